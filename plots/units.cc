#include "plots/units.h"

#include "core/util/errors.h"

namespace adsbtrack {
namespace plots {

UnitSystem ParseUnitSystem(const std::string& name) {
  if (name == "si") return UnitSystem::kSi;
  if (name == "aviation") return UnitSystem::kAviation;
  throw UsageError("--units must be si or aviation, not '" + name + "'");
}

Scale AltitudeScale(UnitSystem units) {
  return units == UnitSystem::kAviation ? Scale{1.0 / kMetresPerFoot, "ft"} : Scale{1.0, "m"};
}

Scale DistanceScale(UnitSystem units) { return AltitudeScale(units); }

Scale HorizontalSpeedScale(UnitSystem units) {
  return units == UnitSystem::kAviation ? Scale{3600.0 / kMetresPerNauticalMile, "kt"}
                                        : Scale{1.0, "m/s"};
}

Scale VerticalRateScale(UnitSystem units) {
  return units == UnitSystem::kAviation ? Scale{60.0 / kMetresPerFoot, "ft/min"}
                                        : Scale{1.0, "m/s"};
}

Scale MapDistanceScale(UnitSystem units) {
  return units == UnitSystem::kAviation ? Scale{1.0 / kMetresPerNauticalMile, "NM"}
                                        : Scale{1e-3, "km"};
}

}  // namespace plots
}  // namespace adsbtrack
