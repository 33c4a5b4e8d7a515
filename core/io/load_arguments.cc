#include "core/io/load_arguments.h"

#include "core/util/errors.h"
#include "core/util/range_check.h"

namespace adsbtrack {

void CheckGridAndGap(const std::string& prefix, std::optional<double> central_meridian_deg,
                     double gap_s) {
  if (central_meridian_deg) {
    RequireInRange(prefix + "central_meridian_deg", *central_meridian_deg, -180.0, 180.0);
  }
  if (!(gap_s > 0.0)) throw UsageError(prefix + "gap_s must be > 0");
  RequireInRange(prefix + "gap_s", gap_s, 0.0, kMaxGapS);
}

bool GridPerTrackFromOrigin(const std::string& prefix, const std::string& origin) {
  if (origin == "file") return false;
  if (origin == "track") return true;
  throw UsageError(prefix + "origin must be file or track (got '" + origin + "')");
}

}  // namespace adsbtrack
