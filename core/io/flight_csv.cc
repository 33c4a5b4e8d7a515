#include "core/io/flight_csv.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/util/errors.h"
#include "core/io/csv_table.h"
#include "core/io/input_file.h"
#include "core/util/two_halves.h"

namespace adsbtrack {
namespace {

// One row's fields by column, with the file and line for messages.
class RowParser {
 public:
  RowParser(const CsvTable& table, const CsvRecord& record) : table_(table), record_(record) {}

  // Value of a required column; sets error_ on failure.
  double Required(int column) {
    if (column < 0 || !error_.empty()) return kNaN;
    std::string why;
    const auto value = ParseFiniteDouble(record_.fields[static_cast<size_t>(column)], &why);
    if (!value) {
      error_field_ = table_.header()[static_cast<size_t>(column)];
      error_ = why;
      return kNaN;
    }
    return *value;
  }
  // Value of an optional column: NaN when the column is absent or the field empty/bad.
  double Optional(int column) const {
    if (column < 0) return kNaN;
    std::string why;
    const auto value = ParseFiniteDouble(record_.fields[static_cast<size_t>(column)], &why);
    return value ? *value : kNaN;
  }
  void Check(bool ok, int column, const std::string& why) {
    if (ok || !error_.empty()) return;
    error_field_ = table_.header()[static_cast<size_t>(column)];
    error_ = why;
  }
  bool failed() const { return !error_.empty(); }
  const std::string& error() const { return error_; }
  const std::string& error_field() const { return error_field_; }

