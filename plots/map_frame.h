// The frame of the estimate maps (`plot --estimates --map`): how a fix becomes a point of
// the map's axes.
//
//   lonlat  x = lon_deg, y = lat_deg, drawn equirectangular: one degree of latitude is
//           1 / cos(phi_m) times as long on screen as one of longitude, phi_m the mean
//           latitude of the map's fixes, so that shapes are true near phi_m (Snyder 1987,
//           "Map projections: a working manual", ch. 12). Ticks in degrees E/W, N/S.
//   enu     east and north of an origin, in km (NM with --units=aviation), through a
//           transverse Mercator (Gauss-Krueger, core/track/geodesy.h) grid whose central
//           meridian and origin are that origin: at the origin x is east and y north, and
//           the scale error is below 1e-4 within 90 km of its meridian (k = 1 + x^2 / 2R^2).
//           The origin is the centre of the fixes' longitude / latitude box, rounded to
//           0.01 degree, and the axis labels name it.
//   grid    the estimate CSV's own x_m, y_m (input without geodetic columns), in m, or km
//           beyond 3 km of extent (NM with aviation units).
// Points that are not finite, or not on the Earth (|lat| > 90, lon outside [-180, 360]),
// stay NaN (a gap in the line) and do not count for the frame.
#pragma once

#include <optional>
#include <string>

#include "core/track/geodesy.h"
#include "plots/axes.h"
#include "plots/units.h"

namespace adsbtrack {
namespace plots {

enum class MapKind { kLonLat, kEnu, kGrid };

// "lonlat" or "enu"; anything else throws UsageError naming --map.
MapKind ParseMapKind(const std::string& name);

// The box of the fixes a map shows, to choose its frame.
struct MapBounds {
  double lon_lo_deg = 0, lon_hi_deg = 0, lat_lo_deg = 0, lat_hi_deg = 0;
  double lat_sum_deg = 0;
  size_t geodetic_fixes = 0;  // fixes with a finite lon_deg, lat_deg
  double x_span_m = 0, y_span_m = 0;  // of the grid fixes
  double x_lo_m = 0, x_hi_m = 0, y_lo_m = 0, y_hi_m = 0;
  size_t grid_fixes = 0;
  void AddGeodetic(double lon_deg, double lat_deg);
  void AddGrid(double x_m, double y_m);
};

class MapFrame {
 public:
  // `kind` is used when `bounds` has geodetic fixes; otherwise the frame is kGrid.
  MapFrame(MapKind kind, const MapBounds& bounds, UnitSystem units);

  MapKind kind() const { return kind_; }
  // The map point of a fix: from lon/lat (kLonLat, kEnu) or from the grid x/y (kGrid).
  cv::Point2d Point(double lon_deg, double lat_deg, double x_m, double y_m) const;
  // Metres along one map unit in x and in y, at the frame's centre.
  double metres_per_x() const { return metres_per_x_; }
  double metres_per_y() const { return metres_per_y_; }
  // Labels, tick formats and aspect of a map axes.
  void Apply(Axes* axes) const;

 private:
  MapKind kind_;
  double aspect_ = 1.0;
  double metres_per_x_ = 1.0, metres_per_y_ = 1.0;
  double factor_ = 1.0;  // map units per metre (enu, grid)
  std::string x_label_, y_label_;
  std::optional<GaussKrugerGrid> enu_;
};

}  // namespace plots
}  // namespace adsbtrack
