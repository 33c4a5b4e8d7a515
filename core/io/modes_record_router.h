// Decoded Mode S records (core/io/modes/modes_decoder.h) into the one position/velocity
// merge (core/io/position_velocity_merger.h), for the file reader (core/io/modes_reader.h)
// and the live tracker (core/live/live_tracker.h) alike:
//   - an airborne position with an altitude in [kMinAltitudeM, kMaxAltitudeM] is a merger
//     position; the altitude is the one `altitude` names (core/io/altitude_source.h: the GNSS
//     height of TC 20-22, the barometric altitude of TC 9-18, or the first else the second);
//   - an identification gives the aircraft's callsign from then on (counted as ignored);
//   - a ground velocity (subtypes 1, 2) with a finite speed, track and vertical rate is a
//     merger velocity, counted in FeedReport::velocity_records;
//   - every other record (identification, TC 29 / 31 status, airspeed velocities, velocities
//     without a vertical rate, positions without a usable altitude) is counted in
//     FeedReport::ignored_records.
// So each record ends in exactly one of velocity_records, ignored_records or a merger
// position. With a BroadcastLog, every position and velocity record's broadcast sigmas
// (core/io/modes/accuracy.h) are logged for the aircraft at the record's time.
#pragma once

#include <cstdint>
#include <string>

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

  PositionVelocityMerger& merger() { return merger_; }
  const PositionVelocityMerger& merger() const { return merger_; }

 private:
  FeedReport* report_;
  BroadcastLog* log_;
  AltitudeSource altitude_;
  PositionVelocityMerger merger_;
};

}  // namespace adsbtrack
