// The error figures of core/track/metrics.h: the sigma columns' per-axis coverage.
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

}  // namespace
}  // namespace adsbtrack
