// Aircraft classes of the simulator: the speed, height, bank, climb and size envelope a
// mission generator (data/mission.h) flies in.
//
// The mission generators are written for the small UAV; another class maps every drawn
// bound through its profile (affine maps, so a uniform draw stays uniform):
//   airspeed    Va = speed_scale Va_uav + speed_offset_mps        [15, 35] m/s -> class range
//   height      h  = height_scale h_uav + height_offset_m         [100, 1500] m -> class range
//   height step dh = height_scale dh_uav
//   bank        phi = bank_scale phi_uav                          uav banks go up to 45 deg
//   distances from the station  r = range_scale r_uav             (keeps flights within
//                                                                  ~120 km of the station)
//   manoeuvre sizes (zigzag offsets, orbit radii, racetrack)  s = manoeuvre_scale s_uav;
//                                                  orbit radii at least 1.5 Va^2/(g tan phi).
// The uav profile is the identity (scale 1, offset 0): its missions are the `paper` ones
// bit for bit.
//
// Climb and descent: the height loop's flight-path angle is limited to
// +-flight_path_angle_limit_deg, so |dh/dt| <= Va_max sin(gamma_max); the airspeed loop's
// gain airspeed_p_per_s sets the longitudinal acceleration k_Va (Va_c - Va).
//
// Envelopes (Va_max = 35 * speed_scale + speed_offset_mps) and scales (range, manoeuvre):
//   uav       15-35 m/s,   100-1500 m,  bank <= 45 deg, gamma <= 15 deg         (1, 1)
//   light     45-75 m/s,   300-3000 m,  bank <= 30 deg, climb <= 75 sin(3.8 deg)
//             = 5.0 m/s                                                      (2.5, 4)
//   airliner  120-240 m/s, 3000-11000 m, bank <= 25 deg, climb <= 240 sin(3.5 deg)
//             = 14.7 m/s                                                     (2, 10)
// Farthest points over 80 flights of each class (seed 77): light 98 km, airliner 105 km.
// Hovering is not modelled (the guidance model is fixed-wing: Va > 0 in every equation).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace adsbtrack {

enum class AircraftClass { kUav, kLight, kAirliner };

struct AircraftClassProfile {
  AircraftClass id = AircraftClass::kUav;
  std::string name = "uav";
  double speed_scale = 1.0;
  double speed_offset_mps = 0.0;
  double height_scale = 1.0;
  double height_offset_m = 0.0;
  double bank_scale = 1.0;
  double range_scale = 1.0;
  double manoeuvre_scale = 1.0;
  double flight_path_angle_limit_deg = 15.0;
  double airspeed_p_per_s = 0.39;  // MATLAB's PAirspeed for the UAV

  double AirspeedMps(double uav_airspeed_mps) const {
    return speed_scale * uav_airspeed_mps + speed_offset_mps;
  }
  double HeightM(double uav_height_m) const {
    return height_scale * uav_height_m + height_offset_m;
  }
  double HeightStepM(double uav_step_m) const { return height_scale * uav_step_m; }
  double BankDeg(double uav_bank_deg) const { return bank_scale * uav_bank_deg; }
  double RangeM(double uav_range_m) const { return range_scale * uav_range_m; }
  double ManoeuvreM(double uav_size_m) const { return manoeuvre_scale * uav_size_m; }
};

// The profile of a class (see the table above).
const AircraftClassProfile& ProfileOf(AircraftClass aircraft_class);

// "uav", "light", "airliner" in AircraftClass order.
const std::vector<std::string>& AircraftClassNames();
std::optional<AircraftClass> AircraftClassFromName(const std::string& name);

}  // namespace adsbtrack
