#include "core/track/run_imm_smoother.h"

#include <Eigen/Cholesky>

#include <stdexcept>
#include <string>
#include <utility>

namespace adsbtrack {
namespace {

// e^T P^-1 e with the smoothed fused 3 x 3 position covariance; NaN unless it is PD.
double SmoothedPositionNees(const ImmSmoothedState<double>& s, const Eigen::Vector3d& truth_m) {
  const Eigen::LLT<Eigen::Matrix3d> llt(s.p.topLeftCorner<3, 3>());
  if (llt.info() != Eigen::Success) return kNaN;
  return llt.matrixL().solve(Eigen::Vector3d(s.x.head<3>() - truth_m)).squaredNorm();
}

void WriteSmoothedRow(const ImmSmoothedState<double>& s, const CartesianSample& sample,
                      EstimateRow* row) {
  row->state = s.x.head<6>();
  row->variance = s.p.diagonal().head<6>();
  row->mu = s.mu;
  row->nees = sample.has_truth ? SmoothedPositionNees(s, sample.truth.head<3>()) : kNaN;
}

}  // namespace

void SmoothSegments(const CartesianTrack& track, const ImmSettings& settings,
                    const ImmSmootherStore& steps, FilterRun* run) {
  const size_t n = run->rows.size();
  if (steps.size() != n) {
    throw std::logic_error("SmoothSegments: " + std::to_string(steps.size()) +
                           " recorded steps for " + std::to_string(n) + " rows");
  }
  ImmFilterState<double> filtered;
  NoiseParameters<double> noise, noise_next;
  double dt_s = 0.0, dt_next_s = 0.0;
  ImmSmoothedState<double> states[2];
  size_t begin = 0;
  while (begin < n) {
    size_t end = begin + 1;
    while (end < n && !run->rows[end].reinitialised) ++end;
    // k = end - 1, then back to begin; `next` is the smoothed state at k + 1.
    ImmSmoothedState<double>* next = &states[0];
    ImmSmoothedState<double>* current = &states[1];
    steps.Get(end - 1, &filtered, &dt_next_s, &noise_next);
    ImmSmoothLast(filtered, next);
    WriteSmoothedRow(*next, track.samples[end - 1], &run->rows[end - 1]);
    for (size_t k = end - 1; k-- > begin;) {
      steps.Get(k, &filtered, &dt_s, &noise);
      ImmSmoothBack(settings, filtered, dt_next_s, noise_next, *next, current);
      WriteSmoothedRow(*current, track.samples[k], &run->rows[k]);
      std::swap(next, current);
      dt_next_s = dt_s;
      std::swap(noise, noise_next);
    }
    begin = end;
  }
}

}  // namespace adsbtrack
