// Reader for raw Mode S recordings (DF17/18 extended squitter), into Flights, one per
// aircraft and continuous segment (feed_segmenter.h), for `filter`:
//   - avr:       AVR text as dump1090 / readsb serve it on port 30002, with the `@` + 12 hex
//                digit 12 MHz receiver counter (`--net-ro-port` with MLAT timestamps);
//   - beast:     Beast binary as on port 30005 (core/io/modes/beast.h);
//   - modes-csv: a CSV of `t_s,message` (UNIX seconds, the message in hex), as pyModeS users
//                keep them.
// Decoding: core/io/modes/ (CRC, CPR global from an even/odd pair at most 10 s apart, else
// local from the aircraft's last position within 30 s; nothing guessed). The airborne
// positions and the ground velocities are merged per aircraft by the rule of
// core/io/position_velocity_merger.h (SbsReadOptions::max_velocity_age_s); the altitude is
// SbsReadOptions::altitude's (core/io/altitude_source.h): by default the GNSS height where
// the message carries it (TC 20-22), else the barometric altitude; geo also takes the
// barometric altitude plus the GNSS-baro difference of the velocity messages
// (core/io/modes_record_router.h); a position without the chosen one is an ignored record.
// Counting (FeedReport): rows_read = frames decoded; undecoded_messages: bad CRC, unsupported
// formats, no CPR pair yet, ...; ignored_records: identifications (whose callsign becomes
// the aircraft's, AdsbMessage::callsign, position_velocity_merger.h), status messages,
// airspeed velocities and velocities without a vertical rate; the log line lists the
// decoder's outcomes by reason.
//
// WARNING 1: a recording holds no wall-clock time for a receiver counter: avr and beast times
//   are seconds from the first timed frame (t_s starts at 0, not at a UTC date). AVR lines
//   without `@` carry no time at all and are refused (the live tracker stamps them on
//   arrival instead).
// WARNING 2: the barometric altitude is pressure altitude (1013.25 hPa), not height above
//   the ellipsoid of lat/lon.
#pragma once

#include <istream>
#include <string>
#include <vector>

#include "core/io/broadcast_log.h"
#include "core/io/feed_format.h"
#include "core/io/feed_report.h"
#include "core/io/feed_segmenter.h"
#include "core/io/sbs_merger.h"
#include "core/track/flight.h"

namespace adsbtrack {

// `format` is kAvr, kBeast or kModesCsv. Throws InputError when nothing usable is decoded.
// With `log`, every aircraft's broadcast accuracy categories over time (core/io/broadcast_log.h).
std::vector<Flight> ReadModes(std::istream& in, const std::string& name, FeedFormat format,
                              const SbsReadOptions& options, FeedReport* report = nullptr,
                              BroadcastLog* log = nullptr);

// The same for the streaming `filter` (as ReadSbsSegments). With `log`, every aircraft's
// broadcast accuracy categories over time (core/io/broadcast_log.h).
std::vector<FeedSegment> ReadModesSegments(std::istream& in, const std::string& name,
                                           FeedFormat format, const SbsReadOptions& options,
                                           SegmentSpill* spill, FeedReport* report = nullptr,
                                           SegmenterStats* stats = nullptr,
                                           BroadcastLog* log = nullptr);

}  // namespace adsbtrack
