#include "core/noise/broadcast_noise.h"

#include <gtest/gtest.h>

#include "core/util/errors.h"

namespace adsbtrack {
namespace {

BroadcastSigmas Broadcast(bool position, bool velocity) {
  BroadcastSigmas sigmas;
  if (position) sigmas.position = {BroadcastCategory::kNacp, 9, 30.0 / 2.4477468306808164};
  if (velocity) sigmas.velocity = {BroadcastCategory::kNacv, 2, 3.0 / 2.4477468306808164};
  return sigmas;
}

TEST(BroadcastNoise, HorizontalComponentsComeFromTheCategoriesTheRestFromTheEstimate) {
  Vector6d r_sigma;
  r_sigma << 4.0, 5.0, 6.0, 0.4, 0.5, 0.6;
  const NoiseOrigins origins = ApplyBroadcastSigmas(Broadcast(true, true), &r_sigma);
  EXPECT_NEAR(r_sigma(0), 12.256, 1e-3);  // x: NACp 9, EPU 30 m
  EXPECT_NEAR(r_sigma(1), 12.256, 1e-3);  // y
  EXPECT_EQ(r_sigma(2), 6.0);             // z: the estimate's
  EXPECT_NEAR(r_sigma(3), 1.2256, 1e-4);  // vx: NACv 2, 3 m/s
  EXPECT_NEAR(r_sigma(4), 1.2256, 1e-4);
  EXPECT_EQ(r_sigma(5), 0.6);             // vz: the estimate's
  EXPECT_EQ(BroadcastSigmaLabel(origins[0]), "NACp 9");
  EXPECT_EQ(BroadcastSigmaLabel(origins[2]), "estimate");
  EXPECT_EQ(BroadcastSigmaLabel(origins[4]), "NACv 2");
  EXPECT_EQ(BroadcastSigmaLabel(origins[5]), "estimate");
}

TEST(BroadcastNoise, AComponentNotBroadcastKeepsTheEstimate) {
  TrackNoiseEstimate estimate;
  estimate.noise.r_sigma << 4.0, 5.0, 6.0, 0.4, 0.5, 0.6;
  const NoiseParameters<double> before = estimate.noise;
  const NoiseOrigins origins = ApplyBroadcastSigmas(Broadcast(false, true), &estimate);
  EXPECT_EQ(estimate.noise.r_sigma(0), 4.0);
  EXPECT_EQ(estimate.noise.r_sigma(1), 5.0);
  EXPECT_FALSE(origins[0].known());
  EXPECT_TRUE(origins[3].known());
  // Process noise is never touched.
  EXPECT_EQ(estimate.noise.sigma_vw, before.sigma_vw);
  EXPECT_EQ(estimate.noise.sigma_jw, before.sigma_jw);
}

// A provider stand-in whose noise is fixed.
struct FixedNoise {
  [[maybe_unused]] static constexpr bool kReportsSigmas = false;
  NoiseParameters<double> noise;
  int observed = 0, resets = 0;
  const NoiseParameters<double>& NoiseFor(size_t, const CartesianSample&) const { return noise; }
  template <class Filter>
  void Observe(size_t, const CartesianSample&, const Filter&) { ++observed; }
  void Reset() { ++resets; }
};

TEST(BroadcastNoise, TheProviderLaysTheLatestBroadcastOverItsBaseMessageByMessage) {
  BroadcastNoise<FixedNoise> provider{FixedNoise()};
  const CartesianSample sample;
  EXPECT_EQ(provider.NoiseFor(0, sample).r_sigma(0), 10.0);  // nothing broadcast yet
  provider.SetBroadcast(Broadcast(true, false));
  EXPECT_NEAR(provider.NoiseFor(1, sample).r_sigma(0), 12.256, 1e-3);
  EXPECT_EQ(provider.NoiseFor(1, sample).r_sigma(3), 1.0);
  provider.SetBroadcast(BroadcastSigmas());
  EXPECT_EQ(provider.NoiseFor(2, sample).r_sigma(0), 10.0);
  provider.Observe(2, sample, 0);
  provider.Reset();
  EXPECT_EQ(provider.base().observed, 1);
  EXPECT_EQ(provider.base().resets, 1);
}

TEST(BroadcastNoise, SourceSpellings) {
  EXPECT_EQ(ParseNoiseSource("estimate"), NoiseSource::kEstimate);
  EXPECT_EQ(ParseNoiseSource("broadcast"), NoiseSource::kBroadcast);
  EXPECT_THROW(ParseNoiseSource("nacp"), UsageError);
}

}  // namespace
}  // namespace adsbtrack
