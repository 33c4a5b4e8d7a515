#include "core/io/ingest.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <climits>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <unordered_map>

#include "core/util/errors.h"
#include "core/io/csv_table.h"
#include "core/io/feed_segmenter.h"
#include "core/io/flight_csv.h"
#include "core/io/position_velocity_merger.h"
#include "core/track/track_builder.h"
#include "core/util/two_halves.h"

namespace adsbtrack {
namespace {

const char* const kShortSegment = "short segment";

// A column of a role, or null when the table has none.
const IngestColumn* Find(const IngestTable& table, const char* role) {
  const auto it = table.columns.find(role);
  return it == table.columns.end() || it->second.values == nullptr ? nullptr : &it->second;
}

const IngestColumn& Require(const IngestTable& table, const char* role, const char* what) {
  const IngestColumn* column = Find(table, role);
  if (column == nullptr) throw InputError(table.source, 0, role, what);
  return *column;
}

// Counts the rows a check leaves out: the feed readers' tallies (FeedReport, per SkipReason)
// or the CSV readers' (ReadReport, per reason text), and the reason's category for
// IngestCounts. Nothing is logged: the caller reports the counts once.
class RowSkips {
 public:
  RowSkips(const std::string& source, bool strict, bool strict_on_missing, FeedReport* feed,
           ReadReport* read)
      : source_(source), strict_(strict), strict_on_missing_(strict_on_missing), feed_(feed),
        read_(read) {}

  void Skip(int line, SkipReason reason, const std::string& field, const std::string& what) {
    if (strict_ && (reason != SkipReason::kMissingValue || strict_on_missing_)) {
      throw InputError(source_, line, field, what);
    }
    ++categories_[static_cast<size_t>(reason)];
    if (feed_ != nullptr) {
      if (reason != SkipReason::kMissingValue) feed_->NoteBadRow(line, field, what);
      SkipTally& tally = feed_->skipped[static_cast<size_t>(reason)];
      ++tally.count;
      if (static_cast<int>(tally.lines.size()) < FeedReadOptions().max_lines_kept) {
        tally.lines.push_back(line);
      }
    }
    if (read_ != nullptr) {
      ++read_->rows_skipped;
      ++read_->skipped_by_reason[what];
      if (static_cast<int>(read_->skipped_lines.size()) < ReadReport::kMaxListedLines) {
        read_->skipped_lines.push_back(line);
      }
    }
  }

  // SkipRecorder::Number on a value already parsed: NaN is missing, +-Inf not finite.
  bool Number(int line, const IngestColumn& column, size_t row, double* value) {
    *value = column.values[row];
    if (std::isnan(*value)) {
      Skip(line, SkipReason::kMissingValue, column.name, "empty");
      return false;
    }
    if (!std::isfinite(*value)) {
      Skip(line, SkipReason::kNotFinite, column.name, "not finite");
      return false;
    }
    return true;
  }

  // SkipRecorder::InRange, with its message.
  bool InRange(int line, const IngestColumn& column, double value, double lo, double hi,
               const char* unit) {
    if (value >= lo && value <= hi) return true;
    std::ostringstream what;
    what << value << " outside [" << lo << ", " << hi << "] " << unit;
    Skip(line, SkipReason::kOutOfRange, column.name, what.str());
    return false;
  }

  bool NumberInRange(int line, const IngestColumn& column, size_t row, double lo, double hi,
                     const char* unit, double* value) {
    return Number(line, column, row, value) && InRange(line, column, *value, lo, hi, unit);
  }

  // A velocity field of a whole row (OptionalField, core/io/feed_report.h) in [lo, hi]: NaN is
  // missing; an infinity records the row's skip.
  OptionalField OptionalInRange(int line, const IngestColumn& column, size_t row, double lo,
                                double hi, double* value) {
    *value = column.values[row];
    if (std::isnan(*value)) return OptionalField::kUnavailable;
    if (!std::isfinite(*value)) {
      Skip(line, SkipReason::kNotFinite, column.name, "not finite");
      return OptionalField::kCorrupt;
    }
    if (*value >= lo && *value <= hi) return OptionalField::kValue;
    *value = kNaN;
    return OptionalField::kUnavailable;
  }

  int category(SkipReason reason) const { return categories_[static_cast<size_t>(reason)]; }

