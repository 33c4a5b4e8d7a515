#include "core/track/geodesy.h"

#include <GeographicLib/Constants.hpp>

#include <cmath>

namespace adsbtrack {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
constexpr double kRadToDeg = 180.0 / M_PI;

// Horizontal speed v_h along a true course at the fix's height -> grid (vx, vy), vz passed
// through (the header's formula).
Eigen::Vector3d HorizontalToGrid(double v_h_mps, double course_deg, double vz_mps,
                                 const GridFix& at) {
  const double course_rad = course_deg * kDegToRad;
  const double gamma_rad = at.gamma_deg * kDegToRad;
  const double v_east_mps = v_h_mps * std::sin(course_rad) * at.east_height_ratio;
  const double v_north_mps = v_h_mps * std::cos(course_rad) * at.north_height_ratio;
  const double c = std::cos(gamma_rad), s = std::sin(gamma_rad);
  return {at.scale * (v_east_mps * c - v_north_mps * s),
          at.scale * (v_east_mps * s + v_north_mps * c), vz_mps};
}

// The header's N / (N + h) and M / (M + h) at latitude phi and height h (m); 1 at an unknown
// height.
void HeightRatios(double lat_deg, double height_m, double* east_ratio, double* north_ratio) {
  *east_ratio = 1.0;
  *north_ratio = 1.0;
  if (!std::isfinite(height_m) || !std::isfinite(lat_deg)) return;
  const double a_m = GeographicLib::Constants::WGS84_a();
  const double f = GeographicLib::Constants::WGS84_f();
  const double e2 = f * (2.0 - f);
  const double sin_phi = std::sin(lat_deg * kDegToRad);
  const double w = std::sqrt(1.0 - e2 * sin_phi * sin_phi);
  const double prime_vertical_m = a_m / w;
  const double meridian_m = a_m * (1.0 - e2) / (w * w * w);
  *east_ratio = prime_vertical_m / (prime_vertical_m + height_m);
  *north_ratio = meridian_m / (meridian_m + height_m);
}

}  // namespace

GaussKrugerGrid::GaussKrugerGrid(double central_meridian_deg, const GeodeticPoint& origin)
    : central_meridian_deg_(central_meridian_deg),
      origin_(origin),
      projection_(GeographicLib::Constants::WGS84_a(), GeographicLib::Constants::WGS84_f(),
                  /*k0=*/1.0) {
  projection_.Forward(central_meridian_deg_, origin_.lat_deg, origin_.lon_deg, easting0_m_,
                      northing0_m_);
}

Eigen::Vector3d GaussKrugerGrid::ToGrid(const GeodeticPoint& point) const {
  return ToGridFix(point).position_m;  // GeographicLib's x, y-only Forward is this one
}

GeodeticPoint GaussKrugerGrid::ToGeodetic(const Eigen::Vector3d& p_grid_m) const {
  GeodeticPoint point;
  projection_.Reverse(central_meridian_deg_, p_grid_m.x() + easting0_m_,
                      p_grid_m.y() + northing0_m_, point.lat_deg, point.lon_deg);
  point.alt_m = p_grid_m.z();
  return point;
}

void GaussKrugerGrid::ConvergenceAndScale(double lat_deg, double lon_deg, double* gamma_deg,
                                          double* scale) const {
  const GridFix fix = ToGridFix({lat_deg, lon_deg, 0.0});
  *gamma_deg = fix.gamma_deg;
  *scale = fix.scale;
}

GridFix GaussKrugerGrid::ToGridFix(const GeodeticPoint& point) const {
  double easting_m = 0.0;
  double northing_m = 0.0;
  GridFix fix;
  projection_.Forward(central_meridian_deg_, point.lat_deg, point.lon_deg, easting_m,
                      northing_m, fix.gamma_deg, fix.scale);
  fix.position_m = {easting_m - easting0_m_, northing_m - northing0_m_, point.alt_m};
  HeightRatios(point.lat_deg, point.alt_m, &fix.east_height_ratio, &fix.north_height_ratio);
  return fix;
}

Eigen::Vector3d GaussKrugerGrid::VelocityFromSpeedHeadingPitch(const GridFix& at,
                                                               double speed_mps,
                                                               double heading_deg,
                                                               double pitch_deg) {
  const double pitch_rad = pitch_deg * kDegToRad;
  return HorizontalToGrid(speed_mps * std::cos(pitch_rad), heading_deg,
                          speed_mps * std::sin(pitch_rad), at);
}

Eigen::Vector3d GaussKrugerGrid::VelocityFromGroundSpeedTrackVrate(const GridFix& at,
                                                                   double ground_speed_mps,
                                                                   double track_deg,
                                                                   double vrate_mps) {
  return HorizontalToGrid(ground_speed_mps, track_deg, vrate_mps, at);
}

Eigen::Vector3d GaussKrugerGrid::VelocityFromSpeedHeadingPitch(const GeodeticPoint& point,
                                                               double speed_mps,
                                                               double heading_deg,
                                                               double pitch_deg) const {
  return VelocityFromSpeedHeadingPitch(ToGridFix(point), speed_mps, heading_deg, pitch_deg);
}

Eigen::Vector3d GaussKrugerGrid::VelocityFromGroundSpeedTrackVrate(const GeodeticPoint& point,
                                                                   double ground_speed_mps,
                                                                   double track_deg,
                                                                   double vrate_mps) const {
  return VelocityFromGroundSpeedTrackVrate(ToGridFix(point), ground_speed_mps, track_deg,
                                           vrate_mps);
}

VelocityReport GaussKrugerGrid::VelocityToReport(const GeodeticPoint& point,
                                                 const Eigen::Vector3d& v_grid_mps) const {
  const GridFix at = ToGridFix(point);
  // The header's grid velocity undone: divide by k, rotate by -gamma, divide by the ratios.
  const double gamma_rad = at.gamma_deg * kDegToRad;
  const double c = std::cos(gamma_rad), s = std::sin(gamma_rad);
  const double gx = v_grid_mps.x() / at.scale, gy = v_grid_mps.y() / at.scale;
  const double v_east_mps = (gx * c + gy * s) / at.east_height_ratio;
  const double v_north_mps = (-gx * s + gy * c) / at.north_height_ratio;
  VelocityReport report;
  report.ground_speed_mps = std::hypot(v_east_mps, v_north_mps);
  report.vrate_mps = v_grid_mps.z();
  report.speed_mps = std::hypot(report.ground_speed_mps, report.vrate_mps);
  report.pitch_deg = std::atan2(report.vrate_mps, report.ground_speed_mps) * kRadToDeg;
  double heading_deg = std::atan2(v_east_mps, v_north_mps) * kRadToDeg;
  heading_deg = std::fmod(heading_deg, 360.0);
  if (heading_deg < 0.0) heading_deg += 360.0;
  report.heading_deg = heading_deg;
  return report;
}

}  // namespace adsbtrack
