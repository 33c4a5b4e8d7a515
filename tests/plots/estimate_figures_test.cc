#include "plots/estimate_figures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "plots/estimate_maps.h"
#include "tests/support/temp_dir_test.h"

namespace adsbtrack {
namespace plots {
namespace {

class EstimateFigures : public testing::TempDirTest {
 protected:
  // Three aircraft in five segments near 46 N 7 E, one row every 10 s from 2018-08-01
  // 05:00 UTC: A (icao24 aaaaaa, callsign AAA) 30 + 30 rows, B 40 rows, C 5 + 5 + 5 rows; a
  // callsign column after the others, as a later writer may add it.
  std::string Csv() const {
    std::ostringstream csv;
    csv << "icao24,t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,lon_deg,lat_deg,segment,callsign\n";
    const auto rows = [&](const std::string& icao24, int segment, int first, int count,
                          double lat0, const std::string& callsign) {
      for (int k = first; k < first + count; ++k) {
        const long long t = 1533099600LL + 10LL * k;
        csv << icao24 << "," << t << "," << 2000.0 * k << ",0," << 3000 + k << ",200,0,0,"
            << 7.0 + 0.026 * k << "," << lat0 + 0.001 * std::sin(k) << "," << segment << ","
            << callsign << "\n";
      }
    };
    rows("aaaaaa", 0, 0, 30, 46.0, "AAA");
    rows("bbbbbb", 0, 0, 40, 46.2, "");
    rows("aaaaaa", 1, 60, 30, 46.0, "AAA");
    for (int s = 0; s < 3; ++s) rows("cccccc", s, 20 * s, 5, 46.4, "CCC");
    return Write("est.csv", csv.str());
  }

  std::map<std::string, std::string> Render(int max_tracks) const {
    EstimateFigureRequest request;
    request.estimates_path = Csv();
    request.max_tracks = max_tracks;
    const EstimateFigureFiles rendered = RenderEstimateFigures(request);
    left_out_ = rendered.left_out;
    return {rendered.files.begin(), rendered.files.end()};
  }