 private:
  const std::string& source_;
  bool strict_;
  bool strict_on_missing_;
  FeedReport* feed_;
  ReadReport* read_;
  std::array<int, kSkipReasonCount> categories_{};
};

void AddDropped(IngestCounts* counts, const std::string& reason, int rows) {
  if (rows > 0) counts->dropped.emplace_back(reason, rows);
}

void AddSkipCategories(const RowSkips& skips, IngestCounts* counts) {
  for (size_t i = 0; i < kSkipReasonCount; ++i) {
    const auto reason = static_cast<SkipReason>(i);
    AddDropped(counts, SkipReasonName(reason), skips.category(reason));
  }
}

// load_tracks.h's rule (FlightGrids). Flights are projected independently: a feed of
// many short flights is split in two halves of its flights, on two threads.
void AddFlights(const std::vector<Flight>& flights, const LoadOptions& options,
                LoadedTracks* loaded) {
  if (flights.empty()) return;
  size_t messages = 0;
  for (const GaussKrugerGrid& grid : FlightGrids(flights, options)) loaded->grids.emplace_back(grid);
  for (const Flight& flight : flights) messages += flight.messages.size();
  const size_t first = loaded->tracks.size();
  loaded->tracks.resize(first + flights.size());
  const size_t parallel_from = messages >= kTwoHalvesFrom ? 2 : flights.size() + 1;
  ForTwoHalves(flights.size(), parallel_from, [&](size_t begin, size_t end, int) {
    for (size_t i = begin; i < end; ++i) {
      loaded->tracks[first + i] = ToCartesianTrack(flights[i], *loaded->grids[first + i]);
    }
  });
}

// The aircraft of each name: normalised (NormaliseIcao24), the same address under two
// spellings one aircraft; -1 for a name that is not an address.
struct Aircraft {
  std::vector<int32_t> id_of_name;
  std::vector<std::string> icao24;  // by id
};

Aircraft NormaliseAircraft(const std::vector<std::string>& names) {
  Aircraft aircraft;
  std::unordered_map<std::string, int32_t> ids;
  for (const std::string& name : names) {
    const std::string icao24 = NormaliseIcao24(name);
    if (icao24.empty()) {
      aircraft.id_of_name.push_back(-1);
      continue;
    }
    const auto [it, inserted] = ids.try_emplace(icao24, static_cast<int32_t>(ids.size()));
    if (inserted) aircraft.icao24.push_back(icao24);
    aircraft.id_of_name.push_back(it->second);
  }
  return aircraft;
}

// One row of a feed that passed the checks: its position part, its velocity part, or both.
struct FeedPart {
  int32_t line = 0;
  int32_t aircraft = 0;
  bool has_position = false, has_velocity = false;
  double t_s = kNaN;
  double lat_deg = kNaN, lon_deg = kNaN, alt_m = kNaN;
  double speed_mps = kNaN, track_deg = kNaN, vrate_mps = kNaN;
  Callsign callsign;
};

struct FeedColumns {
  const IngestColumn* time;
  const IngestColumn* lat;
  const IngestColumn* lon;
  const IngestColumn* velocity;
  const IngestColumn* heading;
  const IngestColumn* vertrate;
  const IngestColumn* geo;   // null unless the altitude source may use it
  const IngestColumn* baro;  // likewise
};

FeedColumns FindFeedColumns(const IngestTable& table, AltitudeSource altitude) {
  const char* const missing = "missing column";
  FeedColumns c{};
  c.time = &Require(table, "time", missing);
  c.lat = &Require(table, "lat", missing);
  c.lon = &Require(table, "lon", missing);
  c.velocity = &Require(table, "velocity", missing);
  c.heading = &Require(table, "heading", missing);
  c.vertrate = &Require(table, "vertrate", missing);
  switch (altitude) {
    case AltitudeSource::kGeometric:
      c.geo = &Require(table, "geoaltitude", missing);
      break;
    case AltitudeSource::kBarometric:
      c.baro = &Require(table, "baroaltitude", missing);
      break;
    case AltitudeSource::kGeometricElseBarometric:
      c.geo = Find(table, "geoaltitude");
      c.baro = Find(table, "baroaltitude");
      if (c.geo == nullptr && c.baro == nullptr) {
        throw InputError(table.source, 0, "geoaltitude",
                         "missing column (and no baroaltitude either)");
      }
      break;
  }
  return c;
}

IngestedTable IngestFeed(const IngestTable& table, const IngestOptions& options) {
  const FeedColumns c = FindFeedColumns(table, options.altitude);
  const FeedReadOptions feed_options = FeedReadOptionsFor(options.load);
  const bool merge = options.merge_velocity_rows;
  FeedReport feed;
  feed.source = table.source;
  RowSkips skips(table.source, feed_options.strict, false, &feed, nullptr);
  const Aircraft aircraft = table.aircraft != nullptr ? NormaliseAircraft(table.aircraft_names)
                                                      : Aircraft{{}, {std::string()}};
  // Each callsign name parsed once; false: not a callsign.
  std::vector<Callsign> callsigns(table.callsign_names.size());
  std::vector<bool> callsign_ok(table.callsign_names.size());
  for (size_t i = 0; i < callsigns.size(); ++i) {
    callsign_ok[i] = ParseCallsign(table.callsign_names[i], &callsigns[i]);
  }
  std::vector<FeedPart> parts;
  parts.reserve(table.rows);
  for (size_t row = 0; row < table.rows; ++row) {
    const int line = static_cast<int>(row) + 1;
    ++feed.rows_read;
    if (table.on_ground != nullptr) {
      if (table.on_ground[row] == 1) {
        ++feed.on_ground;
        continue;
      }
      if (table.on_ground[row] != 0) {
        skips.Skip(line, SkipReason::kNotANumber, table.on_ground_column, "not a boolean");
        continue;
      }
    }
    FeedPart part;
    part.line = line;
    if (table.aircraft != nullptr) {
      const int32_t name = table.aircraft[row];
      if (name < 0 || static_cast<size_t>(name) >= table.aircraft_names.size()) {
        skips.Skip(line, SkipReason::kMissingValue, table.aircraft_column, "empty");
        continue;
      }
      part.aircraft = aircraft.id_of_name[static_cast<size_t>(name)];
      if (part.aircraft < 0) {
        skips.Skip(line, SkipReason::kNotANumber, table.aircraft_column,
                   "not a 24-bit hex address");
        continue;
      }
    }
    if (!skips.Number(line, *c.time, row, &part.t_s)) continue;
    if (table.callsign != nullptr && table.callsign[row] >= 0) {
      const auto name = static_cast<size_t>(table.callsign[row]);
      if (name >= callsigns.size() || !callsign_ok[name]) {
        skips.Skip(line, SkipReason::kNotANumber, table.callsign_column, kNotACallsign);
        continue;
      }
      part.callsign = callsigns[name];
    }
    part.has_position = true;
    part.has_velocity = true;
    if (merge) {
      part.has_position = !std::isnan(c.lat->values[row]) || !std::isnan(c.lon->values[row]);
      part.has_velocity = !std::isnan(c.velocity->values[row]) ||
                          !std::isnan(c.heading->values[row]) ||
                          !std::isnan(c.vertrate->values[row]);
      if (!part.has_position && !part.has_velocity) {
        ++feed.ignored_records;
        // An identification row: its callsign still becomes the aircraft's.
        if (!part.callsign.empty()) parts.push_back(part);
        continue;
      }
    }
    if (part.has_position &&
        (!skips.NumberInRange(line, *c.lat, row, -kMaxAbsLatitudeDeg, kMaxAbsLatitudeDeg, "deg",
                              &part.lat_deg) ||
         !skips.NumberInRange(line, *c.lon, row, -kMaxAbsLongitudeDeg, kMaxAbsLongitudeDeg,
                              "deg", &part.lon_deg))) {
      continue;
    }
    bool velocity_unavailable = false;  // counted when the row is kept
    if (part.has_velocity && (!merge || part.has_position)) {
      // A row with a position keeps it without the velocity values it lacks, missing or out
      // of range (opensky_reader.cc); with merging, a velocity part left with none is none.
      const OptionalField speed = skips.OptionalInRange(line, *c.velocity, row, kMinSpeedMps,
                                                        kMaxSpeedMps, &part.speed_mps);
      const OptionalField track = skips.OptionalInRange(line, *c.heading, row, kMinTrackDeg,
                                                        kMaxTrackDeg, &part.track_deg);
      const OptionalField vrate = skips.OptionalInRange(line, *c.vertrate, row,
                                                        -kMaxAbsVerticalRateMps,
                                                        kMaxAbsVerticalRateMps, &part.vrate_mps);
      const RowVelocity velocity =
          CombineRowVelocity(speed, track, vrate, &part.speed_mps, &part.track_deg);
      if (velocity.corrupt) continue;
      velocity_unavailable = velocity.unavailable;
      if (merge && std::isnan(part.speed_mps) && std::isnan(part.vrate_mps)) {
        // The position merges as a row without velocity (the merger counts it if none comes).
        part.has_velocity = false;
        velocity_unavailable = false;
      }
    } else if (part.has_velocity &&
        (!skips.NumberInRange(line, *c.velocity, row, kMinSpeedMps, kMaxSpeedMps, "m/s",
                              &part.speed_mps) ||
         !skips.NumberInRange(line, *c.heading, row, kMinTrackDeg, kMaxTrackDeg, "deg",
                              &part.track_deg) ||
         !skips.NumberInRange(line, *c.vertrate, row, -kMaxAbsVerticalRateMps,
                              kMaxAbsVerticalRateMps, "m/s", &part.vrate_mps))) {
      continue;
    }
    if (part.has_position) {
      // opensky_reader.cc's choice of altitude, row by row.
      const bool use_geo = c.geo != nullptr &&
                           (options.altitude == AltitudeSource::kGeometric || c.baro == nullptr ||
                            !std::isnan(c.geo->values[row]));
      const IngestColumn& altitude = use_geo ? *c.geo : *c.baro;
      if (options.altitude != AltitudeSource::kGeometricElseBarometric &&
          std::isnan(altitude.values[row])) {
        ++feed.altitude_unavailable;  // and skipped as a missing value
      }
      if (!skips.NumberInRange(line, altitude, row, kMinAltitudeM, kMaxAltitudeM, "m",
                               &part.alt_m)) {
        continue;
      }
      if (!use_geo && options.altitude == AltitudeSource::kGeometricElseBarometric) {
        ++feed.altitude_fallbacks;
      }
    } else {
      ++feed.velocity_records;
    }
    if (velocity_unavailable) ++feed.velocity_unavailable;
    parts.push_back(part);
  }

  // Per aircraft in time order; rows of one aircraft at one time in table order.
  std::vector<uint32_t> order(parts.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    const FeedPart& pa = parts[a];
    const FeedPart& pb = parts[b];
    if (pa.aircraft != pb.aircraft) return pa.aircraft < pb.aircraft;
    return pa.t_s < pb.t_s;
  });

