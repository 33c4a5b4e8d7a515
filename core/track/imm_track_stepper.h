// The IMM-KF over one aircraft, one message at a time: the per-sample body of RunImm
// (core/track/run_imm.h) as an online object, so that the batch `filter` and the live
// `track` (core/live/) share the one restart, gating and non-finite rule.
//
// Step(sample) on the k-th sample since the stepper was made (k = 0, 1, ...):
//   1. why = RestartBetween(k, t_{k-1}, t_k, consecutive_gated, options):
//        kFirst (k = 0), kGap (dt_k > gap_s, < 0 or NaN), kDivergence (divergence_steps
//        consecutive fully gated messages); a gap or divergence counts an event and calls
//        Provider::Reset();
//   2. noise = Provider::NoiseFor(k, sample) (asked before the step: no look-ahead);
//   3. restart: ImmFilter::Initialize(o_k, noise); otherwise ImmFilter::Step(dt_k, o_k,
//      noise), counting failed updates and gated messages;
//   4. a non-finite fused state or variance restarts from o_k (non_finite_resets); a
//      restart that is still not finite throws std::runtime_error (ThrowNonFiniteRestart);
//      a step whose estimate leaves the physical envelope (RunOptions: the track's ground-speed
//      bound from the highest ground speed it has reported up to and with o_k, and the
//      vertical rate) restarts from o_k too (physical_limit_resets): the filter took a stale
//      velocity or a bad fix for a manoeuvre, and no estimate may run off faster than the
//      aircraft can fly;
//   5. Provider::Observe(k, sample, filter).
// The row gets t_s, the fused state and variances, mu, the per-model NIS, the IMM's
// innovation and its NIS (EstimateRow::nis), NEES (with truth) and the restart / gated
// flags; with Provider::kReportsSigmas, `*sigmas` the 12 sigmas in force.
//
// State carried between steps: the filter, t_{k-1}, k, the gated run length and the highest
// reported ground speed, O(1) per aircraft whatever the number of messages. The provider is
// passed to every Step (it is owned by the caller, beside the stepper) so the pair can be
// moved freely.
#pragma once

#include <cmath>
#include <cstddef>
#include <type_traits>

#include "core/track/flight.h"
#include "core/estimation/imm_filter.h"
#include "core/estimation/noise_parameters.h"
#include "core/estimation/small_ldlt.h"
#include "core/track/filter_run.h"

namespace adsbtrack {

template <class Provider>
class ImmTrackStepper {
 public:
  using SigmaVector = Eigen::Matrix<double, kThetaSize, 1>;

  ImmTrackStepper(const ImmSettings& settings, const RunOptions& options)
      : filter_(settings), options_(options) {}

  // One message. `sigmas` may be null; it is written only with Provider::kReportsSigmas.
  void Step(const CartesianSample& sample, Provider* provider, EstimateRow* row,
            RunEvents* events, SigmaVector* sigmas = nullptr) {
    const size_t k = steps_;
    row->t_s = sample.t_s;
    const double reported_speed_mps = sample.obs.segment<2>(3).norm();
    if (std::isfinite(reported_speed_mps) && !(reported_speed_mps <= max_reported_speed_mps_)) {
      max_reported_speed_mps_ = reported_speed_mps;
    }
    const double speed_limit_mps = TrackGroundSpeedLimitMps(max_reported_speed_mps_, options_);
    const double dt_s = k == 0 ? 0.0 : sample.t_s - previous_t_s_;
    const Restart why = RestartBetween(k, previous_t_s_, sample.t_s, consecutive_gated_,
                                       options_);
    const bool restart = why != Restart::kNone;
    if (why == Restart::kGap || why == Restart::kDivergence) {
      ++(why == Restart::kGap ? events->reinitialisations : events->divergence_resets);
      provider->Reset();
    }
    const NoiseParameters<double>& noise = provider->NoiseFor(k, sample);
    bool tentative_fails = false;
    if (restart) {
      Start(sample, sample.obs, noise, row);
    } else if (fused_since_start_ < options_.confirming_updates &&
               FarFromStart(sample, noise.r_sigma(0), speed_limit_mps)) {
      tentative_fails = true;
    } else {
      ImmPredictedObservation<double> predicted;
      const ImmStepInfo<double> info = filter_.Step(dt_s, sample.obs, noise, &predicted);
      SetInnovation(sample.obs, predicted, row);
      if (!info.ok) ++events->failed_updates;
      row->gated = info.all_gated();
      consecutive_gated_ = info.partly_gated() ? consecutive_gated_ + 1 : 0;
      if (row->gated) {
        ++events->gated_messages;
      } else {
        events->gated_model_updates += info.gated[kCvModel] + info.gated[kCjModel];
        for (int j = 0; j < kObsDim; ++j) {
          if ((info.rejected_components >> j & 1u) == 0) continue;
          ++(j < 3 ? events->rejected_position_components : events->rejected_velocity_components);
        }
      }
      row->nis_cv = info.nis[kCvModel];
      row->nis_cj = info.nis[kCjModel];
      // A message with a gross field does not confirm a tentative track: it disagrees
      // with it as a gated one does.
      if (!info.partly_gated()) {
        ++fused_since_start_;
      } else if (fused_since_start_ < options_.confirming_updates) {
        tentative_fails = true;
      }
    }
    if (tentative_fails) {
      // The tentative track is not confirmed (RunOptions, initiation): it starts again here.
      ++events->initiation_restarts;
      StartAgain(sample, sample.obs, noise, provider, row);
    }
    row->state = filter_.state().head<6>();
    row->variance = filter_.position_velocity_variance();
    // A non-finite estimate (dt or sigmas so large that a covariance overflows) is caught
    // where it arises: the track restarts from this message, and the run counts it. A
    // restart that is still not finite means the parameters themselves cannot be used.
    // An estimate beyond the physical envelope restarts the same way, from the observation
    // with its velocity brought within the envelope (an observed velocity beyond it is no
    // aircraft's either).
    const bool finite = EstimateIsFinite(*row);
    if (!finite || !EstimateIsPhysical(*row, speed_limit_mps, options_)) {
      ++(finite ? events->physical_limit_resets : events->non_finite_resets);
      StartAgain(sample, WithinEnvelope(sample.obs, speed_limit_mps, options_), noise, provider,
                 row);
      row->state = filter_.state().head<6>();
      row->variance = filter_.position_velocity_variance();
      if (!EstimateIsFinite(*row)) ThrowNonFiniteRestart(sample.t_s);
    }
    row->mu = filter_.mode_probabilities();
    if (sample.has_truth) row->nees = PositionNees(filter_, sample.truth.head<3>());
    if constexpr (Provider::kReportsSigmas) {
      if (sigmas != nullptr) *sigmas = noise.Flat();
    }
    provider->Observe(k, sample, filter_);
    previous_t_s_ = sample.t_s;
    ++steps_;
  }

