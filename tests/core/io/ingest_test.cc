#include "core/io/ingest.h"

#include <GeographicLib/Ellipsoid.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/estimate_csv.h"
#include "core/io/load_tracks.h"
#include "core/io/sbs_reader.h"
#include "core/util/errors.h"

namespace adsbtrack {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kFootM = 0.3048;
constexpr double kKnotMps = 1852.0 / 3600.0;
constexpr double kFootPerMinuteMps = 0.3048 / 60.0;
// 2016-01-27 17:20:00 UTC in UNIX seconds.
constexpr double kStart = 1453852800.0 + 17 * 3600 + 20 * 60;

// A feed table that owns its columns. Each row: aircraft name index (-1 missing), time,
// position (lat, lon, baro alt) and velocity (speed, track, vrate); NaN for missing.
struct FeedRows {
  std::vector<std::string> names;
  std::vector<int32_t> aircraft;
  std::vector<double> t, lat, lon, alt, speed, track, vrate;
  std::vector<int8_t> on_ground;

  void Add(int32_t name, double t_s, double lat_deg, double lon_deg, double alt_m,
           double speed_mps, double track_deg, double vrate_mps, int8_t ground = 0) {
    aircraft.push_back(name);
    t.push_back(t_s);
    lat.push_back(lat_deg);
    lon.push_back(lon_deg);
    alt.push_back(alt_m);
    speed.push_back(speed_mps);
    track.push_back(track_deg);
    vrate.push_back(vrate_mps);
    on_ground.push_back(ground);
  }
  void Position(int32_t name, double t_s, double lat_deg, double lon_deg, double alt_m) {
    Add(name, t_s, lat_deg, lon_deg, alt_m, kNaN, kNaN, kNaN);
  }
  void Velocity(int32_t name, double t_s, double speed_mps, double track_deg, double vrate_mps) {
    Add(name, t_s, kNaN, kNaN, kNaN, speed_mps, track_deg, vrate_mps);
  }
  // The rows in the order `order` gives (order[k]: the old row of new row k).
  FeedRows Permuted(const std::vector<size_t>& order) const {
    FeedRows out;
    out.names = names;
    for (size_t k : order) {
      out.Add(aircraft[k], t[k], lat[k], lon[k], alt[k], speed[k], track[k], vrate[k],
              on_ground[k]);
    }
    return out;
  }
  IngestTable Table(bool with_on_ground = false) const {
    IngestTable table;
    table.layout = IngestLayout::kFeed;
    table.rows = t.size();
    table.columns["time"] = {"timestamp", t.data()};
    table.columns["lat"] = {"latitude", lat.data()};
    table.columns["lon"] = {"longitude", lon.data()};
    table.columns["baroaltitude"] = {"altitude", alt.data()};
    table.columns["velocity"] = {"groundspeed", speed.data()};
    table.columns["heading"] = {"track", track.data()};
    table.columns["vertrate"] = {"vertical_rate", vrate.data()};
    table.aircraft = aircraft.data();
    table.aircraft_names = names;
    if (with_on_ground) table.on_ground = on_ground.data();
    return table;
  }
};

IngestOptions Merging(double max_age_s = 10.0) {
  IngestOptions options;
  options.merge_velocity_rows = true;
  options.max_velocity_age_s = max_age_s;
  return options;
}

std::map<std::string, int> Dropped(const IngestCounts& counts) {
  return {counts.dropped.begin(), counts.dropped.end()};
}

// The grid speed of the point below an aircraft flying east at `speed_mps`, `height_m` above
// the ellipsoid at `lat_deg`, on its central meridian (k = 1): speed N / (N + h)
// (core/track/geodesy.h).
double EastSpeedBelow(double speed_mps, double lat_deg, double height_m) {
  const double n_m = GeographicLib::Ellipsoid::WGS84().TransverseCurvatureRadius(lat_deg);
  return speed_mps * n_m / (n_m + height_m);
}

int Accounted(const IngestCounts& counts) {
  int total = counts.used + counts.velocity_rows;
  for (const auto& entry : counts.dropped) total += entry.second;
  return total;
}

void ExpectSameTracks(const LoadedTracks& a, const LoadedTracks& b) {
  ASSERT_EQ(a.tracks.size(), b.tracks.size());
  for (size_t i = 0; i < a.tracks.size(); ++i) {
    EXPECT_EQ(a.tracks[i].icao24, b.tracks[i].icao24);
    ASSERT_EQ(a.tracks[i].samples.size(), b.tracks[i].samples.size()) << "track " << i;
    for (size_t k = 0; k < a.tracks[i].samples.size(); ++k) {
      const CartesianSample& sa = a.tracks[i].samples[k];
      const CartesianSample& sb = b.tracks[i].samples[k];
      ASSERT_EQ(sa.t_s, sb.t_s) << "track " << i << " sample " << k;
      for (int j = 0; j < 6; ++j) {
        if (std::isnan(sa.obs(j)) && std::isnan(sb.obs(j))) continue;  // unobserved in both
        ASSERT_EQ(sa.obs(j), sb.obs(j)) << "track " << i << " " << k;
      }
    }
  }
}

// A straight flight of aircraft `name` north of Lelystad, one row per second with both parts.
void AddWholeRows(FeedRows* rows, int32_t name, double t0_s, int count, double lat0_deg) {
  for (int k = 0; k < count; ++k) {
    rows->Add(name, t0_s + k, lat0_deg + 6e-4 * k, 5.5 + 1e-4 * k, 1000.0 + 2.0 * k, 70.0,
              6.0, 2.0);
  }
}

TEST(IngestFeed, ShuffledRowsGiveTheTracksOfTimeOrderedRows) {
  FeedRows rows;
  rows.names = {"484506", "ABC123"};
  AddWholeRows(&rows, 0, kStart, 60, 52.4);
  AddWholeRows(&rows, 1, kStart + 0.5, 60, 52.9);
  std::vector<size_t> order(rows.t.size());
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 shuffle_rng(7);
  std::shuffle(order.begin(), order.end(), shuffle_rng);
  const FeedRows shuffled = rows.Permuted(order);

  const IngestedTable sorted = IngestColumns(rows.Table(), IngestOptions());
  const IngestedTable mixed = IngestColumns(shuffled.Table(), IngestOptions());
  ExpectSameTracks(sorted.loaded, mixed.loaded);
  EXPECT_EQ(mixed.counts.used, 120);
  EXPECT_TRUE(mixed.counts.dropped.empty());
  EXPECT_EQ(mixed.loaded.tracks[1].icao24, "abc123");
  // Each sample names its row of the shuffled table (1-based).
  for (const CartesianTrack& track : mixed.loaded.tracks) {
    for (const CartesianSample& sample : track.samples) {
      EXPECT_EQ(shuffled.t[static_cast<size_t>(sample.source_line - 1)], sample.t_s);
    }
  }
}

TEST(IngestFeed, WholeRowsGiveTheOpenSkyReadersTracksAndCounts) {
  FeedRows rows;
  rows.names = {"484506"};
  AddWholeRows(&rows, 0, kStart, 40, 52.4);
  rows.lat[5] = 95.0;                      // out of range
  rows.speed[9] = kNaN;                    // missing: the position kept without velocity
  rows.track[15] = -111.0;                 // out of range: the same
  rows.speed[20] = kNaN;                   // without velocity, but its altitude is out of
  rows.alt[20] = 1.0e6;                    // range: skipped, not counted as kept
  rows.t[12] = rows.t[11];                 // duplicate
  std::ostringstream text;
  text.precision(17);
  text << "time,icao24,lat,lon,velocity,heading,vertrate,baroaltitude\n";
  for (size_t k = 0; k < rows.t.size(); ++k) {
    text << rows.t[k] << ",484506," << rows.lat[k] << "," << rows.lon[k] << ",";
    if (!std::isnan(rows.speed[k])) text << rows.speed[k];
    text << "," << rows.track[k] << "," << rows.vrate[k] << "," << rows.alt[k] << "\n";
  }
  const LoadedTracks cli = LoadTracksFromText(text.str(), "f.csv", "opensky", LoadOptions());
  const IngestedTable table = IngestColumns(rows.Table(), IngestOptions());
  ExpectSameTracks(cli, table.loaded);
  EXPECT_EQ(table.loaded.report.rows_read, cli.report.rows_read);
  EXPECT_EQ(table.loaded.report.rows_used, cli.report.rows_used);
  EXPECT_EQ(table.loaded.report.rows_skipped, cli.report.rows_skipped);
  EXPECT_EQ(table.loaded.report.duplicates, cli.report.duplicates);
  EXPECT_EQ(table.loaded.report.velocity_unavailable, 2);
  EXPECT_EQ(cli.report.velocity_unavailable, 2);
  const std::map<std::string, int> expected = {{"out of range", 2}, {"duplicate time", 1}};
  EXPECT_EQ(Dropped(table.counts), expected);
  EXPECT_EQ(Accounted(table.counts), 40);
}

// "17:mm:ss.fff" for `t` seconds after 17:20:00.
std::string Clock(double t) {
  char buffer[32];
  const int whole = static_cast<int>(std::floor(t));
  const int ms = static_cast<int>(std::lround((t - whole) * 1000.0));
  std::snprintf(buffer, sizeof(buffer), "17:%02d:%02d.%03d", 20 + whole / 60, whole % 60, ms);
  return buffer;
}

TEST(IngestFeed, SeparatePositionAndVelocityRowsMergeAsTheSbsReaderMerges) {
  // Two aircraft, each a random sequence of MSG,3 and MSG,4 on a 0.25 s grid with gaps of
  // up to 14 s, so that positions merge backwards, wait for the next velocity, are
  // superseded and go unmatched. The same records as SBS-1 text go through ReadSbs.
  std::mt19937_64 kind_rng(11), gap_rng(12);
  std::uniform_int_distribution<int> kind(0, 2), gap(1, 56);
  FeedRows rows;
  rows.names = {"4ca2d6", "406b90"};
  std::vector<std::pair<double, std::string>> lines;
  for (int32_t a = 0; a < 2; ++a) {
    double t = 0.25 * a;
    for (int k = 0; k < 300; ++k) {
      t += 0.25 * gap(gap_rng);
      const double alt_ft = 3000.0 + k;
      const double lat = 52.0 + 0.5 * a + 1e-4 * k, lon = 5.0 + 1e-4 * k;
      const double gs_kt = 150.0 + 0.1 * k, track = 10.0 + 0.2 * k, vrate_fpm = 64.0 * (k % 5);
      char line[256];
      if (kind(kind_rng) == 0) {
        std::snprintf(line, sizeof(line),
                      "MSG,4,1,1,%s,1,2016/01/27,%s,2016/01/27,%s,,,%.17g,%.17g,,,%.17g,,,,,0",
                      rows.names[a].c_str(), Clock(t).c_str(), Clock(t).c_str(), gs_kt, track,
                      vrate_fpm);
        rows.Velocity(a, kStart + t, gs_kt * kKnotMps, track, vrate_fpm * kFootPerMinuteMps);
      } else {
        std::snprintf(line, sizeof(line),
                      "MSG,3,1,1,%s,1,2016/01/27,%s,2016/01/27,%s,,%.17g,,,%.17g,%.17g,,,,,,0",
                      rows.names[a].c_str(), Clock(t).c_str(), Clock(t).c_str(), alt_ft, lat,
                      lon);
        rows.Position(a, kStart + t, lat, lon, alt_ft * kFootM);
      }
      lines.emplace_back(t, line);
    }
  }
  std::stable_sort(lines.begin(), lines.end(),
                   [](const auto& x, const auto& y) { return x.first < y.first; });
  std::string text;
  for (const auto& line : lines) text += line.second + "\n";
  FeedReport sbs_report;
  std::istringstream in(text);
  ReadSbs(in, "feed.sbs", SbsReadOptions(), &sbs_report);
  const LoadedTracks sbs = LoadTracksFromText(text, "feed.sbs", "sbs", LoadOptions());

  // The table ordered by aircraft (as traffic orders flights), the SBS text by time.
  const IngestedTable table = IngestColumns(rows.Table(), Merging());
  ExpectSameTracks(sbs, table.loaded);
  // Positions no velocity accompanied are kept, without one, by both.
  ASSERT_GT(sbs_report.velocity_unavailable, 10);
  EXPECT_EQ(table.loaded.report.velocity_unavailable, sbs_report.velocity_unavailable);
  EXPECT_EQ(sbs_report.positions_without_velocity, 0);
  EXPECT_EQ(Dropped(table.counts).count("position without velocity"), 0u);
  EXPECT_EQ(table.counts.velocity_rows, sbs_report.velocity_records);
  EXPECT_EQ(table.counts.used, sbs_report.messages_used);
  EXPECT_EQ(Accounted(table.counts), 600);
}

TEST(IngestFeed, APositionTakesTheLatestVelocityWithinTheAgeOrWaitsForTheNext) {
  FeedRows rows;
  rows.names = {"abcdef"};
  rows.Velocity(0, 100.0, 50.0, 90.0, 1.0);
  rows.Position(0, 105.0, 52.0, 5.0, 1000.0);    // 5 s after: takes it
  rows.Position(0, 130.0, 52.0, 5.01, 1000.0);   // 30 s after: waits
  rows.Velocity(0, 133.0, 60.0, 90.0, 1.0);      // 3 s after it: served with this one
  rows.Position(0, 150.0, 52.0, 5.02, 1000.0);   // waits, superseded by the next: alone
  rows.Position(0, 151.0, 52.0, 5.03, 1000.0);   // waits, never matched: alone
  IngestOptions options = Merging();
  options.load.gap_s = 100.0;
  const IngestedTable table = IngestColumns(rows.Table(), options);
  ASSERT_EQ(table.loaded.tracks.size(), 1u);
  const auto& samples = table.loaded.tracks[0].samples;
  ASSERT_EQ(samples.size(), 4u);
  EXPECT_EQ(samples[0].t_s, 105.0);
  EXPECT_EQ(samples[1].t_s, 130.0);
  // 60 m/s (not 50) at 1,000 m: the point below moves 0.0094 m/s slower.
  EXPECT_NEAR(samples[1].obs.tail<3>().head<2>().norm(), EastSpeedBelow(60.0, 52.0, 1000.0),
              1e-6);
  EXPECT_EQ(samples[1].source_line, 3);
  // The two positions no velocity accompanied keep their positions, velocity unobserved.
  for (const size_t k : {2u, 3u}) {
    EXPECT_TRUE(samples[k].obs.head<3>().allFinite()) << k;
    EXPECT_TRUE(samples[k].obs.tail<3>().array().isNaN().all()) << k;
  }
  EXPECT_EQ(samples[2].t_s, 150.0);
  EXPECT_EQ(samples[3].source_line, 6);
  EXPECT_EQ(table.loaded.report.velocity_unavailable, 2);
  EXPECT_TRUE(Dropped(table.counts).empty());
  EXPECT_EQ(table.counts.velocity_rows, 2);
  EXPECT_EQ(Accounted(table.counts), 6);
}

TEST(IngestFeed, EveryRowIsAccountedForByReason) {
  FeedRows rows;
  rows.names = {"abcdef", "not-hex", "123456"};
  AddWholeRows(&rows, 0, 1000.0, 10, 52.0);
  rows.Add(0, 1011.0, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN);            // nothing
  rows.Add(0, 1012.0, 52.1, 5.5, 900.0, 70.0, 6.0, 2.0, 1);           // on the ground
  rows.Add(1, 1013.0, 52.1, 5.5, 900.0, 70.0, 6.0, 2.0);              // not an address
  rows.Add(-1, 1014.0, 52.1, 5.5, 900.0, 70.0, 6.0, 2.0);             // no address
  rows.Add(0, 1015.0, 52.1, 5.5, 900.0, 70.0, 400.0, 2.0);  // track out of range: kept
  rows.Add(0, 1016.0, 52.1, 5.5, 900.0, 70.0, kNaN, 2.0);   // part of a velocity: kept
  rows.Add(0, 1017.0, 52.1, 5.5, 900.0, kInf, 6.0, 2.0);    // not finite
  rows.Velocity(0, 1018.0, 70.0, 400.0, 2.0);               // a velocity out of range
  rows.Add(0, 1009.0, 52.1, 5.5, 900.0, 70.0, 6.0, 2.0);    // duplicate time
  rows.Add(2, 5000.0, 52.1, 5.5, 900.0, 70.0, 6.0, 2.0);    // a track of one: kept
  const IngestedTable table = IngestColumns(rows.Table(true), Merging());
  const std::map<std::string, int> expected = {
      {"missing value", 1}, {"not a number", 1}, {"not finite", 1}, {"out of range", 1},
      {"on ground", 1}, {"no position or velocity", 1}, {"duplicate time", 1}};
  EXPECT_EQ(Dropped(table.counts), expected);
  EXPECT_EQ(table.counts.used, 13);
  EXPECT_EQ(table.loaded.report.velocity_unavailable, 2);
  EXPECT_EQ(table.counts.rows, 20);
  EXPECT_EQ(Accounted(table.counts), 20);
}

// Merged rows judge a row's velocity values as whole rows do (opensky_reader.cc): a row with a
// position keeps it without the values it lacks; one with none left is a position only and
// takes the aircraft's latest velocity.
TEST(IngestFeed, AMergedRowKeepsItsPositionWithoutTheVelocityValuesItLacks) {
  FeedRows rows;
  rows.names = {"abcdef"};
  rows.Velocity(0, 100.0, 50.0, 90.0, 1.0);
  rows.Add(0, 101.0, 52.0, 5.0, 1000.0, 55.0, -100.0, 1.5);     // track out of range
  rows.Velocity(0, 101.5, 60.0, 90.0, 1.0);
  rows.Add(0, 102.0, 52.0, 5.001, 1000.0, 5000.0, 400.0, 900.0);  // none in range
  IngestOptions options = Merging();
  const IngestedTable table = IngestColumns(rows.Table(), options);
  ASSERT_EQ(table.loaded.tracks.size(), 1u);
  const auto& samples = table.loaded.tracks[0].samples;
  ASSERT_EQ(samples.size(), 2u);
  EXPECT_TRUE(std::isnan(samples[0].obs(3)) && std::isnan(samples[0].obs(4)));
  EXPECT_NEAR(samples[0].obs(5), 1.5, 1e-12);  // its own vertical rate
  // The latest velocity's, 60 m/s at 1,000 m.
  EXPECT_NEAR(samples[1].obs.segment<2>(3).norm(), EastSpeedBelow(60.0, 52.0, 1000.0), 1e-6);
  EXPECT_EQ(table.loaded.report.velocity_unavailable, 1);
  EXPECT_TRUE(Dropped(table.counts).empty());
  EXPECT_EQ(Accounted(table.counts), 4);
}

TEST(IngestFeed, StrictNamesTheRowAndColumnOfTheFirstBadValue) {
  FeedRows rows;
  rows.names = {"abcdef"};
  AddWholeRows(&rows, 0, 1000.0, 10, 52.0);
  rows.speed[3] = kNaN;  // missing: skipped even under strict
  rows.lat[6] = 95.0;
  rows.track[8] = 400.0;
  IngestOptions options;
  options.load.csv.strict = true;
  try {
    IngestColumns(rows.Table(), options);
    FAIL() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), "DataFrame:7: latitude: 95 outside [-90, 90] deg");
  }
}