  // A table's rows carry no arrival order (they are sorted per aircraft above): no feed clock.
  FeedSegmenter segmenter(feed_options, &feed, nullptr, FeedSegmenter::Order::kNotArrival);
  // A row with both is a velocity, then a position (as an SBS-1 feed sends MSG,4 then MSG,3):
  // the one merge rule of core/io/position_velocity_merger.h.
  SegmenterSink sink(&segmenter);
  PositionVelocityMerger merger(options.max_velocity_age_s, &feed, &sink);
  for (size_t k = 0; k < order.size(); ++k) {
    const FeedPart& part = parts[order[k]];
    const std::string& icao24 = aircraft.icao24[static_cast<size_t>(part.aircraft)];
    if (!part.callsign.empty()) merger.Identification(icao24, part.t_s, part.callsign);
    if (part.has_velocity) {
      merger.Velocity(icao24, {part.t_s, part.speed_mps, part.track_deg, part.vrate_mps});
    }
    if (part.has_position) {
      AdsbMessage m;
      m.source_line = part.line;
      m.t_s = part.t_s;
      m.lat_deg = part.lat_deg;
      m.lon_deg = part.lon_deg;
      m.alt_m = part.alt_m;
      merger.Position(icao24, m);
    }
  }
  merger.Finish();
  std::vector<Flight> flights = segmenter.Finish();
  for (Flight& flight : flights) flight.unix_time = true;  // a feed table's time: UNIX s
  if (flights.empty()) {
    throw InputError(table.source, 0, "", feed.NothingUsable("no usable rows"));
  }

