// The broadcast accuracy of every aircraft of a recording over time, so that a track cut
// from the feed later (core/io/feed_segmenter.h) can be given the categories its aircraft
// sent while it flew it (core/noise/broadcast_noise.h, `filter --noise=broadcast`).
//
// Per aircraft, a list of change points (t_s, sigmas), sorted by time: Add logs one when the
// sigmas differ from those in force at t_s. The sigmas in force at t are those of the latest
// change point at or before t (of the first one for t before it).
//
// ForTrack, per component (position, velocity) independently: the category in force at the
// most of the track's message times, "none" being a category too; a tie goes to the larger
// sigma (categories are upper bounds, WARNING 1 of core/io/modes/accuracy.h: the coarser
// claim is the safer one). One value per track: categories rarely change within a flight
// (a GNSS degradation does), the track's noise estimate that it adjusts is one value per
// track, and a constant R keeps `filter`'s constant-noise IMM (and its instruction-set
// modules, core/isa/).
// Memory: one entry per aircraft and change (a few per flight).
#pragma once

#include <cstddef>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/track/broadcast_sigmas.h"

namespace adsbtrack {

class BroadcastLog {
 public:
  void Add(const std::string& icao24, double t_s, const BroadcastSigmas& sigmas);

  // The track of `icao24` whose messages are at `times_s` (any order); all kNone when the
  // aircraft was never logged.
  BroadcastSigmas ForTrack(const std::string& icao24, const std::vector<double>& times_s) const;

  size_t change_points() const { return change_points_; }

 private:
  struct Change {
    double t_s;
    BroadcastSigmas sigmas;
  };
  std::unordered_map<std::string, std::vector<Change>> aircraft_;
  size_t change_points_ = 0;
};

}  // namespace adsbtrack
