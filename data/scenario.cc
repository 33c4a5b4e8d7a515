#include "data/scenario.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace adsbtrack {

FlightScenario::FlightScenario(const FixedWingState& initial, Commander commander,
                               const FixedWingGains& gains, const SteadyWind& wind,
                               double duration_s, double step_s)
    : gains_(gains), wind_(wind), duration_s_(duration_s), step_s_(step_s) {
  if (!(step_s > 0.0) || !(duration_s > 0.0)) {
    throw std::invalid_argument("FlightScenario: duration and step must be positive");
  }
  const int steps = static_cast<int>(std::ceil(duration_s / step_s - 1e-9));
  states_.reserve(static_cast<size_t>(steps) + 1);
  commands_.reserve(static_cast<size_t>(steps) + 1);
  FixedWingState state = initial;
  states_.push_back(state);
  for (int k = 0; k < steps; ++k) {
    const FixedWingCommand command = commander(k * step_s, state);
    commands_.push_back(command);
    state = RungeKutta4Step(state, command, gains_, wind_, step_s);
    states_.push_back(state);
  }
  commands_.push_back(commander(steps * step_s, state));
}

FlightScenario FlightScenario::FromMission(const Mission& mission, double step_s) {
  auto autopilot = std::make_shared<Autopilot>(mission);
  return FlightScenario(
      mission.initial_state,
      [autopilot](double t_s, const FixedWingState& state) {
        return autopilot->Update(t_s, state);
      },
      mission.gains, mission.wind, mission.duration_s, step_s);
}

int FlightScenario::StepIndex(double t_s) const {
  const int last = static_cast<int>(states_.size()) - 1;
  const int k = static_cast<int>(std::floor(t_s / step_s_));
  return std::clamp(k, 0, last);
}

FixedWingState FlightScenario::StateAt(double t_s) const {
  t_s = std::clamp(t_s, 0.0, duration_s_);
  const int k = StepIndex(t_s);
  const double dt_s = t_s - k * step_s_;
  if (dt_s <= 0.0) return states_[static_cast<size_t>(k)];
  return RungeKutta4Step(states_[static_cast<size_t>(k)], commands_[static_cast<size_t>(k)],
                         gains_, wind_, dt_s);
}

FixedWingCommand FlightScenario::CommandAt(double t_s) const {
  return commands_[static_cast<size_t>(StepIndex(std::clamp(t_s, 0.0, duration_s_)))];
}

TruthSample FlightScenario::TruthAt(double t_s) const {
  using L = FixedWingLayout;
  const double clamped_t_s = std::clamp(t_s, 0.0, duration_s_);
  const FixedWingState state = StateAt(clamped_t_s);
  const FixedWingState derivative =
      FixedWingDerivative(state, CommandAt(clamped_t_s), gains_, wind_);
  TruthSample truth;
  truth.t_s = clamped_t_s;
  truth.p_grid_m = {state[L::kEastM], state[L::kNorthM], state[L::kHeightM]};
  truth.v_grid_mps = GroundVelocityGridMps(state, wind_);
  truth.airspeed_mps = state[L::kAirspeedMps];
  truth.heading_rad = state[L::kHeadingRad];
  truth.flight_path_angle_rad = state[L::kFlightPathAngleRad];
  truth.roll_rad = state[L::kRollRad];
  truth.turn_rate_radps = GroundCourseRateRadps(state, derivative, wind_);
  return truth;
}

}  // namespace adsbtrack
