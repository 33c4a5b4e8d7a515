// core/io/load_arguments: the bounds of central_meridian_deg and gap_s, the two origins, and
// messages that name the argument with the caller's prefix.
#include "core/io/load_arguments.h"

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <optional>
#include <string>

#include "core/util/errors.h"

namespace adsbtrack {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string Message(const std::function<void()>& check) {
  try {
    check();
  } catch (const UsageError& error) {
    return error.what();
  }
  return "";
}

TEST(CheckGridAndGap, AcceptsAnUnsetMeridianAndTheEndsOfTheRanges) {
  EXPECT_EQ(Message([] { CheckGridAndGap("--", std::nullopt, 30.0); }), "");
  EXPECT_EQ(Message([] { CheckGridAndGap("--", -180.0, kMaxGapS); }), "");
  EXPECT_EQ(Message([] { CheckGridAndGap("", 180.0, 1e-9); }), "");
}

TEST(CheckGridAndGap, NamesTheArgumentWithThePrefix) {
  EXPECT_EQ(Message([] { CheckGridAndGap("--", 181.0, 30.0); }),
            "--central_meridian_deg must be in [-180, 180] (got 181)");
  EXPECT_EQ(Message([] { CheckGridAndGap("", std::nullopt, 0.0); }), "gap_s must be > 0");
  EXPECT_EQ(Message([] { CheckGridAndGap("--", std::nullopt, kNaN); }), "--gap_s must be > 0");
  EXPECT_EQ(Message([] { CheckGridAndGap("", std::nullopt, 4e7); }),
            "gap_s must be in [0, 32000000] (got 40000000)");
}

// Unset is nullopt; a NaN given (--central_meridian_deg=nan, central_meridian_deg=nan) is
// a bad value.
TEST(CheckGridAndGap, RefusesAGivenNaNMeridian) {
  EXPECT_EQ(Message([] { CheckGridAndGap("--", kNaN, 30.0); }),
            "--central_meridian_deg must be in [-180, 180] (got nan)");
}

TEST(GridPerTrackFromOrigin, FileIsOneGridTrackIsOnePerTrack) {
  EXPECT_FALSE(GridPerTrackFromOrigin("--", "file"));
  EXPECT_TRUE(GridPerTrackFromOrigin("--", "track"));
  EXPECT_EQ(Message([] { GridPerTrackFromOrigin("--", "grid"); }),
            "--origin must be file or track (got 'grid')");
  EXPECT_EQ(Message([] { GridPerTrackFromOrigin("", "Track"); }),
            "origin must be file or track (got 'Track')");
}

}  // namespace
}  // namespace adsbtrack
