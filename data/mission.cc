#include "data/mission.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "data/random.h"

namespace adsbtrack {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
constexpr double kMinHeightM = 100.0;   // UAV heights; other classes map them
constexpr double kMaxHeightM = 1500.0;
constexpr double kMinDurationS = 600.0;
constexpr double kMaxDurationS = 1500.0;

double TurnRadiusM(double airspeed_mps, double bank_rad) {
  return airspeed_mps * airspeed_mps / (kStandardGravityMps2 * std::tan(bank_rad));
}

// Builds legs and estimates the flying time as it goes.
//
// Every draw (U) is a statement of its own, never one of several in an argument list or
// expression: C++ leaves their order unspecified (GCC 12 evaluates arguments right to left,
// clang left to right), which made the dataset depend on the compiler. The statements keep
// the order GCC gave the committed datasets, so they regenerate byte for byte.
class MissionBuilder {
 public:
  MissionBuilder(std::mt19937_64* engine, const AircraftClassProfile& profile,
                 double start_north_m, double start_east_m)
      : engine_(*engine), profile_(profile), north_m_(start_north_m), east_m_(start_east_m) {
    start_north_m_ = start_north_m;
    start_east_m_ = start_east_m;
  }

  double U(double lo, double hi) { return Uniform(engine_, lo, hi); }

  double ClampHeight(double height_m) const {
    return std::clamp(height_m, profile_.HeightM(kMinHeightM), profile_.HeightM(kMaxHeightM));
  }

  void Waypoint(double north_m, double east_m, double height_m, double airspeed_mps,
                double bank_deg) {
    MissionLeg leg;
    leg.kind = LegKind::kWaypoint;
    leg.north_m = north_m;
    leg.east_m = east_m;
    leg.height_m = ClampHeight(height_m);
    leg.airspeed_mps = airspeed_mps;
    leg.bank_limit_rad = bank_deg * kDegToRad;
    estimated_time_s_ += std::hypot(north_m - north_m_, east_m - east_m_) / airspeed_mps;
    north_m_ = north_m;
    east_m_ = east_m;
    legs_.push_back(leg);
  }

  void Orbit(double north_m, double east_m, double radius_m, int direction, double time_s,
             double height_m, double airspeed_mps, double bank_deg) {
    MissionLeg leg;
    // An orbit the class cannot fly at its bank limit widens to 1.5 turn radii (never for
    // the UAV: its orbits are at least 400 m, 1.5 R <= 230 m).
    radius_m = std::max(radius_m, 1.5 * TurnRadiusM(airspeed_mps, bank_deg * kDegToRad));
    leg.kind = LegKind::kOrbit;
    leg.north_m = north_m;
    leg.east_m = east_m;
    leg.orbit_radius_m = radius_m;
    leg.orbit_direction = direction;
    leg.orbit_time_s = time_s;
    leg.height_m = ClampHeight(height_m);
    leg.airspeed_mps = airspeed_mps;
    leg.bank_limit_rad = bank_deg * kDegToRad;
    estimated_time_s_ +=
        std::max(0.0, std::hypot(north_m - north_m_, east_m - east_m_) - radius_m) /
            airspeed_mps + time_s;
    north_m_ = north_m + radius_m;
    east_m_ = east_m;
    legs_.push_back(leg);
  }

  double estimated_time_s() const { return estimated_time_s_; }

  Mission Finish(const std::string& type, double duration_s) {
    Mission mission;
    mission.type = type;
    mission.aircraft_class = profile_.name;
    mission.gains.flight_path_angle_min_rad = -profile_.flight_path_angle_limit_deg * kDegToRad;
    mission.gains.flight_path_angle_max_rad = profile_.flight_path_angle_limit_deg * kDegToRad;
    mission.gains.airspeed_p = profile_.airspeed_p_per_s;
    mission.legs = legs_;
    const MissionLeg& first = legs_.front();
    const double heading_rad =
        std::atan2(first.east_m - start_east_m_, first.north_m - start_north_m_);
    mission.initial_state = MakeFixedWingState(start_north_m_, start_east_m_, first.height_m,
                                               first.airspeed_mps, heading_rad);
    const double wind_speed_mps = U(0.0, 5.0);
    const double wind_from_rad = U(0.0, 2.0 * M_PI);
    mission.wind.north_mps = -wind_speed_mps * std::cos(wind_from_rad);
    mission.wind.east_mps = -wind_speed_mps * std::sin(wind_from_rad);
    mission.duration_s = std::round(std::clamp(duration_s, kMinDurationS, kMaxDurationS));
    return mission;
  }

