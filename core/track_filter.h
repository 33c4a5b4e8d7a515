// One filter fed four ways: the IMM-KF run over a CartesianTrack with the noise
// parameters supplied per step by a provider (constant, per-message truth, RNN, adaptive).
//
// Provider concept (a template parameter: no virtual call in the per-step loop):
//   const NoiseParameters<double>& NoiseFor(size_t k, const CartesianSample& s);
//       the 12 sigmas in force for step k, asked before the step (no look-ahead);
//   void Observe(size_t k, const CartesianSample& s, const ImmFilter<double>& filter);
//       called after step k with the updated filter (residuals for adaptive providers);
//   void Reset();  a track re-initialisation (gap) restarts the provider's state;
//   static constexpr bool kReportsSigmas;  estimate CSV carries the 12 sigmas per step.
//
// Time: dt_k = t_k - t_{k-1} from the timestamps (never a fixed period). A gap longer than
// RunOptions::gap_s re-initialises the track from the message after the gap instead of
// predicting across it.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include "core/flight.h"
#include "core/huge_page_allocator.h"
#include "core/imm_filter.h"
#include "core/noise_parameters.h"
#include "core/row_progress.h"

namespace adsbtrack {

// Divergence: `divergence_steps` consecutive messages that every model gates mean the
// track is lost (the filter is confidently elsewhere); it re-initialises from the next one.
struct RunOptions {
  double gap_s = 30.0;       // dt above this re-initialises the track
  int divergence_steps = 5;  // consecutive fully gated messages before a re-initialisation
};

// Why sample k (re)starts the track instead of stepping, the one rule RunImm, the tuners'
// FilterPass and the RNN trainer share:
//   kFirst       k == 0;
//   kGap         dt_k = t_k - t_{k-1} is above gap_s, negative or NaN;
//   kDivergence  the last divergence_steps messages were gated by every model.
enum class Restart { kNone, kFirst, kGap, kDivergence };

inline Restart RestartAt(const CartesianTrack& track, size_t k, int consecutive_gated,
                         const RunOptions& options) {
  if (k == 0) return Restart::kFirst;
  const double dt_s = track.samples[k].t_s - track.samples[k - 1].t_s;
  if (!(dt_s <= options.gap_s) || !(dt_s >= 0.0)) return Restart::kGap;
  if (consecutive_gated >= options.divergence_steps) return Restart::kDivergence;
  return Restart::kNone;
}

struct EstimateRow {
  double t_s = 0.0;
  Vector6d state = Vector6d::Zero();     // fused [x, y, z, vx, vy, vz], grid frame
  Vector6d variance = Vector6d::Zero();  // fused variances of those six
  Eigen::Vector2d mu = Eigen::Vector2d(0.5, 0.5);  // mu_cv, mu_cj
  // Position NEES e^T P_pos^-1 e against the sample's truth, with the fused 3 x 3 position
  // covariance (spread term included); NaN without truth or when P_pos is not positive
  // definite.
  double nees = kNaN;
  double nis_cv = kNaN, nis_cj = kNaN;   // normalised innovation squared per model
  bool reinitialised = false;            // first row of a (re)started track
  bool gated = false;                    // every model rejected this message
};

struct RunEvents {
  int reinitialisations = 0;   // gaps longer than gap_s (the first row not counted)
  int divergence_resets = 0;   // re-initialisations after persistent gating
  int failed_updates = 0;      // steps where neither model could update (non-PD S)
  int gated_messages = 0;      // messages every model rejected (outliers)
  int gated_model_updates = 0; // single-model rejections
  int non_finite_resets = 0;   // steps whose estimate was not finite: track restarted there
};

struct FilterRun {
  std::vector<EstimateRow, HugePageAllocator<EstimateRow>> rows;  // one per input sample
  RunEvents events;
  bool has_sigmas = false;
  // With has_sigmas: the 12 sigmas in force at each row (Theta order, noise_parameters.h);
  // empty otherwise (a constant-noise run's sigmas are its parameters).
  std::vector<Eigen::Matrix<double, kThetaSize, 1>,
              HugePageAllocator<Eigen::Matrix<double, kThetaSize, 1>>>
      sigmas;
};

// The constant-parameter provider (empirical and oracle IMM-KF).
class ConstantNoise {
 public:
  static constexpr bool kReportsSigmas = false;
  explicit ConstantNoise(const NoiseParameters<double>& noise) : noise_(noise) {}
  const NoiseParameters<double>& NoiseFor(size_t, const CartesianSample&) const { return noise_; }
  void Observe(size_t, const CartesianSample&, const ImmFilter<double>&) {}
  void Reset() {}

