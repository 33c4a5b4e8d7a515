#include "plots/tick_formats.h"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <string>

#include "plots/axes.h"

namespace adsbtrack {
namespace plots {
namespace {

// 2018-08-01 05:00:00 UTC (date -u -d @1533099600).
constexpr double kAug1At5_s = 1533099600.0;

bool IsClock(const std::string& label) {
  return std::regex_match(label, std::regex("([01][0-9]|2[0-3]):[0-5][0-9]:[0-5][0-9]"));
}

TEST(ClockTicks, FormatsUnixSecondsAsUtcClockTimeAndDate) {
  EXPECT_EQ(FormatClockTick(kAug1At5_s, 1.0), "05:00:00");
  EXPECT_EQ(FormatClockTick(kAug1At5_s + 3723.0, 60.0), "06:02:03");
  // Rounded to the millisecond before the clock is read: no 04:59:59.
  EXPECT_EQ(FormatClockTick(kAug1At5_s - 0.0004, 1.0), "05:00:00");
  EXPECT_EQ(FormatClockTick(kAug1At5_s + 0.25, 0.1), "05:00:00.2");
  EXPECT_EQ(UtcDate(kAug1At5_s), "2018-08-01");
  EXPECT_EQ(FormatClockTick(kAug1At5_s, 86400.0), "2018-08-01");
  EXPECT_EQ(UtcClockAxisLabel(kAug1At5_s, kAug1At5_s + 600.0),
            "time UTC on 2018-08-01 [HH:MM:SS]");
  EXPECT_EQ(UtcClockAxisLabel(kAug1At5_s, kAug1At5_s + 20 * 3600.0),
            "time UTC, 2018-08-01 to 2018-08-02 [HH:MM:SS]");
}

TEST(ClockTicks, AreRoundClockTimesWithAClockStep) {
  for (double span_s : {7.0, 95.0, 1000.0, 4000.0, 30000.0}) {
    const Ticks ticks = UtcClockTicks(kAug1At5_s + 17.3, kAug1At5_s + 17.3 + span_s, 6);
    ASSERT_GE(ticks.major.size(), 2u) << span_s;
    EXPECT_LE(ticks.major.size(), 13u) << span_s;
    for (double tick : ticks.major) {
      EXPECT_DOUBLE_EQ(std::fmod(tick, ticks.step), 0.0) << span_s;
      EXPECT_TRUE(IsClock(FormatClockTick(tick, ticks.step))) << FormatClockTick(tick, ticks.step);
    }
    // A step a clock reader counts in: 1, 2, 5, 10, 15, 30 s or min, or whole hours.
    const double step = ticks.step;
    const bool clock_step = step == 1 || step == 2 || step == 5 || step == 10 || step == 15 ||
                            step == 30 || step == 60 || step == 120 || step == 300 ||
                            step == 600 || step == 900 || step == 1800 ||
                            std::fmod(step, 3600.0) == 0.0;
    EXPECT_TRUE(clock_step) << step;
  }
}

TEST(ClockTicks, OnlyPlausibleUnixTimesAreClockTimes) {
  EXPECT_TRUE(IsUnixClockTime(kAug1At5_s));
  EXPECT_FALSE(IsUnixClockTime(0.0));
  EXPECT_FALSE(IsUnixClockTime(600.0));
  EXPECT_FALSE(IsUnixClockTime(std::nan("")));
}

TEST(DegreeTicks, CarryTheHemisphereAndTheStepsDecimals) {
  EXPECT_EQ(FormatDegreeTick(7.25, 0.05, 'E', 'W'), "7.25 E");
  EXPECT_EQ(FormatDegreeTick(-0.5, 0.5, 'E', 'W'), "0.5 W");
  EXPECT_EQ(FormatDegreeTick(-33.0, 1.0, 'N', 'S'), "33 S");
  EXPECT_EQ(FormatDegreeTick(1e-12, 0.1, 'N', 'S'), "0");
  EXPECT_EQ(FormatTick(TickFormat::kLatitude, 46.1, 0.1), "46.1 N");
  EXPECT_EQ(FormatTick(TickFormat::kNumber, 46.1, 0.1), "46.1");
}

// The axis code itself labels its ticks as clock times and degrees (what Draw writes).
TEST(AxesTickLabels, AreClockTimesOnAClockAxisAndDegreesOnAMap) {
  Figure figure(900, 600, 1, 2);
  Axes& time = figure.axes(0, 0);
  time.SetXTickFormat(TickFormat::kUtcClock);
  time.Plot({kAug1At5_s, kAug1At5_s + 5400.0}, {0.0, 1.0}, "", Style());
  Axes& map = figure.axes(0, 1);
  map.SetXTickFormat(TickFormat::kLongitude);
  map.SetYTickFormat(TickFormat::kLatitude);
  map.Plot({-1.5, 0.5}, {45.0, 46.0}, "", Style());
  figure.Render();
  ASSERT_GE(time.XTickLabels().size(), 2u);
  for (const std::string& label : time.XTickLabels()) EXPECT_TRUE(IsClock(label)) << label;
  for (const std::string& label : time.YTickLabels()) EXPECT_FALSE(IsClock(label)) << label;
  const std::regex longitude("([0-9.]+ [EW])|0"), latitude("[0-9.]+ N");
  ASSERT_GE(map.XTickLabels().size(), 2u);
  bool west = false;
  for (const std::string& label : map.XTickLabels()) {
    EXPECT_TRUE(std::regex_match(label, longitude)) << label;
    west = west || label.back() == 'W';
  }
  EXPECT_TRUE(west);
  for (const std::string& label : map.YTickLabels()) {
    EXPECT_TRUE(std::regex_match(label, latitude)) << label;
  }
}

// One y unit `a` times as long on screen as one x unit, whichever axis is widened.
TEST(AxesDataAspect, MakesOneYUnitATimesOneXUnit) {
  for (double aspect : {1.0, 1.0 / std::cos(46.0 * M_PI / 180.0), 0.5}) {
    for (double y_span : {0.1, 10.0}) {
      Figure figure(1000, 700);
      Axes& axes = figure.axes();
      axes.SetDataAspect(aspect);
      axes.Plot({0.0, 1.0}, {0.0, y_span}, "", Style());
      figure.Render();
      const cv::Point2d origin = axes.DataToPixel(0.0, 0.0);
      const double x_px = axes.DataToPixel(1.0, 0.0).x - origin.x;
      const double y_px = origin.y - axes.DataToPixel(0.0, 1.0).y;
      EXPECT_NEAR(y_px / x_px, aspect, 1e-9 * aspect) << aspect << " " << y_span;
    }
  }
}

}  // namespace
}  // namespace plots
}  // namespace adsbtrack
