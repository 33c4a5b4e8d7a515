// The IMM smoother (core/estimation/imm_smoother.h) over a whole track: RunImm with a provider that
// records each step's mode-conditioned filtered state and noise, then one fixed-interval
// smoother per segment (a segment starts at every row RunImm marks `reinitialised`: the
// first, a gap, a divergence or non-finite restart), whose rows are overwritten with the
// smoothed fused state: state, variance (diagonal of the smoothed fused covariance), mu
// (smoothed mode probabilities), nees (against the smoothed position covariance). The
// gating and restart decisions, nis and the events are the forward filter's.
#pragma once

#include <cstddef>
#include <vector>

#include "core/estimation/imm_smoother.h"
#include "core/track/imm_smoother_store.h"
#include "core/track/run_imm.h"

namespace adsbtrack {

// Wraps a RunImm provider; records what the smoother needs of every step, packed
// (core/track/imm_smoother_store.h). RunImm asks NoiseFor(k) and then Observe(k) once
// for every k in order.
template <class Provider>
class SmootherRecorder {
 public:
  static constexpr bool kReportsSigmas = Provider::kReportsSigmas;
  SmootherRecorder(Provider* inner, const CartesianTrack& track)
      : inner_(inner), track_(track), store_(track.samples.size()) {}

  const NoiseParameters<double>& NoiseFor(size_t k, const CartesianSample& s) {
    const NoiseParameters<double>& noise = inner_->NoiseFor(k, s);
    noise_ = noise;
    dt_s_ = k == 0 ? 0.0 : s.t_s - track_.samples[k - 1].t_s;
    return noise;
  }
  void Observe(size_t k, const CartesianSample& s, const ImmFilter<double>& filter) {
    store_.Append(filter.filter_state(), dt_s_, noise_);
    inner_->Observe(k, s, filter);
  }
  void Reset() { inner_->Reset(); }

  const ImmSmootherStore& store() const { return store_; }
  ImmSmootherStore* mutable_store() { return &store_; }

 private:
  Provider* inner_;
  const CartesianTrack& track_;
  ImmSmootherStore store_;
  NoiseParameters<double> noise_;
  double dt_s_ = 0.0;
};

// Overwrites the rows of every segment of `run` with their smoothed estimates; `steps`
// holds every step of the track (steps.size() == run->rows.size()). Memory beyond `steps`:
// two smoothed states.
void SmoothSegments(const CartesianTrack& track, const ImmSettings& settings,
                    const ImmSmootherStore& steps, FilterRun* run);

// RunImm, then SmoothSegments; `progress` is published once, when the rows are final.
template <class Provider>
void RunImmSmoother(const CartesianTrack& track, const ImmSettings& settings,
                    const RunOptions& options, Provider* provider, FilterRun* run,
                    RowProgress* progress = nullptr) {
  SmootherRecorder<Provider> recorder(provider, track);
  RunImm(track, settings, options, &recorder, run);
  recorder.mutable_store()->ShrinkToFit();
  SmoothSegments(track, settings, recorder.store(), run);
  if (progress != nullptr) progress->Publish(track.samples.size());
}

}  // namespace adsbtrack
