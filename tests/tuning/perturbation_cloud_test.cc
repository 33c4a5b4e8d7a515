// The perturbation cloud of the oracle's rounds: its points and the choice of the lowest.
#include "tuning/perturbation_cloud.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tuning/rmse_objective.h"
#include "tuning/synthetic_track.h"

namespace adsbtrack {
namespace {

LogSigmaVector Center() { return ToLogSigma(ImmParameters().noise); }

TEST(PerturbationCloud, PointsAreSeededFactorsWithinTheBoxAndHoldWhatIsHeld) {
  PerturbationCloudOptions options;
  options.samples = 200;
  options.max_factor = 1.5;
  options.held = {6, 11};
  const LogSigmaBounds bounds = DefaultLogSigmaBounds();
  const LogSigmaVector center = Center();
  const std::vector<LogSigmaVector> points = PerturbationCloud(center, bounds, options);
  ASSERT_EQ(points.size(), 200u);
  const double half_width = std::log(1.5);
  LogSigmaVector low = LogSigmaVector::Constant(1e9), high = LogSigmaVector::Constant(-1e9);
  for (const LogSigmaVector& point : points) {
    EXPECT_TRUE(InsideBounds(point.data(), bounds));
    EXPECT_LE((point - center).cwiseAbs().maxCoeff(), half_width);
    EXPECT_EQ(point(6), center(6));
    EXPECT_EQ(point(11), center(11));
    low = low.cwiseMin(point - center);
    high = high.cwiseMax(point - center);
  }
  // Free components spread over most of [-log 1.5, log 1.5] (200 uniform draws each).
  for (int i : {0, 3, 7, 10}) {
    EXPECT_LT(low(i), -0.9 * half_width) << i;
    EXPECT_GT(high(i), 0.9 * half_width) << i;
  }
  // The same seed gives the same points; another seed others.
  EXPECT_EQ(PerturbationCloud(center, bounds, options)[17], points[17]);
  options.seed = 2;
  EXPECT_NE(PerturbationCloud(center, bounds, options)[17], points[17]);
}

TEST(PerturbationCloud, PointsOnABoundStayInside) {
  PerturbationCloudOptions options;
  options.samples = 50;
  const LogSigmaBounds bounds = DefaultLogSigmaBounds();
  const LogSigmaVector center = bounds.upper;
  for (const LogSigmaVector& point : PerturbationCloud(center, bounds, options)) {
    EXPECT_TRUE(InsideBounds(point.data(), bounds));
  }
}

TEST(PerturbationCloud, BestIsTheLowestPointWhateverTheThreadCount) {
  SyntheticTrackOptions track_options;
  track_options.steps = 200;
  const std::vector<CartesianTrack> tracks = {MakeSyntheticTrack(track_options)};
  const ImmParameters params;
  PerturbationCloudOptions options;
  options.samples = 24;
  const LogSigmaBounds bounds = DefaultLogSigmaBounds();
  const CloudBest one = BestOfPerturbationCloud(tracks, params.settings, RunOptions(), bounds,
                                                Center(), options);
  options.threads = 2;
  const CloudBest two = BestOfPerturbationCloud(tracks, params.settings, RunOptions(), bounds,
                                                Center(), options);
  ASSERT_GE(one.index, 0);
  EXPECT_EQ(one.index, two.index);
  EXPECT_EQ(one.rmse_m, two.rmse_m);
  const std::vector<LogSigmaVector> points = PerturbationCloud(Center(), bounds, options);
  EXPECT_EQ(one.log_sigma, points[static_cast<size_t>(one.index)]);
  for (const LogSigmaVector& point : points) {
    EXPECT_GE(EvaluatePooledRmse(tracks, params.settings, RunOptions(),
                                 FromLogSigma(point.data())),
              one.rmse_m);
  }
}

}  // namespace
}  // namespace adsbtrack
