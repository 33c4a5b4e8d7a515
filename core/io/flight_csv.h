// Readers for the project's own CSV formats (INTERFACES.md):
//   flight CSV    ADS-B as received: t_s, lon_deg, lat_deg, alt_m, speed_mps, heading_deg and
//                 pitch_deg (paper form) or vrate_mps (ADS-B form); optional truth and the
//                 simulator's noise_sigma_* columns; columns in any order, unknown ignored.
//   Cartesian CSV t,x,y,z,vx,vy,vz (ENU grid, m and m/s) with optional truth tx..tvz.
// Bad rows (too few or too many fields, unparsable or non-finite numbers, impossible values:
// |lat| > 90, |lon| > 180, speed outside 0..600 m/s, altitude outside -500..25000 m) are
// skipped and counted in the ReadReport, each logged as `file:line: field: reason`; with
// `strict` the first one is an InputError instead. Messages that repeat the previous time
// or go back in time are dropped and counted. A missing required column, or a file with no
// usable row, is an InputError.
#pragma once

#include <istream>
#include <string>

#include "core/flight.h"
#include "core/io/read_report.h"

namespace adsbtrack {

struct CsvReadOptions {
  bool strict = false;  // first bad row is an InputError rather than skipped
};

// `path` ("-" for standard input) is opened with OpenInputFile (core/io/input_file.h).
Flight ReadFlightCsv(const std::string& path, const CsvReadOptions& options, ReadReport* report);
CartesianTrack ReadCartesianCsv(const std::string& path, const CsvReadOptions& options,
                                ReadReport* report);
// The same from an open stream; `name` is the file named in messages.
Flight ReadFlightCsv(std::istream& in, const std::string& name, const CsvReadOptions& options,
                     ReadReport* report);
CartesianTrack ReadCartesianCsv(std::istream& in, const std::string& name,
                                const CsvReadOptions& options, ReadReport* report);

// Plausibility limits for ADS-B values (shared by every reader).
struct AdsbLimits {
  static constexpr double kMaxSpeedMps = 600.0;
  static constexpr double kMinAltM = -500.0;
  static constexpr double kMaxAltM = 25000.0;
};

}  // namespace adsbtrack
