// The truth-free noise estimate behind `filter`'s default (core/noise/track_noise_estimate.h).
#include "core/noise/track_noise_estimate.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "core/io/load_tracks.h"
#include "core/track/kf6d.h"
#include "core/track/metrics.h"
#include "core/track/run_imm.h"
#include "tests/support/noisy_turn.h"

namespace adsbtrack {
namespace {

using testing::NoisyTurn;

TEST(TrackNoiseEstimate, RecoversWhitePositionNoiseOnAManoeuvringTrack) {
  for (const double sigma_m : {5.0, 40.0, 150.0}) {
    const TrackNoiseEstimate estimate =
        EstimateTrackNoise(NoisyTurn(sigma_m, 1.0, 0.0, 3000, 7));
    ASSERT_TRUE(estimate.fitted);
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(estimate.noise.r_sigma(j), sigma_m, 0.1 * sigma_m) << sigma_m << " " << j;
    }
    EXPECT_EQ(estimate.noise.sigma_jw, kJerkPerAcceleration * estimate.noise.sigma_vw);
  }
}

// A heading-for-track error (8 m/s on vx) is no white noise: the positions contradict it, so
// the horizontal velocity sigma rises well above the white 0.5 m/s under either objective.
// The one-step fit keeps the positions' 20 m; the leave-one-out fit, whose interpolations the
// partly trusted biased velocity still pulls, gives them more (27.7 m at this seed): the cost
// of the default on a constant bias, bounded here.
TEST(TrackNoiseEstimate, AVelocityThatContradictsThePositionsLosesItsWeight) {
  const CartesianTrack clean = NoisyTurn(20.0, 0.5, 0.0, 3000, 3);
  const CartesianTrack heading = NoisyTurn(20.0, 0.5, 8.0, 3000, 3);
  const TrackNoiseEstimate unbiased = EstimateTrackNoise(clean);
  const TrackNoiseEstimate biased = EstimateTrackNoise(heading);
  EXPECT_LT(unbiased.noise.r_sigma(3), 0.8);
  EXPECT_NEAR(unbiased.noise.r_sigma(0), 20.0, 0.1 * 20.0);
  EXPECT_GT(biased.noise.r_sigma(3), 3.0);
  EXPECT_NEAR(biased.noise.r_sigma(0), 20.0, 0.45 * 20.0);
  EXPECT_NEAR(biased.noise.r_sigma(2), unbiased.noise.r_sigma(2), 0.1 * 20.0);
  const CvAxisFit one_step = FitCvAxisNoise(heading, {0, 1}, 30.0, CvFitObjective::kOneStep);
  EXPECT_GT(one_step.noise.velocity_sigma_mps, 3.0);
  EXPECT_NEAR(one_step.noise.position_sigma_m, 20.0, 0.15 * 20.0);
}

// Why the default fits by leave-one-out, on real fixes: the first 1,000 rows of a
// navaid-calibration flight around Vienna (data/samples, OpenSky state vectors every 5 s,
// GNSS fixes good to a few metres, a heading column wrapped to a signed byte). Each fix is
// predicted badly from the past alone (the CV model cannot follow its turns), so the
// one-step fit gives much of the turns to the position noise; predicted from both sides they
// are not. Measured on its one segment (the rows with an out-of-range heading kept as fixes):
// 17.3 m against 53.4 m.
TEST(TrackNoiseEstimate, ACalibrationFlightsTurnsAreNotReadAsPositionNoise) {
  const LoadedTracks loaded =
      LoadTracks(std::string(ADSBTRACK_SOURCE_DIR) +
                     "/data/samples/traffic-calibration-vienna-head.csv",
                 "auto", LoadOptions());
  std::vector<double> leave_one_out, one_step;
  for (const CartesianTrack& track : loaded.tracks) {
    const TrackNoiseEstimate estimate = EstimateTrackNoise(track);
    if (!estimate.fitted) continue;
    leave_one_out.push_back(estimate.noise.r_sigma(0));
    one_step.push_back(
        FitCvAxisNoise(track, {0, 1}, 30.0, CvFitObjective::kOneStep).noise.position_sigma_m);
  }
  ASSERT_GE(leave_one_out.size(), 1u);
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  std::printf("median sigma_p over %zu segments: leave-one-out %.1f m, one-step %.1f m\n",
              leave_one_out.size(), median(leave_one_out), median(one_step));
  EXPECT_LT(median(leave_one_out), 20.0);
  EXPECT_GT(median(one_step), 2.0 * median(leave_one_out));
}

// A frozen velocity (an OpenSky state vector repeating the last velocity it heard) is
// perfectly predictable; the fit must not explain the positions away as noise or outliers.
TEST(TrackNoiseEstimate, AFrozenVelocityDoesNotTurnThePositionsIntoNoise) {
  const CartesianTrack dense = NoisyTurn(10.0, 0.5, 0.0, 3000, 4);
  CartesianTrack track;  // every 10th message: 10 s steps, 0.2 rad of turn between fixes
  for (size_t k = 0; k < dense.samples.size(); k += 10) track.samples.push_back(dense.samples[k]);
  for (CartesianSample& sample : track.samples) {
    sample.obs(3) = 60.0;  // heading 166 deg at 247 m/s, never updated
    sample.obs(4) = -240.0;
  }
  const TrackNoiseEstimate estimate = EstimateTrackNoise(track);
  EXPECT_LT(estimate.noise.r_sigma(0), 100.0);
  EXPECT_GT(estimate.noise.r_sigma(3), 50.0);
  EXPECT_LE(estimate.horizontal.pass.position_outliers,
            kMaxPositionOutlierFraction * estimate.horizontal.pass.position_updates);
}

// A straight 1 Hz cruise whose reported velocity agrees with itself but not with the fixes,
// as ADS-B's does: rounded to 1 kt per component (a constant error on a steady track) and
// 0.6 m/s faster than the fixes move (the pyModeS recording's speed runs 0.6 m/s above its
// fixes'); 70 m of position noise. Scored against its neighbours each velocity is exact, so
// the fit ends at the search's lower bound, and a filter trusting it at 0.1 m/s follows the
// bias (61 m RMSE). The fit stops at one step of the velocity's resolution (42 m).
TEST(TrackNoiseEstimate, AVelocityIsNotTrustedBeyondTheResolutionItIsSentWith) {
  std::mt19937_64 rng(21);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double knot_mps = 1852.0 / 3600.0;
  const double fpm_mps = 0.3048 / 60.0;
  const Eigen::Vector3d velocity(-231.0, 99.6, 0.0);  // 251.6 m/s
  const Eigen::Vector3d reported = velocity * (1.0 + 0.6 / velocity.norm());
  CartesianTrack track;
  for (int k = 0; k < 700; ++k) {
    CartesianSample sample;
    sample.t_s = k;
    sample.truth << Eigen::Vector3d(0.0, 0.0, 11000.0) + k * velocity, velocity;
    sample.has_truth = true;
    sample.obs = sample.truth;
    for (int j = 0; j < 2; ++j) sample.obs(j) += 70.0 * unit(rng);
    sample.obs(2) += 5.0 * unit(rng);
    for (int j = 0; j < 2; ++j) sample.obs(3 + j) = knot_mps * std::round(reported(j) / knot_mps);
    sample.obs(5) = 64.0 * fpm_mps * std::round(reported(2) / (64.0 * fpm_mps));
    track.samples.push_back(sample);
  }
  const TrackNoiseEstimate estimate = EstimateTrackNoise(track);
  ASSERT_TRUE(estimate.fitted);
  EXPECT_GE(estimate.horizontal.noise.velocity_sigma_mps,
            kMinPlausibleHorizontalVelocitySigmaMps);
  EXPECT_LT(estimate.horizontal.noise.velocity_sigma_mps,
            1.15 * kMinPlausibleHorizontalVelocitySigmaMps);
  EXPECT_GE(estimate.vertical.noise.velocity_sigma_mps, kMinPlausibleVerticalVelocitySigmaMps);
  EXPECT_TRUE(estimate.horizontal.at_bound[1]);

  // What the floor is for: the same fit with the velocities trusted at the search's bound.
  NoiseParameters<double> trusting = estimate.noise;
  trusting.r_sigma(3) = trusting.r_sigma(4) = kMinVelocitySigmaMps;
  ConstantNoise floored(estimate.noise), unfloored(trusting);
  const double floored_m =
      ComputeErrorMetrics(track, RunImm(track, ImmSettings(), RunOptions(), &floored))
          .rmse_total_m;
  const double unfloored_m =
      ComputeErrorMetrics(track, RunImm(track, ImmSettings(), RunOptions(), &unfloored))
          .rmse_total_m;
  std::printf("biased velocity: floored %.2f m, at 0.1 m/s %.2f m\n", floored_m, unfloored_m);
  EXPECT_LT(floored_m, 0.8 * unfloored_m);

  // A velocity noisier than the floor keeps its own fit.
  const TrackNoiseEstimate noisy = EstimateTrackNoise(NoisyTurn(20.0, 2.0, 0.0, 1500, 5));
  EXPECT_NEAR(noisy.horizontal.noise.velocity_sigma_mps, 2.0, 0.2 * 2.0);
  EXPECT_FALSE(noisy.horizontal.at_bound[1]);
}

TEST(TrackNoiseEstimate, KeepsTheDefaultsOnShortTracks) {
  const NoiseParameters<double> defaults;
  const TrackNoiseEstimate short_track =
      EstimateTrackNoise(NoisyTurn(10.0, 1.0, 0.0, kMinMessagesToFit - 1, 1));
  EXPECT_FALSE(short_track.fitted);
  EXPECT_EQ(short_track.noise.Flat(), defaults.Flat());
  EXPECT_TRUE(EstimateTrackNoise(NoisyTurn(10.0, 1.0, 0.0, kMinMessagesToFit, 1)).fitted);
}

// The smoother's noise: the estimate's, with the horizontal process noise tripled on a track
// seen every 3 s or more; unchanged at 1 Hz and on the defaults of a short track.
TEST(SmootherNoise, TriplesTheHorizontalProcessNoiseOfASparseTrackOnly) {
  const TrackNoiseEstimate dense = EstimateTrackNoise(NoisyTurn(10.0, 1.0, 0.0, 300, 2));
  EXPECT_EQ(SmootherProcessNoiseFactor(dense), 1.0);
  EXPECT_EQ(SmootherNoise(dense).Flat(), dense.noise.Flat());
  CartesianTrack every_fifth = NoisyTurn(10.0, 1.0, 0.0, 1500, 2);
  for (size_t k = 0; k < every_fifth.samples.size() / 5; ++k) {
    every_fifth.samples[k] = every_fifth.samples[5 * k];
  }
  every_fifth.samples.resize(every_fifth.samples.size() / 5);
  const TrackNoiseEstimate sparse = EstimateTrackNoise(every_fifth);
  ASSERT_TRUE(sparse.fitted);
  EXPECT_EQ(sparse.median_interval_s, 5.0);
  EXPECT_EQ(SmootherProcessNoiseFactor(sparse), kSmootherSparseProcessNoiseFactor);
  const NoiseParameters<double> smoother = SmootherNoise(sparse);
  for (int axis = 0; axis < 3; ++axis) {
    const double factor = axis < 2 ? kSmootherSparseProcessNoiseFactor : 1.0;
    EXPECT_DOUBLE_EQ(smoother.sigma_vw(axis), factor * sparse.noise.sigma_vw(axis)) << axis;
    EXPECT_DOUBLE_EQ(smoother.sigma_jw(axis), factor * sparse.noise.sigma_jw(axis)) << axis;
  }
  EXPECT_EQ(smoother.r_sigma, sparse.noise.r_sigma);
  CartesianTrack few = every_fifth;
  few.samples.resize(kMinMessagesToFit - 1);
  EXPECT_EQ(SmootherProcessNoiseFactor(EstimateTrackNoise(few)), 1.0);
}

TEST(TrackNoiseEstimate, ANoiselessTrackGivesTheSmallestSigmaNotZero) {
  const TrackNoiseEstimate estimate = EstimateTrackNoise(NoisyTurn(0.0, 0.0, 0.0, 100, 1));
  for (int j = 0; j < 6; ++j) {
    EXPECT_GE(estimate.noise.r_sigma(j), kMinSigma);
    EXPECT_TRUE(std::isfinite(estimate.noise.r_sigma(j)));
  }
  EXPECT_LT(estimate.noise.r_sigma(0), 1.2 * kMinPositionSigmaM);  // the search's lower bound
}

// A helicopter's hover: 600 s still, a slow 5 m/s arc, still again with a 1 m/s descent, still
// to the end (8 m, 8 m, 12 m position and 0.4 m/s velocity noise). The estimate must not be
// fooled by a track that hardly moves: the default beats raw and kf6d on it.
TEST(TrackNoiseEstimate, TheDefaultBeatsRawAndKf6dOnAHover) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> unit(0.0, 1.0);
  CartesianTrack track;
  Eigen::Vector3d position(0.0, 0.0, 150.0);
  for (int k = 0; k < 1500; ++k) {
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
    if (k >= 600 && k < 900) velocity << 5.0 * std::cos(k / 60.0), 5.0 * std::sin(k / 60.0), 0.2;
    if (k >= 1100 && k < 1200) velocity << 0.0, 0.0, -1.0;
    if (k > 0) position += velocity;  // 1 s steps
    CartesianSample sample;
    sample.t_s = k;
    sample.truth << position, velocity;
    sample.has_truth = true;
    sample.obs = sample.truth;
    sample.obs(0) += 8.0 * unit(rng);
    sample.obs(1) += 8.0 * unit(rng);
    sample.obs(2) += 12.0 * unit(rng);
    for (int j = 3; j < 6; ++j) sample.obs(j) += 0.4 * unit(rng);
    track.samples.push_back(sample);
  }
  const TrackNoiseEstimate estimate = EstimateTrackNoise(track);
  EXPECT_NEAR(estimate.noise.r_sigma(0), 8.0, 0.1 * 8.0);
  EXPECT_NEAR(estimate.noise.r_sigma(2), 12.0, 0.1 * 12.0);
  ConstantNoise provider(estimate.noise);
  const double default_m =
      ComputeErrorMetrics(track, RunImm(track, ImmSettings(), RunOptions(), &provider))
          .rmse_total_m;
  const double raw_m = ComputeErrorMetrics(track, RunRaw(track)).rmse_total_m;
  const double kf6d_m = ComputeErrorMetrics(track, RunKf6d(track, Kf6dDt::kReal)).rmse_total_m;
  std::printf("hover: default %.2f m, raw %.2f m, kf6d %.2f m\n", default_m, raw_m, kf6d_m);
  EXPECT_LT(default_m, 0.5 * raw_m);
  EXPECT_LT(default_m, kf6d_m);
}