TEST(IngestFeed, WithoutAnAircraftColumnTheRowsAreOneUnnamedAircraft) {
  FeedRows rows;
  rows.names = {"abcdef"};
  AddWholeRows(&rows, 0, 1000.0, 10, 52.0);
  IngestTable table = rows.Table();
  table.aircraft = nullptr;
  const IngestedTable ingested = IngestColumns(table, IngestOptions());
  EXPECT_FALSE(ingested.loaded.multi_aircraft);
  ASSERT_EQ(ingested.loaded.tracks.size(), 1u);
  EXPECT_EQ(ingested.loaded.tracks[0].icao24, "");
}

TEST(IngestFeed, GeometricAltitudeWhereTheRowHasItElseBarometric) {
  FeedRows rows;
  rows.names = {"abcdef"};
  AddWholeRows(&rows, 0, 1000.0, 4, 52.0);
  std::vector<double> geo = {2000.0, kNaN, 2000.0, 2000.0};
  IngestTable table = rows.Table();
  table.columns["geoaltitude"] = {"geoaltitude", geo.data()};
  const IngestedTable automatic = IngestColumns(table, IngestOptions());
  const auto& samples = automatic.loaded.tracks[0].samples;
  EXPECT_NEAR(samples[0].obs(2), 2000.0, 1.0);
  EXPECT_NEAR(samples[1].obs(2), rows.alt[1], 1.0);
  IngestOptions geometric;
  geometric.altitude = AltitudeSource::kGeometric;
  const IngestedTable geo_only = IngestColumns(table, geometric);
  EXPECT_EQ(geo_only.loaded.tracks[0].samples.size(), 3u);
  EXPECT_EQ(Dropped(geo_only.counts)["missing value"], 1);
  table.columns.erase("geoaltitude");
  EXPECT_THROW(IngestColumns(table, geometric), InputError);
}