 private:
  const CsvTable& table_;
  const CsvRecord& record_;
  std::string error_;
  std::string error_field_;
};

int RequireColumn(const CsvTable& table, const char* name) {
  const int column = table.Column(name);
  if (column < 0) {
    throw InputError(table.name(), table.header_line(), name, "missing required column");
  }
  return column;
}

// Keeps times strictly increasing: true when t_s may follow `last_t_s`.
bool AcceptTime(double t_s, double last_t_s, bool have_last, ReadReport* report) {
  if (!have_last || t_s > last_t_s) return true;
  if (t_s == last_t_s) {
    ++report->duplicates;
  } else {
    ++report->out_of_order;
  }
  return false;
}

// Why a row is bad, found while parsing it (possibly on another thread).
struct RowError {
  int line = 0;
  std::string field;
  std::string reason;
};

// Skips (or, when strict, throws for) a bad row.
void RejectRow(const CsvTable& table, const RowError& error, const CsvReadOptions& options,
               ReadReport* report) {
  if (options.strict) throw InputError(table.name(), error.line, error.field, error.reason);
  report->Skip(table.name(), error.line, error.field, error.reason);
}

std::optional<RowError> FieldCountError(const CsvTable& table, const CsvRecord& record) {
  std::optional<std::string> reason = table.ShapeError(record);
  if (!reason) return std::nullopt;
  return RowError{record.line, "", std::move(*reason)};
}

// Parses every line: parse_row(i, record) fills row i of the caller's array and returns
// its error, if any. Rows are independent, so a long file is parsed in two contiguous
// halves on two threads. Returns the bad rows' indices and errors in file order.
template <class ParseRow>
std::vector<std::pair<size_t, RowError>> ParseRows(const CsvLines& lines,
                                                   const ParseRow& parse_row) {
  std::vector<std::pair<size_t, RowError>> errors[2];  // per half, each in file order
  ForTwoHalves(lines.size(), kTwoHalvesFrom, [&](size_t begin, size_t end, int half) {
    CsvRecord record;
    std::string scratch;
    for (size_t i = begin; i < end; ++i) {
      lines.Record(i, &record, &scratch);
      std::optional<RowError> error = parse_row(i, record);
      if (error) errors[half].emplace_back(i, std::move(*error));
    }
  });
  errors[0].insert(errors[0].end(), std::make_move_iterator(errors[1].begin()),
                   std::make_move_iterator(errors[1].end()));
  return std::move(errors[0]);
}

// The sequential pass over parsed rows, in file order: bad rows skipped (or, when
// strict, the first one thrown), rows that do not advance in time dropped and counted,
// the rest compacted to the front of `rows`. Returns the line index of the first kept
// row (lines.size() when none is).
template <class Rows>
size_t KeepRows(const CsvTable& table, const CsvReadOptions& options,
                const std::vector<std::pair<size_t, RowError>>& errors, Rows* rows,
                ReadReport* report) {
  size_t first_kept = rows->size();
  size_t kept = 0;
  size_t next_error = 0;
  for (size_t i = 0; i < rows->size(); ++i) {
    ++report->rows_read;
    if (next_error < errors.size() && errors[next_error].first == i) {
      RejectRow(table, errors[next_error++].second, options, report);
      continue;
    }
    const double t_s = (*rows)[i].t_s;
    if (!AcceptTime(t_s, kept == 0 ? 0.0 : (*rows)[kept - 1].t_s, kept > 0, report)) continue;
    if (kept == 0) first_kept = i;
    if (kept != i) (*rows)[kept] = (*rows)[i];
    ++kept;
  }
  rows->resize(kept);
  return first_kept;
}

// The flight CSV's columns, found by name in the header (-1: absent).
struct FlightColumns {
  explicit FlightColumns(const CsvTable& table)
      : t(RequireColumn(table, "t_s")),
        lon(RequireColumn(table, "lon_deg")),
        lat(RequireColumn(table, "lat_deg")),
        alt(RequireColumn(table, "alt_m")),
        speed(RequireColumn(table, "speed_mps")),
        heading(RequireColumn(table, "heading_deg")),
        pitch(table.Column("pitch_deg")),
        vrate(table.Column("vrate_mps")),
        true_lon(table.Column("true_lon_deg")),
        true_lat(table.Column("true_lat_deg")),
        true_alt(table.Column("true_alt_m")),
        true_speed(table.Column("true_speed_mps")),
        true_heading(table.Column("true_heading_deg")),
        true_pitch(table.Column("true_pitch_deg")),
        sigma_h(table.Column("noise_sigma_h_m")),
        sigma_v(table.Column("noise_sigma_v_m")),
        sigma_vel(table.Column("noise_sigma_vel_mps")),
        icao(table.Column("icao24")) {
    if (pitch < 0 && vrate < 0) {
      throw InputError(table.name(), table.header_line(), "pitch_deg",
                       "missing required column (or vrate_mps for ground speed + vertical rate)");
    }
  }
  VelocityForm velocity_form() const {
    return pitch >= 0 ? VelocityForm::kSpeedHeadingPitch : VelocityForm::kGroundSpeedTrackVrate;
  }
  int t, lon, lat, alt, speed, heading, pitch, vrate;
  int true_lon, true_lat, true_alt, true_speed, true_heading, true_pitch;
  int sigma_h, sigma_v, sigma_vel, icao;
};

// One flight CSV row into *m (every field set); the row's error, if any.
std::optional<RowError> ParseFlightRow(const CsvTable& table, const FlightColumns& c,
                                       const CsvRecord& record, AdsbMessage* out) {
  if (auto error = FieldCountError(table, record)) return error;
  RowParser row(table, record);
  AdsbMessage& m = *out;
  m.source_line = record.line;
  m.t_s = row.Required(c.t);
  m.lon_deg = row.Required(c.lon);
  m.lat_deg = row.Required(c.lat);
  m.alt_m = row.Required(c.alt);
  m.speed_mps = row.Required(c.speed);
  m.heading_deg = row.Required(c.heading);
  if (c.pitch >= 0) {
    m.pitch_deg = row.Required(c.pitch);
  } else {
    m.vrate_mps = row.Required(c.vrate);
  }
  row.Check(std::fabs(m.lat_deg) <= 90.0, c.lat, "latitude outside [-90, 90]");
  row.Check(std::fabs(m.lon_deg) <= 180.0, c.lon, "longitude outside [-180, 180]");
  row.Check(m.alt_m >= AdsbLimits::kMinAltM && m.alt_m <= AdsbLimits::kMaxAltM, c.alt,
            "altitude outside [-500, 25000] m");
  row.Check(m.speed_mps >= 0.0 && m.speed_mps <= AdsbLimits::kMaxSpeedMps, c.speed,
            "speed outside [0, 600] m/s");
  if (c.pitch >= 0) {
    row.Check(std::fabs(m.pitch_deg) <= 90.0, c.pitch, "pitch outside [-90, 90]");
  } else {
    row.Check(std::fabs(m.vrate_mps) <= AdsbLimits::kMaxSpeedMps, c.vrate,
              "vertical rate outside [-600, 600] m/s");
  }
  if (row.failed()) return RowError{record.line, row.error_field(), row.error()};
  m.true_lon_deg = row.Optional(c.true_lon);
  m.true_lat_deg = row.Optional(c.true_lat);
  m.true_alt_m = row.Optional(c.true_alt);
  m.has_truth = IsScorableGeodeticTruth(m.true_lon_deg, m.true_lat_deg, m.true_alt_m);
  m.true_speed_mps = row.Optional(c.true_speed);
  m.true_heading_deg = row.Optional(c.true_heading);
  m.true_pitch_deg = row.Optional(c.true_pitch);
  m.noise_sigma_h_m = row.Optional(c.sigma_h);
  m.noise_sigma_v_m = row.Optional(c.sigma_v);
  m.noise_sigma_vel_mps = row.Optional(c.sigma_vel);
  m.has_noise_sigma =
      m.noise_sigma_h_m > 0.0 && m.noise_sigma_v_m > 0.0 && m.noise_sigma_vel_mps > 0.0;
  return std::nullopt;
}

// The Cartesian CSV's columns.
struct CartesianColumns {
  explicit CartesianColumns(const CsvTable& table) : t(RequireColumn(table, "t")) {
    static const char* kObsColumns[] = {"x", "y", "z", "vx", "vy", "vz"};
    static const char* kTruthColumns[] = {"tx", "ty", "tz", "tvx", "tvy", "tvz"};
    for (int i = 0; i < 6; ++i) {
      obs[i] = RequireColumn(table, kObsColumns[i]);
      truth[i] = table.Column(kTruthColumns[i]);
    }
    truth_position = truth[0] >= 0 && truth[1] >= 0 && truth[2] >= 0;
  }
  int t;
  int obs[6];
  int truth[6];
  bool truth_position;
};

std::optional<RowError> ParseCartesianRow(const CsvTable& table, const CartesianColumns& c,
                                          const CsvRecord& record, CartesianSample* out) {
  if (auto error = FieldCountError(table, record)) return error;
  RowParser row(table, record);
  CartesianSample& s = *out;
  s.source_line = record.line;
  s.t_s = row.Required(c.t);
  for (int j = 0; j < 6; ++j) s.obs(j) = row.Required(c.obs[j]);
  if (!row.failed()) {
    for (int j = 0; j < 3; ++j) {
      row.Check(std::fabs(s.obs(j)) < 1e7, c.obs[j], "position beyond 10000 km");
      row.Check(std::fabs(s.obs(3 + j)) <= AdsbLimits::kMaxSpeedMps, c.obs[3 + j],
                "velocity component beyond 600 m/s");
    }
  }
  if (row.failed()) return RowError{record.line, row.error_field(), row.error()};
  if (c.truth_position) {
    double value[6];
    for (int j = 0; j < 6; ++j) {
      value[j] = c.truth[j] >= 0 ? row.Optional(c.truth[j]) : 0.0;
      // A velocity that is not given, or no velocity, is 0 (the truth's position is scored).
      s.truth(j) = std::fabs(value[j]) < AdsbLimits::kMaxCartesianM ? value[j] : 0.0;
    }
    s.has_truth = IsScorableCartesianTruth(value[0], value[1], value[2]);
  }
  return std::nullopt;
}

// A reader that found no row it could use: the InputError every reader gives.
[[noreturn]] void ThrowNoUsableRow(const std::string& path, const ReadReport& report) {
  throw InputError(path, 0, "", "no usable row (" + std::to_string(report.rows_read) +
                                    " data rows, " + std::to_string(report.rows_skipped) +
                                    " skipped)");
}

}  // namespace

Flight ReadFlightCsv(std::istream& in, const std::string& path, const CsvReadOptions& options,
                     ReadReport* report) {
  *report = ReadReport();
  const auto table = std::make_unique<CsvTable>(in, path);
  Flight flight;
  flight.source = path;
  const FlightColumns columns(*table);
  flight.velocity_form = columns.velocity_form();
  const CsvLines lines = table->ReadRemainingLines();
  flight.messages.resize(lines.size());
  const auto errors = ParseRows(lines, [&](size_t i, const CsvRecord& record) {
    return ParseFlightRow(*table, columns, record, &flight.messages[i]);
  });
  const size_t first_kept = KeepRows(*table, options, errors, &flight.messages, report);
  if (columns.icao >= 0 && first_kept < lines.size()) {  // the flight's icao24: its first row's
    CsvRecord record;
    std::string scratch;
    lines.Record(first_kept, &record, &scratch);
    flight.icao24 = std::string(TrimSpaces(record.fields[static_cast<size_t>(columns.icao)]));
  }
  report->rows_used = static_cast<int>(flight.messages.size());
  report->LogSummary(path);
  if (flight.messages.empty()) ThrowNoUsableRow(path, *report);
  return flight;
}

CartesianTrack ReadCartesianCsv(std::istream& in, const std::string& path,
                                const CsvReadOptions& options, ReadReport* report) {
  *report = ReadReport();
  const auto table = std::make_unique<CsvTable>(in, path);
  CartesianTrack track;
  track.source = path;
  const CartesianColumns columns(*table);
  const CsvLines lines = table->ReadRemainingLines();
  track.samples.resize(lines.size());
  const auto errors = ParseRows(lines, [&](size_t i, const CsvRecord& record) {
    return ParseCartesianRow(*table, columns, record, &track.samples[i]);
  });
  KeepRows(*table, options, errors, &track.samples, report);
  report->rows_used = static_cast<int>(track.samples.size());
  report->LogSummary(path);
  if (track.samples.empty()) ThrowNoUsableRow(path, *report);
  return track;
}

struct CsvTrackStream::State {
  State(std::istream& in, const std::string& path, Kind kind_in, const CsvReadOptions& options_in,
        const GridChoice& grid_choice_in)
      : table(in, path), kind(kind_in), options(options_in), grid_choice(grid_choice_in) {
    if (kind == Kind::kFlight) {
      flight_columns.emplace(table);
    } else {
      cartesian_columns.emplace(table);
    }
  }
  CsvTable table;
  Kind kind;
  CsvReadOptions options;
  GridChoice grid_choice;
  std::optional<FlightColumns> flight_columns;
  std::optional<CartesianColumns> cartesian_columns;
  std::optional<GaussKrugerGrid> grid;
  ReadReport report;
  bool have_last = false;  // the last kept row's time, for AcceptTime across blocks
  double last_t_s = 0.0;
  bool finished = false;
  CsvLines lines;
  CsvRecord record;
  std::string scratch;
};

CsvTrackStream::CsvTrackStream(std::istream& in, const std::string& name, Kind kind,
                               const CsvReadOptions& options, const GridChoice& grid)
    : state_(std::make_unique<State>(in, name, kind, options, grid)) {}

CsvTrackStream::~CsvTrackStream() = default;

const ReadReport& CsvTrackStream::report() const { return state_->report; }

const GaussKrugerGrid* CsvTrackStream::grid() const {
  return state_->grid ? &*state_->grid : nullptr;
}

bool CsvTrackStream::ReadBlock(size_t max_bytes, Samples* samples) {
  State& st = *state_;
  if (st.finished) return false;
  if (!st.table.ReadLines(max_bytes, &st.lines)) {
    st.finished = true;
    st.report.LogSummary(st.table.name());
    if (st.report.rows_used == 0) ThrowNoUsableRow(st.table.name(), st.report);
    return false;
  }
  const std::string& path = st.table.name();
  // At most one sample per line: one allocation per block instead of a doubling per row
  // (each a copy of the block's samples into fresh pages).
  samples->reserve(samples->size() + st.lines.size());
  AdsbMessage message;
  CartesianSample sample;
  // The order of KeepRows: count the row, reject it if bad, drop it if it does not advance.
  for (size_t i = 0; i < st.lines.size(); ++i) {
    st.lines.Record(i, &st.record, &st.scratch);
    ++st.report.rows_read;
    std::optional<RowError> error;
    if (st.kind == Kind::kFlight) {
      message = AdsbMessage();
      error = ParseFlightRow(st.table, *st.flight_columns, st.record, &message);
    } else {
      sample = CartesianSample();
      error = ParseCartesianRow(st.table, *st.cartesian_columns, st.record, &sample);
    }
    if (error) {
      RejectRow(st.table, *error, st.options, &st.report);
      continue;
    }
    const double t_s = st.kind == Kind::kFlight ? message.t_s : sample.t_s;
    if (!AcceptTime(t_s, st.last_t_s, st.have_last, &st.report)) continue;
    st.have_last = true;
    st.last_t_s = t_s;
    ++st.report.rows_used;
    if (st.kind == Kind::kFlight) {
      if (!st.grid) {
        Flight first;
        first.messages.push_back(message);
        st.grid.emplace(MakeGrid(first, st.grid_choice));
      }
      samples->push_back(
          ToCartesianSample(message, *st.grid, st.flight_columns->velocity_form(), path));
    } else {
      samples->push_back(sample);
    }
  }
  return true;
}

Flight ReadFlightCsv(const std::string& path, const CsvReadOptions& options, ReadReport* report) {
  const InputFile input = OpenInputFile(path);
  return ReadFlightCsv(*input.stream, path, options, report);
}

CartesianTrack ReadCartesianCsv(const std::string& path, const CsvReadOptions& options,
                                ReadReport* report) {
  const InputFile input = OpenInputFile(path);
  return ReadCartesianCsv(*input.stream, path, options, report);
}

}  // namespace adsbtrack
