// The truth-free noise estimate of `filter`'s default (core/noise/track_noise_estimate.h) made
// causal, for live tracking (`adsbtrack track` without --params): a provider for
// ImmTrackStepper / RunImm (core/track/run_imm.h's provider concept) that re-estimates the
// noise from the aircraft's own recent messages while it flies.
//
//   - messages 1 .. kOnlineFirstEstimate-1 of an aircraft: the documented defaults
//     (NoiseParameters<double>(), the peer reference's 10 m / 1 m/s);
//   - at kOnlineFirstEstimate messages after a start, then every kOnlineReestimateEvery
//     messages: the noise over the last kOnlineNoiseWindow messages (a ring buffer), the
//     aircraft's first estimate a full likelihood fit (EstimateTrackNoise), later ones a local
//     refinement of the last estimate (RefineTrackNoise), so R and Q follow
//     the receiver and the aircraft with no look-ahead: the sigmas in force at message k come
//     from messages < k;
//   - a restart (gap, divergence, non-finite) empties the window, as the fit must not span a
//     gap, and keeps the estimate in force (the aircraft is the same);
//   - at each estimate, the window's velocities are checked against its positions
//     (FindContradictedVelocities, core/noise/velocity_consistency.h, as `filter` checks a
//     whole track), and the estimate is refined without the contradicted ones;
//   - every kOnlineTrustCheckEvery messages, the last kOnlineTrustEvidence messages as
//     received (a second ring buffer that restarts do not empty) are checked the same way,
//     with the sigma_p in force. When they find the aircraft's horizontal velocities (or
//     vertical rates) untrusted, Screen leaves them out of every message until a later check
//     trusts them again. This buffer survives restarts because a velocity that contradicts
//     the positions makes the filter restart (an unconfirmed start, divergence) every few
//     messages, faster than the window could fill; a velocity already fused is not undone.
//
// Memory: (kOnlineNoiseWindow + kOnlineTrustEvidence) x (t_s + 6 observations) = 36.96 KB per
// aircraft in view.
// Cost: one refinement over the window every 120 messages, about 25 passes of a two-state
// filter over at most 600 messages per axis (docs/performance.md).
#pragma once

#include <cstddef>
#include <vector>

#include "core/track/flight.h"
#include "core/estimation/imm_filter.h"
#include "core/estimation/noise_parameters.h"
#include "core/noise/track_noise_estimate.h"
#include "core/noise/velocity_consistency.h"

namespace adsbtrack {

inline constexpr int kOnlineNoiseWindow = 600;     // messages (10 min at 1 Hz)
inline constexpr int kOnlineFirstEstimate = 30;    // messages before the first estimate
inline constexpr int kOnlineReestimateEvery = 120;  // messages between later estimates
inline constexpr int kOnlineTrustEvidence = 60;     // messages the velocity trust is judged on
inline constexpr int kOnlineTrustCheckEvery = 10;   // messages between trust checks

class OnlineTrackNoise {
 public:
  static constexpr bool kReportsSigmas = false;

  explicit OnlineTrackNoise(const NoiseParameters<double>& defaults = NoiseParameters<double>());

  const NoiseParameters<double>& NoiseFor(size_t, const CartesianSample&) const { return noise_; }
  // Before the filter's step: sets to NaN (unobserved) the velocity components the last
  // estimate found untrusted; returns true when it left out a finite one. Observe then
  // windows the message as it came.
  bool Screen(CartesianSample* sample);
  void Observe(size_t k, const CartesianSample& sample, const ImmFilter<double>& filter);
  void Reset();

  // The sigmas in force and how many estimates have been made.
  const NoiseParameters<double>& noise() const { return noise_; }
  int estimates() const { return estimates_; }
  // The last estimate's verdict on the aircraft's velocities.
  bool horizontal_velocity_trusted() const { return (untrusted_ & kHorizontalVelocityBit) == 0; }
  bool vertical_rate_trusted() const { return (untrusted_ & kVerticalRateBit) == 0; }

 private:
  struct Message {
    double t_s;
    Vector6d obs;
  };

  NoiseParameters<double> noise_;
  TrackNoiseEstimate estimate_;  // the last estimate (unfitted before the first)
  void CheckTrust();

  std::vector<Message> window_;  // ring buffer of the last kOnlineNoiseWindow messages
  size_t next_ = 0;              // where the next message goes once the window is full
  std::vector<Message> evidence_;  // ring buffer of the last kOnlineTrustEvidence messages
  size_t evidence_next_ = 0;
  int since_trust_check_ = 0;
  int since_estimate_ = 0;       // messages since the last estimate (or the restart)
  bool estimated_since_restart_ = false;
  int estimates_ = 0;
  // The last trust check's untrusted velocities (kHorizontalVelocityBit, kVerticalRateBit).
  unsigned char untrusted_ = 0;
  // The last screened message as received (Observe windows it instead of the screened one).
  double screened_t_s_ = kNaN;
  Vector6d screened_obs_ = Vector6d::Zero();
};

}  // namespace adsbtrack
