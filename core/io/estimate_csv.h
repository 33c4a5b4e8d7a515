// The estimate CSV (docs/interfaces.md) that `filter` writes and evaluation and plots read:
//   [icao24,] t_s, x_m, y_m, z_m, vx_mps, vy_mps, vz_mps, lon_deg, lat_deg, alt_m, mu_cv, mu_cj
//   [, the 12 sigmas in force (ThetaColumnNames)]           for rnn and adaptive
//   [, true_x_m, true_y_m, true_z_m]                         when the input has truth
//   [, noise_sigma_h_m, noise_sigma_v_m, noise_sigma_vel_mps] when the input has them
//   , segment, sigma_x_m, sigma_y_m, sigma_z_m, nis,
//     innov_x_m, innov_y_m, innov_z_m, innov_vx_mps, innov_vy_mps, innov_vz_mps   (always)
//   , callsign, time_utc, grid_origin_lat_deg, grid_origin_lon_deg,
//     grid_central_meridian_deg                                                  (always)
// The analysis group (AnalysisColumnNames) follows the optional groups and the record group
// (RecordColumnNames) closes every row, so a reader by position of the leading columns or
// of the optional groups keeps working:
//   segment      0, 1, 2 .. per aircraft (per file without icao24): the tracker's restarts,
//                a new one at each track of a feed (gap) and at each row the filter
//                re-initialises (gap, divergence, non-finite; core/track/filter_run.h);
//   sigma_*_m    sqrt of the estimate's position variances (the fused, or smoothed,
//                covariance's diagonal), grid frame; empty for raw;
//   nis, innov_* the IMM's one-step prediction error before the update and its NIS
//                (EstimateRow::nis: 6 degrees of freedom); empty on a segment's first row
//                and for raw, kf6d and kf6d-smoother; with --smooth, the forward filter's;
//   callsign     the aircraft's latest known callsign at the row's message (empty: none
//                heard, or the input has none; core/track/callsign.h);
//   time_utc     t_s as ISO 8601 UTC, 2018-05-30T16:59:58.707Z (core/io/utc_time.h), when
//                t_s is UNIX time (CartesianTrack::unix_time: OpenSky, SBS-1, Mode S CSV,
//                feed tables); empty for a clock of its own (flight CSV, AVR, Beast,
//                Cartesian) and outside 1970 .. 9999;
//   grid_*       the Gauss-Krueger grid of the row's track (GaussKrugerGrid's origin and
//                central meridian, shortest round-trip text): x_m, y_m of any subset of
//                rows map back to WGS84 through GaussKrugerGrid(grid_central_meridian_deg,
//                {grid_origin_lat_deg, grid_origin_lon_deg, 0}); empty for Cartesian input.
// Grid frame as in core/track/geodesy.h; geodetic columns empty for Cartesian input. NaN (e.g.
// mu for the raw method) is written as an empty field.
// Numbers (the constants below), one rule for filter, bench, study and track:
//   t_s                                 as read (the shortest text that reads back)
//   metres, m/s (positions, velocities, alt_m, truth, noise columns, sigma_*_m, innov_*)
//                                       3 decimals: 1 mm, 1 mm/s
//   lon_deg, lat_deg                    9 decimals: 1e-9 degree, 0.1 mm
//   mu_cv, mu_cj                        6 decimals
//   nis                                 3 decimals
//   the 12 sigmas in force              6 significant digits (they span 1e-9 .. 1e6)
// A value that rounds to zero is written without a sign ("0.000", never "-0.000").
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "core/track/flight.h"
#include "core/track/geodesy.h"
#include "core/util/row_progress.h"
#include "core/track/run_imm.h"

namespace adsbtrack {

struct EstimateTrack {
  const CartesianTrack* track = nullptr;
  const FilterRun* run = nullptr;  // one row per sample of `track`
  const GaussKrugerGrid* grid = nullptr;  // null for Cartesian input
  // Non-null while another thread is still filling `run`: each row is written once it is
  // published (core/util/row_progress.h). The header needs every run's has_sigmas, so it waits
  // for the first row of each such track.
  const RowProgress* progress = nullptr;
};

// The header line (no line end) with the optional column groups above.
std::string EstimateCsvHeader(bool with_icao24, bool has_sigmas, bool has_truth,
                              bool has_noise);

// Appends "t_s,x_m,...,mu_cj" of one row (no leading comma, no line end); the geodetic
// columns from `grid`, empty when it is null.
void AppendEstimateFields(std::string* line, const EstimateRow& row,
                          const GaussKrugerGrid* grid);

// The resolutions above.
inline constexpr int kMetreDecimals = 3;
inline constexpr int kDegreeDecimals = 9;
inline constexpr int kProbabilityDecimals = 6;
inline constexpr int kNisDecimals = 3;
inline constexpr int kSigmaSignificantDigits = 6;

// Appends one value as the estimate CSV writes it: the shortest text that reads back to
// the same double when decimals < 0, otherwise `decimals` fixed decimals; nothing for a
// non-finite value.
void AppendEstimateNumber(std::string* line, double value, int decimals = -1);
// `digits` significant digits (shortest form, as %g without trailing zeros).
void AppendSignificantNumber(std::string* line, double value, int digits);

// segment, sigma_x_m, .., innov_vz_mps: the always-present closing group.
const std::vector<std::string>& AnalysisColumnNames();
// Appends ",segment,sigma_x_m,...,innov_vz_mps" of one row.
void AppendAnalysisFields(std::string* line, const EstimateRow& row, int segment);

// callsign, time_utc, grid_origin_lat_deg, ..: the always-present record group that closes
// every row.
const std::vector<std::string>& RecordColumnNames();
// Appends ",callsign,time_utc,grid_origin_lat_deg,grid_origin_lon_deg,
// grid_central_meridian_deg" of one row: time_utc only when `unix_time`, the grid's
// columns empty when `grid` is null.
void AppendRecordFields(std::string* line, const Callsign& callsign, double t_s,
                        bool unix_time, const GaussKrugerGrid* grid);

// Which optional column groups a file has (the header's arguments), and whether its t_s is
// UNIX time (time_utc).
struct EstimateColumns {
  bool with_icao24 = false;
  bool has_sigmas = false;
  bool has_truth = false;
  bool has_noise = false;
  bool unix_time = false;
};

// Appends one whole row with its line end, in the columns of `columns`: `icao24` (with
// with_icao24), the estimate fields, the 12 sigmas from `sigmas` (empty fields when null),
// the sample's truth and noise columns, the analysis group with `segment`, and the record
// group (the sample's callsign, the row's time, `grid`).
void AppendEstimateLine(std::string* line, const EstimateColumns& columns,
                        const std::string& icao24, const EstimateRow& row,
                        const CartesianSample& sample, const GaussKrugerGrid* grid,
                        const double* sigmas, int segment);

// Writes one or several tracks (several: with the icao24 column first) to `out`; the
// segment column counts per icao24 in the order of `tracks`.
// Throws FilterAborted when a track's filling thread aborts.
void WriteEstimateCsv(std::ostream& out, const std::vector<EstimateTrack>& tracks,
                      bool with_icao24);

}  // namespace adsbtrack
