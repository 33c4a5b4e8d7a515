// The units the estimate figures show quantities in (`plot --units`): the estimate CSV is SI
// (metres, m/s); a figure multiplies by Scale::factor and labels the axis with Scale::unit.
//
//   quantity                          si      aviation  fl
//   altitude, vertical distance       m       ft        FL (hundreds of feet: 10668 m = FL350)
//   horizontal distance (innovations) m       ft        ft
//   horizontal speed                  m/s     kt        kt  (1 kt = 1852 m / 3600 s exactly)
//   vertical rate                     m/s     ft/min    ft/min  (0.3048 m / 60 s)
//   map distance (grid, local east)   km      NM        NM  (1 NM = 1852 m exactly)
// (1 ft = 0.3048 m exactly.) fl is aviation with the altitude axis in flight levels.
//
// WARNING 1: a flight level is pressure altitude (ISA, 1013.25 hPa) over 100 ft. The axis
//   divides the estimate's alt_m, whatever altitude it was filtered from, so it reads as a
//   flight level only for a barometric altitude (`filter --altitude=baro`); from a geometric
//   one it is the GNSS height in hundreds of feet, which differs by the GNSS-baro difference
//   (tens to hundreds of metres).
#pragma once

#include <string>

namespace adsbtrack {
namespace plots {

enum class UnitSystem { kSi, kAviation, kAviationFlightLevel };

inline constexpr double kMetresPerFoot = 0.3048;
inline constexpr double kMetresPerNauticalMile = 1852.0;
inline constexpr double kMetresPerFlightLevel = 100.0 * kMetresPerFoot;

// "si", "aviation" or "fl"; anything else throws UsageError naming --units.
UnitSystem ParseUnitSystem(const std::string& name);
// kt, ft/min and NM: aviation and fl.
bool IsAviation(UnitSystem units);

struct Scale {
  double factor = 1.0;  // shown value = SI value * factor
  std::string unit;     // as written inside the axis label's brackets
};

Scale AltitudeScale(UnitSystem units);
Scale DistanceScale(UnitSystem units);
Scale HorizontalSpeedScale(UnitSystem units);
Scale VerticalRateScale(UnitSystem units);
Scale MapDistanceScale(UnitSystem units);

}  // namespace plots
}  // namespace adsbtrack
