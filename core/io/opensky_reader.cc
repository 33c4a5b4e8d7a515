#include "core/io/opensky_reader.h"

#include <algorithm>
#include <string_view>

#include "core/util/errors.h"
#include "core/io/bounded_line.h"
#include "core/io/csv_table.h"
#include "core/io/feed_reader.h"
#include "core/io/feed_segmenter.h"

namespace adsbtrack {
namespace {

// Column indices in the file; -1 when absent.
struct OpenSkyColumns {
  int time = -1, icao24 = -1, lat = -1, lon = -1, velocity = -1, heading = -1;
  int vertrate = -1, onground = -1, baroaltitude = -1, geoaltitude = -1, lastposupdate = -1;
  int callsign = -1;
  int max_index = -1;  // a record needs max_index + 1 fields
};

int RequireColumn(const CsvTable& table, const char* name) {
  const int index = table.Column(name);
  if (index < 0) throw InputError(table.name(), table.header_line(), name, "missing column");
  return index;
}

OpenSkyColumns FindColumns(const CsvTable& table, AltitudeSource altitude) {
  OpenSkyColumns c;
  c.icao24 = RequireColumn(table, "icao24");
  c.lat = RequireColumn(table, "lat");
  c.lon = RequireColumn(table, "lon");
  c.velocity = RequireColumn(table, "velocity");
  c.heading = RequireColumn(table, "heading");
  c.vertrate = RequireColumn(table, "vertrate");
  c.onground = table.Column("onground");
  c.callsign = table.Column("callsign");
  c.lastposupdate = table.Column("lastposupdate");
  if (c.lastposupdate < 0) c.time = RequireColumn(table, "time");
  switch (altitude) {
    case AltitudeSource::kGeometric:
      c.geoaltitude = RequireColumn(table, "geoaltitude");
      break;
    case AltitudeSource::kBarometric:
      c.baroaltitude = RequireColumn(table, "baroaltitude");
      break;
    case AltitudeSource::kGeometricElseBarometric:
      c.geoaltitude = table.Column("geoaltitude");
      c.baroaltitude = table.Column("baroaltitude");
      if (c.geoaltitude < 0 && c.baroaltitude < 0) {
        throw InputError(table.name(), table.header_line(), "geoaltitude",
                         "missing column (and no baroaltitude either)");
      }
      break;
  }
  c.max_index = std::max({c.time, c.icao24, c.lat, c.lon, c.velocity, c.heading, c.vertrate,
                          c.onground, c.baroaltitude, c.geoaltitude, c.lastposupdate,
                          c.callsign});
  return c;
}

enum class Flag { kTrue, kFalse, kBad };

Flag ParseOnGround(std::string_view text) {
  text = TrimSpaces(text);
  if (text == "true" || text == "True" || text == "TRUE" || text == "1") return Flag::kTrue;
  if (text == "false" || text == "False" || text == "FALSE" || text == "0" ||
      IsMissingField(text)) {
    return Flag::kFalse;
  }
  return Flag::kBad;
}

// A velocity field (OptionalField, core/io/feed_report.h) in [lo, hi]; text that is not a
// finite number records the row's skip.
OptionalField ParseOptional(SkipRecorder& skips, int line, std::string_view field,
                            std::string_view text, double lo, double hi, double* value) {
  *value = kNaN;
  if (IsMissingField(text)) return OptionalField::kUnavailable;
  if (!skips.Number(line, field, text, value)) return OptionalField::kCorrupt;
  if (!(*value >= lo && *value <= hi)) {
    *value = kNaN;
    return OptionalField::kUnavailable;
  }
  return OptionalField::kValue;
}

}  // namespace

namespace {

// OpenSky's parts of the feed reader (core/io/feed_reader.h).
struct OpenSkyFormat {
  static constexpr FeedSegmenter::Order kOrder = FeedSegmenter::Order::kNotArrival;
  static constexpr const char* kNothingUsable = "no usable rows";
  const OpenSkyReadOptions& options;

