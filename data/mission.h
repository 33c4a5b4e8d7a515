// Missions and the autopilot that flies them: the layer that turns a flight plan into the
// height, airspeed and roll commands of the fixed-wing guidance model (data/fixed_wing.h).
//
// Positions are in the grid plane around the ground station: north_m, east_m (the
// simulator's north/east are Gauss-Krueger grid north/east, see data/README.md).
//
// Lateral guidance (Beard & McLain 2012, ch. 10), course chi = atan2(v_e, v_n) of the
// ground velocity:
//   waypoint leg: chi_c = bearing to the waypoint;
//                 phi_c = clamp(k_chi wrap(chi_c - chi), -phi_max, phi_max);
//                 the leg ends inside the acceptance radius max(R_min, 2 Va^2 / (g tan phi_max)).
//   orbit leg (centre c, radius rho, direction lambda = +1 clockwise, -1 anticlockwise):
//                 chi_c = bearing of the aircraft from c + lambda (pi/2 + atan(k_orbit (d - rho) / rho));
//                 phi_c = clamp(lambda atan(Va^2 / (g rho)) + k_chi wrap(chi_c - chi), +-phi_max);
//                 the leg's clock starts when |d - rho| < 0.25 rho and the leg ends after
//                 orbit_time_s on the circle.
// After the last leg the aircraft loiters clockwise about the last leg's point at
// radius max(400 m, 1.5 Va^2 / (g tan phi_max)), holding the last height and airspeed.
// Height and airspeed commands are the active leg's values (steps at leg changes; the
// guidance model's flight-path-angle limit turns them into climbs and descents).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "data/aircraft_class.h"
#include "data/fixed_wing.h"

namespace adsbtrack {

enum class LegKind { kWaypoint, kOrbit };

struct MissionLeg {
  LegKind kind = LegKind::kWaypoint;
  double north_m = 0.0;  // waypoint, or orbit centre
  double east_m = 0.0;
  double height_m = 300.0;
  double airspeed_mps = 25.0;
  double bank_limit_rad = 30.0 * M_PI / 180.0;
  double orbit_radius_m = 0.0;   // orbit legs only
  int orbit_direction = 1;       // +1 clockwise, -1 anticlockwise (seen from above)
  double orbit_time_s = 0.0;     // time on the circle before the next leg
};

// The guidance-model gains used for UAV missions: MATLAB's defaults with the flight-path
// angle limited to +-15 deg (a realistic small-UAV climb and descent limit).
FixedWingGains MissionFixedWingGains();

struct Mission {
  std::string type;  // a MissionTypeName()
  std::string aircraft_class = "uav";  // an AircraftClassNames() entry
  // The class's guidance-model gains (flight-path-angle limit and airspeed gain,
  // data/aircraft_class.h).
  FixedWingGains gains = MissionFixedWingGains();
  FixedWingState initial_state = FixedWingState::Zero();
  std::vector<MissionLeg> legs;
  SteadyWind wind;
  double duration_s = 600.0;  // whole seconds
};

struct AutopilotGains {
  double course_to_roll = 1.0;       // k_chi, rad of roll per rad of course error
  double orbit_gain = 2.0;           // k_orbit, dimensionless
  double min_acceptance_radius_m = 200.0;
};

class Autopilot {
 public:
  Autopilot(const Mission& mission, const AutopilotGains& gains = AutopilotGains());

  // The command for the state at time t_s. Calls must come in increasing t_s (the leg
  // sequence and the orbit clocks advance as a side effect).
  FixedWingCommand Update(double t_s, const FixedWingState& state);

  // Index of the active leg; legs().size() once loitering after the last leg.
  int active_leg() const { return active_leg_; }

 private:
  FixedWingCommand Orbit(const FixedWingState& state, double centre_north_m,
                         double centre_east_m, double radius_m, int direction,
                         double bank_limit_rad) const;

  std::vector<MissionLeg> legs_;
  SteadyWind wind_;
  AutopilotGains gains_;
  int active_leg_ = 0;
  double orbit_clock_start_s_ = -1.0;  // < 0: not yet on the circle
};

// Mission types, chosen by flight index: type = kMissionTypes[flight_index % 4]. The
// distances, heights, speeds and banks below are the UAV's; another aircraft class flies
// them mapped through its profile (data/aircraft_class.h).
//   outbound_survey  from 1-2.5 km out to 32-38 km along a bearing, zigzag survey legs,
//                    climbing in steps, 20-35 m/s;
//   inbound          from 32-38 km back to 2-4 km, zigzag legs, descending, then an orbit
//                    near the station;
//   far_orbit        from 12-20 km out to an orbit of 1-2.5 km radius 30-36 km out, a
//                    second tighter orbit at another height and speed, then back in;
//   racetrack        laps of a narrow racetrack 3-9 km out with 45 deg bank turns,
//                    alternating slow (15-20 m/s) and fast (28-35 m/s) laps and heights.
// Every mission also gets a steady wind of 0-5 m/s from a uniform direction.
const std::vector<std::string>& MissionTypeNames();

// Generates flight `flight_index` (0-based) from the seed (RandomSource::kMission).
Mission GenerateMission(std::uint64_t seed, int flight_index);
// The same mission type and draws flown by another aircraft class: every drawn bound
// mapped through `profile` (data/aircraft_class.h); the UAV profile gives the mission above.
Mission GenerateMission(std::uint64_t seed, int flight_index,
                        const AircraftClassProfile& profile);

}  // namespace adsbtrack
