// Gauss-Krueger grid: golden values, round trips, convergence-aware velocity.
#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/LocalCartesian.hpp>
#include <GeographicLib/TransverseMercatorExact.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "core/util/errors.h"
#include "core/track/geodesy.h"
#include "core/track/track_builder.h"

namespace adsbtrack {
namespace {

// GeographicLib's GeoConvert documentation: 33.3N 44.4E is UTM 38n 444140.54 3684706.36.
// UTM is transverse Mercator with k0 = 0.9996 and a 500 km false easting on zone 38's
// central meridian 45E; the Gauss-Krueger grid (k0 = 1, origin at the equator on the
// meridian) is that divided by k0.
TEST(GaussKrugerGrid, MatchesPublishedUtmCoordinates) {
  const GaussKrugerGrid grid(45.0, {0.0, 45.0, 0.0});
  const Eigen::Vector3d p = grid.ToGrid({33.3, 44.4, 120.0});
  EXPECT_NEAR(p.x() * 0.9996, 444140.54 - 500000.0, 0.01);
  EXPECT_NEAR(p.y() * 0.9996, 3684706.36, 0.01);
  EXPECT_DOUBLE_EQ(p.z(), 120.0);
}

// Against GeographicLib's exact transverse Mercator (Lee's elliptic-function formulation,
// an independent algorithm) at a real location: Nanjing, 3-degree zone meridian 120E.
TEST(GaussKrugerGrid, AgreesWithExactTransverseMercator) {
  const GeodeticPoint origin{32.05, 118.78, 10.0};
  const GaussKrugerGrid grid(120.0, origin);
  const GeographicLib::TransverseMercatorExact exact(GeographicLib::Constants::WGS84_a(),
                                                    GeographicLib::Constants::WGS84_f(), 1.0);
  double e0, n0, e, n;
  exact.Forward(120.0, origin.lat_deg, origin.lon_deg, e0, n0);
  for (const GeodeticPoint point : {GeodeticPoint{32.3, 118.5, 800.0},
                                    GeodeticPoint{31.7, 119.1, 50.0}, origin}) {
    exact.Forward(120.0, point.lat_deg, point.lon_deg, e, n);
    const Eigen::Vector3d p = grid.ToGrid(point);
    EXPECT_NEAR(p.x(), e - e0, 1e-6);
    EXPECT_NEAR(p.y(), n - n0, 1e-6);
  }
  EXPECT_LT(grid.ToGrid(origin).head<2>().norm(), 1e-9);
}

TEST(GaussKrugerGrid, RoundTripIsBelowOneMillimetre) {
  const GaussKrugerGrid grid(120.0, {32.05, 118.78, 0.0});
  const GeographicLib::Geodesic& geodesic = GeographicLib::Geodesic::WGS84();
  double worst_m = 0.0;
  for (double lat = 31.6; lat <= 32.5; lat += 0.07) {
    for (double lon = 118.3; lon <= 119.3; lon += 0.09) {
      const GeodeticPoint back = grid.ToGeodetic(grid.ToGrid({lat, lon, 500.0}));
      double distance_m = 0.0;
      geodesic.Inverse(lat, lon, back.lat_deg, back.lon_deg, distance_m);
      worst_m = std::max(worst_m, distance_m);
      EXPECT_DOUBLE_EQ(back.alt_m, 500.0);
    }
  }
  EXPECT_LT(worst_m, 1e-3);
}

// A true course, flown for one second along the geodesic, must move the grid point in the
// direction of the converted grid velocity; far east of the meridian the convergence is
// about (lon - lon0) sin(lat) = 1.2 deg * sin(32 deg) = 0.64 deg, so ignoring it would put
// a 30 m/s velocity 0.33 m/s off.
TEST(GaussKrugerGrid, VelocityIncludesMeridianConvergence) {
  const GaussKrugerGrid grid(120.0, {32.05, 118.78, 0.0});
  const GeographicLib::Geodesic& geodesic = GeographicLib::Geodesic::WGS84();
  double gamma_deg = 0.0, scale = 0.0;
  grid.ConvergenceAndScale(32.05, 118.78, &gamma_deg, &scale);
  EXPECT_NEAR(gamma_deg, -0.64, 0.02);  // west of the meridian: negative
  for (double course_deg : {0.0, 37.0, 90.0, 181.0, 300.0}) {
    const double lat = 32.05, lon = 118.78, speed = 30.0, pitch_deg = 4.0;
    const double v_h = speed * std::cos(pitch_deg * M_PI / 180.0);
    double lat2, lon2;
    geodesic.Direct(lat, lon, course_deg, v_h * 1.0, lat2, lon2);
    const Eigen::Vector3d moved = grid.ToGrid({lat2, lon2, 0.0}) - grid.ToGrid({lat, lon, 0.0});
    const Eigen::Vector3d v =
        grid.VelocityFromSpeedHeadingPitch({lat, lon, 0.0}, speed, course_deg, pitch_deg);
    EXPECT_NEAR(v.x(), moved.x(), 2e-4) << course_deg;
    EXPECT_NEAR(v.y(), moved.y(), 2e-4) << course_deg;
    EXPECT_NEAR(v.z(), speed * std::sin(pitch_deg * M_PI / 180.0), 1e-12);
    const Eigen::Vector3d v_adsb =
        grid.VelocityFromGroundSpeedTrackVrate({lat, lon, 0.0}, v_h, course_deg, v.z());
    EXPECT_LT((v_adsb - v).norm(), 1e-12);
    const VelocityReport report = grid.VelocityToReport({lat, lon, 0.0}, v);
    EXPECT_NEAR(report.speed_mps, speed, 1e-9);
    EXPECT_NEAR(report.pitch_deg, pitch_deg, 1e-9);
    EXPECT_NEAR(std::remainder(report.heading_deg - course_deg, 360.0), 0.0, 1e-9);
  }
}

// An aircraft at 11 km flying level at 245 m/s (its own speed, as GNSS and ADS-B give it):
// the grid point below it must move at the converted grid velocity. Flown for +-0.5 s along
// its local east-north plane (GeographicLib's LocalCartesian, exact on the ellipsoid), the
// point below moves 0.17 % slower than the aircraft: 0.42 m/s, which the conversion without
// the height ratios would be off by.
TEST(GaussKrugerGrid, AVelocityAtHeightMovesThePointBelowItSlower) {
  const GaussKrugerGrid grid(7.24, {51.15, 7.24, 0.0});
  const double lat = 51.3, lon = 7.9, height_m = 10972.8, speed_mps = 245.4;
  for (double course_deg : {0.0, 75.0, 90.0, 200.0, 285.0}) {
    const GeographicLib::LocalCartesian local(lat, lon, height_m);
    const double course_rad = course_deg * M_PI / 180.0;
    const double east_mps = speed_mps * std::sin(course_rad);
    const double north_mps = speed_mps * std::cos(course_rad);
    GeodeticPoint before, after;
    local.Reverse(-0.5 * east_mps, -0.5 * north_mps, 0.0, before.lat_deg, before.lon_deg,
                  before.alt_m);
    local.Reverse(0.5 * east_mps, 0.5 * north_mps, 0.0, after.lat_deg, after.lon_deg,
                  after.alt_m);
    const Eigen::Vector3d moved_mps = grid.ToGrid(after) - grid.ToGrid(before);
    const Eigen::Vector3d v =
        grid.VelocityFromGroundSpeedTrackVrate({lat, lon, height_m}, speed_mps, course_deg, 0.0);
    EXPECT_NEAR(v.x(), moved_mps.x(), 2e-3) << course_deg;
    EXPECT_NEAR(v.y(), moved_mps.y(), 2e-3) << course_deg;
    const Eigen::Vector3d at_ground =
        grid.VelocityFromGroundSpeedTrackVrate({lat, lon, 0.0}, speed_mps, course_deg, 0.0);
    EXPECT_NEAR((at_ground - v).head<2>().norm(), 0.42, 0.01) << course_deg;
    const VelocityReport report = grid.VelocityToReport({lat, lon, height_m}, v);
    EXPECT_NEAR(report.ground_speed_mps, speed_mps, 1e-9);
    EXPECT_NEAR(std::remainder(report.heading_deg - course_deg, 360.0), 0.0, 1e-9);
  }
  // An unknown altitude converts as at the ellipsoid, never to NaN.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(grid.VelocityFromGroundSpeedTrackVrate({lat, lon, nan}, speed_mps, 75.0, 0.0),
            grid.VelocityFromGroundSpeedTrackVrate({lat, lon, 0.0}, speed_mps, 75.0, 0.0));
}

}  // namespace
}  // namespace adsbtrack