TEST(IngestFeed, ATableWithNoUsableRowIsAnInputError) {
  FeedRows rows;
  rows.names = {"abcdef"};
  rows.Add(0, 1000.0, 95.0, 5.0, 100.0, 70.0, 6.0, 2.0);
  EXPECT_THROW(IngestColumns(rows.Table(), IngestOptions()), InputError);
}

TEST(IngestOptions, TheVelocityAgeMustBeAPositiveNumberOfSeconds) {
  for (const double age : {0.0, -1.0, kNaN, kInf}) {
    IngestOptions options;
    options.max_velocity_age_s = age;
    EXPECT_THROW(ValidateIngestOptions(options), UsageError) << age;
  }
  IngestOptions options;
  options.max_velocity_age_s = 1e-3;
  EXPECT_NO_THROW(ValidateIngestOptions(options));
}

// A flight table and the flight CSV with the same values.
struct FlightRows {
  std::vector<double> t, lon, lat, alt, speed, heading, pitch;
  void Add(double t_s, double lat_deg) {
    t.push_back(t_s);
    lon.push_back(5.5);
    lat.push_back(lat_deg);
    alt.push_back(500.0);
    speed.push_back(30.0);
    heading.push_back(0.0);
    pitch.push_back(0.0);
  }
  IngestTable Table() const {
    IngestTable table;
    table.layout = IngestLayout::kFlight;
    table.rows = t.size();
    table.columns["t_s"] = {"t_s", t.data()};
    table.columns["lon_deg"] = {"lon_deg", lon.data()};
    table.columns["lat_deg"] = {"lat_deg", lat.data()};
    table.columns["alt_m"] = {"alt_m", alt.data()};
    table.columns["speed_mps"] = {"speed_mps", speed.data()};
    table.columns["heading_deg"] = {"heading_deg", heading.data()};
    table.columns["pitch_deg"] = {"pitch_deg", pitch.data()};
    return table;
  }
  std::string Csv() const {
    std::ostringstream text;
    text.precision(17);
    text << "t_s,lon_deg,lat_deg,alt_m,speed_mps,heading_deg,pitch_deg\n";
    for (size_t k = 0; k < t.size(); ++k) {
      text << t[k] << "," << lon[k] << "," << lat[k] << "," << alt[k] << "," << speed[k] << ","
           << heading[k] << "," << pitch[k] << "\n";
    }
    return text.str();
  }
};

