#include "plots/units.h"

#include <gtest/gtest.h>

#include "core/util/errors.h"

namespace adsbtrack {
namespace plots {
namespace {

TEST(UnitSystem, SiShowsTheCsvsMetresAndMetresPerSecond) {
  EXPECT_EQ(AltitudeScale(UnitSystem::kSi).factor, 1.0);
  EXPECT_EQ(AltitudeScale(UnitSystem::kSi).unit, "m");
  EXPECT_EQ(HorizontalSpeedScale(UnitSystem::kSi).unit, "m/s");
  EXPECT_EQ(VerticalRateScale(UnitSystem::kSi).unit, "m/s");
  EXPECT_EQ(MapDistanceScale(UnitSystem::kSi).unit, "km");
  EXPECT_DOUBLE_EQ(MapDistanceScale(UnitSystem::kSi).factor, 1e-3);
}

// Factors multiply SI values: FL350 is 10668 m, 250 kt is 128.611 m/s, 1000 ft/min is
// 5.08 m/s, 1 NM is 1852 m; a division where a multiplication belongs fails each.
TEST(UnitSystem, AviationShowsFeetKnotsFeetPerMinuteAndNauticalMiles) {
  const UnitSystem aviation = ParseUnitSystem("aviation");
  EXPECT_NEAR(10668.0 * AltitudeScale(aviation).factor, 35000.0, 1e-9);
  EXPECT_EQ(AltitudeScale(aviation).unit, "ft");
  EXPECT_NEAR(128.6111111 * HorizontalSpeedScale(aviation).factor, 250.0, 1e-6);
  EXPECT_EQ(HorizontalSpeedScale(aviation).unit, "kt");
  EXPECT_NEAR(5.08 * VerticalRateScale(aviation).factor, 1000.0, 1e-9);
  EXPECT_EQ(VerticalRateScale(aviation).unit, "ft/min");
  EXPECT_NEAR(1852.0 * MapDistanceScale(aviation).factor, 1.0, 1e-15);
  EXPECT_EQ(MapDistanceScale(aviation).unit, "NM");
}

// fl: FL350 is 10668 m, FL100 3048 m; the axis is labelled as flight levels, while the
// innovations stay in feet and the speeds and map distances are aviation's.
TEST(UnitSystem, FlShowsTheAltitudeInFlightLevelsAndTheRestAsAviation) {
  const UnitSystem fl = ParseUnitSystem("fl");
  EXPECT_NEAR(10668.0 * AltitudeScale(fl).factor, 350.0, 1e-9);
  EXPECT_NEAR(3048.0 * AltitudeScale(fl).factor, 100.0, 1e-9);
  EXPECT_EQ(AltitudeScale(fl).unit, "FL, 100 ft");
  EXPECT_EQ(DistanceScale(fl).unit, "ft");
  EXPECT_NEAR(0.3048 * DistanceScale(fl).factor, 1.0, 1e-12);
  EXPECT_EQ(HorizontalSpeedScale(fl).unit, "kt");
  EXPECT_EQ(VerticalRateScale(fl).unit, "ft/min");
  EXPECT_EQ(MapDistanceScale(fl).unit, "NM");
  EXPECT_TRUE(IsAviation(fl));
  EXPECT_FALSE(IsAviation(UnitSystem::kSi));
}

TEST(UnitSystem, ParsesOnlySiAviationAndFl) {
  EXPECT_EQ(ParseUnitSystem("si"), UnitSystem::kSi);
  EXPECT_EQ(ParseUnitSystem("aviation"), UnitSystem::kAviation);
  EXPECT_EQ(ParseUnitSystem("fl"), UnitSystem::kAviationFlightLevel);
  EXPECT_THROW(ParseUnitSystem("FL"), UsageError);
  EXPECT_THROW(ParseUnitSystem("imperial"), UsageError);
  EXPECT_THROW(ParseUnitSystem(""), UsageError);
}

}  // namespace
}  // namespace plots
}  // namespace adsbtrack
