#include "plots/units.h"

#include "core/util/errors.h"

namespace adsbtrack {
namespace plots {

UnitSystem ParseUnitSystem(const std::string& name) {
  if (name == "si") return UnitSystem::kSi;
  if (name == "aviation") return UnitSystem::kAviation;
  if (name == "fl") return UnitSystem::kAviationFlightLevel;
  throw UsageError("--units must be si, aviation or fl, not '" + name + "'");
}

bool IsAviation(UnitSystem units) { return units != UnitSystem::kSi; }

Scale AltitudeScale(UnitSystem units) {
  if (units == UnitSystem::kAviationFlightLevel) {
    return Scale{1.0 / kMetresPerFlightLevel, "FL, 100 ft"};
  }
  return DistanceScale(units);
}

Scale DistanceScale(UnitSystem units) {
  return IsAviation(units) ? Scale{1.0 / kMetresPerFoot, "ft"} : Scale{1.0, "m"};
}

Scale HorizontalSpeedScale(UnitSystem units) {
  return IsAviation(units) ? Scale{3600.0 / kMetresPerNauticalMile, "kt"} : Scale{1.0, "m/s"};
}

Scale VerticalRateScale(UnitSystem units) {
  return IsAviation(units) ? Scale{60.0 / kMetresPerFoot, "ft/min"} : Scale{1.0, "m/s"};
}

Scale MapDistanceScale(UnitSystem units) {
  return IsAviation(units) ? Scale{1.0 / kMetresPerNauticalMile, "NM"} : Scale{1e-3, "km"};
}

}  // namespace plots
}  // namespace adsbtrack
