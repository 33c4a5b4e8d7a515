#include "core/io/flight_csv.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/errors.h"
#include "core/io/csv_table.h"
#include "core/io/input_file.h"
#include "core/two_halves.h"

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
  const size_t expected = table.header().size();
  if (record.fields.size() == expected) return std::nullopt;
  return RowError{record.line, "",
                  (record.fields.size() < expected ? "too few fields (" : "too many fields (") +
                      std::to_string(record.fields.size()) + " of " +
                      std::to_string(expected) + ")"};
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

}  // namespace

Flight ReadFlightCsv(std::istream& in, const std::string& path, const CsvReadOptions& options,
                     ReadReport* report) {
  *report = ReadReport();
  const auto table = std::make_unique<CsvTable>(in, path);
  Flight flight;
  flight.source = path;
  const int t_col = RequireColumn(*table, "t_s");
  const int lon_col = RequireColumn(*table, "lon_deg");
  const int lat_col = RequireColumn(*table, "lat_deg");
  const int alt_col = RequireColumn(*table, "alt_m");
  const int speed_col = RequireColumn(*table, "speed_mps");
  const int heading_col = RequireColumn(*table, "heading_deg");
  const int pitch_col = table->Column("pitch_deg");
  const int vrate_col = table->Column("vrate_mps");
  if (pitch_col < 0 && vrate_col < 0) {
    throw InputError(path, table->header_line(), "pitch_deg",
                     "missing required column (or vrate_mps for ground speed + vertical rate)");
  }
  flight.velocity_form =
      pitch_col >= 0 ? VelocityForm::kSpeedHeadingPitch : VelocityForm::kGroundSpeedTrackVrate;
  const int true_lon_col = table->Column("true_lon_deg");
  const int true_lat_col = table->Column("true_lat_deg");
  const int true_alt_col = table->Column("true_alt_m");
  const int true_speed_col = table->Column("true_speed_mps");
  const int true_heading_col = table->Column("true_heading_deg");
  const int true_pitch_col = table->Column("true_pitch_deg");
  const int sigma_h_col = table->Column("noise_sigma_h_m");
  const int sigma_v_col = table->Column("noise_sigma_v_m");
  const int sigma_vel_col = table->Column("noise_sigma_vel_mps");
  const int icao_col = table->Column("icao24");

  const CsvLines lines = table->ReadRemainingLines();
  flight.messages.resize(lines.size());
  const auto errors = ParseRows(lines, [&](size_t i, const CsvRecord& record)
                                           -> std::optional<RowError> {
    if (auto error = FieldCountError(*table, record)) return error;
    RowParser row(*table, record);
    AdsbMessage& m = flight.messages[i];
    m.source_line = record.line;
    m.t_s = row.Required(t_col);
    m.lon_deg = row.Required(lon_col);
    m.lat_deg = row.Required(lat_col);
    m.alt_m = row.Required(alt_col);
    m.speed_mps = row.Required(speed_col);
    m.heading_deg = row.Required(heading_col);
    if (pitch_col >= 0) {
      m.pitch_deg = row.Required(pitch_col);
    } else {
      m.vrate_mps = row.Required(vrate_col);
    }
    row.Check(std::fabs(m.lat_deg) <= 90.0, lat_col, "latitude outside [-90, 90]");
    row.Check(std::fabs(m.lon_deg) <= 180.0, lon_col, "longitude outside [-180, 180]");
    row.Check(m.alt_m >= AdsbLimits::kMinAltM && m.alt_m <= AdsbLimits::kMaxAltM, alt_col,
              "altitude outside [-500, 25000] m");
    row.Check(m.speed_mps >= 0.0 && m.speed_mps <= AdsbLimits::kMaxSpeedMps, speed_col,
              "speed outside [0, 600] m/s");
    if (pitch_col >= 0) {
      row.Check(std::fabs(m.pitch_deg) <= 90.0, pitch_col, "pitch outside [-90, 90]");
    } else {
      row.Check(std::fabs(m.vrate_mps) <= AdsbLimits::kMaxSpeedMps, vrate_col,
                "vertical rate outside [-600, 600] m/s");
    }
    if (row.failed()) return RowError{record.line, row.error_field(), row.error()};
    m.true_lon_deg = row.Optional(true_lon_col);
    m.true_lat_deg = row.Optional(true_lat_col);
    m.true_alt_m = row.Optional(true_alt_col);
    m.has_truth = std::isfinite(m.true_lon_deg) && std::isfinite(m.true_lat_deg) &&
                  std::isfinite(m.true_alt_m) && std::fabs(m.true_lat_deg) <= 90.0 &&
                  std::fabs(m.true_lon_deg) <= 180.0;
    m.true_speed_mps = row.Optional(true_speed_col);
    m.true_heading_deg = row.Optional(true_heading_col);
    m.true_pitch_deg = row.Optional(true_pitch_col);
    m.noise_sigma_h_m = row.Optional(sigma_h_col);
    m.noise_sigma_v_m = row.Optional(sigma_v_col);
    m.noise_sigma_vel_mps = row.Optional(sigma_vel_col);
    m.has_noise_sigma = m.noise_sigma_h_m > 0.0 && m.noise_sigma_v_m > 0.0 &&
                        m.noise_sigma_vel_mps > 0.0;
    return std::nullopt;
  });
  const size_t first_kept = KeepRows(*table, options, errors, &flight.messages, report);
  if (icao_col >= 0 && first_kept < lines.size()) {  // the flight's icao24: its first row's
    CsvRecord record;
    std::string scratch;
    lines.Record(first_kept, &record, &scratch);
    flight.icao24 = std::string(TrimSpaces(record.fields[static_cast<size_t>(icao_col)]));
  }
  report->rows_used = static_cast<int>(flight.messages.size());
  report->LogSummary(path);
  if (flight.messages.empty()) {
    throw InputError(path, 0, "", "no usable row (" + std::to_string(report->rows_read) +
                                      " data rows, " + std::to_string(report->rows_skipped) +
                                      " skipped)");
  }
  return flight;
}

