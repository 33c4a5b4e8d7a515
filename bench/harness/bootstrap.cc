#include "bench/harness/bootstrap.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace adsbtrack {
namespace {

// Type-7 quantile of sorted values, p in [0, 1].
double Quantile(const std::vector<double>& sorted, double p) {
  const double h = p * static_cast<double>(sorted.size() - 1);
  const size_t below = static_cast<size_t>(std::floor(h));
  const size_t above = std::min(below + 1, sorted.size() - 1);
  return sorted[below] + (h - static_cast<double>(below)) * (sorted[above] - sorted[below]);
}

}  // namespace

BootstrapInterval BootstrapMean(const std::vector<double>& values, int resamples,
                                std::uint64_t seed, double level) {
  if (values.empty()) throw std::invalid_argument("bootstrap: no values");
  if (resamples < 1) throw std::invalid_argument("bootstrap: resamples must be at least 1");
  if (!(level > 0.0 && level < 1.0)) throw std::invalid_argument("bootstrap: level not in (0, 1)");
  double sum = 0.0;
  for (double v : values) {
    if (!std::isfinite(v)) throw std::invalid_argument("bootstrap: a value is not finite");
    sum += v;
  }
  const size_t n = values.size();
  BootstrapInterval interval;
  interval.mean = sum / static_cast<double>(n);
  interval.n = static_cast<int>(n);
  interval.resamples = resamples;
  interval.level = level;
  std::mt19937_64 engine(seed);
  std::vector<double> means(static_cast<size_t>(resamples));
  for (double& mean : means) {
    double resample_sum = 0.0;
    for (size_t i = 0; i < n; ++i) resample_sum += values[engine() % n];
    mean = resample_sum / static_cast<double>(n);
  }
  std::sort(means.begin(), means.end());
  interval.lo = Quantile(means, 0.5 * (1.0 - level));
  interval.hi = Quantile(means, 0.5 * (1.0 + level));
  return interval;
}

double SampleStandardDeviation(const std::vector<double>& values) {
  if (values.size() < 2) return 0.0;
  double mean = 0.0;
  for (double v : values) mean += v;
  mean /= static_cast<double>(values.size());
  double squares = 0.0;
  for (double v : values) squares += (v - mean) * (v - mean);
  return std::sqrt(squares / static_cast<double>(values.size() - 1));
}

}  // namespace adsbtrack
