// Positions and velocities that arrive as separate messages, merged per aircraft into one
// message each (position with its velocity, kGroundSpeedTrackVrate form), as soon as both
// are there. The one merge rule of every feed whose positions and velocities come apart:
// SBS-1 (MSG,3 / MSG,4, core/io/sbs_merger.h) and raw Mode S (airborne position / velocity,
// core/io/modes_reader.h).
//
// Rule, per aircraft (its address as given, already normalised):
//   - a velocity at t_v replaces the aircraft's latest velocity;
//   - a position at t_p: if the latest velocity satisfies |t_p - t_v| <= max_velocity_age_s,
//     one message (that position, that velocity) is emitted at once. Otherwise the position
//     waits: the aircraft's next velocity at t_v emits it (at t_p, with the new velocity) when
//     t_v - t_p <= max_velocity_age_s. A waiting position that is superseded by a newer one,
//     is too old for the next velocity, or is still waiting at Finish or when its aircraft
//     is dropped (DropSilent) is counted in FeedReport::positions_without_velocity.
//   Each position is used at most once; a velocity may serve several positions.
//   - an identification at t_i makes its callsign the aircraft's; a position without a
//     callsign of its own takes the aircraft's when it arrives (the latest known at t_p).
// Memory: one small entry per aircraft heard and not yet dropped.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <unordered_map>

#include "core/io/feed_report.h"
#include "core/track/flight.h"

namespace adsbtrack {

// Receives each merged message.
class SbsMessageSink {
 public:
  virtual ~SbsMessageSink() = default;
  virtual void Message(std::string_view icao24, const AdsbMessage& message) = 0;
};

// A velocity report: ground speed (m/s), track from true north (deg), vertical rate (m/s).
struct VelocityMessage {
  double t_s = kNaN;
  double speed_mps = kNaN, track_deg = kNaN, vrate_mps = kNaN;
};

class PositionVelocityMerger {
 public:
  // `report` and `sink` must outlive the merger; max_velocity_age_s > 0.
  PositionVelocityMerger(double max_velocity_age_s, FeedReport* report, SbsMessageSink* sink);

  // `position`: time, lat, lon, alt (and source_line); its velocity fields are set here.
  void Position(const std::string& icao24, const AdsbMessage& position);
  void Velocity(const std::string& icao24, const VelocityMessage& velocity);
  // `callsign` non-empty: the aircraft's from now on.
  void Identification(const std::string& icao24, double t_s, const Callsign& callsign);

  // Forgets every aircraft whose latest position or velocity is before `before_t_s` (a
  // waiting position is counted); returns how many.
  size_t DropSilent(double before_t_s);
  // Counts every waiting position and forgets all aircraft.
  void Finish();

  size_t pending_positions() const { return pending_; }
  size_t aircraft() const { return merge_.size(); }

 private:
  struct AircraftMerge {
    bool has_velocity = false;
    VelocityMessage velocity;
    bool has_pending = false;
    AdsbMessage pending;       // a position waiting for a fresh velocity
    double latest_t_s = kNaN;  // the latest position, velocity or identification time
    Callsign callsign;         // the latest identification's
  };
  AircraftMerge& State(const std::string& icao24, double t_s);
  void Emit(const std::string& icao24, AdsbMessage message, const VelocityMessage& velocity);

  double max_velocity_age_s_;
  FeedReport* report_;
  SbsMessageSink* sink_;
  std::unordered_map<std::string, AircraftMerge> merge_;
  size_t pending_ = 0;
};

}  // namespace adsbtrack
