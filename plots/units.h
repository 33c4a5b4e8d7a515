// The units the estimate figures show quantities in (`plot --units`): the estimate CSV is SI
// (metres, m/s); a figure multiplies by Scale::factor and labels the axis with Scale::unit.
//
//   quantity                          si      aviation
//   altitude, vertical distance       m       ft      (1 ft = 0.3048 m exactly)
//   horizontal distance (innovations) m       ft
//   horizontal speed                  m/s     kt      (1 kt = 1852 m / 3600 s exactly)
//   vertical rate                     m/s     ft/min  (0.3048 m / 60 s)
//   map distance (grid, local east)   km      NM      (1 NM = 1852 m exactly)
#pragma once

#include <string>

namespace adsbtrack {
namespace plots {

enum class UnitSystem { kSi, kAviation };

inline constexpr double kMetresPerFoot = 0.3048;
inline constexpr double kMetresPerNauticalMile = 1852.0;

// "si" or "aviation"; anything else throws UsageError naming --units.
UnitSystem ParseUnitSystem(const std::string& name);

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
