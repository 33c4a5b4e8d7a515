// Axis tick placement: "nice" linear ticks (1-2-5 steps) and decade ticks for log axes.
//
// Linear: for a range [lo, hi] and a wanted count n, the raw step (hi - lo) / n is rounded
// to the nearest of {1, 2, 5, 10} x 10^k (Heckbert, "Nice numbers for graph labels",
// Graphics Gems, 1990); ticks are the multiples of that step inside [lo, hi].
// Log: ticks at the powers of ten inside [lo, hi] (every m-th power when there are too
// many decades); when the range spans less than two decades, 2 x 10^k and 5 x 10^k are
// added so that there are always labelled ticks.
//
// Invariants (tested): every tick lies in [lo, hi]; linear ticks are evenly spaced by a
// step of the form {1, 2, 5} x 10^k; no gap larger than one step at either end.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace adsbtrack {
namespace plots {

struct Ticks {
  std::vector<double> major;  // labelled tick values, increasing
  std::vector<double> minor;  // unlabelled (log axes: 2..9 x 10^k)
  double step = 0.0;          // linear: spacing of `major`; log: decades between majors
};

// The largest magnitude an axis limit takes: 1e300, so that spans and steps stay finite.
constexpr double kMaxAxisValue = 1e300;

// Limits for data in [lo, hi]: degenerate ranges (lo == hi) are widened around the value
// (by 10 % of |value|, or by 1 at zero); non-finite or inverted input gives [0, 1]; finite
// limits beyond +-kMaxAxisValue are clamped to it.
std::pair<double, double> SafeRange(double lo, double hi);

// The most ticks an axis gets from MultiplesOfStep.
constexpr double kMaxTicks = 1000.0;

// The multiples of `step` inside [lo, hi], clamped into it; none when there would be more
// than kMaxTicks + 1 (a step far below the range, or |lo / step| past 2^53, where k + 1
// no longer advances) or `step` is not a finite positive number.
std::vector<double> MultiplesOfStep(double lo, double hi, double step);

// Nice linear ticks for [lo, hi] with about `target_count` intervals (>= 1).
Ticks LinearTicks(double lo, double hi, int target_count);

// Ticks for a log10 axis over [lo, hi] (both > 0; clamped to [1e-300, 1e300]).
Ticks LogTicks(double lo, double hi, int target_count);

// Tick label for `value` on a linear axis whose step is `step`: as many decimals as the
// step needs, never "-0"; scientific notation for very large or very small magnitudes.
std::string FormatLinearTick(double value, double step);

// Tick label on a log axis: "0.01", "1", "1000", or "1e-05" beyond [1e-4, 1e5].
std::string FormatLogTick(double value);

// Round `value` to a "nice" number {1, 2, 5, 10} x 10^k nearest in log terms.
double NiceStep(double value);

}  // namespace plots
}  // namespace adsbtrack