  IngestedTable out;
  AddFlights(flights, options.load, &out.loaded);
  out.loaded.report = FeedReadReport(feed, options.altitude);
  out.loaded.multi_aircraft = table.aircraft != nullptr;
  IngestCounts& counts = out.counts;
  counts.rows = feed.rows_read;
  counts.used = feed.messages_used;
  counts.velocity_rows = feed.velocity_records;
  AddSkipCategories(skips, &counts);
  AddFeedDropped(out.loaded.report, &counts);
  return out;
}

// flight_csv.cc's RowParser on values: the first failure of a row is its error.
class ValueRow {
 public:
  explicit ValueRow(size_t row) : row_(row) {}

  double Required(const IngestColumn& column) {
    if (failed()) return kNaN;
    const double value = column.values[row_];
    if (std::isnan(value)) {
      Fail(column, SkipReason::kMissingValue, "empty");
    } else if (!std::isfinite(value)) {
      Fail(column, SkipReason::kNotFinite, "not finite");
    }
    return value;
  }
  double Optional(const IngestColumn* column) const {
    if (column == nullptr) return kNaN;
    const double value = column->values[row_];
    return std::isfinite(value) ? value : kNaN;
  }
  void Check(bool ok, const IngestColumn& column, const char* why) {
    if (!ok) Fail(column, SkipReason::kOutOfRange, why);
  }
  bool failed() const { return !error_.empty(); }
  // Skips (or under strict throws for) the row when it failed.
  bool Reject(int line, RowSkips* skips) const {
    if (!failed()) return false;
    skips->Skip(line, reason_, field_, error_);
    return true;
  }

