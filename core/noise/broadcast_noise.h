// Measurement noise from what an aircraft broadcasts of its own accuracy (`filter` and
// `track` with --noise=broadcast): the per-axis sigmas of core/track/broadcast_sigmas.h put
// into R, component by component, over the track's noise estimate as the fallback.
//
//   r_sigma = [x_m, y_m, z_m, vx_mps, vy_mps, vz_mps] (noise_parameters.h):
//     x, y    <- position.sigma (NACp, or NUCp for ADS-B version 0) when known
//     vx, vy  <- velocity.sigma (NACv, or NUCr for version 0) when known
//     z, vz   <- always the estimate's (no category bounds the altitude or the vertical
//                rate per axis: GVA bounds the geometric altitude only, and is not read)
//     any component the aircraft does not give keeps the estimate's value.
//   The process noise (sigma_vw, sigma_jw) is never touched.
// The sigmas are the 95 % bounds of DO-260B / DO-260 divided by sqrt(-2 ln 0.05) = 2.4477
// (a circular 2-D Gaussian; core/io/modes/accuracy.h has the tables), in the grid frame as
// they are: the Gauss-Krueger grid rotates east/north by the meridian convergence, which an
// isotropic horizontal sigma does not see, and scales it by k (at most 1.0004 within 3 deg of
// the central meridian).
//
// WARNING 1: the categories are upper bounds ("EPU < 30 m"): a receiver usually does better,
//   so R from them is conservative, often much larger than the noise the estimate measures.
// WARNING 2: NUCp (version 0) bounds the navigation solution's containment radius, not a
//   measured accuracy.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <utility>

#include "core/estimation/noise_parameters.h"
#include "core/noise/track_noise_estimate.h"
#include "core/track/broadcast_sigmas.h"
#include "core/track/flight.h"

namespace adsbtrack {

// Where the measurement noise R comes from (--noise): each track's noise estimate, or the
// aircraft's broadcast categories over it.
enum class NoiseSource { kEstimate, kBroadcast };
// "estimate" | "broadcast"; anything else is a UsageError naming the spellings.
NoiseSource ParseNoiseSource(const std::string& text);
const char* NoiseSourceName(NoiseSource source);

// Where each r_sigma component came from: a known category, or kNone (the estimate's).
using NoiseOrigins = std::array<BroadcastSigma, 6>;

// Sets the components of *r_sigma that `sigmas` gives (clamped to [kMinSigma, kMaxSigma]);
// returns each component's origin.
NoiseOrigins ApplyBroadcastSigmas(const BroadcastSigmas& sigmas, Vector6d* r_sigma);
// The same on a track's estimate: estimate->noise.r_sigma.
NoiseOrigins ApplyBroadcastSigmas(const BroadcastSigmas& sigmas, TrackNoiseEstimate* estimate);

// A noise provider (core/track/run_imm.h's concept) that is `Base`'s with the aircraft's
// latest broadcast sigmas over it, per message: SetBroadcast before each step gives the
// categories in force at that message (the live tracker, where no whole track exists).
template <class Base>
class BroadcastNoise {
 public:
  static constexpr bool kReportsSigmas = Base::kReportsSigmas;

  explicit BroadcastNoise(Base base) : base_(std::move(base)) {}

  void SetBroadcast(const BroadcastSigmas& sigmas) { sigmas_ = sigmas; }
  const BroadcastSigmas& broadcast() const { return sigmas_; }

  const NoiseParameters<double>& NoiseFor(size_t k, const CartesianSample& sample) {
    noise_ = base_.NoiseFor(k, sample);
    ApplyBroadcastSigmas(sigmas_, &noise_.r_sigma);
    return noise_;
  }
  template <class Filter>
  void Observe(size_t k, const CartesianSample& sample, const Filter& filter) {
    base_.Observe(k, sample, filter);
  }
  // The base's velocity screen (OnlineTrackNoise::Screen); instantiated only where used.
  bool Screen(CartesianSample* sample) { return base_.Screen(sample); }
  void Reset() { base_.Reset(); }

  const Base& base() const { return base_; }

 private:
  Base base_;
  BroadcastSigmas sigmas_;
  NoiseParameters<double> noise_;
};

}  // namespace adsbtrack