TEST(IngestFlight, TimeOrderedRowsGiveTheFlightCsvReadersTrack) {
  FlightRows rows;
  for (int k = 0; k < 30; ++k) rows.Add(k, 52.0 + 3e-4 * k);
  rows.lat[4] = 91.0;
  rows.t[9] = rows.t[8];
  const LoadedTracks cli = LoadTracksFromText(rows.Csv(), "f.csv", "flight", LoadOptions());
  const IngestedTable table = IngestColumns(rows.Table(), IngestOptions());
  ExpectSameTracks(cli, table.loaded);
  EXPECT_EQ(table.loaded.report.rows_skipped, cli.report.rows_skipped);
  EXPECT_EQ(table.loaded.report.duplicates, cli.report.duplicates);
  const std::map<std::string, int> expected = {{"out of range", 1}, {"duplicate time", 1}};
  EXPECT_EQ(Dropped(table.counts), expected);
}

TEST(IngestFlight, RowsOutOfOrderAreSortedNotDropped) {
  FlightRows rows;
  for (int k = 29; k >= 0; --k) rows.Add(k, 52.0 + 3e-4 * k);
  const IngestedTable table = IngestColumns(rows.Table(), IngestOptions());
  ASSERT_EQ(table.loaded.tracks[0].samples.size(), 30u);
  EXPECT_EQ(table.loaded.tracks[0].samples.front().t_s, 0.0);
  EXPECT_EQ(table.loaded.tracks[0].samples.front().source_line, 30);
  EXPECT_TRUE(table.counts.dropped.empty());
}

