// Truth as a function of time (after GTSAM's navigation/Scenario.h): a fixed-wing flight
// integrated once with its commander in the loop, then queried at any time.
//
// Integration: classical RK4 at step_s (default 0.01 s, 100 Hz). The commander is called
// once per step, at the step's start, and its command is held over the step (zero-order
// hold). StateAt(t) restarts from the stored state at the start of t's step and takes one
// RK4 step of length t - t_k with that step's command, so it is the same discrete solution
// at the stored times and continuous in between.
//
// Frames: the simulator's north/east plane is the Gauss-Krueger grid plane around the
// ground station, so TruthSample::p_grid_m = [east, north, height] and v_grid_mps is the
// ground velocity in the same grid frame (x east, y north, z up).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "data/fixed_wing.h"
#include "data/mission.h"

namespace adsbtrack {

struct TruthSample {
  double t_s = 0.0;
  Eigen::Vector3d p_grid_m = Eigen::Vector3d::Zero();    // [east, north, height], m
  Eigen::Vector3d v_grid_mps = Eigen::Vector3d::Zero();  // ground velocity, m/s
  double airspeed_mps = 0.0;
  double heading_rad = 0.0;            // air-relative heading, clockwise from grid north
  double flight_path_angle_rad = 0.0;  // air-relative
  double roll_rad = 0.0;
  double turn_rate_radps = 0.0;        // rate of the ground course, clockwise positive
};

// Returns the command for the state at time t_s; called with increasing t_s.
using Commander = std::function<FixedWingCommand(double t_s, const FixedWingState& state)>;

class FlightScenario {
 public:
  static constexpr double kDefaultStepS = 0.01;

  // Integrates from t = 0 (state `initial`) to duration_s.
  FlightScenario(const FixedWingState& initial, Commander commander, const FixedWingGains& gains,
                 const SteadyWind& wind, double duration_s, double step_s = kDefaultStepS);
  // A mission flown by its Autopilot with the mission's gains.
  static FlightScenario FromMission(const Mission& mission, double step_s = kDefaultStepS);

  double duration_s() const { return duration_s_; }
  double step_s() const { return step_s_; }
  const SteadyWind& wind() const { return wind_; }

  // t_s is clamped to [0, duration_s].
  FixedWingState StateAt(double t_s) const;
  FixedWingCommand CommandAt(double t_s) const;
  TruthSample TruthAt(double t_s) const;

 private:
  int StepIndex(double t_s) const;

  FixedWingGains gains_;
  SteadyWind wind_;
  double duration_s_;
  double step_s_;
  std::vector<FixedWingState> states_;      // at k * step_s, k = 0..steps
  std::vector<FixedWingCommand> commands_;  // held over [k, k+1) * step_s
};

}  // namespace adsbtrack
