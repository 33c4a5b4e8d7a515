// One address heard from two aircraft at once (a duplicated or misconfigured transponder
// address, two feeds' aircraft behind one pseudo-address): their positions are split into
// two tracks instead of being filtered as one track zigzagging between them. Used per
// address by the feed segmenter (`filter`, the Python module; core/io/feed_segmenter.h) and
// the live tracker (core/live/live_tracker.h), before the clock rule.
//
// A position p at t is consistent with a track whose last position is q at t_q when
//   |p - q| <= kTwinMaxSpeedMps * |t - t_q| + kTwinSlackM
// (|p - q| the local flat-earth horizontal distance: radius 6371 km, longitude scaled by the
// cosine of the mean latitude). No aircraft flies kTwinMaxSpeedMps; the slack covers position
// noise over short intervals.
// Rule, per position, in order:
//   1. no track yet, or consistent with the first track's last position: the first track;
//   2. consistent with the twin's last position (a twin heard within gap_s): the twin;
//   3. consistent with the candidate (the previous position that fitted no track, within
//      gap_s): the twin is confirmed and starts with this position (counted);
//   4. otherwise it becomes the candidate and goes to the first track, as without the split
//      (a single bad position stays the first track's, as before; only a second position
//      consistent with it and not with the first track makes a twin).
// A track's last position is that of its last consistent position, never of an outlier.
// The twin's messages carry the address + kTwinSuffix ("#2") as their aircraft.
// Memory: three positions per address.
#pragma once

#include <string>

#include "core/track/flight.h"

namespace adsbtrack {

inline constexpr double kTwinMaxSpeedMps = 1000.0;
inline constexpr double kTwinSlackM = 1000.0;
inline constexpr const char* kTwinSuffix = "#2";

class AddressTwins {
 public:
  struct Route {
    bool twin = false;       // the position goes to the twin
    bool confirmed = false;  // the twin starts with it
  };
  Route Next(const AdsbMessage& position, double gap_s);

 private:
  struct Point {
    double t_s = kNaN, lat_deg = kNaN, lon_deg = kNaN;
    bool valid() const { return t_s == t_s; }
  };
  static Point At(const AdsbMessage& m) { return {m.t_s, m.lat_deg, m.lon_deg}; }
  static bool Consistent(const Point& q, const AdsbMessage& p);

  Point first_, twin_, candidate_;
};

}  // namespace adsbtrack
