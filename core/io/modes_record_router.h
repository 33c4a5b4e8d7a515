// Decoded Mode S records (core/io/modes/modes_decoder.h) into the one position/velocity
// merge (core/io/position_velocity_merger.h), for the file reader (core/io/modes_reader.h)
// and the live tracker (core/live/live_tracker.h) alike:
//   - an airborne position with an altitude in [kMinAltitudeM, kMaxAltitudeM] is a merger
//     position; the altitude is the one `altitude` names (core/io/altitude_source.h):
//       auto  the message's own: the GNSS height of TC 20-22, else the barometric altitude of
//             TC 9-18 (counted as a fallback);
//       baro  the barometric altitude of TC 9-18;
//       geo   the geometric altitude: the GNSS height of TC 20-22, or for TC 9-18
//             h_geo = h_baro + d, d the aircraft's latest GNSS-minus-barometric difference
//             (the velocity messages' GNSSBaroDiff, 25 ft steps, +-3137.5 ft) when
//             |t_position - t_d| <= max_velocity_age_s; without either the position has
//             none (altitude_unavailable);
//   - an identification gives the aircraft's callsign from then on (counted as ignored);
//   - every velocity (subtypes 1-4) with a GNSS-minus-barometric difference sets the
//     aircraft's difference (kept with altitude geo only);
//   - a ground velocity (subtypes 1, 2) with a finite speed, track and vertical rate is a
//     merger velocity, counted in FeedReport::velocity_records;
//   - every other record (identification, TC 29 / 31 status, airspeed velocities, velocities
//     without a vertical rate, positions without a usable altitude) is counted in
//     FeedReport::ignored_records.
// So each record ends in exactly one of velocity_records, ignored_records or a merger
// position. With a BroadcastLog, every position and velocity record's broadcast sigmas
// (core/io/modes/accuracy.h) are logged for the aircraft at the record's time.
// WARNING 1: the difference is the aircraft's at its velocity message; it changes with
//   height (geometric and pressure height steps differ by the ratio of the air's temperature
//   to ISA's: about 4 % per 10 K off ISA) and with the weather, so a difference up to
//   max_velocity_age_s old is off by its change since.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>

#include "core/io/altitude_source.h"
#include "core/io/broadcast_log.h"
#include "core/io/feed_report.h"
#include "core/io/modes/modes_decoder.h"
#include "core/io/position_velocity_merger.h"

namespace adsbtrack {

// "4b1a2c": the address as six lower-case hex digits.
std::string Icao24Hex(std::uint32_t address);

class ModesRecordRouter {
 public:
  // `report` and `sink` (and `log`, when given) must outlive the router.
  ModesRecordRouter(double max_velocity_age_s, FeedReport* report, SbsMessageSink* sink,
                    BroadcastLog* log = nullptr,
                    AltitudeSource altitude = AltitudeSource::kGeometricElseBarometric);

  // `line`: the record's position in its input (AdsbMessage::source_line).
  void Route(const modes::Record& record, int line);

  // The merger's DropSilent(before_s) (PositionVelocityMerger: the feed clock's elapsed time
  // with a clock, else the record time), and every GNSS-minus-barometric difference heard
  // before the message time `before_t_s` forgotten; returns the merger's count.
  size_t DropSilent(double before_s, double before_t_s);

  PositionVelocityMerger& merger() { return merger_; }
  const PositionVelocityMerger& merger() const { return merger_; }

 private:
  struct Difference {
    double t_s;
    double gnss_minus_baro_m;
  };

  FeedReport* report_;
  BroadcastLog* log_;
  AltitudeSource altitude_;
  double max_difference_age_s_;
  PositionVelocityMerger merger_;
  std::unordered_map<std::uint32_t, Difference> differences_;  // geo only, per address
};

}  // namespace adsbtrack
