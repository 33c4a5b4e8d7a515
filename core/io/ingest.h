// A table held as one array per column (a pandas DataFrame's columns, python/adsbtrack) into
// the tracks the filters run on, with the readers' checks and counts and without any text:
// the same LoadedTracks that LoadTracks (load_tracks.h) makes of the file that holds the
// same rows, once the rows are in the order below.
//
// Row order. The rows are taken per aircraft in time order: a stable sort by (aircraft, t_s)
// of the rows that pass the checks, so a table ordered by flight, by time or not at all gives
// the same tracks, and rows of one aircraft at the same time keep their table order. No row
// is ever out of order; a row at the time of its aircraft's previous message is a duplicate.
//
// Layouts and the roles of their columns (IngestTable::columns, named as the readers' CSV
// headers; each column carries the table's own name for messages):
//   kFeed       reports of any number of aircraft, as opensky_reader.h reads them:
//               time [s, UNIX], lat, lon [deg], velocity [m/s], heading [deg], vertrate
//               [m/s], geoaltitude and/or baroaltitude [m]; aircraft per row (icao24),
//               on_ground per row. Each row is judged as the OpenSky reader judges it (on
//               ground, icao24, then time, lat, lon, velocity, heading, vertrate, altitude,
//               the first that fails names the reason), then the feed segmenter's rules
//               (feed_segmenter.h: duplicates, gaps, short segments).
//               With merge_velocity_rows, a row may carry a position (lat or lon given),
//               a velocity (lat and lon missing, velocity, heading or vertrate given), or
//               both, as traffic's decoders give them: each row is its velocity part, then
//               its position part, and per aircraft the parts are merged by sbs_merger.h's
//               rule (a position takes the aircraft's latest velocity when it is at most
//               max_velocity_age_s apart, else waits for the next velocity within that age;
//               superseded or never matched: kept without one, velocity_unavailable). A row with a
//               position judges its velocity values as a whole row does: missing or out of
//               range, a value is unavailable (the row keeps its position and the others,
//               counted in velocity_unavailable); not finite, the row is bad. One with none
//               left is a position only. A row with only velocity values needs all three.
//   kFlight     one flight, flight_csv.h's columns and checks (t_s, lon_deg, lat_deg, alt_m,
//               speed_mps, heading_deg, pitch_deg or vrate_mps, optional truth and
//               noise_sigma_* columns); the flight's icao24 is its first kept row's.
//   kCartesian  one track, t, x, y, z, vx, vy, vz and optional tx .. tvz (flight_csv.h).
// Values: NaN is a missing value (an empty field), +-Inf is not finite; strict makes the
// first row, in table order, with a bad value an InputError, as the readers' --strict (a
// missing value in a feed is skipped even then; in a flight or Cartesian table it is bad).
//
// Rows in messages and counts: `line` is the row's 1-based position in the table, so errors
// read "DataFrame:18: lat: 95 outside [-90, 90] deg"; CartesianSample::source_line holds it,
// and ReadReport::skipped_lines lists such positions.
//
// Accounting, per table (IngestCounts): rows = used + velocity_rows + the sum of dropped.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/io/feed_report.h"
#include "core/io/load_tracks.h"
#include "core/io/opensky_reader.h"

namespace adsbtrack {

enum class IngestLayout { kFeed, kFlight, kCartesian };

// One column: a value per row, and the table's name for it.
struct IngestColumn {
  std::string name;
  const double* values = nullptr;
};

struct IngestTable {
  std::string source = "DataFrame";  // named in messages
  IngestLayout layout = IngestLayout::kFeed;
  size_t rows = 0;
  // Present columns by role (the CSV header names above).
  std::map<std::string, IngestColumn> columns;
  // The aircraft of each row as an index into aircraft_names, -1 for a missing value; null:
  // the table has no aircraft column (kFeed: one unnamed aircraft, estimates without icao24).
  const int32_t* aircraft = nullptr;
  std::vector<std::string> aircraft_names;
  std::string aircraft_column = "icao24";
  // kFeed: 1 on the ground, 0 airborne or unknown, -1 not a flag; null: every row airborne.
  const int8_t* on_ground = nullptr;
  std::string on_ground_column = "onground";
  // kFeed: the callsign of each row as an index into callsign_names, -1 for a missing
  // value; null: the table has none. A name that is not a callsign (core/track/callsign.h)
  // makes its rows bad values. A row without a position or a velocity but with a callsign
  // (traffic's identification rows) still makes it the aircraft's (with merge_velocity_rows).
  const int32_t* callsign = nullptr;
  std::vector<std::string> callsign_names;
  std::string callsign_column = "callsign";
};

struct IngestOptions {
  LoadOptions load;  // strict, gap_s, the grid, grid_per_track
  AltitudeSource altitude = AltitudeSource::kGeometricElseBarometric;  // kFeed
  bool merge_velocity_rows = false;                                      // kFeed
  // Longest time between a position and the velocity merged with it. s, finite, > 0.
  double max_velocity_age_s = 10.0;
};

// Throws UsageError naming the bad option.
void ValidateIngestOptions(const IngestOptions& options);

// What became of the rows.
struct IngestCounts {
  int rows = 0;
  int used = 0;           // rows whose position is a message of a track
  int velocity_rows = 0;  // rows with a velocity only, merged into other rows' positions
  // Reasons in a fixed order, nonzero counts only: the skip reasons (feed_report.h's names),
  // "on ground", "no position or velocity", "undecoded", "position without velocity",
  // "duplicate time", "out of order", "off its aircraft's clock", "short segment".
  std::vector<std::pair<std::string, int>> dropped;
};

// Adds a feed's rows left out for other reasons than a bad value, from its ReadReport
// (FeedReadReport, core/io/load_tracks.h), under the reasons after the skip reasons above:
// the same names for a table and for a file a reader read.
void AddFeedDropped(const ReadReport& report, IngestCounts* counts);

struct IngestedTable {
  LoadedTracks loaded;
  IngestCounts counts;
};

// Throws InputError for a missing column, a bad row under strict, a row with no finite grid
// image, or a table that yields no track ("no usable rows"); UsageError for bad options.
IngestedTable IngestColumns(const IngestTable& table, const IngestOptions& options);

// An estimate CSV's text (estimate_csv.h) as columns: every numeric column as doubles
// (an empty field is NaN), icao24 as an index per row into `names`, segment as integers,
// the text columns (callsign, time_utc) as strings.
struct EstimateColumnsData {
  std::vector<std::string> header;
  std::vector<std::vector<double>> numbers;  // parallel to header; empty for the others
  std::vector<std::vector<std::string>> texts;  // parallel to header; callsign, time_utc
  std::vector<int32_t> icao24;               // when the header has icao24
  std::vector<std::string> names;
  std::vector<int64_t> segment;
  size_t rows = 0;
};
// Whether the estimate CSV column `name` is text (callsign, time_utc).
bool IsEstimateTextColumn(std::string_view name);
// Throws std::runtime_error on text that is not an estimate CSV (a field count that
// differs from the header's, a number that does not parse).
EstimateColumnsData ReadEstimateColumns(const std::string& csv);

}  // namespace adsbtrack
