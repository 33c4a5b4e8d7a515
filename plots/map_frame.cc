#include "plots/map_frame.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/util/errors.h"

namespace adsbtrack {
namespace plots {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = 3.14159265358979323846;
// The mean Earth radius (IUGG R1, Moritz 2000): metres per radian on the sphere the
// equirectangular aspect and the zoom windows use.
constexpr double kEarthRadius_m = 6371008.8;
constexpr double kGridKmThreshold_m = 3000.0;

std::string Degrees(double value_deg, char positive, char negative) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.2f %c", std::fabs(value_deg),
                value_deg >= 0.0 ? positive : negative);
  return buffer;
}

// A longitude and latitude a map can place: |lat| <= 90, lon in [-180, 360] (a CSV value
// beyond them is no position on the Earth and is left out like a NaN).
bool OnTheEarth(double lon_deg, double lat_deg) {
  return std::fabs(lat_deg) <= 90.0 && lon_deg >= -180.0 && lon_deg <= 360.0;
}

}  // namespace

MapKind ParseMapKind(const std::string& name) {
  if (name == "lonlat") return MapKind::kLonLat;
  if (name == "enu") return MapKind::kEnu;
  throw UsageError("--map must be lonlat or enu, not '" + name + "'");
}

void MapBounds::AddGeodetic(double lon_deg, double lat_deg) {
  if (!OnTheEarth(lon_deg, lat_deg)) return;
  if (geodetic_fixes == 0) {
    lon_lo_deg = lon_hi_deg = lon_deg;
    lat_lo_deg = lat_hi_deg = lat_deg;
  }
  lon_lo_deg = std::min(lon_lo_deg, lon_deg);
  lon_hi_deg = std::max(lon_hi_deg, lon_deg);
  lat_lo_deg = std::min(lat_lo_deg, lat_deg);
  lat_hi_deg = std::max(lat_hi_deg, lat_deg);
  lat_sum_deg += lat_deg;
  ++geodetic_fixes;
}

void MapBounds::AddGrid(double x_m, double y_m) {
  if (!std::isfinite(x_m) || !std::isfinite(y_m)) return;
  if (grid_fixes == 0) {
    x_lo_m = x_hi_m = x_m;
    y_lo_m = y_hi_m = y_m;
  }
  x_lo_m = std::min(x_lo_m, x_m);
  x_hi_m = std::max(x_hi_m, x_m);
  y_lo_m = std::min(y_lo_m, y_m);
  y_hi_m = std::max(y_hi_m, y_m);
  x_span_m = x_hi_m - x_lo_m;
  y_span_m = y_hi_m - y_lo_m;
  ++grid_fixes;
}

MapFrame::MapFrame(MapKind kind, const MapBounds& bounds, UnitSystem units)
    : kind_(bounds.geodetic_fixes > 0 ? kind : MapKind::kGrid) {
  const Scale map_scale = MapDistanceScale(units);
  if (kind_ == MapKind::kLonLat) {
    const double mean_lat_deg = bounds.lat_sum_deg / static_cast<double>(bounds.geodetic_fixes);
    // Above 89 degrees cos -> 0: the aspect is bounded so that the map keeps a width.
    const double cos_lat = std::max(0.02, std::cos(mean_lat_deg * kPi / 180.0));
    aspect_ = 1.0 / cos_lat;
    metres_per_y_ = kEarthRadius_m * kPi / 180.0;
    metres_per_x_ = metres_per_y_ * cos_lat;
    char buffer[96];
    std::snprintf(buffer, sizeof(buffer), "latitude [deg]  (equirectangular at %.1f %c)",
                  std::fabs(mean_lat_deg), mean_lat_deg >= 0.0 ? 'N' : 'S');
    x_label_ = "longitude [deg]";
    y_label_ = buffer;
    return;
  }
  if (kind_ == MapKind::kEnu) {
    GeodeticPoint origin;
    origin.lat_deg = std::round(50.0 * (bounds.lat_lo_deg + bounds.lat_hi_deg)) / 100.0;
    origin.lon_deg = std::round(50.0 * (bounds.lon_lo_deg + bounds.lon_hi_deg)) / 100.0;
    enu_.emplace(origin.lon_deg, origin);
    factor_ = map_scale.factor;
    const std::string at =
        Degrees(origin.lat_deg, 'N', 'S') + ", " + Degrees(origin.lon_deg, 'E', 'W');
    x_label_ = "east of " + at + " [" + map_scale.unit + "]";
    y_label_ = "north of " + at + " [" + map_scale.unit + "]";
  } else {
    const bool large = std::max(bounds.x_span_m, bounds.y_span_m) > kGridKmThreshold_m;
    const Scale scale = large || IsAviation(units) ? map_scale : Scale{1.0, "m"};
    factor_ = scale.factor;
    x_label_ = "x east, grid [" + scale.unit + "]";
    y_label_ = "y north, grid [" + scale.unit + "]";
  }
  metres_per_x_ = metres_per_y_ = 1.0 / factor_;
}

cv::Point2d MapFrame::Point(double lon_deg, double lat_deg, double x_m, double y_m) const {
  if (kind_ == MapKind::kGrid) return {x_m * factor_, y_m * factor_};
  if (!OnTheEarth(lon_deg, lat_deg)) return {kNaN, kNaN};
  if (kind_ == MapKind::kLonLat) return {lon_deg, lat_deg};
  const Eigen::Vector3d p_m = enu_->ToGrid({lat_deg, lon_deg, 0.0});
  return {p_m(0) * factor_, p_m(1) * factor_};
}

void MapFrame::Apply(Axes* axes) const {
  axes->SetDataAspect(aspect_);
  axes->SetXLabel(x_label_);
  axes->SetYLabel(y_label_);
  if (kind_ == MapKind::kLonLat) {
    axes->SetXTickFormat(TickFormat::kLongitude);
    axes->SetYTickFormat(TickFormat::kLatitude);
  }
}

}  // namespace plots
}  // namespace adsbtrack
