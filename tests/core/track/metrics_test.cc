// The error figures of core/track/metrics.h: the sigma columns' per-axis coverage and the
// horizontal error along and across the track.
#include "core/track/metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace adsbtrack {
namespace {

// Ten rows with truth, sigma 2 m on every axis: x errors 0..9 m (within 1.96 x 2 = 3.92 m:
// 0, 1, 2, 3), y errors all 1 m, z the same as x but one row's variance NaN (not counted).
TEST(ErrorMetrics, CountsTheRowsWhoseTruthLiesWithinTheSigmaColumns95Interval) {
  CartesianTrack track;
  FilterRun run;
  for (int k = 0; k < 10; ++k) {
    CartesianSample sample;
    sample.t_s = k;
    sample.has_truth = true;
    sample.truth.setZero();
    sample.obs.setZero();
    track.samples.push_back(sample);
    EstimateRow row;
    row.t_s = k;
    row.state << k, 1.0, k, 0.0, 0.0, 0.0;
    row.variance.setConstant(4.0);
    if (k == 9) row.variance(2) = kNaN;
    run.rows.push_back(row);
  }
  const ErrorMetrics m = ComputeErrorMetrics(track, run);
  EXPECT_DOUBLE_EQ(m.sigma_in_95_fraction(0), 0.4);
  EXPECT_DOUBLE_EQ(m.sigma_in_95_fraction(1), 1.0);
  EXPECT_DOUBLE_EQ(m.sigma_in_95_fraction(2), 4.0 / 9.0);
  // The streaming accumulator gives the same.
  ErrorMetricsAccumulator sums;
  for (size_t k = 0; k < track.samples.size(); ++k) sums.Add(track.samples[k], run.rows[k]);
  EXPECT_EQ(sums.Result().sigma_in_95_fraction, m.sigma_in_95_fraction);
  // Without truth, or without variances (raw, kf6d), there is nothing to count.
  for (CartesianSample& sample : track.samples) sample.has_truth = false;
  EXPECT_TRUE(ComputeErrorMetrics(track, run).sigma_in_95_fraction.array().isNaN().all());
}

// Four rows, the estimate 3 m ahead and 4 m to the left of a truth flying north-east: 3 m
// along and 4 m across whichever way the axes lie. The first two rows take the direction from
// the truth's velocity (the estimate's points east); the third, without a true velocity, from
// the estimate's, which points south-east here: 3 m across (left of it), -4 m along. The
// fourth has no velocity fast enough to give a direction and is left out.
TEST(ErrorMetrics, SplitsTheHorizontalErrorAlongAndAcrossTheTrack) {
  const Eigen::Vector2d u = Eigen::Vector2d(1.0, 1.0).normalized();  // north-east
  const Eigen::Vector2d left(-u.y(), u.x());
  const Eigen::Vector2d error = 3.0 * u + 4.0 * left;
  CartesianTrack track;
  FilterRun run;
  for (int k = 0; k < 4; ++k) {
    CartesianSample sample;
    sample.t_s = k;
    sample.has_truth = true;
    sample.truth << 100.0 * k, 50.0, 10.0, 0.0, 0.0, 0.0;
    if (k < 2) sample.truth.segment<2>(3) = 80.0 * u;
    sample.obs = sample.truth;
    track.samples.push_back(sample);
    EstimateRow row;
    row.t_s = k;
    row.state = sample.truth;
    row.state.head<2>() += error;
    row.state.segment<2>(3) = k < 2 ? Eigen::Vector2d(60.0, 0.0)
                              : k == 2 ? Eigen::Vector2d(u.y(), -u.x()) * 60.0  // south-east
                                       : Eigen::Vector2d(0.3, 0.0);
    row.variance.setConstant(1.0);
    run.rows.push_back(row);
  }
  const ErrorMetrics m = ComputeErrorMetrics(track, run);
  EXPECT_EQ(m.along_cross_rows, 3);
  // Rows 0, 1: 3 along, 4 across; row 2 (direction south-east): -4 along, 3 across.
  EXPECT_NEAR(m.rmse_along_track_m, std::sqrt((9.0 + 9.0 + 16.0) / 3.0), 1e-12);
  EXPECT_NEAR(m.rmse_cross_track_m, std::sqrt((16.0 + 16.0 + 9.0) / 3.0), 1e-12);
  // The split keeps the horizontal error: along^2 + across^2 = |e_h|^2 on every counted row.
  EXPECT_NEAR(m.rmse_along_track_m * m.rmse_along_track_m +
                  m.rmse_cross_track_m * m.rmse_cross_track_m,
              25.0, 1e-9);
  ErrorMetricsAccumulator sums;
  for (size_t k = 0; k < track.samples.size(); ++k) sums.Add(track.samples[k], run.rows[k]);
  EXPECT_EQ(sums.Result().rmse_along_track_m, m.rmse_along_track_m);
  EXPECT_EQ(sums.Result().rmse_cross_track_m, m.rmse_cross_track_m);
  // No row with a direction: nothing to split.
  for (EstimateRow& row : run.rows) row.state.segment<2>(3).setZero();
  for (CartesianSample& sample : track.samples) sample.truth.segment<2>(3).setZero();
  const ErrorMetrics none = ComputeErrorMetrics(track, run);
  EXPECT_EQ(none.along_cross_rows, 0);
  EXPECT_TRUE(std::isnan(none.rmse_along_track_m));
  EXPECT_TRUE(std::isnan(none.rmse_cross_track_m));
}

}  // namespace
}  // namespace adsbtrack
