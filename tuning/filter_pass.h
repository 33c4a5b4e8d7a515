// One pass of the templated IMM-KF over a CartesianTrack, for the tuning objectives.
//
// This is RunImm's loop (core/track/run_imm.h) for any scalar T (double, ceres::Jet) and one
// constant Theta: the same ImmFilter<T>, the same dt_k = t_k - t_{k-1}, and the same restart
// rule (RestartAt, core/track/run_imm.h), after which the filter is re-initialised from o_k
// instead of stepping. It runs no second copy of the filter maths,
// so the tuners' figures equal those of `adsbtrack filter` with the tuned parameters.
//
// Observation sigmas: Theta's r_sigma (kTheta), or each row's true noise columns where it has
// them (kTrueColumns: the TrueObservationNoise provider of `oracle-tv`, so that its Q can
// be fitted given the true R; rows without the columns keep Theta's r_sigma).
//
// Visitor concept (a template parameter; called once per sample, in order):
//   void operator()(size_t k, const CartesianSample& sample, const ImmFilter<T>& filter,
//                   const PassStep<T>& step);
// `filter` holds the estimate after sample k; `step` says whether k restarted the track
// and, otherwise, carries the step's ImmStepInfo (with log cbar_j, the predicted mode
// probabilities the mixture predictive density needs).
#pragma once

#include <cstddef>

#include "core/track/flight.h"
#include "core/estimation/imm_filter.h"
#include "core/estimation/noise_parameters.h"
#include "core/track/run_imm.h"

namespace adsbtrack {

enum class ObservationNoiseSource { kTheta, kTrueColumns };

template <typename T>
struct PassStep {
  bool restart = true;          // the filter was (re-)initialised from this sample
  ImmStepInfo<T> info;          // valid when !restart
};

template <typename T, class Visitor>
void FilterPass(const CartesianTrack& track, const ImmSettings& settings,
                const RunOptions& options, const NoiseParameters<T>& noise, Visitor* visitor,
                ObservationNoiseSource source = ObservationNoiseSource::kTheta) {
  ImmFilter<T> filter(settings);
  int consecutive_gated = 0;
  NoiseParameters<T> true_r_noise = noise;  // Q of Theta, R of the row (kTrueColumns)
  for (size_t k = 0; k < track.samples.size(); ++k) {
    const CartesianSample& sample = track.samples[k];
    const ObsVector<T> obs = sample.obs.template cast<T>();
    const NoiseParameters<T>* noise_k = &noise;
    if (source == ObservationNoiseSource::kTrueColumns && sample.has_noise_sigma) {
      true_r_noise.r_sigma = TrueObservationSigma(sample).template cast<T>();
      noise_k = &true_r_noise;
    }
    PassStep<T> step;
    step.restart = RestartAt(track, k, consecutive_gated, options) != Restart::kNone;
    if (step.restart) {
      filter.Initialize(obs, *noise_k);
      consecutive_gated = 0;
    } else {
      const T dt_s = T(sample.t_s - track.samples[k - 1].t_s);
      step.info = filter.Step(dt_s, obs, *noise_k);
      consecutive_gated = step.info.partly_gated() ? consecutive_gated + 1 : 0;
    }
    (*visitor)(k, sample, filter, step);
  }
}

}  // namespace adsbtrack
