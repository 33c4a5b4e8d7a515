#include "tuning/rmse_objective.h"

#include <limits>

namespace adsbtrack {

int CountTruthRows(const CartesianTrack& track) {
  int n = 0;
  for (const CartesianSample& sample : track.samples) n += sample.has_truth ? 1 : 0;
  return n;
}

int TotalTruthRows(const std::vector<CartesianTrack>& tracks) {
  int n = 0;
  for (const CartesianTrack& track : tracks) n += CountTruthRows(track);
  return n;
}

ceres::CostFunction* NewRmseCostFunction(const CartesianTrack* track, const ImmSettings& settings,
                                         const RunOptions& options, double residual_scale,
                                         ObservationNoiseSource source) {
  auto* functor = new RmseResiduals(track, settings, options, residual_scale, source);
  return new ceres::AutoDiffCostFunction<RmseResiduals, ceres::DYNAMIC, kThetaSize>(
      functor, functor->num_residuals());
}

double EvaluatePooledRmse(const std::vector<CartesianTrack>& tracks, const ImmSettings& settings,
                          const RunOptions& options, const NoiseParameters<double>& noise,
                          ObservationNoiseSource source) {
  const int n = TotalTruthRows(tracks);
  if (n == 0) return std::numeric_limits<double>::quiet_NaN();
  double sum_squared = 0.0;
  std::vector<double> residuals;
  for (const CartesianTrack& track : tracks) {
    const RmseResiduals functor(&track, settings, options, 1.0, source);
    residuals.assign(static_cast<size_t>(functor.num_residuals()), 0.0);
    if (!functor.Evaluate(noise, residuals.data())) {
      return std::numeric_limits<double>::quiet_NaN();
    }
    for (double r : residuals) sum_squared += r * r;
  }
  return std::sqrt(sum_squared / (3.0 * n));
}

}  // namespace adsbtrack
