#include "plots/estimate_rows.h"

#include <algorithm>
#include <charconv>
#include <memory>
#include <numeric>
#include <string>
#include <string_view>
#include <unordered_map>

#include "core/io/csv_table.h"
#include "core/io/file_names.h"
#include "core/util/errors.h"
#include "plots/results_figures.h"

namespace adsbtrack {
namespace plots {

const char* const kEstimateFigureColumns[26] = {
    "t_s",       "x_m",          "y_m",          "z_m",          "vx_mps",   "vy_mps",
    "vz_mps",    "lon_deg",      "lat_deg",      "alt_m",        "mu_cv",    "mu_cj",
    "sigma_z_m", "nis",          "innov_x_m",    "innov_y_m",    "innov_z_m", "innov_vx_mps",
    "innov_vy_mps", "innov_vz_mps", "true_x_m", "true_y_m",     "true_z_m",
    "grid_origin_lat_deg", "grid_origin_lon_deg", "grid_central_meridian_deg"};

namespace {

const char* const kRequired[] = {"t_s", "x_m", "y_m", "z_m"};

std::string_view FieldOf(const CsvRecord& record, int column) {
  return column >= 0 && static_cast<size_t>(column) < record.fields.size()
             ? TrimSpaces(record.fields[static_cast<size_t>(column)])
             : std::string_view();
}

struct KeyColumns {
  int icao24 = -1;
  int segment = -1;
};

std::unique_ptr<CsvTable> OpenEstimates(const std::string& path, KeyColumns* keys) {
  std::unique_ptr<CsvTable> csv = CsvTable::Open(path);
  for (const char* name : kRequired) {
    if (csv->Column(name) < 0) throw InputError(path, csv->header_line(), name, "missing column");
  }
  keys->icao24 = csv->Column("icao24");
  keys->segment = csv->Column("segment");
  return csv;
}

// The row's icao24 and segment, checked, after its shape: a row cut short or run on (a
// file written by something else, or damaged) would put its values under other columns.
std::string_view RowKey(const CsvTable& csv, const CsvRecord& record, const KeyColumns& columns,
                        const std::string& path, long* segment) {
  if (const std::optional<std::string> shape = csv.ShapeError(record)) {
    throw InputError(path, record.line, "", *shape);
  }
  const std::string_view icao24 = FieldOf(record, columns.icao24);
  if (columns.icao24 >= 0 && icao24.empty()) throw InputError(path, record.line, "icao24", "empty");
  *segment = 0;
  if (columns.segment >= 0) {
    const std::string_view text = FieldOf(record, columns.segment);
    const char* end = text.data() + text.size();
    const std::from_chars_result parsed = std::from_chars(text.data(), end, *segment);
    if (text.empty() || parsed.ec != std::errc() || parsed.ptr != end || *segment < 0) {
      throw InputError(path, record.line, "segment", "not a non-negative integer");
    }
  }
  return icao24;
}

}  // namespace

const std::vector<double>& AircraftRows::Column(const std::string& name) const {
  static const std::vector<double> kEmpty;
  const auto it = columns.find(name);
  return it == columns.end() ? kEmpty : it->second;
}

std::vector<std::pair<size_t, size_t>> AircraftRows::SegmentRanges() const {
  std::vector<std::pair<size_t, size_t>> ranges;
  for (size_t begin = 0; begin < segment.size();) {
    size_t end = begin + 1;
    while (end < segment.size() && segment[end] == segment[begin]) ++end;
    ranges.emplace_back(begin, end);
    begin = end;
  }
  return ranges;
}

bool SelectedRow(const std::string& icao24, long segment, const std::string& selection) {
  if (selection.empty()) return true;
  const size_t colon = selection.find(':');
  const std::string name = icao24.empty() ? std::string("track") : icao24;
  if (selection.substr(0, colon) != name) return false;
  return colon == std::string::npos || selection.substr(colon + 1) == std::to_string(segment);
}

std::string AircraftFilePrefix(const std::string& icao24, const std::string& selection) {
  std::string prefix = icao24.empty() ? std::string("track") : EscapeNameBytes(icao24);
  const size_t colon = selection.find(':');
  if (colon != std::string::npos) prefix += "-" + selection.substr(colon + 1);
  return prefix;
}

AircraftChoice ChooseAircraft(const std::string& path, const std::string& selection,
                              int max_aircraft) {
  KeyColumns keys;
  std::unique_ptr<CsvTable> csv = OpenEstimates(path, &keys);
  struct Count {
    size_t rows = 0;
    size_t order = 0;  // of its first row among the aircraft
    int first_line = 0;
  };
  // One key per aircraft: a file of 10^6 one-row aircraft costs its keys, never its rows.
  std::unordered_map<std::string, Count> counts;
  bool any_row = false;
  CsvRecord record;
  long segment = 0;
  std::string icao24;
  while (csv->Next(&record)) {
    any_row = true;
    const std::string_view key = RowKey(*csv, record, keys, path, &segment);
    icao24.assign(key.data(), key.size());
    if (!SelectedRow(icao24, segment, selection)) continue;
    const auto [it, inserted] = counts.try_emplace(icao24);
    if (inserted) it->second = {0, counts.size() - 1, record.line};
    ++it->second.rows;
  }
  if (!any_row) throw InputError(path, 0, "", "no data rows");
  if (counts.empty()) throw InputError(path, 0, "icao24", "no track matches --track=" + selection);
  using Entry = const std::pair<const std::string, Count>*;
  std::vector<Entry> ranked;
  ranked.reserve(counts.size());
  for (const auto& entry : counts) ranked.push_back(&entry);
  const size_t drawn = std::min(ranked.size(), static_cast<size_t>(std::max(0, max_aircraft)));
  const size_t named = std::min(ranked.size(), drawn + kMaxNamedLeftOut);
  std::partial_sort(ranked.begin(), ranked.begin() + static_cast<std::ptrdiff_t>(named),
                    ranked.end(), [](Entry a, Entry b) {
                      return a->second.rows != b->second.rows ? a->second.rows > b->second.rows
                                                              : a->second.order < b->second.order;
                    });
  AircraftChoice choice;
  for (size_t rank = 0; rank < drawn; ++rank) {
    const auto& [name, count] = *ranked[rank];
    if (AircraftFilePrefix(name, selection).size() > kMaxNameBytes) {
      throw InputError(path, count.first_line, "icao24",
                       "too long to name a file (" + std::to_string(name.size()) + " bytes)");
    }
    AircraftRows aircraft;
    aircraft.icao24 = name;
    aircraft.counted_rows = count.rows;
    aircraft.first_line = count.first_line;
    choice.drawn.push_back(std::move(aircraft));
  }
  for (size_t rank = drawn; rank < named; ++rank) {
    choice.left_out.named.push_back({ranked[rank]->first, ranked[rank]->second.rows});
  }
  choice.left_out.count = ranked.size() - drawn;
  return choice;
}

void ReadAircraftRows(const std::string& path, const std::string& selection,
                      std::vector<AircraftRows>* drawn) {
  KeyColumns keys;
  std::unique_ptr<CsvTable> csv = OpenEstimates(path, &keys);
  std::vector<std::pair<std::string, int>> numeric;
  for (const char* name : kEstimateFigureColumns) {
    const int column = csv->Column(name);
    if (column >= 0) numeric.emplace_back(name, column);
  }
  const int callsign_column = csv->Column("callsign");
  std::unordered_map<std::string, size_t> index;
  for (size_t i = 0; i < drawn->size(); ++i) {
    AircraftRows& aircraft = (*drawn)[i];
    index.emplace(aircraft.icao24, i);
    aircraft.lines.reserve(aircraft.counted_rows);
    aircraft.segment.reserve(aircraft.counted_rows);
    for (const auto& [name, column] : numeric) {
      aircraft.columns[name].reserve(aircraft.counted_rows);
    }
  }
  CsvRecord record;
  long segment = 0;
  std::string icao24;
  while (csv->Next(&record)) {
    const std::string_view key = RowKey(*csv, record, keys, path, &segment);
    icao24.assign(key.data(), key.size());
    const auto it = index.find(icao24);
    if (it == index.end() || !SelectedRow(icao24, segment, selection)) continue;
    AircraftRows& aircraft = (*drawn)[it->second];
    for (const auto& [name, column] : numeric) {
      aircraft.columns[name].push_back(
          EstimateCsvValue(FieldOf(record, column), path, record.line, name));
    }
    aircraft.lines.push_back(record.line);
    aircraft.segment.push_back(segment);
    const std::string_view callsign = FieldOf(record, callsign_column);
    if (!callsign.empty() &&
        std::find(aircraft.callsigns.begin(), aircraft.callsigns.end(), callsign) ==
            aircraft.callsigns.end()) {
      aircraft.callsigns.emplace_back(callsign);
    }
  }
  for (AircraftRows& aircraft : *drawn) {
    if (aircraft.rows() != aircraft.counted_rows) {
      throw InputError(path, 0, "", "changed while it was read (read twice: first the "
                                    "aircraft, then the rows of those drawn)");
    }
    // Rows by segment, file order inside each (a stable permutation of every column).
    std::vector<size_t> order(aircraft.rows());
    std::iota(order.begin(), order.end(), size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
      return aircraft.segment[a] < aircraft.segment[b];
    });
    const auto permute = [&order](auto* values) {
      auto sorted = *values;
      for (size_t i = 0; i < order.size(); ++i) sorted[i] = (*values)[order[i]];
      *values = std::move(sorted);
    };
    permute(&aircraft.lines);
    permute(&aircraft.segment);
    for (auto& [name, values] : aircraft.columns) permute(&values);
  }
}

}  // namespace plots
}  // namespace adsbtrack
