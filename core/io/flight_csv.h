// Readers for the project's own CSV formats (docs/interfaces.md):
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

#include <cmath>
#include <istream>
#include <memory>
#include <string>

#include "core/track/flight.h"
#include "core/track/geodesy.h"
#include "core/io/read_report.h"
#include "core/track/track_builder.h"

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

// A flight or Cartesian CSV read as a stream, one block of lines at a time (the streaming
// `filter`, core/pipeline/filter_stream.h): the same samples, checks, messages and counts as
// ReadFlightCsv + ToCartesianTrack (or ReadCartesianCsv) on the whole file, holding at
// most one block of the input text. A flight CSV's grid is made from its first kept row
// (MakeGrid). Errors come in file order: a bad row under `strict`, or a row with no finite
// grid image, throws when its block is read.
class CsvTrackStream {
 public:
  enum class Kind { kFlight, kCartesian };
  using Samples = decltype(CartesianTrack::samples);

  // Reads the header (InputError for a missing required column, as the readers above).
  CsvTrackStream(std::istream& in, const std::string& name, Kind kind,
                 const CsvReadOptions& options, const GridChoice& grid);
  ~CsvTrackStream();

  // Appends the kept samples of the next ~max_bytes of input to *samples (possibly none);
  // false at the end of the input, when the report is logged, or InputError "no usable
  // row" when no row was kept.
  bool ReadBlock(size_t max_bytes, Samples* samples);
  const ReadReport& report() const;
  // The track's grid once a row was kept; null before, and always for Cartesian input.
  const GaussKrugerGrid* grid() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// Plausibility limits for ADS-B values (shared by every reader).
struct AdsbLimits {
  static constexpr double kMaxSpeedMps = 600.0;
  static constexpr double kMinAltM = -500.0;
  static constexpr double kMaxAltM = 25000.0;
  // A Cartesian coordinate, or a truth's height, beyond 10,000 km is no position on Earth.
  static constexpr double kMaxCartesianM = 1e7;
};

// Whether a row's truth can be scored: finite, on the globe and within kMaxCartesianM in
// height (geodetic), or finite and within kMaxCartesianM on every axis (Cartesian). A row
// whose truth is not is scored nowhere (has_truth false), as a row without truth, so that
// one absurd value (1e160) cannot overflow every error figure of the file.
inline bool IsScorableGeodeticTruth(double lon_deg, double lat_deg, double alt_m) {
  return std::fabs(lat_deg) <= 90.0 && std::fabs(lon_deg) <= 180.0 &&
         std::fabs(alt_m) < AdsbLimits::kMaxCartesianM;  // false for NaN
}
inline bool IsScorableCartesianTruth(double x_m, double y_m, double z_m) {
  return std::fabs(x_m) < AdsbLimits::kMaxCartesianM &&
         std::fabs(y_m) < AdsbLimits::kMaxCartesianM &&
         std::fabs(z_m) < AdsbLimits::kMaxCartesianM;
}

}  // namespace adsbtrack
