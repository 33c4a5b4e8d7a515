// One live estimate as a line of text, in the estimate CSV's columns and number format
// (core/io/estimate_csv.h) with the aircraft first:
//   csv    icao24,t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,lon_deg,lat_deg,alt_m,mu_cv,mu_cj
//          [,the 12 sigmas in force (ThetaColumnNames)]   (rnn, adaptive)
//          ,segment,sigma_x_m,..,innov_vz_mps (AnalysisColumnNames; segment counts the
//          aircraft's restarts since the tracker first saw it)
//          ,callsign,time_utc,grid_origin_lat_deg,grid_origin_lon_deg,
//          grid_central_meridian_deg (RecordColumnNames: SBS-1 times are UNIX time, so
//          time_utc is always written; the grid is the aircraft's)
//          one header line first; a non-finite value is an empty field;
//   jsonl  one object per line with the same names as keys, in the same order;
//          a non-finite value is null, and so is an unknown callsign.
// x, y, z are in the aircraft's own grid (core/live/live_tracker.h: origin at its first
// fix); lon/lat/alt are WGS84 and comparable across aircraft.
#pragma once

#include <string>
#include <string_view>

#include "core/track/callsign.h"
#include "core/track/geodesy.h"
#include "core/track/filter_run.h"

namespace adsbtrack {

enum class EstimateFormat { kCsv, kJsonLines };

// "csv" | "jsonl"; throws UsageError for anything else.
EstimateFormat ParseEstimateFormat(const std::string& name);

class EstimateLineWriter {
 public:
  EstimateLineWriter(EstimateFormat format, bool with_sigmas);

  // What comes before the first estimate: the CSV header line, nothing for jsonl.
  std::string Preamble() const;

  // Appends one estimate and its line end. `sigmas` (kThetaSize values) is read only
  // with_sigmas; `segment` is the row's segment column; `callsign` the aircraft's latest.
  void Append(std::string* out, std::string_view icao24, const EstimateRow& row,
              const GaussKrugerGrid& grid, const double* sigmas, int segment,
              const Callsign& callsign) const;

 private:
  EstimateFormat format_;
  bool with_sigmas_;
};

}  // namespace adsbtrack
