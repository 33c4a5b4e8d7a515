#include "core/track/metrics.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <utility>

namespace adsbtrack {

namespace {

// The unit horizontal track direction of a row (metrics.h): the truth's velocity, else the
// estimate's; false when neither is fast enough to have one.
bool TrackDirection(const CartesianSample& s, const EstimateRow& row, Eigen::Vector2d* u) {
  for (const Eigen::Vector2d& v : {Eigen::Vector2d(s.truth.segment<2>(3)),
                                  Eigen::Vector2d(row.state.segment<2>(3))}) {
    const double speed_mps = v.norm();
    if (std::isfinite(speed_mps) && speed_mps >= kTrackDirectionMinSpeedMps) {
      *u = v / speed_mps;
      return true;
    }
  }
  return false;
}

}  // namespace

void ErrorMetricsAccumulator::Add(const CartesianSample& s, const EstimateRow& row) {
  // The sums are separate accumulators, each added to in row order: the bits do not depend
  // on whether the NIS and the truth errors are summed in one loop or two.
  // The NIS mean is over fully observed messages (6 degrees of freedom); a message without a
  // velocity has fewer.
  if (std::isfinite(row.nis_cv) && std::isfinite(row.nis_cj) && s.obs.allFinite()) {
    nis_sum_ += row.mu(0) * row.nis_cv + row.mu(1) * row.nis_cj;
    ++nis_count_;
  }
  if (!s.has_truth) return;
  const Eigen::Vector3d error = row.state.head<3>() - s.truth.head<3>();
  sum_squared_ += error.cwiseProduct(error);
  sum_norm_ += error.norm();
  for (int j = 0; j < 3; ++j) {
    const double variance = row.variance(j);
    if (!(std::isfinite(variance) && variance >= 0.0) || !std::isfinite(error(j))) continue;
    ++sigma_count_(j);
    if (std::fabs(error(j)) <= 1.959964 * std::sqrt(variance)) ++sigma_inside_(j);
  }
  Eigen::Vector2d u;
  if (error.head<2>().allFinite() && TrackDirection(s, row, &u)) {
    const double along_m = u.dot(error.head<2>());
    const double cross_m = u.x() * error.y() - u.y() * error.x();
    sum_along_squared_ += along_m * along_m;
    sum_cross_squared_ += cross_m * cross_m;
    ++along_cross_count_;
  }
  if (!row.reinitialised && std::isfinite(row.nees)) {
    nees_sum_ += row.nees;
    ++nees_count_;
    if (row.nees >= 0.2158 && row.nees <= 9.3484) ++nees_inside_;
  }
  ++n_;
}

ErrorMetrics ErrorMetricsAccumulator::Result() const {
  ErrorMetrics m;
  if (nis_count_ > 0) m.nis_mean = nis_sum_ / nis_count_;
  m.n = n_;
  if (nees_count_ > 0) {
    m.nees_mean = nees_sum_ / nees_count_;
    m.nees_in_95_fraction = static_cast<double>(nees_inside_) / nees_count_;
  }
  for (int j = 0; j < 3; ++j) {
    if (sigma_count_(j) > 0) {
      m.sigma_in_95_fraction(j) = static_cast<double>(sigma_inside_(j)) / sigma_count_(j);
    }
  }
  m.along_cross_rows = along_cross_count_;
  if (along_cross_count_ > 0) {
    m.rmse_along_track_m = std::sqrt(sum_along_squared_ / along_cross_count_);
    m.rmse_cross_track_m = std::sqrt(sum_cross_squared_ / along_cross_count_);
  }
  if (m.n == 0) return m;
  const double n = static_cast<double>(m.n);
  m.rmse_x_m = std::sqrt(sum_squared_.x() / n);
  m.rmse_y_m = std::sqrt(sum_squared_.y() / n);
  m.rmse_z_m = std::sqrt(sum_squared_.z() / n);
  m.rmse_total_m = std::sqrt(sum_squared_.sum() / (3.0 * n));
  m.rmse_3d_m = std::sqrt(sum_squared_.sum() / n);
  m.mae_3d_m = sum_norm_ / n;
  return m;
}

ErrorMetrics ComputeErrorMetrics(const CartesianTrack& track, const FilterRun& run) {
  ErrorMetricsAccumulator sums;
  std::vector<double> error_3d_m, t_s;
  const size_t n = std::min(track.samples.size(), run.rows.size());
  for (size_t k = 0; k < n; ++k) {
    const CartesianSample& s = track.samples[k];
    sums.Add(s, run.rows[k]);
    if (!s.has_truth) continue;
    error_3d_m.push_back((run.rows[k].state.head<3>() - s.truth.head<3>()).norm());
    t_s.push_back(s.t_s);
  }
  // Rows without a sample (a run of the track has none) count for the NIS only.
  for (size_t k = n; k < run.rows.size(); ++k) sums.Add(CartesianSample(), run.rows[k]);
  ErrorMetrics m = sums.Result();
  m.error_3d_m = std::move(error_3d_m);
  m.t_s = std::move(t_s);
  return m;
}

}  // namespace adsbtrack
