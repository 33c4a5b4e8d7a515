#include "core/track/run_imm.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace adsbtrack {

double PositionNees(const ImmFilter<double>& filter, const Eigen::Vector3d& truth_m) {
  const Eigen::LLT<Eigen::Matrix3d> llt(filter.position_covariance());
  if (llt.info() != Eigen::Success) return kNaN;
  return llt.matrixL().solve(Eigen::Vector3d(filter.state().head<3>() - truth_m)).squaredNorm();
}

double TrackGroundSpeedLimitMps(double max_reported_mps, const RunOptions& options) {
  if (!std::isfinite(max_reported_mps)) return options.max_ground_speed_mps;
  return std::min(options.max_ground_speed_mps,
                  kEnvelopeReportedSpeedFactor * max_reported_mps +
                      kEnvelopeReportedSpeedMarginMps);
}

bool EstimateIsPhysical(const EstimateRow& row, double ground_speed_limit_mps,
                        const RunOptions& options) {
  const double vx = row.state(3), vy = row.state(4);
  return vx * vx + vy * vy <= ground_speed_limit_mps * ground_speed_limit_mps &&
         std::fabs(row.state(5)) <= options.max_vertical_rate_mps;
}

ObsVector<double> WithinEnvelope(const ObsVector<double>& obs, double ground_speed_limit_mps,
                                 const RunOptions& options) {
  ObsVector<double> bounded = obs;
  const double speed = std::hypot(obs(3), obs(4));
  if (speed > ground_speed_limit_mps) {
    bounded(3) *= ground_speed_limit_mps / speed;
    bounded(4) *= ground_speed_limit_mps / speed;
  }
  bounded(5) = std::clamp(obs(5), -options.max_vertical_rate_mps, options.max_vertical_rate_mps);
  return bounded;
}

bool EstimateIsFinite(const EstimateRow& row) {
  return row.state.allFinite() && row.variance.allFinite();
}

void ThrowNonFiniteRestart(double t_s) {
  std::ostringstream t;  // 1.7e+09, not 1700000000.000000 (or 300 digits for 1e300)
  t.precision(15);
  t << t_s;
  throw std::runtime_error("the filter state is not finite even after a restart at t = " +
                           t.str() + " s: the noise parameters cannot be used");
}

void RunRaw(const CartesianTrack& track, FilterRun* run, RowProgress* progress,
            const RunOptions& options) {
  const size_t n = track.samples.size();
  *run = FilterRun();
  run->rows.resize(n);
  for (size_t k = 0; k < n; ++k) {
    EstimateRow& row = run->rows[k];
    row.t_s = track.samples[k].t_s;
    row.state = track.samples[k].obs;
    row.variance.setConstant(kNaN);
    row.mu.setConstant(kNaN);
    row.reinitialised = RestartAt(track, k, 0, options) != Restart::kNone;
    if (progress != nullptr) progress->RowsFinished(k + 1);
  }
  if (progress != nullptr) progress->Publish(n);
}

FilterRun RunRaw(const CartesianTrack& track) {
  FilterRun run;
  RunRaw(track, &run);
  return run;
}

}  // namespace adsbtrack
