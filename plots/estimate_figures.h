// The figures of any filtered recording (`adsbtrack plot --estimates=EST.csv
// [--input=RAW] --out=DIR`), drawn per track from an estimate CSV (core/io/estimate_csv.h)
// and, optionally, the raw input it was made from.
//
// A track is one (icao24, segment) of the estimate CSV, in the order of its first row (a
// file without icao24 has the segments of one aircraft; one without segment, written
// before the column existed, is one track per icao24). Per track, with the file prefix
// TrackFilePrefix (`<icao24>-<segment>`, `track-<segment>` without icao24):
//   PREFIX_top.png                 top view as the bench draws it (TrajectoryTopFigure):
//                                  the truth under the estimate when the CSV has true_*,
//                                  raw ADS-B as dots, and a zoom on the sharpest turn of
//                                  the truth (without truth, of the estimate);
//   PREFIX_altitude.png            z over time: raw, truth, the estimate and its
//                                  +-2 sigma_z_m band;
//   PREFIX_nis.png                 the per-step NIS (column nis) on a log axis against the
//                                  two-sided 95 % band of chi-square with 6 degrees of
//                                  freedom, [1.237, 14.449], with the fraction inside;
//   PREFIX_mode_probabilities.png  mu_cv and mu_cj over time;
//   PREFIX_innovations.png         innov_x_m .. innov_vz_mps, one panel per axis; a panel
//                                  whose extremes lie far outside its central 99 % shows
//                                  that range and says how many steps are off the axis.
// Time axes are seconds since the track's first row (named in the title as t_s).
//
// Columns are found by name: t_s, x_m, y_m, z_m required; icao24, segment, mu_*, nis,
// innov_*, sigma_z_m, true_* optional (a missing column leaves its curve or figure empty).
// Raw (--input, any format `filter` reads, through LoadTracks) is matched by icao24 (any,
// without icao24) and by time within the track's first and last t_s. When the estimates
// record their grid (grid_origin_lat_deg, grid_origin_lon_deg, grid_central_meridian_deg,
// core/io/estimate_csv.h), each raw fix is mapped into the track's recorded grid through
// WGS84, so any subset of the estimates or of the input plots; the rows of one track must
// record one grid. Without those columns (older files) the raw positions are in the grid
// LoadOptions gives, which must be the estimates' (the same --origin and
// --central_meridian_deg as `filter` had): the first raw fix at an estimate's t_s is
// projected through the estimate's lon_deg/lat_deg and must agree with its x_m/y_m to 1 m,
// otherwise the input is refused.
//
// Selection: `track` is "" (every track), an icao24 (its every segment) or
// "ICAO24:SEGMENT", and of those the first max_tracks in file order; a file without icao24
// calls its aircraft "track" ("track:1"). Only the drawn tracks are read: a first pass reads
// each row's icao24 and segment (checked on every row) to choose them, a second parses
// their rows (so a bad number in a track not drawn is not looked at; the estimates must be
// a regular file, read twice). Everything is read and rendered before anything is written,
// and the PNGs are committed together (core/io/atomic_file.h CommitAll): bad input
// (InputError naming file, line and field) leaves no figure.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/io/load_tracks.h"

namespace adsbtrack {
namespace plots {

struct EstimateFigureRequest {
  std::string estimates_path;
  std::string input_path;        // empty: no raw
  std::string input_format = "auto";
  LoadOptions load;              // how the raw input is read (its grid)
  std::string track;             // "", "ICAO24" or "ICAO24:SEGMENT"
  int max_tracks = 20;
  std::string out_dir;
};

// The two-sided 95 % interval of chi-square with 6 degrees of freedom (the 2.5 % and
// 97.5 % quantiles, e.g. Abramowitz & Stegun 1964, table 26.8).
inline constexpr double kChiSquare6Lower95 = 1.2373442;
inline constexpr double kChiSquare6Upper95 = 14.449375;

// "<icao24>-<segment>" or "track-<segment>", the icao24 with [0-9A-Za-z_] kept and any
// other byte as ~XX (core/io/file_names.h EscapeNameBytes): distinct tracks of one file
// give distinct names ("a.b" a~2Eb-0, "a-b" a~2Db-0). An icao24 too long for a file name
// (beyond kMaxNameBytes) is refused when its track is drawn.
std::string TrackFilePrefix(const std::string& icao24, long segment);

// Every figure of the selected tracks: (file name, PNG bytes). `skipped`, when not null,
// receives the number of tracks left out by max_tracks.
std::vector<std::pair<std::string, std::string>> RenderEstimateFigures(
    const EstimateFigureRequest& request, size_t* skipped = nullptr);

// RenderEstimateFigures, then every PNG into out_dir (created if needed), all committed
// together. Returns the paths written.
std::vector<std::string> WriteEstimateFigures(const EstimateFigureRequest& request,
                                              size_t* skipped = nullptr);

}  // namespace plots
}  // namespace adsbtrack
