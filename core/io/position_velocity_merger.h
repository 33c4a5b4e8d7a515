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
//     t_v - t_p <= max_velocity_age_s. A waiting position that no velocity will accompany
//     (superseded by a newer position, too old for the next velocity, or still waiting at
//     Finish) is emitted on its own, its velocity unobserved (NaN: the filter scores it on
//     its position alone, core/estimation/imm_filter.h), and counted in
//     FeedReport::velocity_unavailable. Only a position still waiting when its aircraft is
//     forgotten (DropSilent, or evicted by the cap) is dropped, counted in
//     FeedReport::positions_without_velocity.
//   Each position is emitted at most once, and an aircraft's in time order; a velocity may
//   serve several positions.
//   - an identification at t_i makes its callsign the aircraft's; a position without a
//     callsign of its own takes the aircraft's when it arrives (the latest known at t_p).
// Clock (set_clock): every position, velocity and identification time is offered to the
// feed clock (core/io/feed_clock.h) in arrival order, and an aircraft's entry is stamped with
// the clock's elapsed time when heard; DropSilent then compares those stamps. Without a clock
// the stamp is the record's own time.
// Memory: one small entry per aircraft heard and not yet dropped; with set_max_aircraft(N),
// at most N: a new aircraft beyond N evicts the least recently heard (its waiting position
// dropped, counted in positions_without_velocity), counted in evicted().
#pragma once

#include <cstddef>
#include <list>
#include <string>
#include <string_view>
#include <unordered_map>

#include "core/io/feed_clock.h"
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

  // `clock` (may be null; must outlive the merger) gets every record's time.
  void set_clock(FeedClock* clock) { clock_ = clock; }
  // 0: no cap.
  void set_max_aircraft(size_t max_aircraft) { max_aircraft_ = max_aircraft; }

  // Forgets every aircraft last heard before `before_s` (the clock's elapsed time, or the
  // record time without a clock; a waiting position is counted); returns how many.
  size_t DropSilent(double before_s);
  // Emits every waiting position on its own (in time order, then by address) and forgets all
  // aircraft.
  void Finish();

  size_t pending_positions() const { return pending_; }
  size_t aircraft() const { return merge_.size(); }
  size_t evicted() const { return evicted_; }

 private:
  struct AircraftMerge {
    bool has_velocity = false;
    VelocityMessage velocity;
    bool has_pending = false;
    AdsbMessage pending;       // a position waiting for a fresh velocity
    double heard_s = kNaN;     // when last heard: the clock's elapsed time or the latest time
    Callsign callsign;         // the latest identification's
    std::list<const std::string*>::iterator recency;  // with a cap: its place in recency_
  };
  AircraftMerge& State(const std::string& icao24, double t_s);
  void Emit(const std::string& icao24, AdsbMessage message, const VelocityMessage& velocity);
  // A waiting position that no velocity will accompany: emitted with its velocity unobserved.
  void EmitAlone(const std::string& icao24, const AdsbMessage& position);

  double max_velocity_age_s_;
  FeedReport* report_;
  SbsMessageSink* sink_;
  void Forget(std::unordered_map<std::string, AircraftMerge>::iterator it);

  std::unordered_map<std::string, AircraftMerge> merge_;
  size_t pending_ = 0;
  FeedClock* clock_ = nullptr;
  size_t max_aircraft_ = 0;
  size_t evicted_ = 0;
  std::list<const std::string*> recency_;  // with a cap: keys, least recently heard first
};

}  // namespace adsbtrack
