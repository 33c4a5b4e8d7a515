// The figures of any filtered recording (`adsbtrack plot --estimates=EST.csv
// [--input=RAW] --out=DIR`), one set per aircraft (every segment of an icao24 together;
// estimate_rows.h says how the rows are read and which aircraft are drawn), from an
// estimate CSV (core/io/estimate_csv.h) and, optionally, the raw input it was made from.
//
// Per aircraft, with the file prefix AircraftFilePrefix (`<icao24>`, `track` without icao24,
// `<prefix>-<segment>` when --track chooses one segment):
//   PREFIX_top.png                 the map (estimate_maps.h AircraftMapFigure): whole flight
//                                  and a zoom on the sharpest turn, every segment;
//   PREFIX_altitude.png, PREFIX_speed.png (when the CSV has vx_mps, vy_mps, vz_mps),
//   PREFIX_nis.png, PREFIX_mode_probabilities.png, PREFIX_innovations.png
//                                  over time (estimate_time_figures.h);
// and per file:
//   overview.png                   every drawn aircraft on one map (OverviewMapFigure);
//   index.html                     the page that shows them all (estimate_index.h).
// Every map of one run has one frame (map_frame.h): `map` (lon/lat by default) when the
// drawn fixes have lon_deg/lat_deg, the estimates' grid otherwise.
//
// Raw (--input, any format `filter` reads, through LoadTracks) is matched by icao24 (any,
// without icao24) and by time within the aircraft's first and last t_s; its positions are in
// the grid its first row records (grid_origin_lat_deg, grid_origin_lon_deg,
// grid_central_meridian_deg, core/io/estimate_csv.h), each raw fix mapped into it through
// WGS84, so any subset of the estimates or of the input plots. Without those columns (older
// files) the raw positions are in the grid LoadOptions gives, which must be the estimates'
// (the same --origin and --central_meridian_deg as `filter` had): the first raw fix at an
// estimate's t_s is projected through the estimate's lon_deg/lat_deg and must agree with its
// x_m/y_m to 1 m, otherwise the input is refused. Its lon/lat come from its grid.
//
// Everything is read and rendered before anything is written, and the files are committed
// together (core/io/atomic_file.h CommitAll): bad input (InputError naming file, line and
// field) leaves no figure.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/io/load_tracks.h"
#include "plots/estimate_rows.h"
#include "plots/estimate_time_figures.h"
#include "plots/map_frame.h"
#include "plots/units.h"

namespace adsbtrack {
namespace plots {

struct EstimateFigureRequest {
  std::string estimates_path;
  std::string input_path;        // empty: no raw
  std::string input_format = "auto";
  LoadOptions load;              // how the raw input is read (its grid)
  std::string track;             // "", "ICAO24" or "ICAO24:SEGMENT"
  int max_tracks = 20;           // aircraft drawn, those with the most rows
  UnitSystem units = UnitSystem::kSi;
  MapKind map = MapKind::kLonLat;
  std::string out_dir;
};

inline constexpr const char* kOverviewFile = "overview.png";
inline constexpr const char* kIndexFile = "index.html";

struct EstimateFigureFiles {
  std::vector<std::pair<std::string, std::string>> files;  // (file name, bytes)
  LeftOutReport left_out;                                  // by max_tracks
};

// Every figure of the drawn aircraft, the overview and index.html.
EstimateFigureFiles RenderEstimateFigures(const EstimateFigureRequest& request);

// RenderEstimateFigures, then every file into out_dir (created if needed), all committed
// together. Returns the paths written; `left_out`, when not null, receives the aircraft
// max_tracks left out.
std::vector<std::string> WriteEstimateFigures(const EstimateFigureRequest& request,
                                              LeftOutReport* left_out = nullptr);

}  // namespace plots
}  // namespace adsbtrack
