// `adsbtrack filter`'s outputs a practitioner maps and pipes: --output=- on standard output,
// --export=geojson|kml (core/io/estimate_export.h); and what a sparse feed keeps: the restart
// gap follows each aircraft's own interval (core/track/track_gap.h), and a one-message segment
// is passed through and counted, never dropped.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/io/json.h"
#include "tests/support/sbs_feed.h"
#include "tests/support/temp_dir_test.h"
#include "tests/support/text_file.h"

namespace {

namespace fs = std::filesystem;
using adsbtrack::Json;

using adsbtrack::testing::ReadText;

class FilterOutputs : public adsbtrack::testing::TempDirTest {
 protected:
  int Run(const std::string& args, std::string* err = nullptr, const std::string& suffix = "") {
    const std::string err_path = Path("stderr.txt");
    const std::string command =
        std::string(ADSBTRACK_BINARY) + " " + args + " " + suffix + " 2>" + err_path;
    const int status = std::system(command.c_str());
    if (err != nullptr) *err = ReadText(err_path);
    return WEXITSTATUS(status);
  }
  // The (icao24, segment) tracks of an estimate CSV with icao24, and its data rows.
  static std::pair<std::set<std::string>, int> Tracks(const std::string& csv) {
    std::istringstream in(csv);
    std::string line;
    std::getline(in, line);
    int segment_column = 0, column = 0;
    for (size_t start = 0;; ++column) {
      const size_t comma = line.find(',', start);
      if (line.substr(start, comma - start) == "segment") segment_column = column;
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    std::set<std::string> tracks;
    int rows = 0;
    while (std::getline(in, line)) {
      std::vector<std::string> fields;
      std::stringstream fields_in(line);
      for (std::string field; std::getline(fields_in, field, ',');) fields.push_back(field);
      tracks.insert(fields.at(0) + " " + fields.at(static_cast<size_t>(segment_column)));
      ++rows;
    }
    return {tracks, rows};
  }
  static constexpr const char* kSbs = ADSBTRACK_SOURCE_DIR "/tests/core/io/data/sbs_sample.txt";
  static constexpr const char* kOpenSky =
      ADSBTRACK_SOURCE_DIR "/data/samples/opensky-belevingsvlucht-head.csv";
};

TEST_F(FilterOutputs, DashIsStandardOutputWithTheFilesBytes) {
  std::string err;
  ASSERT_EQ(Run(std::string("filter --input=") + kSbs + " --output=" + Path("file.csv"), &err), 0)
      << err;
  ASSERT_EQ(Run(std::string("filter --input=") + kSbs + " --output=- --metrics=" + Path("m.json"),
                &err, "> " + Path("stdout.csv")),
            0)
      << err;
  EXPECT_EQ(ReadText(Path("stdout.csv")), ReadText(Path("file.csv")));
  EXPECT_FALSE(fs::exists(Path("-")));
  EXPECT_TRUE(fs::exists(Path("m.json")));
}

// One Feature per (icao24, segment) of the CSV, a LineString of [lon, lat, alt] (a Point for
// one row) whose vertices are the CSV's rows, with the track's times.
TEST_F(FilterOutputs, GeoJsonHasOneFeaturePerTrackWithItsRowsAndTimes) {
  std::string err;
  ASSERT_EQ(Run(std::string("filter --input=") + kSbs + " --output=" + Path("e.csv"), &err), 0);
  ASSERT_EQ(Run(std::string("filter --input=") + kSbs + " --export=geojson --output=" +
                    Path("e.geojson"),
                &err),
            0)
      << err;
  const auto [tracks, rows] = Tracks(ReadText(Path("e.csv")));
  const Json doc = Json::ParseFile(Path("e.geojson"));
  EXPECT_EQ(doc.Find("type")->string(), "FeatureCollection");
  const auto& features = doc.Find("features")->items();
  ASSERT_EQ(features.size(), tracks.size());
  int vertices = 0;
  std::set<std::string> seen;
  for (const Json& feature : features) {
    const Json& geometry = *feature.Find("geometry");
    const Json& properties = *feature.Find("properties");
    const int points = static_cast<int>(properties.Find("points")->number());
    const auto& times = properties.Find("times_s")->items();
    ASSERT_EQ(static_cast<int>(times.size()), points);
    for (size_t i = 1; i < times.size(); ++i) EXPECT_LT(times[i - 1].number(), times[i].number());
    if (points == 1) {
      EXPECT_EQ(geometry.Find("type")->string(), "Point");
    } else {
      EXPECT_EQ(geometry.Find("type")->string(), "LineString");
      ASSERT_EQ(static_cast<int>(geometry.Find("coordinates")->items().size()), points);
      for (const Json& xyz : geometry.Find("coordinates")->items()) {
        EXPECT_GT(xyz.items().at(1).number(), 40.0);  // the sample is over Europe
        EXPECT_LT(xyz.items().at(1).number(), 60.0);
      }
    }
    EXPECT_EQ(properties.Find("start_utc")->string().back(), 'Z');
    vertices += points;
    seen.insert(properties.Find("icao24")->string() + " " +
                std::to_string(static_cast<int>(properties.Find("segment")->number())));
  }
  EXPECT_EQ(vertices, rows);
  EXPECT_EQ(seen, tracks);
}

TEST_F(FilterOutputs, KmlHasAPlacemarkWithATimeSpanPerTrack) {
  std::string err;
  ASSERT_EQ(Run(std::string("filter --input=") + kSbs + " --output=" + Path("e.csv"), &err), 0);
  ASSERT_EQ(Run(std::string("filter --input=") + kSbs + " --export=kml --output=" + Path("e.kml"),
                &err),
            0)
      << err;
  const std::string kml = ReadText(Path("e.kml"));
  const auto count = [&](const std::string& what) {
    int n = 0;
    for (size_t at = kml.find(what); at != std::string::npos; at = kml.find(what, at + 1)) ++n;
    return n;
  };
  const size_t tracks = Tracks(ReadText(Path("e.csv"))).first.size();
  EXPECT_EQ(count("<Placemark>"), static_cast<int>(tracks));
  EXPECT_EQ(count("</Placemark>"), static_cast<int>(tracks));
  EXPECT_EQ(count("<TimeSpan><begin>"), static_cast<int>(tracks));
  EXPECT_NE(kml.find("</kml>"), std::string::npos);
}

TEST_F(FilterOutputs, GeoJsonAndKmlCarryTheCallsignAndTheRowsUtcTimes) {
  std::string err;
  ASSERT_EQ(Run(std::string("filter --input=") + kOpenSky + " --export=geojson --output=" +
                    Path("e.geojson"),
                &err),
            0)
      << err;
  const Json doc = Json::ParseFile(Path("e.geojson"));
  const auto& features = doc.Find("features")->items();
  ASSERT_EQ(features.size(), 1u);
  const Json& properties = *features[0].Find("properties");
  EXPECT_EQ(properties.Find("callsign")->string(), "TRA051");
  EXPECT_EQ(properties.Find("start_utc")->string(), "2018-05-30T16:59:58.707Z");
  const auto& times_utc = properties.Find("times_utc")->items();
  ASSERT_EQ(times_utc.size(), properties.Find("times_s")->items().size());
  EXPECT_EQ(times_utc.at(1).string(), "2018-05-30T17:00:01.798Z");
  ASSERT_EQ(Run(std::string("filter --input=") + kOpenSky + " --export=kml --output=" +
                    Path("e.kml"),
                &err),
            0)
      << err;
  const std::string kml = ReadText(Path("e.kml"));
  EXPECT_NE(kml.find("<Data name=\"callsign\"><value>TRA051</value></Data>"), std::string::npos);
  EXPECT_NE(kml.find("<name>TRA051 "), std::string::npos) << kml.substr(0, 400);
  EXPECT_NE(kml.find("<TimeSpan><begin>2018-05-30T16:59:58.707Z</begin>"), std::string::npos);
}

TEST_F(FilterOutputs, AFlightCsvsOwnClockHasNoUtcTimeInTheMaps) {
  const std::string flight = ADSBTRACK_SOURCE_DIR "/data/uav10/flight01.csv";
  std::string err;
  ASSERT_EQ(Run("filter --input=" + flight + " --export=geojson --output=" + Path("f.geojson"),
                &err),
            0)
      << err;
  const Json doc = Json::ParseFile(Path("f.geojson"));
  const Json& properties = *doc.Find("features")->items().at(0).Find("properties");
  EXPECT_TRUE(properties.Find("start_utc")->is_null());
  EXPECT_TRUE(properties.Find("callsign")->is_null());
  ASSERT_EQ(Run("filter --input=" + flight + " --export=kml --output=" + Path("f.kml"), &err), 0);
  EXPECT_EQ(ReadText(Path("f.kml")).find("<TimeSpan>"), std::string::npos);
}

// The first data row's value of `column` in an estimate CSV.
std::string FirstValue(const std::string& csv, const std::string& column) {
  std::istringstream in(csv);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  std::vector<std::string> names, fields;
  std::stringstream h(header), r(row);
  for (std::string f; std::getline(h, f, ',');) names.push_back(f);
  for (std::string f; std::getline(r, f, ',');) fields.push_back(f);
  for (size_t i = 0; i < names.size() && i < fields.size(); ++i) {
    if (names[i] == column) return fields[i];
  }
  return "?";
}

TEST_F(FilterOutputs, AltitudeBaroGivesTheBarometricAltitudeAndTheMetricsSaySo) {
  // The sample's first row: baroaltitude 1828.8 m, geoaltitude 1889.76 m.
  std::string err;
  for (const auto& [altitude, z] : {std::pair<std::string, std::string>{"auto", "1889.760"},
                                    {"geo", "1889.760"},
                                    {"baro", "1828.800"}}) {
    ASSERT_EQ(Run(std::string("filter --method=raw --input=") + kOpenSky + " --altitude=" +
                      altitude + " --output=" + Path(altitude + ".csv") + " --metrics=" +
                      Path(altitude + ".json"),
                  &err),
              0)
        << err;
    EXPECT_EQ(FirstValue(ReadText(Path(altitude + ".csv")), "z_m"), z) << altitude;
    const Json metrics = Json::ParseFile(Path(altitude + ".json"));
    EXPECT_EQ(metrics.Find("altitude_source")->string(), altitude);
    EXPECT_EQ(metrics.Find("altitude_fallbacks")->number(), 0.0);
  }
}

TEST_F(FilterOutputs, AltitudeGeoDropsAndCountsRowsWithoutAGeometricAltitude) {
  const std::string csv = Write(
      "o.csv",
      "time,icao24,lat,lon,velocity,heading,vertrate,baroaltitude,geoaltitude,lastposupdate\n"
      "0,abcdef,48.0,2.0,200,90,0,10000,10050,0\n"
      "1,abcdef,48.0,2.003,200,90,0,10000,,1\n"
      "2,abcdef,48.0,2.006,200,90,0,10000,10050,2\n");
  std::string err;
  ASSERT_EQ(Run("filter --method=raw --input=" + csv + " --output=" + Path("auto.csv") +
                    " --metrics=" + Path("auto.json"),
                &err),
            0)
      << err;
  Json metrics = Json::ParseFile(Path("auto.json"));
  EXPECT_EQ(metrics.Find("messages")->number(), 3.0);
  EXPECT_EQ(metrics.Find("altitude_fallbacks")->number(), 1.0);  // the middle row, barometric
  ASSERT_EQ(Run("filter --method=raw --input=" + csv + " --altitude=geo --output=" +
                    Path("geo.csv") + " --metrics=" + Path("geo.json"),
                &err),
            0)
      << err;
  metrics = Json::ParseFile(Path("geo.json"));
  EXPECT_EQ(metrics.Find("messages")->number(), 2.0);
  EXPECT_EQ(metrics.Find("altitude_unavailable")->number(), 1.0);
  EXPECT_EQ(metrics.Find("altitude_fallbacks")->number(), 0.0);
}

TEST_F(FilterOutputs, AltitudeIsRefusedWhereThereIsNoChoice) {
  std::string err;
  EXPECT_EQ(Run(std::string("filter --input=") + ADSBTRACK_SOURCE_DIR +
                    "/data/uav10/flight01.csv --altitude=baro --output=" + Path("x.csv"),
                &err),
            2);
  EXPECT_NE(err.find("--altitude=baro"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(Path("x.csv")));
  EXPECT_EQ(Run("track --altitude=geo --input_format=sbs --output=" + Path("t.csv"), &err,
                "< /dev/null"),
            2);
  EXPECT_NE(err.find("barometric altitude only"), std::string::npos) << err;
  EXPECT_EQ(Run(std::string("filter --input=") + kSbs + " --altitude=gnss --output=" +
                    Path("x.csv"),
                &err),
            2);
  EXPECT_NE(err.find("--altitude must be auto, geo or baro"), std::string::npos) << err;
}

TEST_F(FilterOutputs, Kf6dDtIsNamedInTheMetricsAndRefusedWhenMisspelt) {
  std::string err;
  for (const char* dt : {"real", "unit"}) {
    ASSERT_EQ(Run(std::string("filter --method=kf6d --input=") + kOpenSky + " --kf6d_dt=" + dt +
                      " --output=" + Path("k.csv") + " --metrics=" + Path("k.json"),
                  &err),
              0)
        << err;
    EXPECT_EQ(Json::ParseFile(Path("k.json")).Find("kf6d_dt")->string(), dt);
  }
  EXPECT_EQ(Run(std::string("filter --method=kf6d --input=") + kOpenSky +
                    " --kf6d_dt=1 --output=" + Path("k2.csv"),
                &err),
            2);
  EXPECT_NE(err.find("--kf6d_dt"), std::string::npos) << err;
}

TEST_F(FilterOutputs, ExportIsRefusedWhereThereIsNoMapPosition) {
  const std::string cartesian = Write("c.csv", "t,x,y,z,vx,vy,vz\n0,0,0,0,1,0,0\n1,1,0,0,1,0,0\n");
  std::string err;
  EXPECT_EQ(Run("filter --input=" + cartesian + " --export=geojson --output=" + Path("o.json"),
                &err),
            2);
  EXPECT_NE(err.find("lon_deg"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(Path("o.json")));
  EXPECT_EQ(Run(std::string("filter --input=") + kSbs + " --export=svg --output=" + Path("o.svg"),
                &err),
            2);
  EXPECT_NE(err.find("--export"), std::string::npos) << err;
}

// An aircraft heard every 29 s (a fire-fighting feed): the 30 s floor would cut it at every
// interval above 30 s; the gap follows its own interval, so it stays one track. A lone message
// an hour later is passed through as a one-message track and counted.
TEST_F(FilterOutputs, SparseFeedsKeepTheirTracksAndEveryMessage) {
  std::string feed;
  double t_s = adsbtrack::testing::kFeedStartS;
  for (int k = 0; k < 40; ++k) {
    t_s += (k % 2 == 0) ? 31.0 : 29.0;  // the first interval 29 s, then 31, 29, ...
    const double lon_deg = 8.0 + 0.04 * k;
    feed += adsbtrack::testing::SbsVelocity("4b1234", t_s, 194.0, 90.0, 0.0);
    feed += adsbtrack::testing::SbsPosition("4b1234", t_s, 47.0, lon_deg, 30000.0);
  }
  t_s += 3600.0;
  feed += adsbtrack::testing::SbsVelocity("4b1234", t_s, 194.0, 90.0, 0.0);
  feed += adsbtrack::testing::SbsPosition("4b1234", t_s, 47.0, 9.7, 30000.0);
  const std::string input = Write("sparse.sbs", feed);
  std::string err;
  ASSERT_EQ(Run("filter --input=" + input + " --output=" + Path("e.csv") + " --metrics=" +
                    Path("m.json"),
                &err),
            0)
      << err;
  const auto [tracks, rows] = Tracks(ReadText(Path("e.csv")));
  EXPECT_EQ(rows, 41);
  EXPECT_EQ(tracks, (std::set<std::string>{"4b1234 0", "4b1234 1"}));
  const Json metrics = Json::ParseFile(Path("m.json"));
  EXPECT_EQ(metrics.Find("single_message_tracks")->number(), 1.0);
  EXPECT_EQ(metrics.Find("gap_reinitialisations")->number(), 0.0);
  EXPECT_EQ(metrics.Find("tracks")->number(), 2.0);
}

}  // namespace
