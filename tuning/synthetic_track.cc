#include "tuning/synthetic_track.h"

#include <cmath>
#include <random>

namespace adsbtrack {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Turn rate (rad/s) and vertical speed (m/s) at time t_s of the segment cycle.
void Manoeuvre(const SyntheticTrackOptions& options, double t_s, double* omega_rps,
               double* vz_mps) {
  const double omega = options.turn_rate_dps * kPi / 180.0;
  const double cycle = std::fmod(t_s, 175.0);
  *omega_rps = 0.0;
  *vz_mps = 0.0;
  if (cycle < 60.0) return;
  if (cycle < 90.0) {
    *omega_rps = omega;
  } else if (cycle < 130.0) {
    *vz_mps = options.climb_rate_mps;
  } else {
    *omega_rps = -omega;
    *vz_mps = -options.climb_rate_mps;
  }
}

}  // namespace

CartesianTrack MakeSyntheticTrack(const SyntheticTrackOptions& options) {
  CartesianTrack track;
  track.source = "synthetic";
  std::mt19937_64 position_rng(options.position_seed);
  std::mt19937_64 velocity_rng(options.velocity_seed);
  // One distribution per engine: normal_distribution caches a second variate.
  std::normal_distribution<double> position_normal(0.0, 1.0);
  std::normal_distribution<double> velocity_normal(0.0, 1.0);
  Eigen::Vector3d p_m(0.0, 0.0, 300.0);
  double heading_rad = 0.5;
  double t_s = 0.0;
  double flight_time_s = 0.0;  // manoeuvre clock (does not run during a gap)
  constexpr int kSubsteps = 20;
  for (int k = 0; k < options.steps; ++k) {
    if (k > 0) {
      const double h = options.dt_s / kSubsteps;
      for (int i = 0; i < kSubsteps; ++i) {
        double omega = 0.0, vz = 0.0;
        Manoeuvre(options, flight_time_s + 0.5 * h, &omega, &vz);
        const double mid_heading = heading_rad + 0.5 * h * omega;
        p_m += h * Eigen::Vector3d(options.speed_mps * std::sin(mid_heading),
                                   options.speed_mps * std::cos(mid_heading), vz);
        heading_rad += h * omega;
        flight_time_s += h;
      }
      t_s += options.dt_s;
      if (k == options.gap_before_step) t_s += options.gap_s;
    }
    double omega = 0.0, vz = 0.0;
    Manoeuvre(options, flight_time_s, &omega, &vz);
    CartesianSample sample;
    sample.t_s = t_s;
    sample.has_truth = true;
    sample.truth << p_m, options.speed_mps * std::sin(heading_rad),
        options.speed_mps * std::cos(heading_rad), vz;
    sample.obs = sample.truth;
    const double scale =
        options.steps > 1 ? 1.0 + (options.noise_scale_last - 1.0) * k / (options.steps - 1.0)
                          : 1.0;
    for (int a = 0; a < 3; ++a) {
      sample.obs(a) += scale * options.sigma_pos_m(a) * position_normal(position_rng);
    }
    for (int a = 0; a < 3; ++a) {
      sample.obs(3 + a) += scale * options.sigma_vel_mps(a) * velocity_normal(velocity_rng);
    }
    sample.has_noise_sigma = options.sigma_pos_m.x() == options.sigma_pos_m.y() &&
                             options.sigma_vel_mps.x() == options.sigma_vel_mps.y() &&
                             options.sigma_vel_mps.x() == options.sigma_vel_mps.z();
    if (sample.has_noise_sigma) {
      sample.noise_sigma_h_m = scale * options.sigma_pos_m.x();
      sample.noise_sigma_v_m = scale * options.sigma_pos_m.z();
      sample.noise_sigma_vel_mps = scale * options.sigma_vel_mps.x();
    }
    track.samples.push_back(sample);
  }
  return track;
}

}  // namespace adsbtrack
