// Error figures against the truth (docs/interfaces.md, "Metrics JSON"), over the rows that
// carry truth, in the grid frame (metres):
//   rmse_x_m, rmse_y_m, rmse_z_m   per-axis RMSE
//   rmse_total_m                   sqrt(1/(3N) sum(dx^2 + dy^2 + dz^2))  (the paper's total)
//   rmse_3d_m                      sqrt(1/N sum |e|^2) = sqrt(3) rmse_total_m
//   mae_3d_m                       1/N sum |e|                           (Fig. 5a's mean)
// Consistency (filters only): nees_mean = mean of e^T P_pos^-1 e (3 degrees of freedom: a
// consistent filter averages 3) and the fraction of steps inside the two-sided 95 %
// chi-square(3) interval [0.216, 9.348]; nis_mean = mean of the mode-weighted NIS
// (6 degrees of freedom: 6 when consistent).
// Along and across the track (the decomposition of EUROCONTROL's SASS-C surveillance
// analysis): the horizontal error e_h = (e_x, e_y) split on the unit track direction u,
//   e_along = e_h . u,   e_cross = u_x e_y - u_y e_x,   e_along^2 + e_cross^2 = |e_h|^2,
// u from the truth's horizontal velocity when it is at least kTrackDirectionMinSpeedMps
// (an input with true_speed_mps), else from the estimate's; a row where neither is (a hover,
// no velocity) is left out of both. rmse_along_track_m = sqrt(1/M sum e_along^2) over those M
// rows, and the same across.
#pragma once

#include <vector>

#include "core/track/flight.h"
#include "core/track/run_imm.h"

namespace adsbtrack {

inline constexpr double kTrackDirectionMinSpeedMps = 1.0;

struct ErrorMetrics {
  double rmse_x_m = kNaN, rmse_y_m = kNaN, rmse_z_m = kNaN;
  double rmse_total_m = kNaN, rmse_3d_m = kNaN, mae_3d_m = kNaN;
  int n = 0;
  double nees_mean = kNaN, nees_in_95_fraction = kNaN, nis_mean = kNaN;
  // Per axis (x, y, z): the fraction of rows with truth and a finite variance whose error
  // lies within +-1.959964 sigma (sigma = sqrt of the row's variance of that axis, the
  // estimate CSV's sigma_*_m): 0.95 when the sigmas are honest and the errors Gaussian.
  Eigen::Vector3d sigma_in_95_fraction = Eigen::Vector3d::Constant(kNaN);
  // The horizontal error along and across the track (the header), and over how many rows.
  double rmse_along_track_m = kNaN, rmse_cross_track_m = kNaN;
  int along_cross_rows = 0;
  std::vector<double> error_3d_m;  // per row with truth
  std::vector<double> t_s;         // the matching times
};

ErrorMetrics ComputeErrorMetrics(const CartesianTrack& track, const FilterRun& run);

// The same figures as running sums, one (sample, row) pair at a time in track order, with
// no per-row storage (the streaming `filter`): after adding the rows of ComputeErrorMetrics'
// tracks in the same order, Result() is its result to the bit, without the per-row series
// (error_3d_m, t_s stay empty).
class ErrorMetricsAccumulator {
 public:
  void Add(const CartesianSample& sample, const EstimateRow& row);
  ErrorMetrics Result() const;

 private:
  Eigen::Vector3d sum_squared_ = Eigen::Vector3d::Zero();  // m^2 per axis
  double sum_norm_ = 0.0;                                  // m
  double nees_sum_ = 0.0, nis_sum_ = 0.0;
  int n_ = 0, nees_count_ = 0, nees_inside_ = 0, nis_count_ = 0;
  Eigen::Vector3i sigma_count_ = Eigen::Vector3i::Zero(), sigma_inside_ = Eigen::Vector3i::Zero();
  double sum_along_squared_ = 0.0, sum_cross_squared_ = 0.0;  // m^2
  int along_cross_count_ = 0;
};

}  // namespace adsbtrack
