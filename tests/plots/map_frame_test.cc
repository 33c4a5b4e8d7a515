#include "plots/map_frame.h"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "core/util/errors.h"

namespace adsbtrack {
namespace plots {
namespace {

MapBounds Box(double lon_lo, double lon_hi, double lat_lo, double lat_hi) {
  MapBounds bounds;
  bounds.AddGeodetic(lon_lo, lat_lo);
  bounds.AddGeodetic(lon_hi, lat_hi);
  return bounds;
}

// A degree of longitude at 60 N is half as long as one of latitude: the lon/lat map draws it
// half as long on screen (aspect 1 / cos 60 = 2), so a 1 x 1 degree box is twice as high as
// wide.
TEST(MapFrame, LonLatIsEquirectangularAtTheMeanLatitude) {
  const MapFrame frame(MapKind::kLonLat, Box(10.0, 11.0, 59.5, 60.5), UnitSystem::kSi);
  EXPECT_EQ(frame.kind(), MapKind::kLonLat);
  EXPECT_NEAR(frame.metres_per_x() / frame.metres_per_y(), 0.5, 1e-12);
  Figure figure(1000, 1000);
  Axes& axes = figure.axes();
  frame.Apply(&axes);
  const cv::Point2d a = frame.Point(10.0, 59.5, 0.0, 0.0), b = frame.Point(11.0, 60.5, 0.0, 0.0);
  axes.Plot({a.x, b.x}, {a.y, b.y}, "", Style());
  figure.Render();
  const cv::Point2d pa = axes.DataToPixel(a.x, a.y), pb = axes.DataToPixel(b.x, b.y);
  EXPECT_NEAR((pa.y - pb.y) / (pb.x - pa.x), 2.0, 1e-9);
  for (const std::string& label : axes.YTickLabels()) {
    EXPECT_TRUE(std::regex_match(label, std::regex("[0-9.]+ N"))) << label;
  }
}

// The enu frame is km east and north of the box's centre (rounded to 0.01 degree), named in
// its labels: the origin maps to (0, 0), 0.1 degree north is 11.1 km north and 0.1 degree
// east at 46 N 7.7 km east.
TEST(MapFrame, EnuIsKilometresFromTheNamedCentre) {
  const MapFrame frame(MapKind::kEnu, Box(7.0, 8.0, 45.5, 46.5), UnitSystem::kSi);
  const cv::Point2d origin = frame.Point(7.5, 46.0, 0.0, 0.0);
  EXPECT_NEAR(origin.x, 0.0, 1e-9);
  EXPECT_NEAR(origin.y, 0.0, 1e-9);
  const cv::Point2d north = frame.Point(7.5, 46.1, 0.0, 0.0);
  EXPECT_NEAR(north.x, 0.0, 1e-6);
  EXPECT_NEAR(north.y, 11.11, 0.02);
  const cv::Point2d east = frame.Point(7.6, 46.0, 0.0, 0.0);
  EXPECT_NEAR(east.x, 7.73, 0.02);
  Figure figure;
  frame.Apply(&figure.axes());
  figure.axes().Plot({-1.0, 1.0}, {-1.0, 1.0}, "", Style());
  figure.Render();
  EXPECT_EQ(figure.axes().x_label(), "east of 46.00 N, 7.50 E [km]");
  EXPECT_EQ(figure.axes().y_label(), "north of 46.00 N, 7.50 E [km]");
  const MapFrame aviation(MapKind::kEnu, Box(7.0, 8.0, 45.5, 46.5), UnitSystem::kAviation);
  EXPECT_NEAR(aviation.Point(7.5, 46.1, 0.0, 0.0).y, 11.11 / 1.852, 0.02);
}

TEST(MapFrame, WithoutGeodeticFixesIsTheGrid) {
  MapBounds bounds;
  bounds.AddGrid(0.0, 0.0);
  bounds.AddGrid(500.0, 800.0);
  const MapFrame small(MapKind::kLonLat, bounds, UnitSystem::kSi);
  EXPECT_EQ(small.kind(), MapKind::kGrid);
  EXPECT_EQ(small.Point(std::nan(""), std::nan(""), 500.0, 800.0), cv::Point2d(500.0, 800.0));
  bounds.AddGrid(20000.0, 0.0);
  const MapFrame large(MapKind::kLonLat, bounds, UnitSystem::kSi);
  EXPECT_EQ(large.Point(std::nan(""), std::nan(""), 20000.0, 0.0), cv::Point2d(20.0, 0.0));
}

TEST(MapFrame, PositionsOffTheEarthAreGapsAndDoNotMoveTheOrigin) {
  MapBounds bounds = Box(7.0, 8.0, 45.5, 46.5);
  bounds.AddGeodetic(7.5, 1e300);
  bounds.AddGeodetic(-1e300, 46.0);
  EXPECT_EQ(bounds.geodetic_fixes, 2u);
  const MapFrame frame(MapKind::kEnu, bounds, UnitSystem::kSi);
  EXPECT_NEAR(frame.Point(7.5, 46.0, 0.0, 0.0).x, 0.0, 1e-9);
  EXPECT_TRUE(std::isnan(frame.Point(7.5, 91.0, 0.0, 0.0).x));
  const MapFrame lonlat(MapKind::kLonLat, bounds, UnitSystem::kSi);
  EXPECT_TRUE(std::isnan(lonlat.Point(400.0, 46.0, 0.0, 0.0).y));
}

TEST(MapFrame, ParsesOnlyLonLatAndEnu) {
  EXPECT_EQ(ParseMapKind("lonlat"), MapKind::kLonLat);
  EXPECT_EQ(ParseMapKind("enu"), MapKind::kEnu);
  EXPECT_THROW(ParseMapKind("utm"), UsageError);
}

}  // namespace
}  // namespace plots
}  // namespace adsbtrack
