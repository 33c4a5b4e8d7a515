#include "plots/estimate_figures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <string>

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

  mutable std::vector<LeftOutAircraft> left_out_;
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
  EXPECT_TRUE(left_out_.empty());
}

TEST_F(EstimateFigures, TheCapDrawsTheLongestAircraftAndListsTheRest) {
  const std::map<std::string, std::string> files = Render(2);
  std::set<std::string> expected = {"overview.png", "index.html"};
  for (const char* prefix : {"aaaaaa", "bbbbbb"}) {
    for (const std::string& name : FigureSet(prefix)) expected.insert(name);
  }
  EXPECT_EQ(Names(files), expected);
  ASSERT_EQ(left_out_.size(), 1u);
  EXPECT_EQ(left_out_[0].icao24, "cccccc");
  EXPECT_EQ(left_out_[0].rows, 15u);
  EXPECT_NE(files.at("index.html").find("<tr class=\"left_out\"><td>cccccc</td>"),
            std::string::npos);
}

}  // namespace
}  // namespace plots
}  // namespace adsbtrack
