// The truth-free noise estimate behind `filter`'s default (core/noise/track_noise_estimate.h).
#include "core/noise/track_noise_estimate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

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
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(estimate.noise.r_sigma(j), sigma_m, 0.08 * sigma_m) << sigma_m << " " << j;
    }
    EXPECT_EQ(estimate.position_samples, 2997);
  }
}

TEST(TrackNoiseEstimate, AVelocityBiasRaisesThatVelocitySigmaOnly) {
  const TrackNoiseEstimate unbiased = EstimateTrackNoise(NoisyTurn(20.0, 0.5, 0.0, 3000, 3));
  const TrackNoiseEstimate biased = EstimateTrackNoise(NoisyTurn(20.0, 0.5, 8.0, 3000, 3));
  EXPECT_LT(unbiased.noise.r_sigma(3), 1.5);
  // The bias is invisible to the velocity's own differences but not to the positions.
  EXPECT_GT(biased.noise.r_sigma(3), 6.0);
  // Counted kVelocityBiasMemory times (a filter cannot average a bias away). A constant bias
  // makes r^2 = b^2 on every term, so the median / 0.455 (exact for a Gaussian r) reads it as
  // b^2 / 0.455: sqrt(0.5^2 + 9 * 8^2 / 0.455) = 35.6 m/s.
  const double expected_mps = std::sqrt(0.25 + kVelocityBiasMemory * 64.0 / 0.455);
  EXPECT_NEAR(biased.noise.r_sigma(3), expected_mps, 0.05 * expected_mps);
  EXPECT_NEAR(biased.noise.r_sigma(4), unbiased.noise.r_sigma(4), 0.2);
  EXPECT_GT(biased.velocity_samples, 2000);
}

TEST(TrackNoiseEstimate, ScalesTheProcessNoiseAndKeepsDefaultsOnShortTracks) {
  const NoiseParameters<double> defaults;
  const TrackNoiseEstimate estimate = EstimateTrackNoise(NoisyTurn(10.0, 1.0, 0.0, 500, 1));
  EXPECT_EQ(estimate.noise.sigma_vw, kProcessNoiseScale * defaults.sigma_vw);
  EXPECT_EQ(estimate.noise.sigma_jw, kProcessNoiseScale * defaults.sigma_jw);
  const TrackNoiseEstimate short_track = EstimateTrackNoise(NoisyTurn(10.0, 1.0, 0.0, 7, 1));
  EXPECT_EQ(short_track.noise.Flat(), defaults.Flat());
}

TEST(TrackNoiseEstimate, ANoiselessTrackGivesTheSmallestSigmaNotZero) {
  const TrackNoiseEstimate estimate = EstimateTrackNoise(NoisyTurn(0.0, 0.0, 0.0, 100, 1));
  for (int j = 0; j < 6; ++j) {
    EXPECT_GE(estimate.noise.r_sigma(j), kMinSigma);
    EXPECT_TRUE(std::isfinite(estimate.noise.r_sigma(j)));
  }
}

// Barometric altitude at cruise: 25 ft steps, held for minutes, so most third differences
// are exactly 0. The spread is then that of the quantisation, q / sqrt(12) (2.2 m), not the
// smallest sigma (which made the filter reject every later altitude change as an outlier).
TEST(TrackNoiseEstimate, AQuantisedConstantAltitudeGetsTheQuantisationSpread) {
  const double quantum_m = 25.0 * 0.3048;
  CartesianTrack track = NoisyTurn(20.0, 0.5, 0.0, 2000, 5);
  for (size_t k = 0; k < track.samples.size(); ++k) {
    const double level_m = 10000.0 + (k >= 1500 ? quantum_m : 0.0);  // one step at k = 1500
    track.samples[k].obs(2) = level_m;
    track.samples[k].obs(5) = 0.0;  // vertical rate: never changes
  }
  const TrackNoiseEstimate estimate = EstimateTrackNoise(track);
  EXPECT_NEAR(estimate.noise.r_sigma(2), quantum_m / std::sqrt(12.0), 1e-9);
  // A component that never changes carries no information about its noise: the default.
  EXPECT_EQ(estimate.noise.r_sigma(5), NoiseParameters<double>().r_sigma(5));
  // The continuous components are unchanged by the floor (their smallest step is tiny).
  EXPECT_NEAR(estimate.noise.r_sigma(0), 20.0, 0.08 * 20.0);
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

// The process noise's factor follows the median interval, rounded to 0.1 s: 16 at 1 Hz (with
// or without a 50 ms jitter) and faster, 16 / 10 at 10 s; the estimate says what it used.
TEST(TrackNoiseEstimate, SpreadsTheProcessNoiseOverSparseIntervals) {
  EXPECT_EQ(ProcessNoiseScale(1.0), kProcessNoiseScale);
  EXPECT_EQ(ProcessNoiseScale(0.5), kProcessNoiseScale);
  EXPECT_DOUBLE_EQ(ProcessNoiseScale(10.0), 1.6);
  const NoiseParameters<double> defaults;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  CartesianTrack jittered = NoisyTurn(20.0, 0.5, 0.0, 600, 9);
  for (size_t k = 0; k < jittered.samples.size(); ++k) jittered.samples[k].t_s += jitter(rng);
  const TrackNoiseEstimate at_1_hz = EstimateTrackNoise(jittered);
  EXPECT_EQ(at_1_hz.median_interval_s, 1.0);
  EXPECT_EQ(at_1_hz.process_noise_scale, kProcessNoiseScale);
  CartesianTrack sparse = NoisyTurn(20.0, 0.5, 0.0, 600, 9);
  for (CartesianSample& sample : sparse.samples) sample.t_s *= 10.0;
  const TrackNoiseEstimate at_10_s = EstimateTrackNoise(sparse);
  EXPECT_EQ(at_10_s.median_interval_s, 10.0);
  EXPECT_DOUBLE_EQ(at_10_s.process_noise_scale, 1.6);
  EXPECT_EQ(at_10_s.noise.sigma_vw, at_10_s.process_noise_scale * defaults.sigma_vw);
  EXPECT_EQ(at_10_s.noise.sigma_jw, at_10_s.process_noise_scale * defaults.sigma_jw);
  EXPECT_EQ(EstimateTrackNoise(NoisyTurn(20.0, 0.5, 0.0, 7, 9)).process_noise_scale, 1.0);
}

}  // namespace
}  // namespace adsbtrack
