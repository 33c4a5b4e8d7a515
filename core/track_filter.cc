#include "core/track_filter.h"

#include <Eigen/Cholesky>

namespace adsbtrack {

double PositionNees(const ImmFilter<double>& filter, const Eigen::Vector3d& truth_m) {
  const Eigen::LLT<Eigen::Matrix3d> llt(filter.position_covariance());
  if (llt.info() != Eigen::Success) return kNaN;
  return llt.matrixL().solve(Eigen::Vector3d(filter.state().head<3>() - truth_m)).squaredNorm();
}

FilterRun RunRaw(const CartesianTrack& track) {
  FilterRun run;
  run.rows.resize(track.samples.size());
  for (size_t k = 0; k < track.samples.size(); ++k) {
    run.rows[k].t_s = track.samples[k].t_s;
    run.rows[k].state = track.samples[k].obs;
    run.rows[k].variance.setConstant(kNaN);
    run.rows[k].mu.setConstant(kNaN);
  }
  return run;
}

}  // namespace adsbtrack