  void Validate() const { ValidateFeedReadOptions(options.feed); }
  // Every row of `in` into `segmenter`, whose report is `r`.
  void Rows(std::istream& in, const std::string& name, FeedReport& r,
            FeedSegmenter& segmenter) const;
};

void OpenSkyFormat::Rows(std::istream& in, const std::string& name, FeedReport& r,
                         FeedSegmenter& segmenter) const {
  CsvTable table(in, name);
  const OpenSkyColumns c = FindColumns(table, options.altitude);
  const char* const time_name = c.lastposupdate >= 0 ? "lastposupdate" : "time";
  const int time_column = c.lastposupdate >= 0 ? c.lastposupdate : c.time;
  const std::size_t fields_needed = static_cast<std::size_t>(c.max_index) + 1;

  SkipRecorder skips(options.feed, &r);
  CsvRecord record;
  while (table.Next(&record)) {
    ++r.rows_read;
    const int line = record.line;
    const std::vector<std::string_view>& f = record.fields;
    if (record.too_long) {
      skips.Skip(line, SkipReason::kLineTooLong, "", LineTooLongReason());
      continue;
    }
    if (f.size() < fields_needed) {
      skips.Skip(line, SkipReason::kTooFewFields, "",
                 std::to_string(f.size()) + " fields, need " + std::to_string(fields_needed));
      continue;
    }
    if (c.onground >= 0) {
      const Flag on_ground = ParseOnGround(f[c.onground]);
      if (on_ground == Flag::kTrue) {
        ++r.on_ground;
        continue;
      }
      if (on_ground == Flag::kBad) {
        skips.Skip(line, SkipReason::kNotANumber, "onground", "not a boolean");
        continue;
      }
    }
    if (IsMissingField(f[c.icao24])) {
      skips.Skip(line, SkipReason::kMissingValue, "icao24", "empty");
      continue;
    }
    const std::string icao24 = NormaliseIcao24(f[c.icao24]);
    if (icao24.empty()) {
      skips.Skip(line, SkipReason::kNotANumber, "icao24", "not a 24-bit hex address");
      continue;
    }

    AdsbMessage m;
    m.source_line = line;
    if (!skips.Number(line, time_name, f[time_column], &m.t_s)) continue;
    if (!skips.Number(line, "lat", f[c.lat], &m.lat_deg) ||
        !skips.InRange(line, "lat", m.lat_deg, -kMaxAbsLatitudeDeg, kMaxAbsLatitudeDeg, "deg")) {
      continue;
    }
    if (!skips.Number(line, "lon", f[c.lon], &m.lon_deg) ||
        !skips.InRange(line, "lon", m.lon_deg, -kMaxAbsLongitudeDeg, kMaxAbsLongitudeDeg,
                       "deg")) {
      continue;
    }
    // The velocity is optional: the message is kept for its position (a NaN velocity
    // component is unobserved, core/estimation/imm_filter.h) and counted once.
    const OptionalField speed = ParseOptional(skips, line, "velocity", f[c.velocity],
                                              kMinSpeedMps, kMaxSpeedMps, &m.speed_mps);
    const OptionalField track = ParseOptional(skips, line, "heading", f[c.heading],
                                              kMinTrackDeg, kMaxTrackDeg, &m.heading_deg);
    const OptionalField vrate = ParseOptional(skips, line, "vertrate", f[c.vertrate],
                                              -kMaxAbsVerticalRateMps, kMaxAbsVerticalRateMps,
                                              &m.vrate_mps);
    const RowVelocity velocity =
        CombineRowVelocity(speed, track, vrate, &m.speed_mps, &m.heading_deg);
    if (velocity.corrupt) continue;
    const bool use_geo = c.geoaltitude >= 0 &&
                         (options.altitude == AltitudeSource::kGeometric ||
                          c.baroaltitude < 0 || !IsMissingField(f[c.geoaltitude]));
    const char* const altitude_name = use_geo ? "geoaltitude" : "baroaltitude";
    const int altitude_column = use_geo ? c.geoaltitude : c.baroaltitude;
    if (options.altitude != AltitudeSource::kGeometricElseBarometric &&
        IsMissingField(f[altitude_column])) {
      ++r.altitude_unavailable;  // and skipped as a missing value below
    }
    if (!skips.Number(line, altitude_name, f[altitude_column], &m.alt_m) ||
        !skips.InRange(line, altitude_name, m.alt_m, kMinAltitudeM, kMaxAltitudeM, "m")) {
      continue;
    }
    if (c.callsign >= 0 && !IsMissingField(f[c.callsign]) &&
        !ParseCallsign(f[c.callsign], &m.callsign)) {
      skips.Skip(line, SkipReason::kNotANumber, "callsign", kNotACallsign);
      continue;
    }
    if (!use_geo && options.altitude == AltitudeSource::kGeometricElseBarometric) {
      ++r.altitude_fallbacks;
    }
    if (velocity.unavailable) ++r.velocity_unavailable;
    segmenter.Add(icao24, m);
  }
  skips.Finish();
}

}  // namespace

std::vector<Flight> ReadOpenSky(std::istream& in, const std::string& name,
                                const OpenSkyReadOptions& options, FeedReport* report) {
  return ReadFeed(OpenSkyFormat{options}, in, name, report);
}

std::vector<FeedSegment> ReadOpenSkySegments(std::istream& in, const std::string& name,
                                             const OpenSkyReadOptions& options,
                                             SegmentSpill* spill, FeedReport* report,
                                             SegmenterStats* stats) {
  return ReadFeedSegments(OpenSkyFormat{options}, in, name, spill, report, stats);
}

std::vector<Flight> ReadOpenSkyFile(const std::string& path, const OpenSkyReadOptions& options,
                                    FeedReport* report) {
  return ReadFeedFile(OpenSkyFormat{options}, path, report);
}

}  // namespace adsbtrack