TEST(IngestFlight, StrictRefusesAMissingValueAsTheFlightCsvReaderDoes) {
  FlightRows rows;
  for (int k = 0; k < 5; ++k) rows.Add(k, 52.0);
  rows.speed[2] = kNaN;
  IngestOptions options;
  options.load.csv.strict = true;
  try {
    IngestColumns(rows.Table(), options);
    FAIL() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), "DataFrame:3: speed_mps: empty");
  }
  IngestTable table = rows.Table();
  table.columns.erase("alt_m");
  EXPECT_THROW(IngestColumns(table, IngestOptions()), InputError);
}

TEST(IngestCartesian, RowsAreCheckedAndSortedAsTheCartesianCsvReaderChecks) {
  std::vector<double> t = {2, 1, 0, 3}, x = {2, 1, 0, 2e7}, zero(4, 0.0), vx = {1, 1, 1, 1};
  IngestTable table;
  table.layout = IngestLayout::kCartesian;
  table.rows = 4;
  table.columns["t"] = {"t", t.data()};
  table.columns["x"] = {"x", x.data()};
  for (const char* name : {"y", "z", "vy", "vz"}) table.columns[name] = {name, zero.data()};
  table.columns["vx"] = {"vx", vx.data()};
  const IngestedTable ingested = IngestColumns(table, IngestOptions());
  const auto& samples = ingested.loaded.tracks[0].samples;
  ASSERT_EQ(samples.size(), 3u);
  EXPECT_EQ(samples[0].t_s, 0.0);
  EXPECT_EQ(samples[2].obs(0), 2.0);
  EXPECT_FALSE(ingested.loaded.grids[0]);
  EXPECT_EQ(Dropped(ingested.counts)["out of range"], 1);
}