 private:
  void Fail(const IngestColumn& column, SkipReason reason, const char* why) {
    if (failed()) return;
    field_ = column.name;
    error_ = why;
    reason_ = reason;
  }
  size_t row_;
  std::string field_, error_;
  SkipReason reason_ = SkipReason::kNotANumber;
};

// Stable sort by time, then flight_csv.cc's KeepRows rule: a time that does not advance is
// a duplicate (the sort leaves nothing out of order).
template <class Rows>
void SortAndKeepAdvancing(Rows* rows, ReadReport* report) {
  std::stable_sort(rows->begin(), rows->end(),
                   [](const auto& a, const auto& b) { return a.t_s < b.t_s; });
  size_t kept = 0;
  for (size_t i = 0; i < rows->size(); ++i) {
    if (kept > 0 && !((*rows)[i].t_s > (*rows)[kept - 1].t_s)) {
      ++report->duplicates;
      continue;
    }
    if (kept != i) (*rows)[kept] = (*rows)[i];
    ++kept;
  }
  rows->resize(kept);
}

[[noreturn]] void ThrowNoUsableRow(const std::string& source, const ReadReport& report) {
  throw InputError(source, 0, "", "no usable row (" + std::to_string(report.rows_read) +
                                      " data rows, " + std::to_string(report.rows_skipped) +
                                      " skipped)");
}

void CountCsvRows(const RowSkips& skips, const ReadReport& report, IngestCounts* counts) {
  counts->rows = report.rows_read;
  counts->used = report.rows_used;
  AddSkipCategories(skips, counts);
  AddDropped(counts, "duplicate time", report.duplicates);
}

IngestedTable IngestFlight(const IngestTable& table, const IngestOptions& options) {
  const char* const missing = "missing required column";
  const IngestColumn& t = Require(table, "t_s", missing);
  const IngestColumn& lon = Require(table, "lon_deg", missing);
  const IngestColumn& lat = Require(table, "lat_deg", missing);
  const IngestColumn& alt = Require(table, "alt_m", missing);
  const IngestColumn& speed = Require(table, "speed_mps", missing);
  const IngestColumn& heading = Require(table, "heading_deg", missing);
  const IngestColumn* pitch = Find(table, "pitch_deg");
  const IngestColumn* vrate = Find(table, "vrate_mps");
  if (pitch == nullptr && vrate == nullptr) {
    throw InputError(table.source, 0, "pitch_deg",
                     "missing required column (or vrate_mps for ground speed + vertical rate)");
  }
  const IngestColumn* true_lon = Find(table, "true_lon_deg");
  const IngestColumn* true_lat = Find(table, "true_lat_deg");
  const IngestColumn* true_alt = Find(table, "true_alt_m");
  const IngestColumn* true_speed = Find(table, "true_speed_mps");
  const IngestColumn* true_heading = Find(table, "true_heading_deg");
  const IngestColumn* true_pitch = Find(table, "true_pitch_deg");
  const IngestColumn* sigma_h = Find(table, "noise_sigma_h_m");
  const IngestColumn* sigma_v = Find(table, "noise_sigma_v_m");
  const IngestColumn* sigma_vel = Find(table, "noise_sigma_vel_mps");

  ReadReport report;
  RowSkips skips(table.source, options.load.csv.strict, true, nullptr, &report);
  Flight flight;
  flight.source = table.source;
  flight.velocity_form =
      pitch != nullptr ? VelocityForm::kSpeedHeadingPitch : VelocityForm::kGroundSpeedTrackVrate;
  auto& messages = flight.messages;
  messages.reserve(table.rows);
  for (size_t row = 0; row < table.rows; ++row) {
    const int line = static_cast<int>(row) + 1;
    ++report.rows_read;
    ValueRow v(row);
    AdsbMessage m;
    m.source_line = line;
    m.t_s = v.Required(t);
    m.lon_deg = v.Required(lon);
    m.lat_deg = v.Required(lat);
    m.alt_m = v.Required(alt);
    m.speed_mps = v.Required(speed);
    m.heading_deg = v.Required(heading);
    if (pitch != nullptr) {
      m.pitch_deg = v.Required(*pitch);
    } else {
      m.vrate_mps = v.Required(*vrate);
    }
    v.Check(std::fabs(m.lat_deg) <= 90.0, lat, "latitude outside [-90, 90]");
    v.Check(std::fabs(m.lon_deg) <= 180.0, lon, "longitude outside [-180, 180]");
    v.Check(m.alt_m >= AdsbLimits::kMinAltM && m.alt_m <= AdsbLimits::kMaxAltM, alt,
            "altitude outside [-500, 25000] m");
    v.Check(m.speed_mps >= 0.0 && m.speed_mps <= AdsbLimits::kMaxSpeedMps, speed,
            "speed outside [0, 600] m/s");
    if (pitch != nullptr) {
      v.Check(std::fabs(m.pitch_deg) <= 90.0, *pitch, "pitch outside [-90, 90]");
    } else {
      v.Check(std::fabs(m.vrate_mps) <= AdsbLimits::kMaxSpeedMps, *vrate,
              "vertical rate outside [-600, 600] m/s");
    }
    if (v.Reject(line, &skips)) continue;
    m.true_lon_deg = v.Optional(true_lon);
    m.true_lat_deg = v.Optional(true_lat);
    m.true_alt_m = v.Optional(true_alt);
    m.has_truth = IsScorableGeodeticTruth(m.true_lon_deg, m.true_lat_deg, m.true_alt_m);
    m.true_speed_mps = v.Optional(true_speed);
    m.true_heading_deg = v.Optional(true_heading);
    m.true_pitch_deg = v.Optional(true_pitch);
    m.noise_sigma_h_m = v.Optional(sigma_h);
    m.noise_sigma_v_m = v.Optional(sigma_v);
    m.noise_sigma_vel_mps = v.Optional(sigma_vel);
    m.has_noise_sigma =
        m.noise_sigma_h_m > 0.0 && m.noise_sigma_v_m > 0.0 && m.noise_sigma_vel_mps > 0.0;
    messages.push_back(m);
  }
  SortAndKeepAdvancing(&messages, &report);
  report.rows_used = static_cast<int>(messages.size());
  if (messages.empty()) ThrowNoUsableRow(table.source, report);
  if (table.aircraft != nullptr) {  // the flight's icao24: its first kept row's
    const int32_t name = table.aircraft[messages.front().source_line - 1];
    if (name >= 0 && static_cast<size_t>(name) < table.aircraft_names.size()) {
      flight.icao24 = std::string(TrimSpaces(table.aircraft_names[static_cast<size_t>(name)]));
    }
  }

  IngestedTable out;
  std::vector<Flight> flights;
  flights.push_back(std::move(flight));
  AddFlights(flights, options.load, &out.loaded);
  out.loaded.report = report;
  CountCsvRows(skips, report, &out.counts);
  return out;
}

IngestedTable IngestCartesian(const IngestTable& table, const IngestOptions& options) {
  const char* const missing = "missing required column";
  static const char* kObs[] = {"x", "y", "z", "vx", "vy", "vz"};
  static const char* kTruth[] = {"tx", "ty", "tz", "tvx", "tvy", "tvz"};
  const IngestColumn& t = Require(table, "t", missing);
  const IngestColumn* obs[6];
  const IngestColumn* truth[6];
  for (int j = 0; j < 6; ++j) {
    obs[j] = &Require(table, kObs[j], missing);
    truth[j] = Find(table, kTruth[j]);
  }
  const bool truth_position = truth[0] != nullptr && truth[1] != nullptr && truth[2] != nullptr;

  ReadReport report;
  RowSkips skips(table.source, options.load.csv.strict, true, nullptr, &report);
  CartesianTrack track;
  track.source = table.source;
  auto& samples = track.samples;
  samples.reserve(table.rows);
  for (size_t row = 0; row < table.rows; ++row) {
    const int line = static_cast<int>(row) + 1;
    ++report.rows_read;
    ValueRow v(row);
    CartesianSample s;
    s.source_line = line;
    s.t_s = v.Required(t);
    for (int j = 0; j < 6; ++j) s.obs(j) = v.Required(*obs[j]);
    if (!v.failed()) {
      for (int j = 0; j < 3; ++j) {
        v.Check(std::fabs(s.obs(j)) < 1e7, *obs[j], "position beyond 10000 km");
        v.Check(std::fabs(s.obs(3 + j)) <= AdsbLimits::kMaxSpeedMps, *obs[3 + j],
                "velocity component beyond 600 m/s");
      }
    }
    if (v.Reject(line, &skips)) continue;
    if (truth_position) {
      double value[6];
      for (int j = 0; j < 6; ++j) {
        value[j] = truth[j] != nullptr ? v.Optional(truth[j]) : 0.0;
        s.truth(j) = std::fabs(value[j]) < AdsbLimits::kMaxCartesianM ? value[j] : 0.0;
      }
      s.has_truth = IsScorableCartesianTruth(value[0], value[1], value[2]);
    }
    samples.push_back(s);
  }
  SortAndKeepAdvancing(&samples, &report);
  report.rows_used = static_cast<int>(samples.size());
  if (samples.empty()) ThrowNoUsableRow(table.source, report);

  IngestedTable out;
  out.loaded.tracks.push_back(std::move(track));
  out.loaded.grids.emplace_back();
  out.loaded.report = report;
  CountCsvRows(skips, report, &out.counts);
  return out;
}

}  // namespace

