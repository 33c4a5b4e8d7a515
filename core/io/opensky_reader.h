// Reader for OpenSky Network state-vector CSV (the historical `state_vectors_data4`
// export) into Flights, one per aircraft and continuous segment (feed_segmenter.h).
//
// Columns are found by header name, in any order; extra columns are ignored:
//   time, icao24, lat, lon, velocity, heading, vertrate, callsign, onground, alert, spi,
//   squawk, baroaltitude, geoaltitude, lastposupdate, lastcontact[, hour]
// Units: degrees (WGS84), m/s, m, UNIX seconds (UTC). Needed: icao24, lat, lon, velocity,
// heading, vertrate, lastposupdate or time, and the altitude column(s) the option asks
// for; onground is optional (absent: every row is taken as airborne), and so is callsign
// (AdsbMessage::callsign; a row without one takes its aircraft's latest, feed_segmenter.h).
//
// Each row becomes an AdsbMessage in the ADS-B form (kGroundSpeedTrackVrate):
//   t_s = lastposupdate (time of the last real position report) when the column exists,
//         else time;
//   speed_mps = velocity (horizontal ground speed), heading_deg = heading (track, clockwise
//   from true north), vrate_mps = vertrate, alt_m per AltitudeSource below.
// Rows are then judged in this order (the first that applies):
//   - too few fields for the columns used: skipped, counted, warned;
//   - on the ground (onground true/True/TRUE/1; false/False/FALSE/0/empty are airborne,
//     anything else is a bad value): dropped, counted in on_ground;
//   - missing a needed value (empty, NA, null): skipped, counted, not warned;
//   - a bad value (text in a number, NaN/Inf, an icao24 that is not 6 hex digits, a callsign
//     that is not one (core/track/callsign.h), impossible values: limits in
//     feed_report.h): skipped, counted, warned as
//     `file:line: field: reason` (capped, FeedReadOptions::max_line_warnings);
//   - a repeat of the aircraft's previous lastposupdate (the state vector's 1 s grid
//     repeating the last known position): dropped as a duplicate by the segmenter.
//
// WARNING 1: geoaltitude (GNSS height) and baroaltitude (pressure altitude, 1013.25 hPa)
//   differ by tens of metres (about 60 m in the Lelystad sample). The default per-row
//   fallback (core/io/altitude_source.h) keeps rows that lack geoaltitude but can mix the
//   two references within one track; each such row is counted in
//   FeedReport::altitude_fallbacks. kGeometric (a row without geoaltitude is a missing
//   value, counted in altitude_unavailable) keeps a track on one reference.
// WARNING 2: `velocity`, `heading` and `vertrate` are the last values received, which
//   may be up to lastcontact - lastposupdate older or newer than the position.
#pragma once

#include <istream>
#include <string>
#include <vector>

#include "core/track/flight.h"
#include "core/io/altitude_source.h"
#include "core/io/feed_report.h"
#include "core/io/feed_segmenter.h"

namespace adsbtrack {

struct OpenSkyReadOptions {
  FeedReadOptions feed;
  AltitudeSource altitude = AltitudeSource::kGeometricElseBarometric;
};

// Reads `path`. Throws InputError when the file cannot be opened, has no header, lacks a
// needed column (the message names it), or yields no flight at all. `report` may be null.
std::vector<Flight> ReadOpenSkyFile(const std::string& path, const OpenSkyReadOptions& options,
                                    FeedReport* report = nullptr);

// The same from a stream; `name` is the file name used in messages and Flight::source.
std::vector<Flight> ReadOpenSky(std::istream& in, const std::string& name,
                                const OpenSkyReadOptions& options,
                                FeedReport* report = nullptr);

// The same rows for the streaming `filter` (core/pipeline/feed_stream.h): the messages go to
// `spill` as their aircraft leave view (core/io/feed_segmenter.h); returns the kept
// segments, sorted as ReadOpenSky's flights, and their ids in the spill. Throws as
// ReadOpenSky. `report` and `stats` may be null.
std::vector<FeedSegment> ReadOpenSkySegments(std::istream& in, const std::string& name,
                                             const OpenSkyReadOptions& options,
                                             SegmentSpill* spill, FeedReport* report = nullptr,
                                             SegmenterStats* stats = nullptr);

}  // namespace adsbtrack