  const ImmFilter<double>& filter() const { return filter_; }
  size_t steps() const { return steps_; }

 private:
  // row->innovation = o - z and row->nis = (o - z)^T S^-1 (o - z) (EstimateRow::nis); NaN
  // when S is not positive definite. An unobserved component (NaN in o) has a NaN innovation
  // and is left out of the NIS: the quadratic form of the observed components' own block of
  // S (its row and column replaced by those of the identity, its innovation by 0).
  static void SetInnovation(const ObsVector<double>& obs,
                            const ImmPredictedObservation<double>& predicted, EstimateRow* row) {
    row->innovation = obs - predicted.z;
    SmallLdlt<double, kObsDim> ldlt;
    if (row->innovation.allFinite()) {
      row->nis = ldlt.Factor(predicted.s) ? ldlt.QuadraticForm(row->innovation) : kNaN;
      return;
    }
    ObsMatrix<double> s = predicted.s;
    ObsVector<double> innovation = row->innovation;
    for (int j = 0; j < kObsDim; ++j) {
      if (std::isfinite(innovation(j))) continue;
      s.row(j).setZero();
      s.col(j).setZero();
      s(j, j) = 1.0;
      innovation(j) = 0.0;
    }
    row->nis = ldlt.Factor(s) ? ldlt.QuadraticForm(innovation) : kNaN;
  }

  // A (re)start at `sample` from the observation `from`: the row is the first of a track, and
  // the track is tentative, from sample's fix (RunOptions, initiation).
  void Start(const CartesianSample& sample, const ObsVector<double>& from,
             const NoiseParameters<double>& noise, EstimateRow* row) {
    filter_.Initialize(from, noise);
    row->reinitialised = true;
    consecutive_gated_ = 0;
    fused_since_start_ = 0;
    start_t_s_ = sample.t_s;
    start_position_m_ = sample.obs.head<3>();
  }

  // Start after this row was stepped or judged (an unconfirmed start, an estimate non-finite
  // or beyond the envelope): the provider forgets, and the row keeps no innovation or gating.
  void StartAgain(const CartesianSample& sample, const ObsVector<double>& from,
                  const NoiseParameters<double>& noise, Provider* provider, EstimateRow* row) {
    provider->Reset();
    Start(sample, from, noise, row);
    row->gated = false;
    row->nis_cv = row->nis_cj = row->nis = kNaN;
    row->innovation.setConstant(kNaN);
  }

  // Whether sample's horizontal position is farther from the start's fix than the track's
  // ground-speed bound covers over the time since (RunOptions, initiation), beyond the two
  // fixes' noise (5 sqrt(2) sigma_p).
  bool FarFromStart(const CartesianSample& sample, double sigma_p_m,
                    double speed_limit_mps) const {
    const double reach_m = speed_limit_mps * (sample.t_s - start_t_s_) +
                           5.0 * std::sqrt(2.0) * sigma_p_m;
    return (sample.obs.head<2>() - start_position_m_.head<2>()).norm() > reach_m;
  }

  ImmFilter<double> filter_;
  RunOptions options_;
  int fused_since_start_ = 0;
  double start_t_s_ = kNaN;
  Eigen::Vector3d start_position_m_ = Eigen::Vector3d::Zero();
  size_t steps_ = 0;
  double previous_t_s_ = kNaN;
  int consecutive_gated_ = 0;
  double max_reported_speed_mps_ = kNaN;  // the highest finite reported ground speed so far
};

}  // namespace adsbtrack
