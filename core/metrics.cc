#include "core/metrics.h"

#include <Eigen/Cholesky>

#include <cmath>

namespace adsbtrack {

ErrorMetrics ComputeErrorMetrics(const CartesianTrack& track, const FilterRun& run) {
  ErrorMetrics m;
  Eigen::Vector3d sum_squared = Eigen::Vector3d::Zero();
  double sum_norm = 0.0;
  double nees_sum = 0.0, nis_sum = 0.0;
  int nees_count = 0, nees_inside = 0, nis_count = 0;
  for (const EstimateRow& row : run.rows) {
    if (std::isfinite(row.nis_cv) && std::isfinite(row.nis_cj)) {
      nis_sum += row.mu(0) * row.nis_cv + row.mu(1) * row.nis_cj;
      ++nis_count;
    }
  }
  if (nis_count > 0) m.nis_mean = nis_sum / nis_count;
  for (size_t k = 0; k < track.samples.size() && k < run.rows.size(); ++k) {
    const CartesianSample& s = track.samples[k];
    if (!s.has_truth) continue;
    const Eigen::Vector3d error = run.rows[k].state.head<3>() - s.truth.head<3>();
    sum_squared += error.cwiseProduct(error);
    const double norm = error.norm();
    sum_norm += norm;
    m.error_3d_m.push_back(norm);
    if (!run.rows[k].reinitialised && std::isfinite(run.rows[k].nees)) {
      const double nees = run.rows[k].nees;
      nees_sum += nees;
      ++nees_count;
      if (nees >= 0.2158 && nees <= 9.3484) ++nees_inside;
    }
    m.t_s.push_back(s.t_s);
    ++m.n;
  }
  if (nees_count > 0) {
    m.nees_mean = nees_sum / nees_count;
    m.nees_in_95_fraction = static_cast<double>(nees_inside) / nees_count;
  }
  if (m.n == 0) return m;
  const double n = static_cast<double>(m.n);
  m.rmse_x_m = std::sqrt(sum_squared.x() / n);
  m.rmse_y_m = std::sqrt(sum_squared.y() / n);
  m.rmse_z_m = std::sqrt(sum_squared.z() / n);
  m.rmse_total_m = std::sqrt(sum_squared.sum() / (3.0 * n));
  m.rmse_3d_m = std::sqrt(sum_squared.sum() / n);
  m.mae_3d_m = sum_norm / n;
  return m;
}

Json ErrorMetricsToJson(const ErrorMetrics& m) {
  Json json = Json::Object();
  json.Set("rmse_x_m", Json(m.rmse_x_m));
  json.Set("rmse_y_m", Json(m.rmse_y_m));
  json.Set("rmse_z_m", Json(m.rmse_z_m));
  json.Set("rmse_total_m", Json(m.rmse_total_m));
  json.Set("rmse_3d_m", Json(m.rmse_3d_m));
  json.Set("mae_3d_m", Json(m.mae_3d_m));
  json.Set("n", Json(m.n));
  json.Set("nees_mean", Json(m.nees_mean));
  json.Set("nees_in_95_fraction", Json(m.nees_in_95_fraction));
  json.Set("nis_mean", Json(m.nis_mean));
  return json;
}

}  // namespace adsbtrack
