// What a filter run over a track produces and the rules it follows, shared by the batch
// loop (RunImm, core/track/run_imm.h) and the online stepper (core/track/imm_track_stepper.h):
// run options, the restart rule, the estimate row, the health counts, the constant-noise
// provider. The Provider concept is described in core/track/run_imm.h.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include "core/track/flight.h"
#include "core/util/huge_page_allocator.h"
#include "core/estimation/imm_filter.h"
#include "core/estimation/noise_parameters.h"

namespace adsbtrack {

// Divergence: `divergence_steps` consecutive messages that every model gates, whole or by a
// gross field (ImmStepInfo::partly_gated, core/estimation/imm_filter.h), mean the track
// is lost (the filter is confidently elsewhere); it re-initialises from the next one.
// Physical envelope: an estimate faster than any aircraft ADS-B tracks (ground speed above
// max_ground_speed_mps or vertical rate above max_vertical_rate_mps) is no aircraft's state;
// the track restarts at that message from its observation. 600 m/s (Mach 2 at altitude) is
// far above the fastest civil ground speeds (about 360 m/s in a jet stream), and 300 m/s
// (59,000 ft/min) above any climb or dive; both are above the speeds the recorded truths of
// the development sets reach where their tracks jump (490 m/s, 225 m/s), so that the
// envelope catches a filter running off, never an aircraft. Per track the ground-speed bound
// is lower once the aircraft has reported its speed: an aircraft's class shows in its own
// reports, and a glider or a helicopter that has reported at most v is not flying at
//   TrackGroundSpeedLimitMps = min(max_ground_speed_mps, 2 v + 100 m/s)
// (kEnvelopeReportedSpeedFactor, kEnvelopeReportedSpeedMarginMps): a dive, a jet stream or a
// climb-out's acceleration between two reports stays far inside it. A glider that teleports
// 5 km in 12 s (two sources on one address) otherwise becomes a 578 m/s estimate that the
// 600 m/s bound lets through.
// Initiation (M of N with M = N = confirming_updates): a (re)started track is tentative until
// that many messages after its start have been fused. While it is, a message that every model
// gates, whole or by a gross field, or (in the truth-free default) whose horizontal fix is
// inconsistent with the track beyond a whole-second stamp error (ImmStepInfo::partly_gated),
// or whose position is farther from the start's fix than the track's ground-speed bound allows
// over the time since, restarts the track at that message from its observation: one bad fix at the
// start (a stale position under a new stamp) is not followed for divergence_steps messages,
// nor taken for a velocity.
inline constexpr double kEnvelopeReportedSpeedFactor = 2.0;
inline constexpr double kEnvelopeReportedSpeedMarginMps = 100.0;

struct RunOptions {
  double gap_s = 30.0;       // dt above this re-initialises the track
  int divergence_steps = 5;  // consecutive partly gated messages before a re-initialisation
  double max_ground_speed_mps = 600.0;   // sqrt(vx^2 + vy^2) of the estimate, grid frame
  double max_vertical_rate_mps = 300.0;  // |vz| of the estimate
  int confirming_updates = 3;  // fused messages after a (re)start before it is confirmed
};

// Why sample k (re)starts the track instead of stepping, the one rule RunImm, the tuners'
// FilterPass and the RNN trainer share:
//   kFirst       k == 0;
//   kGap         dt_k = t_k - t_{k-1} is above gap_s, negative or NaN;
//   kDivergence  the last divergence_steps messages were gated by every model (partly_gated).
enum class Restart { kNone, kFirst, kGap, kDivergence };

// The same rule from the times alone, for a stepper that keeps only t_{k-1}
// (core/track/imm_track_stepper.h); `previous_t_s` is ignored when k == 0.
inline Restart RestartBetween(size_t k, double previous_t_s, double t_s, int consecutive_gated,
                              const RunOptions& options) {
  if (k == 0) return Restart::kFirst;
  const double dt_s = t_s - previous_t_s;
  if (!(dt_s <= options.gap_s) || !(dt_s >= 0.0)) return Restart::kGap;
  if (consecutive_gated >= options.divergence_steps) return Restart::kDivergence;
  return Restart::kNone;
}

inline Restart RestartAt(const CartesianTrack& track, size_t k, int consecutive_gated,
                         const RunOptions& options) {
  return RestartBetween(k, k == 0 ? kNaN : track.samples[k - 1].t_s, track.samples[k].t_s,
                        consecutive_gated, options);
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
  // The IMM's one-step prediction error before this row's update, in the grid frame:
  // innovation = o_k - z with z, S the predictive moments of o_k mixed over the models
  // with the predicted mode probabilities cbar (ImmPredictedObservation, imm_filter.h), and
  //   nis = innovation^T S^-1 innovation   (S = L D L^T, small_ldlt.h),
  // chi-square with 6 degrees of freedom when the models and noise are right. One number
  // for the IMM rather than mu-weighted nis_cv, nis_cj: the mixture's S carries the spread
  // between the models' predictions, which a weighted average of the per-model NIS leaves
  // out, and the sum of chi-square variables weighted by mu is not chi-square. NaN on the
  // first row of a (re)started track (no prediction) and for methods without one (raw,
  // kf6d); the smoother keeps the forward filter's.
  double nis = kNaN;
  Vector6d innovation = Vector6d::Constant(kNaN);  // [x, y, z] m, [vx, vy, vz] m/s
  bool reinitialised = false;            // first row of a (re)started track
  bool gated = false;                    // every model rejected this message
};

struct RunEvents {
  int reinitialisations = 0;   // gaps longer than gap_s (the first row not counted)
  int divergence_resets = 0;   // re-initialisations after persistent gating
  int failed_updates = 0;      // steps where neither model could update (non-PD S)
  int gated_messages = 0;      // messages every model rejected (outliers)
  int gated_model_updates = 0; // single-model rejections
  // Components the per-component outlier test left out of an update (ImmSettings::
  // outlier_probability): positions (x, y, z) and velocities (vx, vy, vz), one count each.
  int rejected_position_components = 0;
  int rejected_velocity_components = 0;
  int non_finite_resets = 0;   // steps whose estimate was not finite: track restarted there
  int physical_limit_resets = 0;  // estimates beyond RunOptions' envelope: restarted there
  int initiation_restarts = 0;    // tentative tracks restarted (RunOptions, initiation)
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
// The ground-speed bound of a track whose highest reported ground speed so far is
// max_reported_mps (NaN: none reported yet, the bound is options.max_ground_speed_mps):
// min(max_ground_speed_mps, kEnvelopeReportedSpeedFactor max_reported_mps +
// kEnvelopeReportedSpeedMarginMps), m/s (RunOptions, physical envelope).
double TrackGroundSpeedLimitMps(double max_reported_mps, const RunOptions& options);
// True when the row's velocity is within the physical envelope: ground speed at most
// ground_speed_limit_mps, |vertical rate| at most options.max_vertical_rate_mps.
bool EstimateIsPhysical(const EstimateRow& row, double ground_speed_limit_mps,
                        const RunOptions& options);
// `obs` with its horizontal velocity scaled down to ground_speed_limit_mps and its vertical
// rate clamped to +-max_vertical_rate_mps where they exceed them; unchanged otherwise.
ObsVector<double> WithinEnvelope(const ObsVector<double>& obs, double ground_speed_limit_mps,
                                 const RunOptions& options);
// Throws std::runtime_error: the state is not finite even right after a restart at t_s, so
// the noise parameters themselves cannot be used.
[[noreturn]] void ThrowNonFiniteRestart(double t_s);

// e^T P_pos^-1 e for the position error e = x_hat_pos - truth_pos; NaN when the fused
// position covariance is not positive definite.
double PositionNees(const ImmFilter<double>& filter, const Eigen::Vector3d& truth_m);

}  // namespace adsbtrack
