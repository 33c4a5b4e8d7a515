// The causal noise estimate of `track`'s default (core/noise/online_track_noise.h).
#include "core/noise/online_track_noise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "core/io/load_tracks.h"
#include "core/track/metrics.h"
#include "core/track/run_imm.h"
#include "core/noise/track_noise_estimate.h"

namespace adsbtrack {
namespace {

// A turning 1 Hz track with white position noise `sigma_m` and velocity noise 0.5 m/s.
CartesianTrack NoisyTrack(double sigma_m, int steps, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  CartesianTrack track;
  for (int k = 0; k < steps; ++k) {
    const double t = k, w = 0.02;
    CartesianSample sample;
    sample.t_s = t;
    sample.truth << 7500.0 * std::sin(w * t), 7500.0 * (1.0 - std::cos(w * t)), 1000.0,
        150.0 * std::cos(w * t), 150.0 * std::sin(w * t), 0.0;
    sample.has_truth = true;
    sample.obs = sample.truth;
    for (int j = 0; j < 3; ++j) sample.obs(j) += sigma_m * unit(rng);
    for (int j = 3; j < 6; ++j) sample.obs(j) += 0.5 * unit(rng);
    track.samples.push_back(sample);
  }
  return track;
}

CartesianTrack Slice(const CartesianTrack& track, size_t begin, size_t end) {
  CartesianTrack part;
  part.samples.assign(track.samples.begin() + static_cast<std::ptrdiff_t>(begin),
                      track.samples.begin() + static_cast<std::ptrdiff_t>(end));
  return part;
}

TEST(OnlineTrackNoise, StartsOnTheDefaultsAndEstimatesFromTheLastWindowOnly) {
  const CartesianTrack track = NoisyTrack(40.0, 2000, 3);
  const ImmFilter<double> unused{ImmSettings()};
  OnlineTrackNoise provider;
  const NoiseParameters<double> defaults;
  for (int k = 0; k < kOnlineFirstEstimate - 1; ++k) {
    provider.Observe(k, track.samples[k], unused);
  }
  EXPECT_EQ(provider.estimates(), 0);
  EXPECT_EQ(provider.noise().r_sigma, defaults.r_sigma);
  provider.Observe(kOnlineFirstEstimate - 1, track.samples[kOnlineFirstEstimate - 1], unused);
  EXPECT_EQ(provider.estimates(), 1);
  EXPECT_EQ(provider.noise().r_sigma,
            EstimateTrackNoise(Slice(track, 0, kOnlineFirstEstimate)).noise.r_sigma);
  // Later estimates refine the one before over the window, every kOnlineReestimateEvery
  // messages after the first: the last falls due at 30 + 12 x 120 = 1470 (messages 870..1469).
  TrackNoiseEstimate expected = EstimateTrackNoise(Slice(track, 0, kOnlineFirstEstimate));
  for (size_t k = kOnlineFirstEstimate; k < 1500; ++k) {
    provider.Observe(k, track.samples[k], unused);
    if ((k + 1 - kOnlineFirstEstimate) % kOnlineReestimateEvery == 0) {
      const size_t begin = k + 1 > kOnlineNoiseWindow ? k + 1 - kOnlineNoiseWindow : 0;
      expected = RefineTrackNoise(Slice(track, begin, k + 1), expected);
    }
  }
  EXPECT_EQ(provider.estimates(), 1 + (1500 - kOnlineFirstEstimate) / kOnlineReestimateEvery);
  EXPECT_EQ(provider.noise().r_sigma, expected.noise.r_sigma);
  EXPECT_EQ(provider.noise().sigma_vw, expected.noise.sigma_vw);
  EXPECT_NEAR(provider.noise().r_sigma(0), 40.0, 6.0);
}

TEST(OnlineTrackNoise, ARestartEmptiesTheWindowAndKeepsTheEstimate) {
  const CartesianTrack track = NoisyTrack(25.0, 400, 5);
  const ImmFilter<double> unused{ImmSettings()};
  OnlineTrackNoise provider;
  for (size_t k = 0; k < 300; ++k) provider.Observe(k, track.samples[k], unused);
  const NoiseParameters<double> before = provider.noise();
  const int estimates = provider.estimates();
  provider.Reset();
  EXPECT_EQ(provider.noise().r_sigma, before.r_sigma);
  for (size_t k = 300; k < 300 + kOnlineFirstEstimate - 1; ++k) {
    provider.Observe(k, track.samples[k], unused);
  }
  EXPECT_EQ(provider.estimates(), estimates);  // no estimate across the restart yet
  provider.Observe(329, track.samples[329], unused);
  // The first estimate after the restart refines the one before it (the aircraft is the same).
  TrackNoiseEstimate expected = EstimateTrackNoise(Slice(track, 0, kOnlineFirstEstimate));
  for (size_t end = kOnlineFirstEstimate + kOnlineReestimateEvery; end <= 300;
       end += kOnlineReestimateEvery) {
    expected = RefineTrackNoise(Slice(track, 0, end), expected);
  }
  EXPECT_EQ(provider.noise().r_sigma, RefineTrackNoise(Slice(track, 300, 330), expected).noise.r_sigma);
}

TEST(OnlineTrackNoise, FiltersBetterThanTheFixedDefaultsWithoutLookingAhead) {
  const CartesianTrack track = NoisyTrack(60.0, 1500, 7);
  const ImmSettings settings;
  ConstantNoise fixed{NoiseParameters<double>()};
  OnlineTrackNoise online;
  const FilterRun fixed_run = RunImm(track, settings, RunOptions(), &fixed);
  const FilterRun online_run = RunImm(track, settings, RunOptions(), &online);
  // Causal: the rows before message k are those of the track cut at k.
  OnlineTrackNoise prefix_provider;
  const FilterRun prefix = RunImm(Slice(track, 0, 700), settings, RunOptions(), &prefix_provider);
  for (size_t k = 0; k < 700; ++k) ASSERT_EQ(prefix.rows[k].state, online_run.rows[k].state) << k;
  double fixed_sq = 0.0, online_sq = 0.0;
  for (size_t k = 100; k < track.samples.size(); ++k) {
    fixed_sq += (fixed_run.rows[k].state.head<3>() - track.samples[k].truth.head<3>()).squaredNorm();
    online_sq += (online_run.rows[k].state.head<3>() - track.samples[k].truth.head<3>()).squaredNorm();
  }
  EXPECT_LT(online_sq, 0.8 * fixed_sq);
}

// Velocities pointing backwards (a heading 180 deg off) for the first 300 messages of a
// 1200-message track. The first trust check (after message 9) distrusts the aircraft's
// horizontal velocities, and Screen leaves them out from message 10, keeping the vertical
// rate. The check after message 349 sees messages 290..349, of which 10 of 60 are
// contradicted (under a fifth): from message 350 they are trusted and used again.
TEST(OnlineTrackNoise, UntrustedVelocitiesAreLeftOutUntilTrustedAgain) {
  CartesianTrack track = NoisyTrack(5.0, 1200, 9);
  for (size_t k = 0; k < 300; ++k) track.samples[k].obs.segment<2>(3) *= -1.0;
  const ImmFilter<double> unused{ImmSettings()};
  OnlineTrackNoise provider;
  int left_out = 0, first_left_out = -1, last_left_out = -1;
  for (size_t k = 0; k < track.samples.size(); ++k) {
    CartesianSample sample = track.samples[k];
    if (provider.Screen(&sample)) {
      ++left_out;
      if (first_left_out < 0) first_left_out = static_cast<int>(k);
      last_left_out = static_cast<int>(k);
      EXPECT_TRUE(std::isnan(sample.obs(3)) && std::isnan(sample.obs(4))) << k;
      EXPECT_EQ(sample.obs(5), track.samples[k].obs(5)) << k;
    } else {
      EXPECT_EQ(sample.obs, track.samples[k].obs) << k;
    }
    provider.Observe(k, sample, unused);
    if (k == kOnlineFirstEstimate - 1) {
      EXPECT_FALSE(provider.horizontal_velocity_trusted());
      EXPECT_TRUE(provider.vertical_rate_trusted());
    }
  }
  EXPECT_EQ(first_left_out, kOnlineTrustCheckEvery);
  EXPECT_EQ(last_left_out, 349);
  EXPECT_EQ(left_out, 340);
  EXPECT_TRUE(provider.horizontal_velocity_trusted());
  // The clean track is trusted throughout.
  const CartesianTrack clean = NoisyTrack(5.0, 400, 9);
  OnlineTrackNoise trusting;
  for (size_t k = 0; k < clean.samples.size(); ++k) {
    CartesianSample sample = clean.samples[k];
    EXPECT_FALSE(trusting.Screen(&sample)) << k;
    trusting.Observe(k, sample, unused);
  }
  EXPECT_TRUE(trusting.horizontal_velocity_trusted());
}

}  // namespace
}  // namespace adsbtrack
