// ImmSmootherStore (core/track/imm_smoother_store.h): every appended step comes back
// bit for bit (asymmetric covariances, signed zeros and noise changes included) and the
// store keeps the bytes per step its header promises.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "core/track/imm_smoother_store.h"

namespace adsbtrack {
namespace {

template <class Matrix>
bool SameBits(const Matrix& a, const Matrix& b) {
  return std::memcmp(a.data(), b.data(), sizeof(typename Matrix::Scalar) * a.size()) == 0;
}

bool SameBits(const NoiseParameters<double>& a, const NoiseParameters<double>& b) {
  return SameBits(a.sigma_vw, b.sigma_vw) && SameBits(a.sigma_jw, b.sigma_jw) &&
         SameBits(a.r_sigma, b.r_sigma);
}

// A symmetric positive definite covariance, then (asymmetric) its lower triangle nudged by
// one ulp, as the filter's unmirrored mixing leaves it.
template <int n>
Eigen::Matrix<double, n, n> RandomCovariance(std::mt19937_64* rng, bool asymmetric) {
  std::normal_distribution<double> normal;
  Eigen::Matrix<double, n, n> a;
  for (int i = 0; i < n * n; ++i) a.data()[i] = normal(*rng);
  Eigen::Matrix<double, n, n> p = a * a.transpose();
  p = (0.5 * (p + p.transpose())).eval();
  if (asymmetric) p(n - 1, 0) = std::nextafter(p(n - 1, 0), 1e300);
  return p;
}

struct Step {
  ImmFilterState<double> filtered;
  double dt_s;
  NoiseParameters<double> noise;
};

std::vector<Step> RandomSteps(int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  std::vector<Step> steps(count);
  NoiseParameters<double> noise;
  for (int k = 0; k < count; ++k) {
    Step& s = steps[k];
    for (int i = 0; i < 6; ++i) s.filtered.x_cv(i) = normal(rng);
    for (int i = 0; i < 12; ++i) s.filtered.x_cj(i) = normal(rng);
    s.filtered.p_cv = RandomCovariance<6>(&rng, k % 7 == 3);
    s.filtered.p_cj = RandomCovariance<12>(&rng, k % 5 == 1);
    s.filtered.log_mu << std::log(0.3), std::log(0.7);
    s.dt_s = k == 0 ? 0.0 : 1.0 + 0.1 * normal(rng);
    if (k % 10 == 0) noise.r_sigma(0) = 5.0 + k;  // a new noise run every 10 steps
    s.noise = noise;
  }
  steps[4].filtered.p_cj(0, 11) = 0.0;  // +0 above, -0 below: not bitwise symmetric
  steps[4].filtered.p_cj(11, 0) = -0.0;
  return steps;
}

TEST(ImmSmootherStore, GivesBackEveryStepBitForBit) {
  const std::vector<Step> steps = RandomSteps(200, 3);
  ImmSmootherStore store(steps.size());
  for (const Step& s : steps) store.Append(s.filtered, s.dt_s, s.noise);
  ASSERT_EQ(store.size(), steps.size());
  for (size_t k = steps.size(); k-- > 0;) {  // in the backward pass's order
    ImmFilterState<double> filtered;
    double dt_s = -1.0;
    NoiseParameters<double> noise;
    store.Get(k, &filtered, &dt_s, &noise);
    EXPECT_TRUE(SameBits(filtered.x_cv, steps[k].filtered.x_cv)) << k;
    EXPECT_TRUE(SameBits(filtered.x_cj, steps[k].filtered.x_cj)) << k;
    EXPECT_TRUE(SameBits(filtered.p_cv, steps[k].filtered.p_cv)) << k;
    EXPECT_TRUE(SameBits(filtered.p_cj, steps[k].filtered.p_cj)) << k;
    EXPECT_TRUE(SameBits(filtered.log_mu, steps[k].filtered.log_mu)) << k;
    EXPECT_EQ(std::memcmp(&dt_s, &steps[k].dt_s, sizeof(double)), 0) << k;
    EXPECT_TRUE(SameBits(noise, steps[k].noise)) << k;
  }
}

TEST(ImmSmootherStore, KeepsTheAsymmetricTrianglesAndNoiseRunsOnlyWhereTheyOccur) {
  const std::vector<Step> steps = RandomSteps(200, 4);
  ImmSmootherStore store(steps.size());
  for (const Step& s : steps) store.Append(s.filtered, s.dt_s, s.noise);
  size_t asymmetric = 0;
  for (int k = 0; k < 200; ++k) asymmetric += (k % 7 == 3 || k % 5 == 1 || k == 4);
  EXPECT_EQ(store.asymmetric_steps(), asymmetric);
  EXPECT_EQ(store.noise_runs(), 20u);
}

TEST(ImmSmootherStore, HoldsAtMostTheBoundPerStep) {
  // Worst case: every covariance asymmetric and the noise changing at every step.
  const int n = 5000;
  std::vector<Step> steps = RandomSteps(n, 5);
  ImmSmootherStore worst(n);
  for (int k = 0; k < n; ++k) {
    steps[k].filtered.p_cj(11, 0) = std::nextafter(steps[k].filtered.p_cj(0, 11), 1e300);
    steps[k].noise.sigma_vw(0) = 1.0 + k;
    worst.Append(steps[k].filtered, steps[k].dt_s, steps[k].noise);
  }
  worst.ShrinkToFit();
  EXPECT_EQ(worst.asymmetric_steps(), static_cast<size_t>(n));
  EXPECT_LE(worst.BytesUsed(), n * ImmSmootherStore::kMaxBytesPerStep);
  // The usual case: symmetric covariances and one noise run, 960 bytes per step.
  ImmSmootherStore usual(n);
  ImmFilterState<double> filtered;
  const NoiseParameters<double> noise;
  for (int k = 0; k < n; ++k) usual.Append(filtered, 1.0, noise);
  usual.ShrinkToFit();
  EXPECT_EQ(usual.asymmetric_steps(), 0u);
  EXPECT_LE(usual.BytesUsed(), n * sizeof(ImmSmootherStore::PackedStep) + 1024);
  EXPECT_EQ(sizeof(ImmSmootherStore::PackedStep), 960u);
}

}  // namespace
}  // namespace adsbtrack
