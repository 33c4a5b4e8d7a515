#include "core/util/range_check.h"

#include <charconv>
#include <cmath>
#include <string>

#include "core/util/errors.h"

namespace adsbtrack {
namespace {

// The value as the user would write it: a whole number below 1e15 in full (10000001, not
// 1e+07, so that a value just outside a bound does not read as the bound), anything else in
// the fewest digits that read back exactly.
std::string Written(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  const bool whole = std::fabs(value) < 1e15 && value == std::trunc(value);
  const std::to_chars_result written =
      whole ? std::to_chars(buffer, buffer + sizeof(buffer), static_cast<long long>(value))
            : std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, written.ptr);
}

}  // namespace

void RequireInRange(const std::string& name, double value, double lo, double hi) {
  if (value >= lo && value <= hi) return;  // false for NaN
  throw UsageError(name + " must be in [" + Written(lo) + ", " + Written(hi) + "] (got " +
                   Written(value) + ")");
}

}  // namespace adsbtrack