namespace adsbtrack {
namespace {

// One projection for a fix and its velocity gives what the separate calls give, bit for bit.
TEST(GaussKrugerGrid, ToGridFixIsToGridWithTheConvergenceAndScale) {
  const GaussKrugerGrid grid(120.0, {31.2, 121.3, 0.0});
  const GeodeticPoint point{31.9, 122.7, 812.5};
  const GridFix fix = grid.ToGridFix(point);
  EXPECT_EQ(fix.position_m, grid.ToGrid(point));
  double gamma_deg = 0.0;
  double scale = 0.0;
  grid.ConvergenceAndScale(point.lat_deg, point.lon_deg, &gamma_deg, &scale);
  EXPECT_EQ(fix.gamma_deg, gamma_deg);
  EXPECT_EQ(fix.scale, scale);
  EXPECT_GT(std::fabs(gamma_deg), 1.0);  // 2.7 deg east of the meridian: a real rotation
  EXPECT_EQ(GaussKrugerGrid::VelocityFromSpeedHeadingPitch(fix, 30.0, 75.0, 4.0),
            grid.VelocityFromSpeedHeadingPitch(point, 30.0, 75.0, 4.0));
  EXPECT_EQ(GaussKrugerGrid::VelocityFromGroundSpeedTrackVrate(fix, 30.0, 75.0, -2.0),
            grid.VelocityFromGroundSpeedTrackVrate(point, 30.0, 75.0, -2.0));
}

Flight LongFlight(int messages) {
  Flight flight;
  flight.source = "long.csv";
  for (int k = 0; k < messages; ++k) {
    AdsbMessage m;
    m.source_line = k + 2;
    m.t_s = k;
    m.lat_deg = 31.0 + 2e-5 * k;
    m.lon_deg = 121.0 + 3e-5 * k;
    m.alt_m = 300.0 + 0.01 * k;
    m.speed_mps = 25.0;
    m.heading_deg = std::fmod(7.0 * k, 360.0);
    m.pitch_deg = 1.0;
    m.has_truth = true;
    m.true_lat_deg = m.lat_deg + 1e-5;
    m.true_lon_deg = m.lon_deg - 1e-5;
    m.true_alt_m = m.alt_m;
    m.true_speed_mps = 25.0;
    m.true_heading_deg = m.heading_deg;
    m.true_pitch_deg = 1.0;
    flight.messages.push_back(m);
  }
  return flight;
}

// A long flight is converted in two halves on two threads (core/track/track_builder.cc): every
// sample is what converting its message alone gives, and the error reported is the first
// bad message in file order.
TEST(ToCartesianTrack, LongFlightInTwoHalvesIsMessageByMessageAndNamesTheFirstBadLine) {
  const Flight flight = LongFlight(20000);
  const GaussKrugerGrid grid = MakeGrid(flight, GridChoice());
  const CartesianTrack track = ToCartesianTrack(flight, grid);
  ASSERT_EQ(track.samples.size(), flight.messages.size());
  for (size_t k : {size_t{0}, size_t{9999}, size_t{10000}, size_t{19999}}) {
    Flight one = flight;
    one.messages = {flight.messages[k]};
    const CartesianSample alone = ToCartesianTrack(one, grid).samples[0];
    EXPECT_EQ(track.samples[k].obs, alone.obs) << k;
    EXPECT_EQ(track.samples[k].truth, alone.truth) << k;
    EXPECT_EQ(track.samples[k].source_line, flight.messages[k].source_line);
  }
  auto error_of = [&grid](const Flight& bad) -> std::string {
    try {
      ToCartesianTrack(bad, grid);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  Flight bad = flight;
  bad.messages[15000].true_lat_deg = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(error_of(bad), "long.csv:15002: true_lon_deg: no finite image in the grid (too "
                           "far from its central meridian, or too large)");
  bad.messages[3000].true_lat_deg = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(error_of(bad).substr(0, 15), "long.csv:3002: ");
}

}  // namespace
}  // namespace adsbtrack
