// The flight types every reader produces and every filter consumes.
//
// A Flight is ADS-B as received: geodetic position (WGS84), altitude, and velocity in
// one of two forms (docs/interfaces.md, "Flight CSV"):
//   - kSpeedHeadingPitch: speed along the flight path, heading, pitch (the paper's form);
//   - kGroundSpeedTrackVrate: horizontal ground speed, track, vertical rate (ADS-B form).
// Headings are degrees clockwise from true north. Optional truth and the simulator's
// per-row noise standard deviations ride along for evaluation; absent values are NaN
// and flagged by has_truth / has_noise_sigma.
//
// A CartesianTrack is the filter's input: o_k = [x, y, z, vx, vy, vz] in a local
// east-north-up grid (metres, m/s), with the same optional truth.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "core/track/callsign.h"
#include "core/util/huge_page_allocator.h"

namespace adsbtrack {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

enum class VelocityForm { kSpeedHeadingPitch, kGroundSpeedTrackVrate };

struct AdsbMessage {
  double t_s = kNaN;           // receive (or position-update) time, seconds
  double lon_deg = kNaN;       // WGS84
  double lat_deg = kNaN;       // WGS84
  double alt_m = kNaN;         // altitude, metres
  double speed_mps = kNaN;     // path speed (paper form) or ground speed (ADS-B form)
  double heading_deg = kNaN;   // heading / track, clockwise from true north
  double pitch_deg = kNaN;     // flight-path angle, paper form only
  double vrate_mps = kNaN;     // vertical rate, ADS-B form only

  bool has_truth = false;
  double true_lon_deg = kNaN, true_lat_deg = kNaN, true_alt_m = kNaN;
  double true_speed_mps = kNaN, true_heading_deg = kNaN, true_pitch_deg = kNaN;

  bool has_noise_sigma = false;  // simulator's standard deviations used for this row
  double noise_sigma_h_m = kNaN, noise_sigma_v_m = kNaN, noise_sigma_vel_mps = kNaN;

  int source_line = 0;  // 1-based line in the file it came from (0: not from a file)
  // The aircraft's latest known callsign at t_s (empty: none heard yet, or not in the feed).
  Callsign callsign;
};

struct Flight {
  std::string source;  // file name, for messages
  std::string icao24;  // empty when the feed does not say
  VelocityForm velocity_form = VelocityForm::kSpeedHeadingPitch;
  // t_s is UNIX time (seconds since 1970-01-01T00:00:00Z, UTC): OpenSky, SBS-1, a Mode S
  // `t_s,message` CSV, a feed table. False: a clock of its own (flight CSV, AVR and Beast
  // receiver counters).
  bool unix_time = false;
  std::vector<AdsbMessage, HugePageAllocator<AdsbMessage>> messages;  // strictly increasing t_s
};

using Vector6d = Eigen::Matrix<double, 6, 1>;

struct CartesianSample {
  double t_s = kNaN;
  Vector6d obs = Vector6d::Zero();   // [x_m, y_m, z_m, vx_mps, vy_mps, vz_mps], ENU grid
  bool has_truth = false;
  Vector6d truth = Vector6d::Zero();  // same layout; velocity zero if only position known
  bool has_noise_sigma = false;
  double noise_sigma_h_m = kNaN, noise_sigma_v_m = kNaN, noise_sigma_vel_mps = kNaN;
  int source_line = 0;
  Callsign callsign;  // AdsbMessage::callsign; empty for Cartesian input
};

// The simulator's standard deviations of a row in r_sigma order (x, y: horizontal; z:
// vertical, metres; vx, vy, vz: velocity, m/s). Meaningful only with has_noise_sigma.
inline Vector6d TrueObservationSigma(const CartesianSample& sample) {
  Vector6d sigma;
  sigma << sample.noise_sigma_h_m, sample.noise_sigma_h_m, sample.noise_sigma_v_m,
      sample.noise_sigma_vel_mps, sample.noise_sigma_vel_mps, sample.noise_sigma_vel_mps;
  return sigma;
}

struct CartesianTrack {
  std::string source;
  std::string icao24;
  bool geodetic = false;  // true when built from a Flight through a GaussKrugerGrid
  bool unix_time = false;  // Flight::unix_time; false for Cartesian input
  std::vector<CartesianSample, HugePageAllocator<CartesianSample>> samples;
};

}  // namespace adsbtrack
