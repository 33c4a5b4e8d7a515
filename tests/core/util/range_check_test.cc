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
            "gap_s must be in [0, 3.2e+07] (got nan)");
}

}  // namespace
}  // namespace adsbtrack