// An aircraft circling at 90 m/s on a 1.5 km radius (a turn every 105 s) seen every 10-30 s,
// positions only (a feed without velocities), with 10 m of noise: between fixes the CV model
// cannot follow it, and the fit's best reading is the circle as kilometres of position noise.
// A sigma_p beyond kMaxPlausiblePositionSigmaM is no position source's, so the fit stops there
// and searches the process noise again: the estimates stay within 1 km of the fixes (about
// 200 m) and the RMSE is about 94 m.
TEST(TrackNoiseEstimate, ACircleSeenRarelyIsNotReadAsKilometresOfPositionNoise) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> jitter(0.5, 1.5);
  const double speed_mps = 90.0, radius_m = 1500.0, w = speed_mps / radius_m;
  CartesianTrack track;
  double t = 0.0;
  for (int k = 0; k < 80; ++k) {
    CartesianSample sample;
    sample.t_s = t;
    sample.has_truth = true;
    sample.truth << radius_m * std::sin(w * t), radius_m * (1.0 - std::cos(w * t)), 3000.0,
        speed_mps * std::cos(w * t), speed_mps * std::sin(w * t), 0.0;
    sample.obs = sample.truth;
    for (int j = 0; j < 3; ++j) sample.obs(j) += 10.0 * unit(rng);
    for (int j = 3; j < 6; ++j) sample.obs(j) = std::numeric_limits<double>::quiet_NaN();
    track.samples.push_back(sample);
    t += 20.0 * jitter(rng);
  }
  const CvAxisFit fit = FitCvAxisNoise(track, {0, 1}, 1e9);
  EXPECT_NEAR(fit.noise.position_sigma_m, kMaxPlausiblePositionSigmaM, 1e-6);
  EXPECT_TRUE(fit.at_bound[0]);
  const TrackNoiseEstimate estimate = EstimateTrackNoise(track);
  EXPECT_LE(estimate.noise.r_sigma(0), kMaxPlausiblePositionSigmaM + 1e-6);
  ConstantNoise provider(estimate.noise);
  const FilterRun run = RunImm(track, ImmSettings(), RunOptions(), &provider);
  double worst_m = 0.0;
  for (size_t k = 0; k < run.rows.size(); ++k) {
    worst_m = std::max(worst_m,
                       (run.rows[k].state.head<2>() - track.samples[k].obs.head<2>()).norm());
  }
  const double rmse_m = ComputeErrorMetrics(track, run).rmse_total_m;
  std::printf("circle every 10-30 s: estimates within %.0f m of the fixes, RMSE %.1f m\n",
              worst_m, rmse_m);
  EXPECT_LT(worst_m, 1000.0);
  EXPECT_LT(rmse_m, 200.0);
}