void ValidateIngestOptions(const IngestOptions& options) {
  ValidateFeedReadOptions(FeedReadOptionsFor(options.load));
  if (!(std::isfinite(options.max_velocity_age_s) && options.max_velocity_age_s > 0.0)) {
    throw UsageError("max_velocity_age_s must be a positive number of seconds");
  }
}

IngestedTable IngestColumns(const IngestTable& table, const IngestOptions& options) {
  ValidateIngestOptions(options);
  // Rows are numbered by int (source_line), 1-based.
  if (table.rows >= static_cast<size_t>(INT_MAX)) {
    throw InputError(table.source, 0, "", "more than 2^31 - 2 rows");
  }
  switch (table.layout) {
    case IngestLayout::kFeed: return IngestFeed(table, options);
    case IngestLayout::kFlight: return IngestFlight(table, options);
    case IngestLayout::kCartesian: return IngestCartesian(table, options);
  }
  throw UsageError("unknown table layout");
}

namespace {

void SplitFields(std::string_view line, std::vector<std::string_view>* fields) {
  fields->clear();
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      fields->push_back(line.substr(start));
      return;
    }
    fields->push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
}

[[noreturn]] void BadEstimateCsv(size_t line, const std::string& what) {
  throw std::runtime_error("estimate CSV line " + std::to_string(line) + ": " + what);
}

}  // namespace

