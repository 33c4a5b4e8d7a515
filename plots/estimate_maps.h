// The maps of `plot --estimates` (MapFrame, map_frame.h, decides the axes):
//   AircraftMapFigure  one aircraft, every segment: whole flight and a zoom on the sharpest
//                      turn (within a segment) of the truth or, without truth, of the
//                      estimate, outlined on the first panel. The estimate is
//                      one line broken between segments, a thin dotted grey line bridges
//                      each gap between segments, a square marks each segment's start; raw
//                      fixes as dots and the truth underneath when present.
//   OverviewMapFigure  every drawn aircraft on one map, a palette colour each, labelled at
//                      its last fix with its icao24 (and callsign).
// A truth (true_x_m, true_y_m, grid frame) on a lon/lat or enu map is placed by its offset
// from the estimate at the same row, turned into map units with the frame's metres per
// unit: exact on a grid map, within the meridian convergence's share of that offset
// (metres) on the others.
#pragma once

#include <string>
#include <vector>

#include "plots/axes.h"
#include "plots/estimate_rows.h"
#include "plots/map_frame.h"

namespace adsbtrack {
namespace plots {

// The raw fixes matched to one aircraft: grid frame of the raw input, and geodetic (NaN for
// Cartesian input).
struct RawFixes {
  std::vector<double> t_s, x_m, y_m, z_m, lon_deg, lat_deg;
};

// Adds the aircraft's estimate (and raw) fixes to `bounds`.
void AddToBounds(const AircraftRows& aircraft, const RawFixes* raw, MapBounds* bounds);

Figure AircraftMapFigure(const AircraftRows& aircraft, const RawFixes* raw,
                         const MapFrame& frame, const std::string& title);

Figure OverviewMapFigure(const std::vector<const AircraftRows*>& aircraft,
                         const std::vector<std::string>& labels, const MapFrame& frame,
                         const std::string& title);

}  // namespace plots
}  // namespace adsbtrack