// The same turn at 1 s and at 10 s (every 10th message: 0.2 rad and ~150 m of departure from
// a straight line between fixes). Where the noise is not far below that departure (50-200 m) the
// positions' white noise is told from the motion; a third-difference spread read 10 s of turning
// as tens of metres of noise. Far below it (20 m) sigma_p is not identified and falls towards its
// lower bound, which lets the filter follow the fixes, the right thing for good fixes. The
// altitude, which hardly accelerates, is recovered at every level; the median interval is
// reported.
TEST(TrackNoiseEstimate, TellsNoiseFromMotionAtSparseIntervals) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  CartesianTrack jittered = NoisyTurn(20.0, 0.5, 0.0, 600, 9);
  for (size_t k = 0; k < jittered.samples.size(); ++k) jittered.samples[k].t_s += jitter(rng);
  EXPECT_EQ(EstimateTrackNoise(jittered).median_interval_s, 1.0);
  for (const double sigma_m : {20.0, 50.0, 100.0, 200.0}) {
    const CartesianTrack dense = NoisyTurn(sigma_m, 0.5, 0.0, 6000, 9);
    CartesianTrack sparse;
    for (size_t k = 0; k < dense.samples.size(); k += 10) sparse.samples.push_back(dense.samples[k]);
    const TrackNoiseEstimate at_10_s = EstimateTrackNoise(sparse);
    EXPECT_EQ(at_10_s.median_interval_s, 10.0);
    EXPECT_NEAR(at_10_s.noise.r_sigma(2), sigma_m, 0.1 * sigma_m) << sigma_m;
    if (sigma_m >= 50.0) {
      EXPECT_NEAR(at_10_s.noise.r_sigma(0), sigma_m, 0.35 * sigma_m) << sigma_m;
    } else {
      EXPECT_LT(at_10_s.noise.r_sigma(0), sigma_m) << sigma_m;
    }
  }
}

}  // namespace
}  // namespace adsbtrack
