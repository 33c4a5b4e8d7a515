// The estimate CSV (INTERFACES.md) that `filter` writes and evaluation and plots read:
//   [icao24,] t_s, x_m, y_m, z_m, vx_mps, vy_mps, vz_mps, lon_deg, lat_deg, alt_m, mu_cv, mu_cj
//   [, the 12 sigmas in force (ThetaColumnNames)]           for rnn and adaptive
//   [, true_x_m, true_y_m, true_z_m]                         when the input has truth
//   [, noise_sigma_h_m, noise_sigma_v_m, noise_sigma_vel_mps] when the input has them
// Grid frame as in core/geodesy.h; geodetic columns empty for Cartesian input. NaN (e.g.
// mu for the raw method) is written as an empty field.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "core/flight.h"
#include "core/geodesy.h"
#include "core/row_progress.h"
#include "core/track_filter.h"

namespace adsbtrack {

struct EstimateTrack {
  const CartesianTrack* track = nullptr;
  const FilterRun* run = nullptr;  // one row per sample of `track`
  const GaussKrugerGrid* grid = nullptr;  // null for Cartesian input
  // Non-null while another thread is still filling `run`: each row is written once it is
  // published (core/row_progress.h). The header needs every run's has_sigmas, so it waits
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

// Appends one value as the estimate CSV writes it: the shortest text that reads back to
// the same double, or `decimals` fixed decimals when >= 0; nothing for a non-finite value.
void AppendEstimateNumber(std::string* line, double value, int decimals = -1);

// Which optional column groups a file has (the header's arguments).
struct EstimateColumns {
  bool with_icao24 = false;
  bool has_sigmas = false;
  bool has_truth = false;
  bool has_noise = false;
};

// Appends one whole row with its line end, in the columns of `columns`: `icao24` (with
// with_icao24), the estimate fields, the 12 sigmas from `sigmas` (empty fields when null),
// the sample's truth and noise columns.
void AppendEstimateLine(std::string* line, const EstimateColumns& columns,
                        const std::string& icao24, const EstimateRow& row,
                        const CartesianSample& sample, const GaussKrugerGrid* grid,
                        const double* sigmas);

// Writes one or several tracks (several: with the icao24 column first) to `out`.
// Throws FilterAborted when a track's filling thread aborts.
void WriteEstimateCsv(std::ostream& out, const std::vector<EstimateTrack>& tracks,
                      bool with_icao24);

}  // namespace adsbtrack
