#include "plots/ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

namespace adsbtrack {
namespace plots {

std::pair<double, double> SafeRange(double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || hi < lo) return {0.0, 1.0};
  // Finite limits whose span overflows (-1e308 .. 1e308) are clamped to +-kMaxAxisValue,
  // so that every later (hi - lo) / n is finite.
  lo = std::max(lo, -kMaxAxisValue);
  hi = std::min(hi, kMaxAxisValue);
  if (hi < lo) return {0.0, 1.0};
  const double scale = std::max(std::fabs(lo), std::fabs(hi));
  if (hi - lo <= 1e-12 * std::max(scale, 1e-300)) {
    // Magnitudes near the smallest doubles widen like zero: 10 % of a denormal is 0.
    const double half = scale > 1e-290 ? 0.1 * scale : 1.0;
    return {lo - half, hi + half};
  }
  return {lo, hi};
}

double NiceStep(double value) {
  if (!(value > 0.0) || !std::isfinite(value)) return 1.0;
  const double exponent = std::floor(std::log10(value));
  const double magnitude = std::pow(10.0, exponent);
  const double fraction = value / magnitude;  // in [1, 10)
  // Thresholds at the geometric means of neighbouring nice numbers.
  double nice = 10.0;
  if (fraction < std::sqrt(2.0)) {
    nice = 1.0;
  } else if (fraction < std::sqrt(10.0)) {
    nice = 2.0;
  } else if (fraction < std::sqrt(50.0)) {
    nice = 5.0;
  }
  return nice * magnitude;
}

namespace {

// The next smaller nice step: 10 -> 5 -> 2 -> 1 (times the power of ten).
double SmallerNiceStep(double step) {
  const double magnitude = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  const double fraction = step / magnitude;
  if (fraction > 5.0 + 1e-9) return 5.0 * magnitude;
  if (fraction > 2.0 + 1e-9) return 2.0 * magnitude;
  if (fraction > 1.0 + 1e-9) return magnitude;
  return 0.5 * magnitude;
}

}  // namespace

std::vector<double> MultiplesOfStep(double lo, double hi, double step) {
  std::vector<double> values;
  if (!(step > 0.0) || !std::isfinite(step)) return values;
  const double first = std::ceil(lo / step - 1e-9);
  const double last = std::floor(hi / step + 1e-9);
  if (!std::isfinite(first) || !std::isfinite(last) || !(last - first <= kMaxTicks)) {
    return values;
  }
  const int count = static_cast<int>(last - first);
  for (int i = 0; i <= count; ++i) {
    double value = (first + i) * step;
    if (std::fabs(value) < 1e-9 * step) value = 0.0;
    values.push_back(std::clamp(value, lo, hi));
  }
  return values;
}

Ticks LinearTicks(double lo, double hi, int target_count) {
  std::tie(lo, hi) = SafeRange(lo, hi);
  const int count = std::max(1, target_count);
  Ticks ticks;
  ticks.step = NiceStep((hi - lo) / count);
  ticks.major = MultiplesOfStep(lo, hi, ticks.step);
  // Rounding the step up can leave a single tick: refine until there are two. A range too
  // narrow for its magnitude (1e300 + [0, 1e285]) has no two representable nice multiples:
  // after a bounded number of refinements the limits themselves are the ticks.
  for (int refinement = 0; ticks.major.size() < 2; ++refinement) {
    if (refinement == 64) {
      ticks.step = hi - lo;
      ticks.major = {lo, hi};
      break;
    }
    ticks.step = SmallerNiceStep(ticks.step);
    ticks.major = MultiplesOfStep(lo, hi, ticks.step);
  }
  return ticks;
}

Ticks LogTicks(double lo, double hi, int target_count) {
  Ticks ticks;
  if (!(lo > 0.0) || !(hi > 0.0) || !std::isfinite(lo) || !std::isfinite(hi) || hi < lo) {
    lo = 1.0;
    hi = 10.0;
  }
  // Decades of denormals or of 1e308 have no finite widening or log: clamp like SafeRange.
  lo = std::clamp(lo, 1.0 / kMaxAxisValue, kMaxAxisValue);
  hi = std::clamp(hi, 1.0 / kMaxAxisValue, kMaxAxisValue);
  if (hi / lo < 1.0 + 1e-9) {
    lo /= 2.0;
    hi *= 2.0;
  }
  const double log_lo = std::log10(lo);
  const double log_hi = std::log10(hi);
  const int first = static_cast<int>(std::floor(log_lo + 1e-9));
  const int last = static_cast<int>(std::ceil(log_hi - 1e-9));
  const int decades = std::max(1, last - first);
  // Every decade is labelled up to six decades, whatever the target.
  const int every = std::max(1, static_cast<int>(std::ceil(
                                    static_cast<double>(decades) / std::max(6, target_count))));
  ticks.step = every;
  const bool add_125 = log_hi - log_lo < 2.0;
  const double slack = 1e-9;
  for (int e = first; e <= last; ++e) {
    const double decade = std::pow(10.0, e);
    for (int m = 1; m <= 9; ++m) {
      const double value = m * decade;
      if (value < lo * (1.0 - slack) || value > hi * (1.0 + slack)) continue;
      const bool labelled = (m == 1 && (e - first) % every == 0) ||
                            (add_125 && (m == 2 || m == 5));
      if (labelled) {
        ticks.major.push_back(value);
      } else if (every == 1) {
        ticks.minor.push_back(value);
      }
    }
  }
  return ticks;
}

std::string FormatLinearTick(double value, double step) {
  char buffer[64];
  const double magnitude = std::max(std::fabs(value), std::fabs(step));
  if (magnitude >= 1e7 || (step > 0.0 && step < 1e-5)) {
    std::snprintf(buffer, sizeof(buffer), "%.3g", value);
    return buffer;
  }
  int decimals = 0;
  if (step > 0.0) {
    decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  }
  if (std::fabs(value) < 0.5 * std::pow(10.0, -decimals)) value = 0.0;
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, value);
  return buffer;
}

std::string FormatLogTick(double value) {
  char buffer[64];
  if (value >= 1e-4 && value < 1e5) {
    std::snprintf(buffer, sizeof(buffer), "%g", value);
  } else {
    std::snprintf(buffer, sizeof(buffer), "%.0e", value);
  }
  return buffer;
}

}  // namespace plots
}  // namespace adsbtrack