 private:
  std::mt19937_64& engine_;
  const AircraftClassProfile& profile_;
  double north_m_;
  double east_m_;
  double start_north_m_ = 0.0;
  double start_east_m_ = 0.0;
  double estimated_time_s_ = 0.0;
  std::vector<MissionLeg> legs_;
};

// Point at range r along bearing b (clockwise from grid north), shifted by `lateral_m` to
// the right of the bearing.
void PolarPoint(double range_m, double bearing_rad, double lateral_m, double* north_m,
                double* east_m) {
  *north_m = range_m * std::cos(bearing_rad) - lateral_m * std::sin(bearing_rad);
  *east_m = range_m * std::sin(bearing_rad) + lateral_m * std::cos(bearing_rad);
}

// Waypoints 1..steps from range r0_m to r1_m along bearing_rad, alternately right and left
// of that line by a random manoeuvre offset (on it at the last), each at a random bank and
// airspeed. next_height_m(i): waypoint i's height, drawn after its offset and before its bank.
template <typename Height>
void Zigzag(MissionBuilder* builder, const AircraftClassProfile& c, double r0_m, double r1_m,
            double bearing_rad, int steps, Height next_height_m) {
  for (int i = 1; i <= steps; ++i) {
    const double range_m = r0_m + (r1_m - r0_m) * i / steps;
    const double side = (i % 2 == 1) ? 1.0 : -1.0;
    const double lateral_m =
        i == steps ? 0.0 : side * builder->U(c.ManoeuvreM(800.0), c.ManoeuvreM(2000.0));
    double north_m = 0.0, east_m = 0.0;
    PolarPoint(range_m, bearing_rad, lateral_m, &north_m, &east_m);
    const double height_m = next_height_m(i);
    const double bank_deg = builder->U(c.BankDeg(25.0), c.BankDeg(45.0));
    const double airspeed_mps = builder->U(c.AirspeedMps(20.0), c.AirspeedMps(35.0));
    builder->Waypoint(north_m, east_m, height_m, airspeed_mps, bank_deg);
  }
}

Mission OutboundSurvey(std::mt19937_64* engine, const AircraftClassProfile& c) {
  const double bearing_rad = Uniform(*engine, 0.0, 2.0 * M_PI);
  const double r0_m = Uniform(*engine, c.RangeM(1000.0), c.RangeM(2500.0));
  const double r1_m = Uniform(*engine, c.RangeM(32000.0), c.RangeM(38000.0));
  double n0 = 0.0, e0 = 0.0;
  PolarPoint(r0_m, bearing_rad, 0.0, &n0, &e0);
  MissionBuilder builder(engine, c, n0, e0);
  const int steps = 6 + static_cast<int>(builder.U(0.0, 3.0));
  double height_m = builder.U(c.HeightM(150.0), c.HeightM(400.0));
  Zigzag(&builder, c, r0_m, r1_m, bearing_rad, steps, [&](int) {
    height_m = builder.ClampHeight(height_m +
                                   builder.U(c.HeightStepM(-100.0), c.HeightStepM(250.0)));
    return height_m;
  });
  return builder.Finish("outbound_survey", builder.estimated_time_s() + builder.U(60.0, 200.0));
}

Mission Inbound(std::mt19937_64* engine, const AircraftClassProfile& c) {
  const double bearing_rad = Uniform(*engine, 0.0, 2.0 * M_PI);
  const double r0_m = Uniform(*engine, c.RangeM(32000.0), c.RangeM(38000.0));
  const double r1_m = Uniform(*engine, c.RangeM(2000.0), c.RangeM(4000.0));
  double n0 = 0.0, e0 = 0.0;
  PolarPoint(r0_m, bearing_rad, 0.0, &n0, &e0);
  MissionBuilder builder(engine, c, n0, e0);
  const int steps = 6 + static_cast<int>(builder.U(0.0, 3.0));
  const double h0_m = builder.U(c.HeightM(1000.0), c.HeightM(1500.0));
  const double h1_m = builder.U(c.HeightM(150.0), c.HeightM(400.0));
  Zigzag(&builder, c, r0_m, r1_m, bearing_rad, steps, [&](int i) {
    return h0_m + (h1_m - h0_m) * i / steps +
           builder.U(c.HeightStepM(-50.0), c.HeightStepM(50.0));
  });
  double north_m = 0.0, east_m = 0.0;
  PolarPoint(r1_m, bearing_rad, 0.0, &north_m, &east_m);
  const double orbit_time_s = builder.U(150.0, 300.0);
  const double orbit_airspeed_mps = builder.U(c.AirspeedMps(18.0), c.AirspeedMps(25.0));
  const int direction = builder.U(0.0, 1.0) < 0.5 ? 1 : -1;
  const double radius_m = builder.U(c.ManoeuvreM(400.0), c.ManoeuvreM(800.0));
  builder.Orbit(north_m, east_m, radius_m, direction, orbit_time_s, h1_m, orbit_airspeed_mps,
                c.BankDeg(35.0));
  return builder.Finish("inbound", builder.estimated_time_s());
}

Mission FarOrbit(std::mt19937_64* engine, const AircraftClassProfile& c) {
  const double bearing_rad = Uniform(*engine, 0.0, 2.0 * M_PI);
  const double r0_m = Uniform(*engine, c.RangeM(12000.0), c.RangeM(20000.0));
  double n0 = 0.0, e0 = 0.0;
  PolarPoint(r0_m, bearing_rad, 0.0, &n0, &e0);
  MissionBuilder builder(engine, c, n0, e0);
  double north_m = 0.0, east_m = 0.0;
  const double height_m = builder.U(c.HeightM(400.0), c.HeightM(1000.0));
  const double out_lateral_m = builder.U(c.ManoeuvreM(-3000.0), c.ManoeuvreM(3000.0));
  const double out_range_m = builder.U(c.RangeM(26000.0), c.RangeM(30000.0));
  PolarPoint(out_range_m, bearing_rad, out_lateral_m, &north_m, &east_m);
  builder.Waypoint(north_m, east_m, height_m, builder.U(c.AirspeedMps(25.0), c.AirspeedMps(35.0)),
                   c.BankDeg(30.0));
  double centre_north_m = 0.0, centre_east_m = 0.0;
  const double centre_lateral_m = builder.U(c.ManoeuvreM(-2000.0), c.ManoeuvreM(2000.0));
  const double centre_range_m = builder.U(c.RangeM(30000.0), c.RangeM(36000.0));
  PolarPoint(centre_range_m, bearing_rad, centre_lateral_m, &centre_north_m, &centre_east_m);
  const int direction = builder.U(0.0, 1.0) < 0.5 ? 1 : -1;
  const double outer_airspeed_mps = builder.U(c.AirspeedMps(20.0), c.AirspeedMps(30.0));
  const double outer_time_s = builder.U(300.0, 500.0);
  const double outer_radius_m = builder.U(c.ManoeuvreM(1000.0), c.ManoeuvreM(2500.0));
  builder.Orbit(centre_north_m, centre_east_m, outer_radius_m, direction, outer_time_s,
                height_m, outer_airspeed_mps, c.BankDeg(35.0));
  const double climb_sign = builder.U(0.0, 1.0) < 0.5 ? -1.0 : 1.0;
  const double climb_m = climb_sign * builder.U(c.HeightStepM(200.0), c.HeightStepM(500.0));
  const double inner_airspeed_mps = builder.U(c.AirspeedMps(15.0), c.AirspeedMps(35.0));
  const double inner_time_s = builder.U(200.0, 400.0);
  const double inner_radius_m = builder.U(c.ManoeuvreM(600.0), c.ManoeuvreM(1000.0));
  builder.Orbit(centre_north_m, centre_east_m, inner_radius_m, -direction, inner_time_s,
                height_m + climb_m, inner_airspeed_mps, c.BankDeg(40.0));
  const double back_lateral_m = builder.U(c.ManoeuvreM(-3000.0), c.ManoeuvreM(3000.0));
  const double back_range_m = builder.U(c.RangeM(5000.0), c.RangeM(10000.0));
  PolarPoint(back_range_m, bearing_rad, back_lateral_m, &north_m, &east_m);
  const double back_airspeed_mps = builder.U(c.AirspeedMps(28.0), c.AirspeedMps(35.0));
  const double back_height_m = builder.U(c.HeightM(200.0), c.HeightM(600.0));
  builder.Waypoint(north_m, east_m, back_height_m, back_airspeed_mps, c.BankDeg(30.0));
  return builder.Finish("far_orbit", builder.estimated_time_s());
}

Mission Racetrack(std::mt19937_64* engine, const AircraftClassProfile& c) {
  const double bearing_rad = Uniform(*engine, 0.0, 2.0 * M_PI);
  double centre_north_m = 0.0, centre_east_m = 0.0;
  PolarPoint(Uniform(*engine, c.RangeM(3000.0), c.RangeM(9000.0)), bearing_rad, 0.0,
             &centre_north_m, &centre_east_m);
  const double axis_rad = Uniform(*engine, 0.0, M_PI);
  const double half_length_m = Uniform(*engine, c.ManoeuvreM(1500.0), c.ManoeuvreM(3000.0));
  const double half_width_m = Uniform(*engine, c.ManoeuvreM(150.0), c.ManoeuvreM(300.0));
  // Corners in flying order: along the axis, across, back, across.
  const double along[4] = {half_length_m, half_length_m, -half_length_m, -half_length_m};
  const double across[4] = {half_width_m, -half_width_m, -half_width_m, half_width_m};
  double n0 = 0.0, e0 = 0.0;
  PolarPoint(-half_length_m, axis_rad, half_width_m, &n0, &e0);
  MissionBuilder builder(engine, c, centre_north_m + n0, centre_east_m + e0);
  const double duration_s = builder.U(600.0, 1000.0);
  const double base_height_m = builder.U(c.HeightM(300.0), c.HeightM(800.0));
  for (int lap = 0; builder.estimated_time_s() < duration_s + 300.0; ++lap) {
    const bool slow = lap % 2 == 0;
    const double airspeed_mps = slow ? builder.U(c.AirspeedMps(15.0), c.AirspeedMps(20.0))
                                     : builder.U(c.AirspeedMps(28.0), c.AirspeedMps(35.0));
    const double height_m =
        base_height_m + (slow ? -1.0 : 1.0) * builder.U(c.HeightStepM(150.0), c.HeightStepM(300.0));
    for (int corner = 0; corner < 4; ++corner) {
      double north_m = 0.0, east_m = 0.0;
      PolarPoint(along[corner], axis_rad, across[corner], &north_m, &east_m);
      builder.Waypoint(centre_north_m + north_m, centre_east_m + east_m, height_m,
                       airspeed_mps, c.BankDeg(45.0));
    }
  }
  return builder.Finish("racetrack", duration_s);
}

}  // namespace

