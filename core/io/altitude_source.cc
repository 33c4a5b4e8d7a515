#include "core/io/altitude_source.h"

#include "core/util/errors.h"

namespace adsbtrack {

AltitudeSource ParseAltitudeSource(const std::string& text) {
  if (text == "auto" || text == "geo-else-baro") return AltitudeSource::kGeometricElseBarometric;
  if (text == "geo") return AltitudeSource::kGeometric;
  if (text == "baro") return AltitudeSource::kBarometric;
  throw UsageError("--altitude must be auto, geo or baro (got '" + text + "')");
}

const char* AltitudeSourceName(AltitudeSource source) {
  switch (source) {
    case AltitudeSource::kGeometricElseBarometric: return "auto";
    case AltitudeSource::kGeometric: return "geo";
    case AltitudeSource::kBarometric: return "baro";
  }
  return "unknown";
}

}  // namespace adsbtrack
