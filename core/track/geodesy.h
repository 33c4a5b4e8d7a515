// WGS84 <-> Gauss-Krueger grid, and ADS-B velocity into the grid frame.
//
// Projection: transverse Mercator on the WGS84 ellipsoid with scale k0 = 1 on the
// central meridian lambda0 (Gauss-Krueger), by GeographicLib::TransverseMercator
// (Krueger's series to n^6, accurate to 5 nm within 3900 km of lambda0; Karney 2011,
// "Transverse Mercator with an accuracy of a few nanometers", J. Geodesy 85).
//
// Grid frame (ENU grid): x_m = E - E0 (grid east), y_m = N - N0 (grid north), where
// (E0, N0) is the projection of the local origin, and z_m = altitude in metres (the
// altitude itself, not a height above the origin). The origin is the ground station when
// the dataset names one, otherwise the first fix; lambda0 is the dataset's
// `projection.central_meridian_deg`, otherwise the first fix's longitude.
//
// Velocity: a grid position is the projection of the point on the ellipsoid below the
// aircraft, so a grid velocity is that point's. ADS-B's ground speed is the aircraft's own, at
// its height h above the ellipsoid (a GNSS velocity at the antenna), and the point below moves
// slower by the ratio of the radii of curvature: east by N / (N + h), north by M / (M + h),
//   N = a / W,  M = a (1 - e^2) / W^3,  W = sqrt(1 - e^2 sin^2 phi)
// (prime vertical and meridian radii; e.g. Torge & Mueller, "Geodesy", 4th ed., 2012, 3.2).
// At h = 11 km that is 0.17 %: 0.42 m/s at 245 m/s, most of a 1-kt step and more than the
// velocity's white noise, which a filter that trusts the velocity integrates into drift along
// the track (docs/design.md, "Geodesy"). Grid north differs from true north by the meridian
// convergence gamma (GeographicLib's convention: the bearing of grid north clockwise from
// true north), and grid distances are true distances times the point scale k.
// A course chi (clockwise from true north) with horizontal speed v_h at height h has the
// east and north speeds below it
//   v_e = v_h sin(chi) N / (N + h),  v_n = v_h cos(chi) M / (M + h),
// and the grid velocity
//   vx = k (v_e cos(gamma) - v_n sin(gamma)),  vy = k (v_e sin(gamma) + v_n cos(gamma)).
// h is the altitude (z_m, geometric or barometric: 300 m either way moves the ratio by 5e-5);
// an unknown altitude counts as h = 0.
// Paper form (speed along the path v, pitch theta): v_h = v cos(theta), vz = v sin(theta).
// ADS-B form (ground speed, track, vertical rate): v_h = ground speed, vz = vertical rate.
#pragma once

#include <GeographicLib/TransverseMercator.hpp>

#include <Eigen/Core>

namespace adsbtrack {

struct GeodeticPoint {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double alt_m = 0.0;
};

// Course, speeds and pitch of a velocity, as ADS-B reports it.
struct VelocityReport {
  double speed_mps = 0.0;      // along the flight path (paper form)
  double ground_speed_mps = 0.0;
  double heading_deg = 0.0;    // [0, 360), clockwise from true north
  double pitch_deg = 0.0;      // flight-path angle, positive climbing
  double vrate_mps = 0.0;
};

// A point's grid position with the meridian convergence and point scale there, from one
// projection: what converting both a fix and its velocity needs.
struct GridFix {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // grid frame, as ToGrid
  double gamma_deg = 0.0;                                // meridian convergence
  double scale = 1.0;                                    // point scale k
  // The speed of the point below per unit of speed at the point's height (header): east
  // N / (N + h), north M / (M + h); 1 at h = 0.
  double east_height_ratio = 1.0;
  double north_height_ratio = 1.0;
};

class GaussKrugerGrid {
 public:
  // origin: the point that maps to (0, 0); its altitude is not subtracted from z.
  GaussKrugerGrid(double central_meridian_deg, const GeodeticPoint& origin);

  double central_meridian_deg() const { return central_meridian_deg_; }
  const GeodeticPoint& origin() const { return origin_; }

  // WGS84 -> [x_m, y_m, z_m] in the grid frame.
  Eigen::Vector3d ToGrid(const GeodeticPoint& point) const;
  // Grid frame -> WGS84; inverse of ToGrid.
  GeodeticPoint ToGeodetic(const Eigen::Vector3d& p_grid_m) const;

  // ToGrid with gamma, k and the height ratios at the point (one projection; position
  // identical to ToGrid's).
  GridFix ToGridFix(const GeodeticPoint& point) const;

  // Meridian convergence gamma (degrees) and point scale k at a geodetic point.
  void ConvergenceAndScale(double lat_deg, double lon_deg, double* gamma_deg,
                           double* scale) const;

  // Paper form: speed along the path, heading (true), pitch at `point` -> grid velocity (m/s).
  Eigen::Vector3d VelocityFromSpeedHeadingPitch(const GeodeticPoint& point, double speed_mps,
                                                double heading_deg, double pitch_deg) const;
  // ADS-B form: ground speed, track (true), vertical rate at `point` -> grid velocity (m/s).
  Eigen::Vector3d VelocityFromGroundSpeedTrackVrate(const GeodeticPoint& point,
                                                    double ground_speed_mps, double track_deg,
                                                    double vrate_mps) const;
  // The same two conversions at a fix already projected (its gamma, k and height ratios).
  static Eigen::Vector3d VelocityFromSpeedHeadingPitch(const GridFix& at, double speed_mps,
                                                       double heading_deg, double pitch_deg);
  static Eigen::Vector3d VelocityFromGroundSpeedTrackVrate(const GridFix& at,
                                                           double ground_speed_mps,
                                                           double track_deg, double vrate_mps);
  // Grid velocity at a geodetic point (its altitude included) -> what ADS-B would report;
  // inverse of the above.
  VelocityReport VelocityToReport(const GeodeticPoint& point,
                                  const Eigen::Vector3d& v_grid_mps) const;

 private:
  double central_meridian_deg_;
  GeodeticPoint origin_;
  double easting0_m_ = 0.0;
  double northing0_m_ = 0.0;
  GeographicLib::TransverseMercator projection_;
};

}  // namespace adsbtrack
