#include "data/aircraft_class.h"

namespace adsbtrack {
namespace {

// The UAV's envelope, which the mission generators draw in.
constexpr double kUavMinAirspeedMps = 15.0, kUavMaxAirspeedMps = 35.0;
constexpr double kUavMinHeightM = 100.0, kUavMaxHeightM = 1500.0;
constexpr double kUavMaxBankDeg = 45.0;

// The affine maps that take the UAV's envelope to [min, max] airspeed and height and the
// bank limit (exactly the identity for the UAV's own envelope).
AircraftClassProfile MakeProfile(AircraftClass id, const char* name, double min_airspeed_mps,
                                 double max_airspeed_mps, double min_height_m,
                                 double max_height_m, double max_bank_deg, double range_scale,
                                 double manoeuvre_scale, double flight_path_angle_limit_deg,
                                 double airspeed_p_per_s) {
  AircraftClassProfile p;
  p.id = id;
  p.name = name;
  p.speed_scale =
      (max_airspeed_mps - min_airspeed_mps) / (kUavMaxAirspeedMps - kUavMinAirspeedMps);
  p.speed_offset_mps = min_airspeed_mps - kUavMinAirspeedMps * p.speed_scale;
  p.height_scale = (max_height_m - min_height_m) / (kUavMaxHeightM - kUavMinHeightM);
  p.height_offset_m = min_height_m - kUavMinHeightM * p.height_scale;
  p.bank_scale = max_bank_deg / kUavMaxBankDeg;
  p.range_scale = range_scale;
  p.manoeuvre_scale = manoeuvre_scale;
  p.flight_path_angle_limit_deg = flight_path_angle_limit_deg;
  p.airspeed_p_per_s = airspeed_p_per_s;
  return p;
}

}  // namespace

const AircraftClassProfile& ProfileOf(AircraftClass aircraft_class) {
  // Range scales keep the farthest point (outbound_survey's end, far_orbit's outer circle,
  // each with its loiter or orbit radius) near 100 km (data/aircraft_class.h); airspeed gains keep the
  // acceleration between legs near 3 m/s^2 (light 0.1 x 30 m/s, airliner 0.03 x 120 m/s).
  static const AircraftClassProfile kProfiles[] = {
      MakeProfile(AircraftClass::kUav, "uav", 15.0, 35.0, 100.0, 1500.0, 45.0, 1.0, 1.0, 15.0,
                  0.39),
      MakeProfile(AircraftClass::kLight, "light", 45.0, 75.0, 300.0, 3000.0, 30.0, 2.5, 4.0,
                  3.8, 0.1),
      MakeProfile(AircraftClass::kAirliner, "airliner", 120.0, 240.0, 3000.0, 11000.0, 25.0,
                  2.0, 10.0, 3.5, 0.03)};
  return kProfiles[static_cast<int>(aircraft_class)];
}

const std::vector<std::string>& AircraftClassNames() {
  static const std::vector<std::string> kNames = {"uav", "light", "airliner"};
  return kNames;
}

std::optional<AircraftClass> AircraftClassFromName(const std::string& name) {
  const std::vector<std::string>& names = AircraftClassNames();
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<AircraftClass>(i);
  }
  return std::nullopt;
}

}  // namespace adsbtrack
