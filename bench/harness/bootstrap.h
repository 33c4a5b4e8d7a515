// Percentile bootstrap of a mean (Efron & Tibshirani, "An Introduction to the Bootstrap",
// 1993, ch. 13): for paired per-flight differences d_i = RMSE_i(method) - RMSE_i(reference)
// over the n test flights,
//   mean  = (1/n) sum_i d_i
//   B resamples: n indices drawn uniformly with replacement, mean_b of the d they pick;
//   [lo, hi] = the (1 - level)/2 and (1 + level)/2 quantiles of the B means (linear
//              interpolation between order statistics, Hyndman & Fan type 7).
// Indices come from std::mt19937_64(seed) as engine() % n (the engine is fully specified by
// the standard, so the interval is the same on every platform; the modulo bias is below
// n / 2^64). An interval that excludes 0 says the difference holds over flights like these
// at that level; it says nothing about flights unlike the test set.
#pragma once

#include <cstdint>
#include <vector>

namespace adsbtrack {

struct BootstrapInterval {
  double mean = 0.0;
  double lo = 0.0, hi = 0.0;  // the level's percentile interval of the mean
  int n = 0;
  int resamples = 0;
  double level = 0.95;
};

// Throws std::invalid_argument for no values, a non-finite value, resamples < 1 or a level
// outside (0, 1).
BootstrapInterval BootstrapMean(const std::vector<double>& values, int resamples,
                                std::uint64_t seed, double level = 0.95);

// Sample standard deviation (n - 1 in the denominator; 0 for n < 2).
double SampleStandardDeviation(const std::vector<double>& values);

}  // namespace adsbtrack