  mutable LeftOutReport left_out_;
};

std::set<std::string> Names(const std::map<std::string, std::string>& files) {
  std::set<std::string> names;
  for (const auto& [name, bytes] : files) names.insert(name);
  return names;
}

std::set<std::string> FigureSet(const std::string& prefix) {
  return {prefix + "_top.png", prefix + "_altitude.png", prefix + "_speed.png",
          prefix + "_nis.png", prefix + "_mode_probabilities.png", prefix + "_innovations.png"};
}

TEST_F(EstimateFigures, ThreeAircraftInFiveSegmentsGiveThreeFigureSetsAnOverviewAndAnIndex) {
  const std::map<std::string, std::string> files = Render(20);
  std::set<std::string> expected = {"overview.png", "index.html"};
  for (const char* prefix : {"aaaaaa", "bbbbbb", "cccccc"}) {
    for (const std::string& name : FigureSet(prefix)) expected.insert(name);
  }
  EXPECT_EQ(Names(files), expected);
  for (const auto& [name, bytes] : files) {
    if (name == "index.html") continue;
    EXPECT_EQ(bytes.compare(1, 3, "PNG"), 0) << name;
  }
  const std::string& index = files.at("index.html");
  EXPECT_NE(index.find("<td>aaaaaa</td><td>AAA</td>"), std::string::npos);
  EXPECT_NE(index.find("<td>bbbbbb</td><td></td>"), std::string::npos);
  EXPECT_NE(index.find("<td>cccccc</td><td>CCC</td>"), std::string::npos);
  // A: 60 rows in 2 segments, 2018-08-01 05:00:00 to 05:14:50.
  EXPECT_NE(index.find("2018-08-01 05:00:00 to 05:14:50 UTC"), std::string::npos);
  EXPECT_NE(index.find("<td class=\"n\">60</td><td class=\"n\">2</td>"), std::string::npos);
  EXPECT_NE(index.find("<td class=\"n\">15</td><td class=\"n\">3</td>"), std::string::npos);
  EXPECT_EQ(left_out_.count, 0u);
}

TEST_F(EstimateFigures, TheCapDrawsTheLongestAircraftAndListsTheRest) {
  const std::map<std::string, std::string> files = Render(2);
  std::set<std::string> expected = {"overview.png", "index.html"};
  for (const char* prefix : {"aaaaaa", "bbbbbb"}) {
    for (const std::string& name : FigureSet(prefix)) expected.insert(name);
  }
  EXPECT_EQ(Names(files), expected);
  ASSERT_EQ(left_out_.count, 1u);
  ASSERT_EQ(left_out_.named.size(), 1u);
  EXPECT_EQ(left_out_.named[0].icao24, "cccccc");
  EXPECT_EQ(left_out_.named[0].rows, 15u);
  EXPECT_NE(files.at("index.html").find("<tr class=\"left_out\"><td>cccccc</td>"),
            std::string::npos);
}

// The figures of aaaaaa (two segments, 05:00:00 .. 05:04:50 and 05:10:00 .. 05:14:50 UTC)
// read the way a practitioner reads them: clock times with the date, units in the labels,
// degrees on the map, and the gap between the segments shaded.
TEST_F(EstimateFigures, AxesAreClockTimesDegreesAndTheChosenUnitsWithTheGapShaded) {
  const std::string path = Csv();
  AircraftChoice choice = ChooseAircraft(path, "aaaaaa", 20);
  ReadAircraftRows(path, "aaaaaa", &choice.drawn);
  const AircraftRows& aircraft = choice.drawn.at(0);
  ASSERT_EQ(aircraft.SegmentRanges().size(), 2u);
  const std::regex clock("0[45]:[0-5][0-9]:[0-5][0-9]");

  Figure altitude = AltitudeFigure(aircraft, nullptr, UnitSystem::kAviation, "A");
  const cv::Mat image = altitude.Render();
  const Axes& axes = altitude.axes();
  EXPECT_EQ(axes.x_label(), "time UTC on 2018-08-01 [HH:MM:SS]");
  EXPECT_EQ(axes.y_label(), "z (altitude) [ft]");
  ASSERT_GE(axes.XTickLabels().size(), 3u);
  for (const std::string& label : axes.XTickLabels()) {
    EXPECT_TRUE(std::regex_match(label, clock)) << label;
  }
  // 3000 m is 9843 ft: the y axis is in feet.
  EXPECT_GT(axes.y_lo(), 9000.0);
  // Mid-gap (05:07:25) the plot is the gap's grey; inside a segment (05:02:00) it is not.
  const auto pixel = [&](double t_s) {
    const cv::Point2d p = axes.DataToPixel(t_s, axes.y_lo() + 0.93 * (axes.y_hi() - axes.y_lo()));
    return image.at<cv::Vec3b>(static_cast<int>(p.y), static_cast<int>(p.x));
  };
  EXPECT_EQ(pixel(1533099600.0 + 445.0), cv::Vec3b(0xED, 0xED, 0xED));
  EXPECT_NE(pixel(1533099600.0 + 120.0), cv::Vec3b(0xED, 0xED, 0xED));

  // Flight levels: 3000 m is FL98.4; the axis says FL.
  Figure flight_levels = AltitudeFigure(aircraft, nullptr, UnitSystem::kAviationFlightLevel, "A");
  flight_levels.Render();
  EXPECT_EQ(flight_levels.axes().y_label(), "z (altitude) [FL, 100 ft]");
  EXPECT_GT(flight_levels.axes().y_lo(), 90.0);
  EXPECT_LT(flight_levels.axes().y_hi(), 110.0);

  Figure speed = SpeedFigure(aircraft, UnitSystem::kAviation, "A");
  speed.Render();
  EXPECT_EQ(speed.axes(0, 0).y_label(), "ground speed [kt]");
  EXPECT_EQ(speed.axes(1, 0).y_label(), "vertical rate [ft/min]");
  EXPECT_GT(speed.axes(0, 0).y_hi(), 200.0 * 1.9);  // 200 m/s is 389 kt

  const MapBounds bounds = [&] {
    MapBounds b;
    AddToBounds(aircraft, nullptr, &b);
    return b;
  }();
  Figure map = AircraftMapFigure(aircraft, nullptr, MapFrame(MapKind::kLonLat, bounds,
                                                             UnitSystem::kSi), "A");
  map.Render();
  ASSERT_GE(map.axes(0, 0).XTickLabels().size(), 2u);
  for (const std::string& label : map.axes(0, 0).XTickLabels()) {
    EXPECT_TRUE(std::regex_match(label, std::regex("[0-9.]+ E"))) << label;
  }
  for (const std::string& label : map.axes(0, 0).YTickLabels()) {
    EXPECT_TRUE(std::regex_match(label, std::regex("[0-9.]+ N"))) << label;
  }
}

}  // namespace
}  // namespace plots
}  // namespace adsbtrack
