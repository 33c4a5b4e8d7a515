// RequireInRange (core/util/range_check.h): both ends are inside, NaN never is, and the
// message names the argument as given with the range and the value.
#include "core/util/range_check.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "core/util/errors.h"

namespace adsbtrack {
namespace {

std::string Message(const std::string& name, double value, double lo, double hi) {
  try {
    RequireInRange(name, value, lo, hi);
  } catch (const UsageError& error) {
    return error.what();
  }
  return "";
}

TEST(RequireInRange, AcceptsBothEndsAndRefusesJustOutside) {
  EXPECT_EQ(Message("kicks", 0.0, 0.0, 100.0), "");
  EXPECT_EQ(Message("kicks", 100.0, 0.0, 100.0), "");
  EXPECT_EQ(Message("kicks", 100.5, 0.0, 100.0), "kicks must be in [0, 100] (got 100.5)");
  EXPECT_EQ(Message("--kicks", -1.0, 0.0, 100.0), "--kicks must be in [0, 100] (got -1)");
}

TEST(RequireInRange, RefusesNaN) {
  EXPECT_EQ(Message("gap_s", std::numeric_limits<double>::quiet_NaN(), 0.0, 3.2e7),
            "gap_s must be in [0, 32000000] (got nan)");
}

// A whole number is written in full: 10000001 in %g would read "1e+07", the bound itself.
TEST(RequireInRange, WritesAValueJustOutsideSoThatItDiffersFromTheBound) {
  EXPECT_EQ(Message("--max_aircraft", 10000001.0, 1.0, 1e7),
            "--max_aircraft must be in [1, 10000000] (got 10000001)");
  EXPECT_EQ(Message("x", 1e20, 0.0, 1e-9), "x must be in [0, 1e-09] (got 1e+20)");
  EXPECT_EQ(Message("x", 0.1 + 0.2, 0.0, 0.3), "x must be in [0, 0.3] (got 0.30000000000000004)");
}

}  // namespace
}  // namespace adsbtrack
