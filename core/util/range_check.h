// The range check of a numeric argument, worded alike for a command's flag and the Python
// package's keyword: the caller names it as the user wrote it ("--gap_s", "gap_s").
#pragma once

#include <string>

namespace adsbtrack {

// Throws UsageError "NAME must be in [lo, hi] (got V)" unless lo <= value <= hi (never true
// for NaN).
void RequireInRange(const std::string& name, double value, double lo, double hi);

}  // namespace adsbtrack
