// Which altitude a feed reader gives its messages (`--altitude`, the Python `altitude=`):
//   auto  per message the geometric (GNSS height above the WGS84 ellipsoid) altitude where
//         the message has one, else the barometric (pressure altitude, 1013.25 hPa); each
//         barometric one is counted as a fallback (ReadReport::altitude_fallbacks);
//   geo   the geometric altitude only;
//   baro  the barometric altitude only.
// With geo or baro a message without that altitude has none: it is dropped and counted
// (ReadReport::altitude_unavailable; within the readers' own tallies, as a missing value
// for OpenSky, SBS-1 and feed tables, as an ignored record for Mode S), never given the
// other one. Where each format has which: OpenSky geoaltitude / baroaltitude; SBS-1 MSG,3
// barometric only; Mode S TC 20-22 geometric, TC 9-18 barometric, and with geo also a
// TC 9-18 barometric altitude plus the aircraft's GNSS-minus-barometric difference from its
// velocity messages (core/io/modes_record_router.h).
//
// WARNING 1: the two differ by tens of metres (about 60 m in the Lelystad sample): auto
//   can mix them within one track.
#pragma once

#include <string>

namespace adsbtrack {

enum class AltitudeSource {
  kGeometricElseBarometric,  // auto
  kGeometric,                // geo
  kBarometric,               // baro
};

// "auto" (also "geo-else-baro") | "geo" | "baro"; anything else is a UsageError naming
// --altitude.
AltitudeSource ParseAltitudeSource(const std::string& text);
// "auto", "geo" or "baro".
const char* AltitudeSourceName(AltitudeSource source);

}  // namespace adsbtrack
