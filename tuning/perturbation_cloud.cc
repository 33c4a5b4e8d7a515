#include "tuning/perturbation_cloud.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "tuning/multi_start.h"
#include "tuning/rmse_objective.h"

namespace adsbtrack {

std::vector<LogSigmaVector> PerturbationCloud(const LogSigmaVector& center,
                                              const LogSigmaBounds& bounds,
                                              const PerturbationCloudOptions& options) {
  if (options.samples < 0 || !(options.max_factor >= 1.0)) {
    throw std::invalid_argument("PerturbationCloud: samples >= 0 and max_factor >= 1");
  }
  bool held[kThetaSize] = {};
  for (int i : options.held) {
    if (i < 0 || i >= kThetaSize) throw std::invalid_argument("PerturbationCloud: bad index");
    held[i] = true;
  }
  const double half_width = std::log(options.max_factor);
  std::mt19937_64 engine(options.seed);
  std::vector<LogSigmaVector> points;
  points.reserve(static_cast<size_t>(options.samples));
  for (int s = 0; s < options.samples; ++s) {
    LogSigmaVector point = center;
    for (int i = 0; i < kThetaSize; ++i) {
      const double u = static_cast<double>(engine() >> 11) * 0x1.0p-53;  // [0, 1)
      if (!held[i]) point(i) += half_width * (2.0 * u - 1.0);
    }
    points.push_back(ClampToBounds(point, bounds));
  }
  return points;
}

CloudBest BestOfPerturbationCloud(const std::vector<CartesianTrack>& tracks,
                                  const ImmSettings& settings, const RunOptions& run,
                                  const LogSigmaBounds& bounds, const LogSigmaVector& center,
                                  const PerturbationCloudOptions& options) {
  const std::vector<LogSigmaVector> points = PerturbationCloud(center, bounds, options);
  std::vector<double> rmse_m(points.size(), kNaN);
  RunParallel(static_cast<int>(points.size()), std::max(1, options.threads), [&](int s) {
    const size_t index = static_cast<size_t>(s);
    rmse_m[index] = EvaluatePooledRmse(tracks, settings, run,
                                       FromLogSigma(points[index].data()),
                                       options.observation_noise);
  });
  CloudBest best;
  for (size_t s = 0; s < points.size(); ++s) {
    if (std::isfinite(rmse_m[s]) && !(rmse_m[s] >= best.rmse_m)) {
      best.log_sigma = points[s];
      best.rmse_m = rmse_m[s];
      best.index = static_cast<int>(s);
    }
  }
  return best;
}

}  // namespace adsbtrack
