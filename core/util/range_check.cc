#include "core/util/range_check.h"

#include <sstream>

#include "core/util/errors.h"

namespace adsbtrack {

void RequireInRange(const std::string& name, double value, double lo, double hi) {
  if (value >= lo && value <= hi) return;  // false for NaN
  std::ostringstream message;
  message << name << " must be in [" << lo << ", " << hi << "] (got " << value << ")";
  throw UsageError(message.str());
}

}  // namespace adsbtrack
