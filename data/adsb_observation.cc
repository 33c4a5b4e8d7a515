#include "data/adsb_observation.h"

#include <cmath>
#include <random>

#include "data/random.h"

namespace adsbtrack {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

double Quantise(double value, double quantum) {
  return quantum > 0.0 ? std::round(value / quantum) * quantum : value;
}

// Times are kept to whole microseconds so the CSV text (6 decimals) is the exact time at
// which the truth was sampled.
double RoundToMicroseconds(double t_s) { return std::round(t_s * 1e6) / 1e6; }

}  // namespace

double AdsbNoiseModel::SigmaHorizontalM(double range_m) const {
  return sigma_h_m + sigma_h_m_per_km * range_m / 1000.0;
}
double AdsbNoiseModel::SigmaVerticalM(double range_m) const {
  return sigma_v_m + sigma_v_m_per_km * range_m / 1000.0;
}
double AdsbNoiseModel::SigmaVelocityMps(double range_m) const {
  return sigma_vel_mps + sigma_vel_mps_per_km * range_m / 1000.0;
}

AdsbNoiseModel AdsbNoiseModel::Paper() { return AdsbNoiseModel(); }

AdsbNoiseModel AdsbNoiseModel::Harsh() {
  AdsbNoiseModel model;
  model.preset = "harsh";
  model.drop_probability = 0.02;
  model.jitter_half_width_s = 0.05;
  model.outlier_probability = 0.005;
  model.altitude_quantum_m = 25.0 * kFootM;
  model.speed_quantum_mps = kKnotMps;
  return model;
}

AdsbNoiseModel AdsbNoiseModel::Scaled(double factor) const {
  AdsbNoiseModel model = *this;
  model.sigma_h_m *= factor;
  model.sigma_h_m_per_km *= factor;
  model.sigma_v_m *= factor;
  model.sigma_v_m_per_km *= factor;
  model.sigma_vel_mps *= factor;
  model.sigma_vel_mps_per_km *= factor;
  return model;
}

std::optional<AdsbNoiseModel> AdsbNoiseModel::FromPreset(const std::string& name) {
  if (name == "paper") return Paper();
  if (name == "harsh") return Harsh();
  return std::nullopt;
}

std::vector<SimulatedRow> ObserveFlight(const FlightScenario& scenario,
                                        const GaussKrugerGrid& grid,
                                        const AdsbNoiseModel& noise, std::uint64_t seed,
                                        int flight_index) {
  std::mt19937_64 jitter = MakeEngine(seed, flight_index, RandomSource::kJitter);
  std::mt19937_64 outlier = MakeEngine(seed, flight_index, RandomSource::kOutlier);
  std::mt19937_64 horizontal = MakeEngine(seed, flight_index, RandomSource::kHorizontalPosition);
  std::mt19937_64 vertical = MakeEngine(seed, flight_index, RandomSource::kVerticalPosition);
  std::mt19937_64 velocity = MakeEngine(seed, flight_index, RandomSource::kVelocity);
  std::mt19937_64 drop = MakeEngine(seed, flight_index, RandomSource::kDrop);

  const int last = static_cast<int>(std::floor(scenario.duration_s() + 1e-9));
  std::vector<SimulatedRow> rows;
  rows.reserve(static_cast<size_t>(last) + 1);
  for (int k = 0; k <= last; ++k) {
    const double jitter_s = Uniform(jitter, -1.0, 1.0) * noise.jitter_half_width_s;
    const bool is_outlier = UniformOpen01(outlier) < noise.outlier_probability;
    const double e_east = StandardNormal(horizontal);
    const double e_north = StandardNormal(horizontal);
    const double e_up = StandardNormal(vertical);
    // One statement per draw (z, y, x: the order GCC gave the committed datasets); three
    // draws in one constructor call would be in a compiler-dependent order.
    Eigen::Vector3d e_velocity;
    e_velocity.z() = StandardNormal(velocity);
    e_velocity.y() = StandardNormal(velocity);
    e_velocity.x() = StandardNormal(velocity);
    const bool dropped = UniformOpen01(drop) < noise.drop_probability;
    if (k > 0 && dropped) continue;

    const double t_s = k == 0 ? 0.0
                              : RoundToMicroseconds(std::min(k + jitter_s, scenario.duration_s()));
    const TruthSample truth = scenario.TruthAt(t_s);
    const double range_m = std::hypot(truth.p_grid_m.x(), truth.p_grid_m.y());
    const double scale = is_outlier ? noise.outlier_sigma_multiple : 1.0;
    const double sigma_h_m = scale * noise.SigmaHorizontalM(range_m);
    const double sigma_v_m = scale * noise.SigmaVerticalM(range_m);
    const double sigma_vel_mps = scale * noise.SigmaVelocityMps(range_m);

    SimulatedRow row;
    row.true_p_grid_m = truth.p_grid_m;
    row.true_v_grid_mps = truth.v_grid_mps;
    row.obs_p_grid_m = truth.p_grid_m + Eigen::Vector3d(sigma_h_m * e_east, sigma_h_m * e_north,
                                                        sigma_v_m * e_up);
    row.obs_v_grid_mps = truth.v_grid_mps + sigma_vel_mps * e_velocity;
    row.true_roll_deg = truth.roll_rad * kRadToDeg;
    row.true_turn_rate_dps = truth.turn_rate_radps * kRadToDeg;
    row.true_airspeed_mps = truth.airspeed_mps;
    row.true_range_m = range_m;
    row.outlier = is_outlier;

    AdsbMessage& message = row.message;
    message.t_s = t_s;
    const GeodeticPoint observed = grid.ToGeodetic(row.obs_p_grid_m);
    message.lon_deg = observed.lon_deg;
    message.lat_deg = observed.lat_deg;
    message.alt_m = Quantise(observed.alt_m, noise.altitude_quantum_m);
    const VelocityReport report =
        grid.VelocityToReport(observed, row.obs_v_grid_mps);
    message.speed_mps = Quantise(report.speed_mps, noise.speed_quantum_mps);
    message.heading_deg = report.heading_deg;
    message.pitch_deg = report.pitch_deg;

    message.has_truth = true;
    const GeodeticPoint true_point = grid.ToGeodetic(truth.p_grid_m);
    message.true_lon_deg = true_point.lon_deg;
    message.true_lat_deg = true_point.lat_deg;
    message.true_alt_m = true_point.alt_m;
    const VelocityReport true_report =
        grid.VelocityToReport(true_point, truth.v_grid_mps);
    message.true_speed_mps = true_report.speed_mps;
    message.true_heading_deg = true_report.heading_deg;
    message.true_pitch_deg = true_report.pitch_deg;

    message.has_noise_sigma = true;
    message.noise_sigma_h_m = sigma_h_m;
    message.noise_sigma_v_m = sigma_v_m;
    message.noise_sigma_vel_mps = sigma_vel_mps;
    rows.push_back(row);
  }
  return rows;
}

}  // namespace adsbtrack