 private:
  NoiseParameters<double> noise_;
};

// True when the row's state and variances are all finite (out of line: the check stays
// off the filter's inlined hot path).
bool EstimateIsFinite(const EstimateRow& row);
// Throws std::runtime_error: the state is not finite even right after a restart at t_s, so
// the noise parameters themselves cannot be used.
[[noreturn]] void ThrowNonFiniteRestart(double t_s);

// e^T P_pos^-1 e for the position error e = x_hat_pos - truth_pos; NaN when the fused
// position covariance is not positive definite.
double PositionNees(const ImmFilter<double>& filter, const Eigen::Vector3d& truth_m);

// Fills `*run` (resized here) with one row per sample. With `progress`, the rows are
// published to a reader on another thread as they are finished (core/row_progress.h).
template <class Provider>
void RunImm(const CartesianTrack& track, const ImmSettings& settings, const RunOptions& options,
            Provider* provider, FilterRun* run, RowProgress* progress = nullptr) {
  const size_t n = track.samples.size();
  run->events = RunEvents();
  run->has_sigmas = Provider::kReportsSigmas;
  run->rows.assign(n, EstimateRow());
  if constexpr (Provider::kReportsSigmas) {
    run->sigmas.resize(n);
  } else {
    run->sigmas.clear();
  }
  ImmFilter<double> filter(settings);
  int consecutive_gated = 0;
  for (size_t k = 0; k < n; ++k) {
    const CartesianSample& sample = track.samples[k];
    EstimateRow& row = run->rows[k];
    row.t_s = sample.t_s;
    const double dt_s = k == 0 ? 0.0 : sample.t_s - track.samples[k - 1].t_s;
    const Restart why = RestartAt(track, k, consecutive_gated, options);
    const bool restart = why != Restart::kNone;
    if (why == Restart::kGap || why == Restart::kDivergence) {
      ++(why == Restart::kGap ? run->events.reinitialisations : run->events.divergence_resets);
      provider->Reset();
    }
    const NoiseParameters<double>& noise = provider->NoiseFor(k, sample);
    if (restart) {
      filter.Initialize(sample.obs, noise);
      row.reinitialised = true;
      consecutive_gated = 0;
    } else {
      const ImmStepInfo<double> info = filter.Step(dt_s, sample.obs, noise);
      if (!info.ok) ++run->events.failed_updates;
      row.gated = info.all_gated();
      consecutive_gated = row.gated ? consecutive_gated + 1 : 0;
      if (row.gated) {
        ++run->events.gated_messages;
      } else {
        run->events.gated_model_updates += info.gated[kCvModel] + info.gated[kCjModel];
      }
      row.nis_cv = info.nis[kCvModel];
      row.nis_cj = info.nis[kCjModel];
    }
    row.state = filter.state().head<6>();
    row.variance = filter.position_velocity_variance();
    // A non-finite estimate (dt or sigmas so large that a covariance overflows) is caught
    // where it arises: the track restarts from this message, and the run counts it. A
    // restart that is still not finite means the parameters themselves cannot be used.
    if (!EstimateIsFinite(row)) {
      ++run->events.non_finite_resets;
      provider->Reset();
      filter.Initialize(sample.obs, noise);
      row.reinitialised = true;
      row.gated = false;
      row.nis_cv = row.nis_cj = kNaN;
      consecutive_gated = 0;
      row.state = filter.state().head<6>();
      row.variance = filter.position_velocity_variance();
      if (!EstimateIsFinite(row)) ThrowNonFiniteRestart(sample.t_s);
    }
    row.mu = filter.mode_probabilities();
    if (sample.has_truth) row.nees = PositionNees(filter, sample.truth.head<3>());
    if constexpr (Provider::kReportsSigmas) run->sigmas[k] = noise.Flat();
    provider->Observe(k, sample, filter);
    if (progress != nullptr) progress->RowsFinished(k + 1);
  }
  if (progress != nullptr) progress->Publish(n);
}

template <class Provider>
FilterRun RunImm(const CartesianTrack& track, const ImmSettings& settings,
                 const RunOptions& options, Provider* provider) {
  FilterRun run;
  RunImm(track, settings, options, provider, &run);
  return run;
}

// The raw method: the observation itself is the estimate. `run` and `progress` as RunImm's.
void RunRaw(const CartesianTrack& track, FilterRun* run, RowProgress* progress = nullptr);
FilterRun RunRaw(const CartesianTrack& track);

}  // namespace adsbtrack
