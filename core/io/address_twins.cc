#include "core/io/address_twins.h"

#include <cmath>

namespace adsbtrack {

bool AddressTwins::Consistent(const Point& q, const AdsbMessage& p) {
  constexpr double kRadiusM = 6371000.0;
  constexpr double kRadPerDeg = M_PI / 180.0;
  double dlon_deg = p.lon_deg - q.lon_deg;
  if (dlon_deg > 180.0) dlon_deg -= 360.0;
  if (dlon_deg < -180.0) dlon_deg += 360.0;
  const double east_m =
      kRadiusM * dlon_deg * kRadPerDeg * std::cos(0.5 * (p.lat_deg + q.lat_deg) * kRadPerDeg);
  const double north_m = kRadiusM * (p.lat_deg - q.lat_deg) * kRadPerDeg;
  const double distance_m = std::hypot(east_m, north_m);
  return distance_m <= kTwinMaxSpeedMps * std::fabs(p.t_s - q.t_s) + kTwinSlackM;
}

AddressTwins::Route AddressTwins::Next(const AdsbMessage& position, double gap_s) {
  Route route;
  const auto recent = [&](const Point& q) {
    return q.valid() && std::fabs(position.t_s - q.t_s) <= gap_s;
  };
  if (!first_.valid() || Consistent(first_, position)) {
    first_ = At(position);
  } else if (recent(twin_) && Consistent(twin_, position)) {
    twin_ = At(position);
    route.twin = true;
  } else if (recent(candidate_) && Consistent(candidate_, position)) {
    twin_ = At(position);
    candidate_ = Point();
    route.twin = route.confirmed = true;
  } else {
    candidate_ = At(position);
  }
  return route;
}

}  // namespace adsbtrack
