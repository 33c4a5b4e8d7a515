#include "core/noise/broadcast_noise.h"

#include <algorithm>

#include "core/util/errors.h"

namespace adsbtrack {
namespace {

enum Component { kX, kY, kZ, kVx, kVy, kVz };

}  // namespace

NoiseSource ParseNoiseSource(const std::string& text) {
  if (text == "estimate") return NoiseSource::kEstimate;
  if (text == "broadcast") return NoiseSource::kBroadcast;
  throw UsageError("--noise must be estimate or broadcast (got '" + text + "')");
}

const char* NoiseSourceName(NoiseSource source) {
  return source == NoiseSource::kBroadcast ? "broadcast" : "estimate";
}

NoiseOrigins ApplyBroadcastSigmas(const BroadcastSigmas& sigmas, Vector6d* r_sigma) {
  NoiseOrigins origins{};
  const auto set = [&](const BroadcastSigma& sigma, Component a, Component b) {
    if (!sigma.known()) return;
    const double value = std::clamp(sigma.sigma, kMinSigma, kMaxSigma);
    (*r_sigma)(a) = value;
    (*r_sigma)(b) = value;
    origins[a] = sigma;
    origins[b] = sigma;
  };
  set(sigmas.position, kX, kY);
  set(sigmas.velocity, kVx, kVy);
  return origins;
}

NoiseOrigins ApplyBroadcastSigmas(const BroadcastSigmas& sigmas, TrackNoiseEstimate* estimate) {
  return ApplyBroadcastSigmas(sigmas, &estimate->noise.r_sigma);
}

}  // namespace adsbtrack