FixedWingGains MissionFixedWingGains() {
  FixedWingGains gains;
  gains.flight_path_angle_min_rad = -15.0 * kDegToRad;
  gains.flight_path_angle_max_rad = 15.0 * kDegToRad;
  return gains;
}

const std::vector<std::string>& MissionTypeNames() {
  static const std::vector<std::string> kNames = {"outbound_survey", "inbound", "far_orbit",
                                                  "racetrack"};
  return kNames;
}

Mission GenerateMission(std::uint64_t seed, int flight_index) {
  return GenerateMission(seed, flight_index, ProfileOf(AircraftClass::kUav));
}

Mission GenerateMission(std::uint64_t seed, int flight_index,
                        const AircraftClassProfile& profile) {
  std::mt19937_64 engine = MakeEngine(seed, flight_index, RandomSource::kMission);
  switch (flight_index % 4) {
    case 0:
      return OutboundSurvey(&engine, profile);
    case 1:
      return Inbound(&engine, profile);
    case 2:
      return FarOrbit(&engine, profile);
    default:
      return Racetrack(&engine, profile);
  }
}

Autopilot::Autopilot(const Mission& mission, const AutopilotGains& gains)
    : legs_(mission.legs), wind_(mission.wind), gains_(gains) {}

FixedWingCommand Autopilot::Orbit(const FixedWingState& state, double centre_north_m,
                                  double centre_east_m, double radius_m, int direction,
                                  double bank_limit_rad) const {
  using L = FixedWingLayout;
  const double dn_m = state[L::kNorthM] - centre_north_m;
  const double de_m = state[L::kEastM] - centre_east_m;
  const double distance_m = std::hypot(dn_m, de_m);
  const double lambda = direction >= 0 ? 1.0 : -1.0;
  const double course_c_rad =
      std::atan2(de_m, dn_m) +
      lambda * (M_PI / 2.0 + std::atan(gains_.orbit_gain * (distance_m - radius_m) / radius_m));
  const Eigen::Vector3d v_grid_mps = GroundVelocityGridMps(state, wind_);
  const double course_rad = std::atan2(v_grid_mps.x(), v_grid_mps.y());
  const double va_mps = state[L::kAirspeedMps];
  const double feedforward_rad =
      lambda * std::atan(va_mps * va_mps / (kStandardGravityMps2 * radius_m));
  FixedWingCommand command;
  command.roll_rad = std::clamp(
      feedforward_rad + gains_.course_to_roll * WrapToPi(course_c_rad - course_rad),
      -bank_limit_rad, bank_limit_rad);
  return command;
}

