// Reading back what a command or a writer produced: a file's bytes, and the numeric columns
// of a CSV it wrote (an estimate CSV), split by the project's own CSV rules (CsvTable).
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/io/csv_table.h"

namespace adsbtrack::testing {

// The file's bytes; empty when it cannot be read (a test then fails on its content).
inline std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// Per data row of `csv`, the values of `columns` in their order. A column the header lacks,
// or a row without it, is a test failure (and yields no row).
inline std::vector<std::vector<double>> NumericColumns(const std::string& csv,
                                                       const std::vector<std::string>& columns) {
  std::istringstream in(csv);
  CsvTable table(in, "csv");
  std::vector<int> index;
  for (const std::string& name : columns) {
    index.push_back(table.Column(name));
    if (index.back() < 0) {
      ADD_FAILURE() << "no column " << name;
      return {};
    }
  }
  std::vector<std::vector<double>> rows;
  CsvRecord record;
  while (table.Next(&record)) {
    std::vector<double> row;
    for (const int i : index) {
      if (static_cast<size_t>(i) >= record.fields.size()) {
        ADD_FAILURE() << "line " << record.line << " has no field " << i;
        return rows;
      }
      row.push_back(std::stod(std::string(record.fields[i])));
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

// One column of `csv` (see NumericColumns).
inline std::vector<double> NumericColumn(const std::string& csv, const std::string& column) {
  std::vector<double> values;
  for (const std::vector<double>& row : NumericColumns(csv, {column})) values.push_back(row[0]);
  return values;
}

// An estimate row's time and geodetic position.
struct EstimatePoint {
  double t_s, lon_deg, lat_deg;
};

inline std::vector<EstimatePoint> EstimatePoints(const std::string& csv) {
  std::vector<EstimatePoint> points;
  for (const std::vector<double>& row : NumericColumns(csv, {"t_s", "lon_deg", "lat_deg"})) {
    points.push_back({row[0], row[1], row[2]});
  }
  return points;
}

}  // namespace adsbtrack::testing
