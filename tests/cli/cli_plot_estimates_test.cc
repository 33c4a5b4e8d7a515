// `adsbtrack plot --estimates=EST.csv [--input=RAW] --out=DIR` end to end: `filter` on the
// committed samples (a three-aircraft SBS-1 feed, one OpenSky aircraft), then the figures
// of every aircraft, the overview and index.html, with and without the raw input, and the
// refusals of bad input.
#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "plots/estimate_figures.h"
#include "tests/support/temp_dir_test.h"
#include "tests/support/text_file.h"

namespace adsbtrack {
namespace plots {
namespace {

namespace fs = std::filesystem;

// The figures of an aircraft; _speed.png when the CSV has the velocity columns.
const char* const kFigureSuffixes[] = {"_top.png", "_altitude.png", "_nis.png",
                                       "_mode_probabilities.png", "_innovations.png"};
const char* const kSpeedSuffix = "_speed.png";

std::string SbsSample() {
  return std::string(ADSBTRACK_SOURCE_DIR) + "/tests/core/io/data/sbs_sample.txt";
}
std::string OpenSkySample() {
  return std::string(ADSBTRACK_SOURCE_DIR) + "/data/samples/opensky-belevingsvlucht-head.csv";
}

class PlotEstimates : public testing::TempDirTest {
 protected:
  // Runs adsbtrack with `arguments`; returns its exit status, stderr in *err.
  int Run(const std::string& arguments, std::string* err = nullptr) const {
    const std::string err_path = Path("stderr.txt");
    const std::string command =
        std::string(ADSBTRACK_BINARY) + " " + arguments + " 2> " + err_path;
    const int status = std::system(command.c_str());
    if (err != nullptr) {
      *err = adsbtrack::testing::ReadText(err_path);
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  std::string Filter(const std::string& input, const std::string& name,
                     const std::string& extra = "") const {
    const std::string out = Path(name);
    EXPECT_EQ(Run("filter --input=" + input + " --output=" + out + " " + extra), 0);
    return out;
  }

  std::set<std::string> Files(const std::string& dir) const {
    std::set<std::string> names;
    if (!fs::exists(dir)) return names;
    for (const auto& entry : fs::directory_iterator(dir)) {
      names.insert(entry.path().filename().string());
    }
    return names;
  }

  // The rows per icao24 of an estimate CSV, read by column name.
  std::map<std::string, size_t> RowsPerAircraft(const std::string& csv) const {
    std::ifstream in(csv);
    std::string line;
    std::getline(in, line);
    std::vector<std::string> header;
    std::stringstream split(line);
    for (std::string name; std::getline(split, name, ',');) header.push_back(name);
    const auto at = [&](const std::string& name) {
      return static_cast<size_t>(std::find(header.begin(), header.end(), name) - header.begin());
    };
    const size_t icao = at("icao24");
    std::map<std::string, size_t> rows;
    while (std::getline(in, line)) {
      std::vector<std::string> fields;
      std::stringstream row(line);
      for (std::string field; std::getline(row, field, ',');) fields.push_back(field);
      ++rows[fields[icao]];
    }
    return rows;
  }

  std::set<std::string> Aircraft(const std::string& csv) const {
    std::set<std::string> names;
    for (const auto& [icao24, rows] : RowsPerAircraft(csv)) names.insert(icao24);
    return names;
  }

  // Every aircraft's figures, the overview and index.html.
  std::set<std::string> ExpectedFiles(const std::set<std::string>& prefixes,
                                      bool speed = true) const {
    std::set<std::string> names = {"overview.png", "index.html"};
    for (const std::string& prefix : prefixes) {
      for (const char* suffix : kFigureSuffixes) names.insert(prefix + suffix);
      if (speed) names.insert(prefix + kSpeedSuffix);
    }
    return names;
  }

  std::string Read(const std::string& path) const { return adsbtrack::testing::ReadText(path); }
};

// Pixels of the figure that are not white: a figure with its data drawn has far more than
// one with axes alone.
int InkPixels(const std::string& png) {
  const cv::Mat image = cv::imread(png, cv::IMREAD_GRAYSCALE);
  if (image.empty()) return -1;
  return cv::countNonZero(image < 250);
}

int DifferentPixels(const std::string& a_png, const std::string& b_png) {
  const cv::Mat a = cv::imread(a_png, cv::IMREAD_GRAYSCALE);
  const cv::Mat b = cv::imread(b_png, cv::IMREAD_GRAYSCALE);
  if (a.empty() || a.size() != b.size()) return -1;
  return cv::countNonZero(a != b);
}

TEST_F(PlotEstimates, WritesOneFigureSetPerAircraftOfAMultiAircraftFeed) {
  const std::string est = Filter(SbsSample(), "est.csv");
  const std::set<std::string> aircraft = Aircraft(est);
  ASSERT_EQ(aircraft.size(), 3u);
  ASSERT_EQ(Run("plot --estimates=" + est + " --out=" + Path("figs")), 0);
  EXPECT_EQ(Files(Path("figs")), ExpectedFiles(aircraft));
  const std::string index = Read(Path("figs/index.html"));
  for (const std::string& icao24 : aircraft) {
    EXPECT_NE(index.find("<td>" + icao24 + "</td>"), std::string::npos) << icao24;
    EXPECT_NE(index.find("src=\"" + icao24 + "_top.png\""), std::string::npos) << icao24;
  }
  EXPECT_GT(InkPixels(Path("figs/overview.png")), 20000);
}

TEST_F(PlotEstimates, AviationAndFlightLevelUnitsAndEnuMapAreAcceptedAndOthersRefused) {
  const std::string est = Filter(OpenSkySample(), "est.csv");
  ASSERT_EQ(Run("plot --estimates=" + est + " --units=aviation --map=enu --out=" +
                Path("aviation")), 0);
  ASSERT_EQ(Run("plot --estimates=" + est + " --out=" + Path("si")), 0);
  EXPECT_GT(DifferentPixels(Path("si/484506_altitude.png"), Path("aviation/484506_altitude.png")),
            5000);
  EXPECT_GT(DifferentPixels(Path("si/484506_top.png"), Path("aviation/484506_top.png")), 5000);
  // Flight levels: another altitude axis than feet.
  ASSERT_EQ(Run("plot --estimates=" + est + " --units=fl --map=enu --out=" + Path("fl")), 0);
  EXPECT_GT(DifferentPixels(Path("aviation/484506_altitude.png"), Path("fl/484506_altitude.png")),
            500);
  std::string err;
  EXPECT_EQ(Run("plot --estimates=" + est + " --units=imperial --out=" + Path("a"), &err), 2);
  EXPECT_NE(err.find("--units"), std::string::npos) << err;
  EXPECT_EQ(Run("plot --estimates=" + est + " --map=utm --out=" + Path("b"), &err), 2);
  EXPECT_NE(err.find("--map"), std::string::npos) << err;
  EXPECT_TRUE(Files(Path("a")).empty());
  EXPECT_TRUE(Files(Path("b")).empty());
}

TEST_F(PlotEstimates, RawInputAddsTheObservationsToTheFigures) {
  const std::string est = Filter(OpenSkySample(), "est.csv");
  ASSERT_EQ(Run("plot --estimates=" + est + " --out=" + Path("plain")), 0);
  ASSERT_EQ(Run("plot --estimates=" + est + " --input=" + OpenSkySample() + " --out=" +
                Path("raw")), 0);
  const std::set<std::string> names = ExpectedFiles(Aircraft(est));
  ASSERT_EQ(Files(Path("raw")), names);
  for (const std::string& name : names) {
    if (name == "index.html") continue;
    const int plain = InkPixels(Path("plain/" + name));
    const int raw = InkPixels(Path("raw/" + name));
    // Axes, ticks and a title alone are a few percent of a 1800 x 1100 canvas.
    EXPECT_GT(plain, 20000) << name;
    if (name.find("_top.png") != std::string::npos ||
        name.find("_altitude.png") != std::string::npos) {
      EXPECT_GT(DifferentPixels(Path("plain/" + name), Path("raw/" + name)), 5000)
          << name << ": the raw dots are drawn";
      EXPECT_GT(raw, 20000) << name;
    }
  }
}

TEST_F(PlotEstimates, NisFigureCountsTheStepsInsideTheChiSquareBand) {
  EXPECT_NEAR(kChiSquare6Lower95, 1.2373, 1e-4);
  EXPECT_NEAR(kChiSquare6Upper95, 14.4494, 1e-4);
  const std::string est = Filter(OpenSkySample(), "est.csv");
  ASSERT_EQ(Run("plot --estimates=" + est + " --track=484506:0 --out=" + Path("figs")), 0);
  EXPECT_EQ(Files(Path("figs")), ExpectedFiles({"484506-0"}));
  EXPECT_GT(InkPixels(Path("figs/484506-0_nis.png")), 20000);
}

TEST_F(PlotEstimates, SmoothedAndTruthEstimatesAreDrawn) {
  const std::string flight = std::string(ADSBTRACK_SOURCE_DIR) + "/data/uav10/flight10.csv";
  const std::string est = Filter(flight, "est.csv", "--smooth");
  ASSERT_EQ(Run("plot --estimates=" + est + " --input=" + flight + " --out=" + Path("figs")), 0);
  EXPECT_EQ(Files(Path("figs")), ExpectedFiles({"track"}));
  EXPECT_GT(InkPixels(Path("figs/track_top.png")), 20000);
}

TEST_F(PlotEstimates, MaxTracksKeepsTheAircraftWithTheMostRowsAndNamesTheOthers) {
  const std::string est = Filter(SbsSample(), "est.csv");
  const std::map<std::string, size_t> rows = RowsPerAircraft(est);
  ASSERT_EQ(rows.size(), 3u);
  std::vector<std::pair<size_t, std::string>> by_rows;
  for (const auto& [icao24, count] : rows) by_rows.emplace_back(count, icao24);
  std::sort(by_rows.rbegin(), by_rows.rend());
  ASSERT_GT(by_rows[0].first, by_rows[1].first) << "the sample needs one longest aircraft";
  std::string err;
  ASSERT_EQ(Run("plot --estimates=" + est + " --max_tracks=1 --out=" + Path("figs"), &err), 0);
  EXPECT_EQ(Files(Path("figs")), ExpectedFiles({by_rows[0].second}));
  EXPECT_NE(err.find("2 more aircraft not drawn"), std::string::npos) << err;
  const std::string index = Read(Path("figs/index.html"));
  for (size_t i = 1; i < 3; ++i) {
    const std::string named = by_rows[i].second + " (" + std::to_string(by_rows[i].first) + " rows)";
    EXPECT_NE(err.find(named), std::string::npos) << err;
    EXPECT_NE(index.find("<td>" + by_rows[i].second + "</td>"), std::string::npos);
  }
}

// Only the drawn tracks are read: the rows of the others are counted by their icao24 and
// segment (checked on every row), never parsed, so a bad number there is not an error and
// ten thousand tracks beyond --max_tracks cost a key each.
TEST_F(PlotEstimates, ReadsOnlyTheTracksItDraws) {
  std::ostringstream csv;
  csv << "icao24,t_s,x_m,y_m,z_m,segment\n";
  for (int k = 0; k < 3; ++k) csv << "aaaaaa," << k << "," << k << ",0,100,0\n";
  csv << "bbbbbb,0,east,0,100,0\n";  // not drawn with --max_tracks=1
  for (int i = 0; i < 10000; ++i) csv << "c" << i << ",0,0,0,100,0\n";
  for (int k = 3; k < 6; ++k) csv << "aaaaaa," << k << "," << k << ",0,100,0\n";
  const std::string est = Write("est.csv", csv.str());
  std::string err;
  ASSERT_EQ(Run("plot --estimates=" + est + " --max_tracks=1 --out=" + Path("figs"), &err), 0)
      << err;
  EXPECT_EQ(Files(Path("figs")), ExpectedFiles({"aaaaaa"}, false));
  EXPECT_NE(err.find("10001 more aircraft not drawn"), std::string::npos) << err;
  // Drawn, the bad field is an error naming it.
  EXPECT_EQ(Run("plot --estimates=" + est + " --track=bbbbbb --out=" + Path("b"), &err), 2);
  EXPECT_NE(err.find("est.csv:5: x_m"), std::string::npos) << err;
  EXPECT_TRUE(Files(Path("b")).empty());
  // A bad segment is an error wherever it is.
  std::string with_bad_segment = csv.str() + "c5,0,0,0,100,x\n";
  const std::string seg = Write("seg.csv", with_bad_segment);
  EXPECT_EQ(Run("plot --estimates=" + seg + " --max_tracks=1 --out=" + Path("c"), &err), 2);
  EXPECT_NE(err.find("seg.csv:10009: segment"), std::string::npos) << err;
}

TEST_F(PlotEstimates, BadFieldExitsTwoNamingFileLineAndFieldAndWritesNothing) {
  const std::string est = Filter(SbsSample(), "est.csv");
  std::string contents = adsbtrack::testing::ReadText(est);
  // Line 3's x_m (the third field: icao24, t_s, x_m) becomes text.
  size_t line3 = contents.find('\n', contents.find('\n') + 1) + 1;
  size_t x_begin = contents.find(',', contents.find(',', line3) + 1) + 1;
  size_t x_end = contents.find(',', x_begin);
  contents.replace(x_begin, x_end - x_begin, "east");
  const std::string bad = Write("bad.csv", contents);
  std::string err;
  EXPECT_EQ(Run("plot --estimates=" + bad + " --out=" + Path("figs"), &err), 2);
  EXPECT_NE(err.find("bad.csv:3: x_m"), std::string::npos) << err;
  EXPECT_TRUE(Files(Path("figs")).empty());
}

// The header and the rows of aircraft `icao24` of an estimate CSV, each line cut to its
// first `drop_last` fewer fields: a subset as a user cuts it (grep, head, cut).
std::string Subset(const std::string& csv, const std::string& out, const std::string& icao24,
                   size_t drop_last) {
  std::ifstream in(csv);
  std::ofstream subset(out);
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (!header && line.compare(0, icao24.size() + 1, icao24 + ",") != 0) continue;
    header = false;
    for (size_t i = 0; i < drop_last; ++i) line.erase(line.rfind(','));
    subset << line << "\n";
  }
  return out;
}

constexpr size_t kRecordColumns = 5;  // callsign .. grid_central_meridian_deg

TEST_F(PlotEstimates, OneAircraftsRowsPlotWithTheInputThroughTheRecordedGrid) {
  // --origin=track: every aircraft in a grid of its own, none of which is the grid plot
  // reads --input in (the file's, at its first fix).
  const std::string est = Filter(SbsSample(), "est.csv", "--origin=track");
  const std::string one = Subset(est, Path("one.csv"), "4ca2d6", 0);
  ASSERT_EQ(Run("plot --estimates=" + one + " --out=" + Path("plain")), 0);
  std::string err;
  ASSERT_EQ(Run("plot --estimates=" + one + " --input=" + SbsSample() + " --out=" +
                Path("raw"), &err), 0) << err;
  const std::set<std::string> names = ExpectedFiles(Aircraft(one));
  ASSERT_EQ(Files(Path("raw")), names);
  for (const std::string& name : names) {
    if (name.find("_top.png") == std::string::npos) continue;
    EXPECT_GT(DifferentPixels(Path("plain/" + name), Path("raw/" + name)), 2000)
        << name << ": the raw dots are drawn";
  }
}

TEST_F(PlotEstimates, FilesWithoutGridColumnsStillRefuseRawInputInAnotherGrid) {
  const std::string est = Filter(SbsSample(), "est.csv", "--origin=track");
  const std::string old = Subset(est, Path("old.csv"), "4ca2d6", kRecordColumns);
  std::string err;
  EXPECT_EQ(Run("plot --estimates=" + old + " --input=" + SbsSample() + " --out=" +
                Path("figs"), &err), 2);
  EXPECT_NE(err.find("not in the grid of --input"), std::string::npos) << err;
  EXPECT_TRUE(Files(Path("figs")).empty());
  EXPECT_EQ(Run("plot --estimates=" + old + " --input=" + SbsSample() +
                " --origin=track --out=" + Path("figs")), 0);
}

TEST_F(PlotEstimates, RefusesATrackWhoseRowsRecordTwoGrids) {
  const std::string est = Filter(SbsSample(), "est.csv", "--origin=track");
  const std::string one = Subset(est, Path("one.csv"), "4ca2d6", 0);
  std::ifstream in(one);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_GE(lines.size(), 4u);
  lines[3].erase(lines[3].rfind(','));
  lines[3] += ",13.5";  // another central meridian on the third row
  std::ofstream(one) << [&] {
    std::string text;
    for (const std::string& line : lines) text += line + "\n";
    return text;
  }();
  std::string err;
  EXPECT_EQ(Run("plot --estimates=" + one + " --input=" + SbsSample() + " --out=" +
                Path("figs"), &err), 2);
  EXPECT_NE(err.find(":4: grid_central_meridian_deg: differs"), std::string::npos) << err;
  EXPECT_TRUE(Files(Path("figs")).empty());
}

TEST_F(PlotEstimates, RefusesUnknownTrackMissingColumnsAndBadFlags) {
  const std::string est = Filter(SbsSample(), "est.csv");
  std::string err;
  EXPECT_EQ(Run("plot --estimates=" + est + " --track=abcdef --out=" + Path("a"), &err), 2);
  EXPECT_NE(err.find("no track matches"), std::string::npos) << err;
  const std::string no_x = Write("no_x.csv", "t_s,y_m,z_m\n0,1,2\n");
  EXPECT_EQ(Run("plot --estimates=" + no_x + " --out=" + Path("b"), &err), 2);
  EXPECT_NE(err.find("x_m"), std::string::npos) << err;
  const std::string bad_segment = Write("seg.csv", "t_s,x_m,y_m,z_m,segment\n0,1,2,3,-1\n");
  EXPECT_EQ(Run("plot --estimates=" + bad_segment + " --out=" + Path("c"), &err), 2);
  EXPECT_NE(err.find("seg.csv:2: segment"), std::string::npos) << err;
  EXPECT_EQ(Run("plot --estimates=" + est + " --results=x.json --out=" + Path("d")), 2);
  EXPECT_EQ(Run("plot --estimates=" + est + " --max_tracks=0 --out=" + Path("e")), 2);
  // What is wrong with a path that is not a regular file, as filter's readers say it.
  EXPECT_EQ(Run("plot --estimates=" + Path("") + " --out=" + Path("f"), &err), 2);
  EXPECT_NE(err.find("is a directory, not a file"), std::string::npos) << err;
  EXPECT_EQ(Run("plot --estimates=" + Path("none.csv") + " --out=" + Path("f"), &err), 2);
  EXPECT_NE(err.find("none.csv: no such file"), std::string::npos) << err;
  EXPECT_EQ(Run("plot --estimates=/dev/null --out=" + Path("f"), &err), 2);
  EXPECT_NE(err.find("not a regular file"), std::string::npos) << err;
  for (const char* dir : {"a", "b", "c", "d", "e", "f"}) EXPECT_TRUE(Files(Path(dir)).empty());
}

TEST_F(PlotEstimates, HugeAndNonFiniteValuesDoNotHangTheFigures) {
  const std::string est = Write("huge.csv",
                                "t_s,x_m,y_m,z_m,nis,mu_cv,mu_cj,innov_x_m\n"
                                "0,1e300,-1e300,1e308,1e300,0.5,0.5,1e300\n"
                                "1,0,0,0,,,,-1e300\n"
                                "2,1,1,1,0,1,0,0\n");
  ASSERT_EQ(Run("plot --estimates=" + est + " --out=" + Path("figs")), 0);
  EXPECT_EQ(Files(Path("figs")), ExpectedFiles({"track"}, false));
}

// --altitude reads the raw input's altitudes as filter read them: the OpenSky sample's
// geometric and barometric altitudes differ, so the raw dots of the altitude figure move; a
// bad value is refused.
TEST_F(PlotEstimates, RawAltitudesAreReadWithFiltersAltitudeSource) {
  const std::string est = Filter(OpenSkySample(), "est.csv");
  for (const std::string altitude : {"geo", "baro"}) {
    ASSERT_EQ(Run("plot --estimates=" + est + " --input=" + OpenSkySample() + " --altitude=" +
                  altitude + " --out=" + Path(altitude)),
              0);
  }
  const std::string aircraft = *Aircraft(est).begin();
  EXPECT_GT(DifferentPixels(Path("geo/" + aircraft + "_altitude.png"),
                            Path("baro/" + aircraft + "_altitude.png")),
            500);
  std::string err;
  EXPECT_EQ(Run("plot --estimates=" + est + " --input=" + OpenSkySample() +
                    " --altitude=gps --out=" + Path("bad"),
                &err),
            2);
  EXPECT_NE(err.find("altitude"), std::string::npos) << err;
}

}  // namespace

}  // namespace plots
}  // namespace adsbtrack
