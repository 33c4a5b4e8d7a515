// core/io/utc_time.h: UNIX seconds as ISO 8601 UTC with milliseconds, against dates worked
// out by hand and by `date -u -d @T`.
#include "core/io/utc_time.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace adsbtrack {
namespace {

std::string Utc(double t_s) {
  std::string out;
  AppendUtcTime(&out, t_s);
  return out;
}

TEST(UtcTime, MatchesKnownDates) {
  EXPECT_EQ(Utc(0.0), "1970-01-01T00:00:00.000Z");
  EXPECT_EQ(Utc(1527699598.707), "2018-05-30T16:59:58.707Z");  // date -u -d @1527699598
  EXPECT_EQ(Utc(951782400.0), "2000-02-29T00:00:00.000Z");     // a leap day of a century
  EXPECT_EQ(Utc(4107542400.0), "2100-03-01T00:00:00.000Z");    // 2100 is not a leap year
  EXPECT_EQ(Utc(kMaxUtcTimeS - 0.001), "9999-12-31T23:59:59.999Z");
}

TEST(UtcTime, RoundsToTheNearestMillisecondCarryingIntoTheSecond) {
  EXPECT_EQ(Utc(59.9996), "1970-01-01T00:01:00.000Z");
  EXPECT_EQ(Utc(1.0004), "1970-01-01T00:00:01.000Z");
  EXPECT_EQ(Utc(86399.9999), "1970-01-02T00:00:00.000Z");
}

TEST(UtcTime, HasNoTextOutsideItsRange) {
  for (const double t_s : {-0.5, kMaxUtcTimeS, 1e300, std::nan(""), std::numeric_limits<double>::infinity()}) {
    std::string out = "x";
    EXPECT_FALSE(AppendUtcTime(&out, t_s)) << t_s;
    EXPECT_EQ(out, "x");
  }
}

}  // namespace
}  // namespace adsbtrack