TEST(ReadEstimateColumns, ReadsEveryColumnOfAnEstimateCsv) {
  const std::string csv = "icao24,t_s,x_m,mu_cv,segment\n"
                          "abc123,1.5,0.001,,0\n"
                          "def456,2,-3.25,0.5,1\n"
                          "abc123,3,4,1,2\n";
  const EstimateColumnsData data = ReadEstimateColumns(csv);
  ASSERT_EQ(data.rows, 3u);
  EXPECT_EQ(data.header, (std::vector<std::string>{"icao24", "t_s", "x_m", "mu_cv", "segment"}));
  EXPECT_EQ(data.names, (std::vector<std::string>{"abc123", "def456"}));
  EXPECT_EQ(data.icao24, (std::vector<int32_t>{0, 1, 0}));
  EXPECT_EQ(data.numbers[1], (std::vector<double>{1.5, 2.0, 3.0}));
  EXPECT_EQ(data.numbers[2][0], 0.001);
  EXPECT_TRUE(std::isnan(data.numbers[3][0]));
  EXPECT_EQ(data.segment, (std::vector<int64_t>{0, 1, 2}));
  EXPECT_THROW(ReadEstimateColumns("t_s,x_m\n1,2,3\n"), std::runtime_error);
  EXPECT_THROW(ReadEstimateColumns("t_s,x_m\n1,north\n"), std::runtime_error);
}

}  // namespace
}  // namespace adsbtrack