FixedWingCommand Autopilot::Update(double t_s, const FixedWingState& state) {
  using L = FixedWingLayout;
  const int leg_count = static_cast<int>(legs_.size());
  // Advance past finished legs (at most one per call keeps the logic simple and exact at
  // 100 Hz).
  if (active_leg_ < leg_count) {
    const MissionLeg& leg = legs_[active_leg_];
    const double dn_m = leg.north_m - state[L::kNorthM];
    const double de_m = leg.east_m - state[L::kEastM];
    const double distance_m = std::hypot(dn_m, de_m);
    if (leg.kind == LegKind::kWaypoint) {
      const double acceptance_m =
          std::max(gains_.min_acceptance_radius_m,
                   2.0 * TurnRadiusM(state[L::kAirspeedMps], leg.bank_limit_rad));
      if (distance_m < acceptance_m) ++active_leg_;
    } else {
      if (orbit_clock_start_s_ < 0.0 &&
          std::abs(distance_m - leg.orbit_radius_m) < 0.25 * leg.orbit_radius_m) {
        orbit_clock_start_s_ = t_s;
      }
      if (orbit_clock_start_s_ >= 0.0 && t_s - orbit_clock_start_s_ >= leg.orbit_time_s) {
        ++active_leg_;
        orbit_clock_start_s_ = -1.0;
      }
    }
  }

  if (active_leg_ >= leg_count) {
    const MissionLeg& last = legs_.back();
    const double radius_m =
        std::max(400.0, 1.5 * TurnRadiusM(last.airspeed_mps, last.bank_limit_rad));
    FixedWingCommand command =
        Orbit(state, last.north_m, last.east_m, radius_m, 1, last.bank_limit_rad);
    command.height_m = last.height_m;
    command.airspeed_mps = last.airspeed_mps;
    return command;
  }

  const MissionLeg& leg = legs_[active_leg_];
  FixedWingCommand command;
  if (leg.kind == LegKind::kWaypoint) {
    const double course_c_rad =
        std::atan2(leg.east_m - state[L::kEastM], leg.north_m - state[L::kNorthM]);
    const Eigen::Vector3d v_grid_mps = GroundVelocityGridMps(state, wind_);
    const double course_rad = std::atan2(v_grid_mps.x(), v_grid_mps.y());
    command.roll_rad =
        std::clamp(gains_.course_to_roll * WrapToPi(course_c_rad - course_rad),
                   -leg.bank_limit_rad, leg.bank_limit_rad);
  } else {
    command = Orbit(state, leg.north_m, leg.east_m, leg.orbit_radius_m, leg.orbit_direction,
                    leg.bank_limit_rad);
  }
  command.height_m = leg.height_m;
  command.airspeed_mps = leg.airspeed_mps;
  return command;
}

}  // namespace adsbtrack