bool IsEstimateTextColumn(std::string_view name) {
  return name == "callsign" || name == "time_utc";
}

EstimateColumnsData ReadEstimateColumns(const std::string& csv) {
  EstimateColumnsData out;
  const std::string_view text(csv);
  const size_t header_end = text.find('\n');
  if (header_end == std::string_view::npos) BadEstimateCsv(1, "no header");
  std::vector<std::string_view> fields;
  SplitFields(text.substr(0, header_end), &fields);
  const size_t n = fields.size();
  int icao24 = -1, segment = -1;
  for (size_t j = 0; j < n; ++j) {
    out.header.emplace_back(fields[j]);
    if (fields[j] == "icao24") icao24 = static_cast<int>(j);
    if (fields[j] == "segment") segment = static_cast<int>(j);
  }
  // Where each row starts, then the rows parsed in two halves.
  std::vector<size_t> starts;
  for (size_t at = header_end + 1; at < text.size();) {
    starts.push_back(at);
    const size_t end = text.find('\n', at);
    at = end == std::string_view::npos ? text.size() : end + 1;
  }
  const size_t rows = starts.size();
  out.rows = rows;
  out.numbers.resize(n);
  out.texts.resize(n);
  for (size_t j = 0; j < n; ++j) {
    if (IsEstimateTextColumn(out.header[j])) {
      out.texts[j].resize(rows);
    } else if (static_cast<int>(j) != icao24 && static_cast<int>(j) != segment) {
      out.numbers[j].resize(rows);
    }
  }
  if (segment >= 0) out.segment.resize(rows);
  std::vector<std::string_view> addresses(icao24 >= 0 ? rows : 0);
  ForTwoHalves(rows, kTwoHalvesFrom, [&](size_t begin, size_t end, int) {
    std::vector<std::string_view> row_fields;
    for (size_t r = begin; r < end; ++r) {
      const size_t line = r + 2;
      const size_t stop = r + 1 < rows ? starts[r + 1] - 1 : text.size();
      std::string_view row = text.substr(starts[r], stop - starts[r]);
      if (!row.empty() && row.back() == '\n') row.remove_suffix(1);
      SplitFields(row, &row_fields);
      if (row_fields.size() != n) {
        BadEstimateCsv(line, std::to_string(row_fields.size()) + " fields, the header has " +
                                 std::to_string(n));
      }
      for (size_t j = 0; j < n; ++j) {
        const std::string_view field = row_fields[j];
        if (static_cast<int>(j) == icao24) {
          addresses[r] = field;
        } else if (static_cast<int>(j) == segment) {
          int64_t value = 0;
          const auto [at, error] = std::from_chars(field.data(), field.data() + field.size(), value);
          if (error != std::errc() || at != field.data() + field.size()) {
            BadEstimateCsv(line, "segment '" + std::string(field) + "' is not an integer");
          }
          out.segment[r] = value;
        } else if (!out.texts[j].empty()) {
          out.texts[j][r] = std::string(field);
        } else {
          double value = kNaN;
          if (!field.empty()) {
            const auto [at, error] =
                std::from_chars(field.data(), field.data() + field.size(), value);
            if (error != std::errc() || at != field.data() + field.size()) {
              BadEstimateCsv(line, out.header[j] + " '" + std::string(field) +
                                       "' is not a number");
            }
          }
          out.numbers[j][r] = value;
        }
      }
    }
  });
  if (icao24 >= 0) {
    out.icao24.reserve(rows);
    std::unordered_map<std::string_view, int32_t> ids;
    for (const std::string_view address : addresses) {
      const auto [it, inserted] = ids.try_emplace(address, static_cast<int32_t>(out.names.size()));
      if (inserted) out.names.emplace_back(address);
      out.icao24.push_back(it->second);
    }
  }
  return out;
}

void AddFeedDropped(const ReadReport& report, IngestCounts* counts) {
  AddDropped(counts, "on ground", report.on_ground);
  AddDropped(counts, "no position or velocity", report.ignored_records);
  AddDropped(counts, "undecoded", report.undecoded_messages);
  AddDropped(counts, "position without velocity", report.positions_without_velocity);
  AddDropped(counts, "duplicate time", report.duplicates);
  AddDropped(counts, "out of order", report.out_of_order);
  AddDropped(counts, "off its aircraft's clock", report.clock_outliers);
  AddDropped(counts, kShortSegment, report.messages_in_short_segments);
}

}  // namespace adsbtrack
