// kf6d (core/track/kf6d.h): the traffic library's KalmanFilter6D as a baseline method, checked
// against the independent numpy transcription in ../shared/peers/traffic_kf6d.py and
// against the rules it is built from.
#include "core/track/kf6d.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/io/dataset_manifest.h"
#include "core/track/metrics.h"
#include "core/util/errors.h"

namespace adsbtrack {
namespace {

CartesianTrack StraightTrack(int steps) {
  CartesianTrack track;
  for (int k = 0; k < steps; ++k) {
    CartesianSample sample;
    sample.t_s = k;
    // Deterministic wiggle so that every component has a non-zero rolling spread.
    const double w = std::sin(0.7 * k) + 0.5 * std::cos(1.9 * k);
    sample.obs << 20.0 * k + 3.0 * w, 5.0 * k - 2.0 * w, 500.0 + w, 20.0 + 0.3 * w,
        5.0 - 0.2 * w, 0.1 * w;
    sample.truth << 20.0 * k, 5.0 * k, 500.0, 20.0, 5.0, 0.0;
    sample.has_truth = true;
    track.samples.push_back(sample);
  }
  return track;
}

// The same statistic written out the long way: residuals against the trailing 17-sample
// mean, then their sample standard deviation from the pairwise identity
// s^2 = sum_{i<j} (r_i - r_j)^2 / (n (n - 1)), which needs no mean.
double BruteForceRollingStd(const std::vector<double>& v) {
  std::vector<double> residuals;
  for (size_t i = 16; i < v.size(); ++i) {
    double mean = 0.0;
    for (size_t j = i - 16; j <= i; ++j) mean += v[j];
    residuals.push_back(v[i] - mean / 17.0);
  }
  const double n = static_cast<double>(residuals.size());
  double pairs = 0.0;
  for (size_t i = 0; i < residuals.size(); ++i) {
    for (size_t j = i + 1; j < residuals.size(); ++j) {
      pairs += (residuals[i] - residuals[j]) * (residuals[i] - residuals[j]);
    }
  }
  return std::sqrt(pairs / (n * (n - 1.0)));
}

TEST(Kf6d, ReproducesTheTrafficPeerOnTheCommittedTestFlight) {
  // ../shared/peers/README.md: KalmanFilter6D on data/uav10/flight10.csv, 5.750 m (ECEF
  // errors in the peer's tangent plane; here the dataset's Gauss-Krueger grid).
  const DatasetManifest manifest =
      ReadDatasetManifest(ADSBTRACK_SOURCE_DIR "/data/uav10/dataset.json");
  const std::vector<DatasetFlight> test = manifest.Split("test");
  ASSERT_EQ(test.size(), 1u);
  const CartesianTrack track = LoadDatasetTrack(manifest, test.front());
  const ErrorMetrics metrics = ComputeErrorMetrics(track, RunKf6d(track, Kf6dDt::kUnit));
  EXPECT_NEAR(metrics.rmse_total_m, 5.750, 0.005 * 5.750);
}

TEST(Kf6dSmoother, ReproducesTheAlignedTrafficPeerOnTheCommittedTestFlight) {
  // traffic_kf6d.py --smooth --aligned on data/uav10/flight10.csv: 4.42 m (its tangent
  // plane; here the dataset's grid), below the filter's 5.75 m.
  const DatasetManifest manifest =
      ReadDatasetManifest(ADSBTRACK_SOURCE_DIR "/data/uav10/dataset.json");
  const CartesianTrack track = LoadDatasetTrack(manifest, manifest.Split("test").front());
  FilterRun run;
  RunKf6dSmoother(track, Kf6dDt::kUnit, &run);
  ASSERT_EQ(run.rows.size(), track.samples.size());
  const ErrorMetrics metrics = ComputeErrorMetrics(track, run);
  EXPECT_NEAR(metrics.rmse_total_m, 4.42, 0.01 * 4.42);
  // At the last row the backward pass has only its initial state, the forward one (with
  // 100 times the covariance): the fused estimate is the forward one.
  const FilterRun forward = RunKf6d(track, Kf6dDt::kUnit);
  EXPECT_EQ(run.rows.back().state, forward.rows.back().state);
  EXPECT_LT(metrics.rmse_total_m, ComputeErrorMetrics(track, forward).rmse_total_m);
  for (const EstimateRow& row : run.rows) {
    EXPECT_TRUE(EstimateIsFinite(row));
    EXPECT_TRUE((row.variance.array() > 0.0).all());
  }
}

TEST(Kf6d, NoiseIsTheRollingResidualSpreadAndQAFixedFractionOfIt) {
  const CartesianTrack track = StraightTrack(200);
  const Kf6dNoise noise = Kf6dNoiseFromTrack(track);
  for (int j = 0; j < 6; ++j) {
    std::vector<double> component;
    for (const CartesianSample& s : track.samples) component.push_back(s.obs(j));
    const double sd = BruteForceRollingStd(component);
    EXPECT_NEAR(noise.r(j, j), sd * sd, 1e-9 * sd * sd) << j;
  }
  EXPECT_TRUE(noise.r.isDiagonal());
  for (int i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(noise.q(i, i), 0.025 * noise.r(i, i));
    EXPECT_DOUBLE_EQ(noise.q(i + 3, i + 3), 0.1 * noise.r(i + 3, i + 3));
    EXPECT_DOUBLE_EQ(noise.q(i, i + 3), 0.5 * noise.q(i + 3, i + 3));
    EXPECT_DOUBLE_EQ(noise.q(i + 3, i), noise.q(i, i + 3));
  }
}

TEST(Kf6d, AFaultyComponentIsReplacedByThePredictionAndTheOthersStillUpdate) {
  CartesianTrack track = StraightTrack(120);
  const FilterRun clean = RunKf6d(track, Kf6dDt::kReal);
  track.samples[80].obs(0) += 5000.0;  // one x far off: a fault, not a manoeuvre
  const FilterRun faulty = RunKf6d(track, Kf6dDt::kReal);
  // x at the faulty row is the prediction, kilometres from the bad observation.
  EXPECT_LT(std::abs(faulty.rows[80].state(0) - track.samples[80].truth(0)), 50.0);
  EXPECT_FALSE(faulty.rows[80].gated);  // the other five components were used
  // y took its update as in the clean run (x and y are not coupled by R or Q).
  EXPECT_NEAR(faulty.rows[80].state(1), clean.rows[80].state(1), 1e-6);
  for (const EstimateRow& row : faulty.rows) {
    EXPECT_TRUE(row.state.allFinite());
    EXPECT_TRUE(row.variance.allFinite());
  }
}

TEST(Kf6d, UnitStepsOneSecondWhateverTheRealIntervalAsTrafficDoes) {
  CartesianTrack track = StraightTrack(60);
  CartesianTrack stretched = track;
  for (CartesianSample& s : stretched.samples) s.t_s *= 7.0;
  const FilterRun a = RunKf6d(track, Kf6dDt::kUnit);
  const FilterRun b = RunKf6d(stretched, Kf6dDt::kUnit);
  for (size_t k = 0; k < a.rows.size(); ++k) EXPECT_EQ(a.rows[k].state, b.rows[k].state);
}

TEST(Kf6d, RealDtEqualsTheUnitStepOnOneSecondData) {
  const CartesianTrack track = StraightTrack(60);  // t_s = 0, 1, 2, ..
  const FilterRun real = RunKf6d(track, Kf6dDt::kReal);
  const FilterRun unit = RunKf6d(track, Kf6dDt::kUnit);
  for (size_t k = 0; k < real.rows.size(); ++k) EXPECT_EQ(real.rows[k].state, unit.rows[k].state);
}

// A straight track at 10 s between messages: 200 m east and 50 m north per message at
// 20 and 5 m/s. With the real dt the prediction covers the 200 m; with traffic's 1 s step
// it covers 20 m and the estimate lags.
CartesianTrack StraightTrackEvery10s(int steps) {
  CartesianTrack track;
  for (int k = 0; k < steps; ++k) {
    CartesianSample sample;
    sample.t_s = 10.0 * k;
    const double w = std::sin(0.7 * k) + 0.5 * std::cos(1.9 * k);
    sample.obs << 200.0 * k + 3.0 * w, 50.0 * k - 2.0 * w, 500.0 + w, 20.0 + 0.3 * w,
        5.0 - 0.2 * w, 0.1 * w;
    sample.truth << 200.0 * k, 50.0 * k, 500.0, 20.0, 5.0, 0.0;
    sample.has_truth = true;
    track.samples.push_back(sample);
  }
  return track;
}

TEST(Kf6d, RealDtMovesTheEstimateTheDistanceOfTheRealInterval) {
  const CartesianTrack track = StraightTrackEvery10s(60);
  const FilterRun real = RunKf6d(track, Kf6dDt::kReal);
  const FilterRun unit = RunKf6d(track, Kf6dDt::kUnit);
  // One step late in the track: the estimate's move between two messages.
  const size_t k = 50;
  const double real_step_m = (real.rows[k].state.head<2>() - real.rows[k - 1].state.head<2>()).norm();
  const double truth_step_m = std::hypot(200.0, 50.0);
  EXPECT_NEAR(real_step_m, truth_step_m, 0.05 * truth_step_m);
  // The prediction alone (no measurement weight): x_pre = x + dt v moves 10x the 1 s distance.
  const Eigen::Matrix<double, 6, 6> f10 = Kf6dTransition(10.0);
  const Vector6d predicted = f10 * real.rows[k - 1].state;
  const double predicted_step_m = (predicted.head<2>() - real.rows[k - 1].state.head<2>()).norm();
  const double one_second_m = real.rows[k - 1].state.segment<2>(3).norm();
  EXPECT_NEAR(predicted_step_m, 10.0 * one_second_m, 1e-9 * predicted_step_m);
  EXPECT_NEAR(predicted_step_m, truth_step_m, 0.05 * truth_step_m);
  // Against the truth: the real dt tracks, the unit step lags by far more.
  const double real_rmse_m = ComputeErrorMetrics(track, real).rmse_total_m;
  const double unit_rmse_m = ComputeErrorMetrics(track, unit).rmse_total_m;
  EXPECT_LT(real_rmse_m, 5.0);
  EXPECT_GT(unit_rmse_m, 3.0 * real_rmse_m);
}

TEST(Kf6dSmoother, RealDtTracksTenSecondData) {
  const CartesianTrack track = StraightTrackEvery10s(60);
  FilterRun real, unit;
  RunKf6dSmoother(track, Kf6dDt::kReal, &real);
  RunKf6dSmoother(track, Kf6dDt::kUnit, &unit);
  const double real_rmse_m = ComputeErrorMetrics(track, real).rmse_total_m;
  EXPECT_LT(real_rmse_m, 5.0);
  EXPECT_GT(ComputeErrorMetrics(track, unit).rmse_total_m, 3.0 * real_rmse_m);
}

TEST(Kf6d, ProcessNoiseAtOneSecondIsTrafficsAndGrowsAsDiscreteWhiteAcceleration) {
  const Kf6dNoise noise = Kf6dNoiseFromTrack(StraightTrack(200));
  EXPECT_EQ(Kf6dProcessNoise(noise.q, 1.0), noise.q);
  const double dt = 4.0;
  const Eigen::Matrix<double, 6, 6> q = Kf6dProcessNoise(noise.q, dt);
  for (int i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(q(i, i), std::pow(dt, 4) * noise.q(i, i));
    EXPECT_DOUBLE_EQ(q(i, i + 3), std::pow(dt, 3) * noise.q(i, i + 3));
    EXPECT_DOUBLE_EQ(q(i + 3, i + 3), std::pow(dt, 2) * noise.q(i + 3, i + 3));
  }
  EXPECT_EQ(Kf6dProcessNoise(noise.q, -dt), q);  // the backward pass's step has the same Q
  EXPECT_EQ(q, q.transpose());
}

// An interval the readers accept but no prediction can cover (1e80 s: dt^4 in Q overflows)
// makes the state Inf or NaN: the filter and both passes of the smoother start again at that
// message instead of failing the run.
TEST(Kf6d, AStepThatOverflowsStartsTheFilterAgainThere) {
  CartesianTrack track = StraightTrack(60);
  // From row 30 on, stamps 1e66 s apart around 1e80 s: the step to row 30 overflows (dt^4
  // = 1e320), the later ones do not.
  for (size_t k = 30; k < track.samples.size(); ++k) {
    track.samples[k].t_s = 1e80 * (1.0 + 1e-14 * static_cast<double>(k - 30));
  }
  for (const bool smooth : {false, true}) {
    FilterRun run;
    if (smooth) {
      RunKf6dSmoother(track, Kf6dDt::kReal, &run);
    } else {
      RunKf6d(track, Kf6dDt::kReal, &run);
    }
    ASSERT_EQ(run.rows.size(), track.samples.size());
    for (size_t k = 0; k < run.rows.size(); ++k) {
      ASSERT_TRUE(run.rows[k].state.allFinite() && run.rows[k].variance.allFinite()) << k;
      EXPECT_EQ(run.rows[k].reinitialised, k == 0 || k == 30) << smooth << " " << k;
    }
    if (!smooth) {  // before the overflow, the filter of the same fixes at 1 s (R is theirs)
      const FilterRun regular = RunKf6d(StraightTrack(60), Kf6dDt::kReal);
      for (size_t k = 0; k < 30; ++k) EXPECT_EQ(run.rows[k].state, regular.rows[k].state) << k;
    }
  }
}

TEST(Kf6d, DtSpellings) {
  EXPECT_EQ(ParseKf6dDt("real"), Kf6dDt::kReal);
  EXPECT_EQ(ParseKf6dDt("unit"), Kf6dDt::kUnit);
  EXPECT_STREQ(Kf6dDtName(Kf6dDt::kUnit), "unit");
  EXPECT_THROW(ParseKf6dDt("1"), UsageError);
}

}  // namespace
}  // namespace adsbtrack
