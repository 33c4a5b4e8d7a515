// The rows `plot --estimates` draws, read from an estimate CSV (core/io/estimate_csv.h) per
// aircraft: every segment of one icao24 together (a file without icao24 is one aircraft,
// named "track"; one without segment has segment 0 on every row).
//
// Columns are found by name: t_s, x_m, y_m, z_m required; icao24, segment, callsign and the
// numeric kEstimateFigureColumns optional. Extra columns (time_utc, ...) are ignored.
//
// Selection: `selection` is "" (every row), an icao24 (its every segment) or
// "ICAO24:SEGMENT" ("track", "track:1" without icao24). Of the aircraft with selected rows,
// the `max_aircraft` with the most selected rows are drawn (ties: the one whose first row
// comes first), longest first; the others are counted, and the longest kMaxNamedLeftOut of
// them reported with their row counts. Only the drawn aircraft are parsed: a first pass
// reads each row's icao24 and segment (checked on every row) to count the rows, a second
// parses the drawn aircraft's rows (a bad number of an aircraft not drawn is not looked at;
// the file must be a regular file, read twice). Memory beyond the drawn rows is one key per
// aircraft.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace adsbtrack {
namespace plots {

// The numeric columns read when present.
extern const char* const kEstimateFigureColumns[26];

// One drawn aircraft: its selected rows ordered by segment (file order inside a segment).
struct AircraftRows {
  std::string icao24;                                  // "" without an icao24 column
  size_t counted_rows = 0;                             // by the first pass
  int first_line = 0;                                  // its first row's line
  std::map<std::string, std::vector<double>> columns;  // the present kEstimateFigureColumns
  std::vector<long> segment;                           // per row
  std::vector<int> lines;                              // the file line of each row
  std::vector<std::string> callsigns;  // distinct non-empty `callsign`s, first seen first

  const std::vector<double>& Column(const std::string& name) const;
  bool Has(const std::string& name) const { return columns.count(name) > 0; }
  size_t rows() const { return lines.size(); }
  // [begin, end) row ranges of one segment each, in order.
  std::vector<std::pair<size_t, size_t>> SegmentRanges() const;
};

struct LeftOutAircraft {
  std::string icao24;
  size_t rows = 0;
};

inline constexpr size_t kMaxNamedLeftOut = 1000;

// The aircraft the cap left out: how many, and the longest of them by name.
struct LeftOutReport {
  std::vector<LeftOutAircraft> named;  // longest first, at most kMaxNamedLeftOut
  size_t count = 0;
};

struct AircraftChoice {
  std::vector<AircraftRows> drawn;  // longest first, rows not yet read
  LeftOutReport left_out;
};

// The first pass. Throws InputError for a missing required column, no data rows, a bad
// segment or empty icao24 on any row, a selection matching no row, or a drawn icao24 too
// long to name a file.
AircraftChoice ChooseAircraft(const std::string& path, const std::string& selection,
                              int max_aircraft);

// The second pass: fills the rows of `drawn`.
void ReadAircraftRows(const std::string& path, const std::string& selection,
                      std::vector<AircraftRows>* drawn);

// Whether a row of (icao24, segment) is in `selection`.
bool SelectedRow(const std::string& icao24, long segment, const std::string& selection);

// The file prefix of an aircraft's figures: its icao24 with [0-9A-Za-z_] kept and any other
// byte as ~XX (core/io/file_names.h EscapeNameBytes), "track" without icao24; with a
// selection of one segment, "<prefix>-<segment>".
std::string AircraftFilePrefix(const std::string& icao24, const std::string& selection);

}  // namespace plots
}  // namespace adsbtrack