CartesianTrack ReadCartesianCsv(std::istream& in, const std::string& path,
                                const CsvReadOptions& options, ReadReport* report) {
  *report = ReadReport();
  const auto table = std::make_unique<CsvTable>(in, path);
  CartesianTrack track;
  track.source = path;
  static const char* kObsColumns[] = {"x", "y", "z", "vx", "vy", "vz"};
  static const char* kTruthColumns[] = {"tx", "ty", "tz", "tvx", "tvy", "tvz"};
  const int t_col = RequireColumn(*table, "t");
  int obs_cols[6];
  int truth_cols[6];
  for (int i = 0; i < 6; ++i) {
    obs_cols[i] = RequireColumn(*table, kObsColumns[i]);
    truth_cols[i] = table->Column(kTruthColumns[i]);
  }
  const bool truth_position = truth_cols[0] >= 0 && truth_cols[1] >= 0 && truth_cols[2] >= 0;
  const CsvLines lines = table->ReadRemainingLines();
  track.samples.resize(lines.size());
  const auto errors = ParseRows(lines, [&](size_t i, const CsvRecord& record)
                                           -> std::optional<RowError> {
    if (auto error = FieldCountError(*table, record)) return error;
    RowParser row(*table, record);
    CartesianSample& s = track.samples[i];
    s.source_line = record.line;
    s.t_s = row.Required(t_col);
    for (int j = 0; j < 6; ++j) s.obs(j) = row.Required(obs_cols[j]);
    if (!row.failed()) {
      for (int j = 0; j < 3; ++j) {
        row.Check(std::fabs(s.obs(j)) < 1e7, obs_cols[j], "position beyond 10000 km");
        row.Check(std::fabs(s.obs(3 + j)) <= AdsbLimits::kMaxSpeedMps, obs_cols[3 + j],
                  "velocity component beyond 600 m/s");
      }
    }
    if (row.failed()) return RowError{record.line, row.error_field(), row.error()};
    if (truth_position) {
      bool finite = true;
      for (int j = 0; j < 6; ++j) {
        const double value = truth_cols[j] >= 0 ? row.Optional(truth_cols[j]) : 0.0;
        s.truth(j) = std::isfinite(value) ? value : 0.0;
        if (j < 3 && !std::isfinite(value)) finite = false;
      }
      s.has_truth = finite;
    }
    return std::nullopt;
  });
  KeepRows(*table, options, errors, &track.samples, report);
  report->rows_used = static_cast<int>(track.samples.size());
  report->LogSummary(path);
  if (track.samples.empty()) {
    throw InputError(path, 0, "", "no usable row (" + std::to_string(report->rows_read) +
                                      " data rows, " + std::to_string(report->rows_skipped) +
                                      " skipped)");
  }
  return track;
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
