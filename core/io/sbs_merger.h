// SBS-1 / BaseStation text, as dump1090 prints it on TCP port 30003, one line at a time:
// each line is parsed, checked and merged per aircraft into position + velocity messages,
// handed to a sink as soon as they are complete. The file reader (sbs_reader.h) sinks them
// into the segmenter; the live tracker (core/live/live_tracker.h) filters each at once.
//
// One record per line, comma-separated, no header, no quoting (fields 1-based):
//   1 MSG  2 type  3 session  4 aircraft  5 hex ident  6 flight  7 date generated
//   8 time generated  9 date logged  10 time logged  11 callsign  12 altitude (ft)
//   13 ground speed (kt)  14 track (deg)  15 lat  16 lon  17 vertical rate (ft/min)
//   18 squawk  19 alert  20 emergency  21 spi  22 is on ground
// Trailing fields may be empty or missing; flags are 0, -1 (true, dump1090) or 1 (true),
// or empty. Dates are 2016/01/27, times 17:20:33.123. LF or CRLF; blank lines and lines
// starting with '#' are skipped.
//
// Used records (anything else - MSG,2/5/6/7/8 and SEL, ID, AIR, STA, CLK - is ignored
// and counted in FeedReport::ignored_records):
//   MSG,1 identification: the callsign (field 11, core/track/callsign.h) becomes the
//         aircraft's latest, carried by its later positions; counted in ignored_records
//         (it gives no message). Without a callsign it is only counted; a bad hex ident,
//         callsign or time skips it as a bad value.
//   MSG,3 airborne position: altitude, lat, lon (needs fields 1-16), and field 11 when a
//         feeder fills it there. is-on-ground true: dropped, counted in on_ground.
//   MSG,4 airborne velocity: ground speed, track, vertical rate (needs fields 1-17).
// Time t_s = date + time generated (fields 7, 8; fields 9, 10 when 7 or 8 is empty) read
// as UTC, in UNIX seconds (timegm). Units: 1 ft = 0.3048 m, 1 kt = 1852/3600 m/s,
// 1 ft/min = 0.3048/60 m/s.
//
// Merge rule, per aircraft (hex ident, case-insensitive, kept in lower case), that of
// core/io/position_velocity_merger.h with MSG,3 as the positions and MSG,4 as the velocities:
//   - MSG,4 at t_v replaces the aircraft's latest velocity.
//   - MSG,3 at t_p: if the latest velocity satisfies |t_p - t_v| <= max_velocity_age_s,
//     one message (position of the MSG,3 at t_p, that velocity) is emitted at once.
//     Otherwise the position waits: the next MSG,4 of that aircraft at t_v emits it (at t_p,
//     with the new velocity) when t_v - t_p <= max_velocity_age_s. A waiting position that
//     is superseded by a newer MSG,3, is too old for the next MSG,4, or is still waiting
//     at the end of the input (Finish) is emitted without a velocity (counted in
//     velocity_unavailable); one still waiting when its aircraft is dropped (DropSilent) is
//     dropped and counted in positions_without_velocity.
//   Each MSG,3 is used at most once; a velocity may serve several positions.
//
// WARNING 1: dump1090 writes the generated/logged date and time in the receiver's local
//   time zone; run it with TZ=UTC (as feeders usually do), or times are shifted.
// WARNING 2: the altitude of MSG,3 is barometric (pressure altitude, 1013.25 hPa, 25 ft
//   or 100 ft steps), not height above the WGS84 ellipsoid of lat/lon.
// WARNING 3: dump1090 gives lat/lon to 5 decimals (about 1.1 m) and speed and track as
//   whole knots and degrees: a quantisation floor under any filter's error.
#pragma once

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/track/flight.h"
#include "core/io/altitude_source.h"
#include "core/io/feed_report.h"
#include "core/io/position_velocity_merger.h"

namespace adsbtrack {

struct SbsReadOptions {
  FeedReadOptions feed;
  // Longest time between an MSG,3 position and the MSG,4 velocity merged with it. s, > 0.
  double max_velocity_age_s = 10.0;
  // core/io/altitude_source.h. MSG,3 carries the barometric altitude only: kGeometric drops
  // every position (a missing value), auto counts each as a fallback. Mode S
  // (modes_reader.h): TC 20-22 geometric, TC 9-18 barometric.
  AltitudeSource altitude = AltitudeSource::kGeometricElseBarometric;
};

// Throws UsageError naming the bad option.
void ValidateSbsReadOptions(const SbsReadOptions& options);

// The per-line parser and per-aircraft merge. Counts go to `report` (rows_read, skipped by
// reason, on_ground, ignored_records, velocity_records, positions_without_velocity); its
// source names the lines in warnings. `options`, `report` and `sink` must outlive it.
// Memory: one small merge entry per aircraft heard and not yet dropped.
class SbsLineMerger {
 public:
  SbsLineMerger(const SbsReadOptions& options, FeedReport* report, SbsMessageSink* sink);

  // One record: not blank, not a comment, trimmed, without its line end. `line` is the
  // 1-based line number used in warnings.
  void Line(int line, std::string_view text);
  // A line longer than kMaxInputLineBytes (core/io/bounded_line.h): counted and skipped.
  void LineTooLong(int line);

  // Drops the merge state of every aircraft last heard before `before_s`
  // (PositionVelocityMerger::DropSilent: the feed clock's elapsed time with a clock, else
  // the latest record time); a position still waiting is counted in
  // positions_without_velocity. Returns the number of aircraft dropped.
  size_t DropSilent(double before_s);

  // Emits every waiting position without a velocity and forgets all aircraft; logs the
  // suppressed-warning summary.
  void Finish();

  // Positions waiting for a velocity now.
  size_t pending_positions() const { return merger_.pending_positions(); }
  size_t aircraft() const { return merger_.aircraft(); }
  PositionVelocityMerger& merger() { return merger_; }
  const PositionVelocityMerger& merger() const { return merger_; }

 private:
  bool Time(int line, double* t_s);
  void Position(int line);
  void VelocityRecord(int line);
  void IdentificationRecord(int line);
  // Field 11 into *callsign when present; false (the line skipped) when it is not one.
  bool CallsignField(int line, Callsign* callsign);
  bool HexIdent(int line);

  const SbsReadOptions& options_;
  FeedReport* report_;
  SkipRecorder skips_;
  PositionVelocityMerger merger_;
  std::vector<std::string_view> f_;  // fields of the current line
  std::string icao24_;
  std::string cached_date_;  // the date of the previous line and its UNIX seconds
  double cached_day_s_ = kNaN;
};

// UTC UNIX seconds of an SBS date "YYYY/MM/DD" and time "HH:MM:SS[.fff]" (also accepts
// '-' in the date). False when either is malformed or out of range.
bool ParseSbsDateTime(std::string_view date, std::string_view time, double* t_s);

}  // namespace adsbtrack
