#include "core/io/utc_time.h"

#include <cmath>
#include <cstdint>
#include <cstdio>

namespace adsbtrack {
namespace {

// Year, month, day of a count of days since 1970-01-01 (H. Hinnant, "chrono-compatible
// low-level date algorithms", civil_from_days), for days >= 0.
void CivilFromDays(int64_t days, int64_t* year, int* month, int* day) {
  const int64_t z = days + 719468;
  const int64_t era = z / 146097;
  const int64_t doe = z - era * 146097;                                  // [0, 146096]
  const int64_t yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;  // [0, 399]
  const int64_t doy = doe - (365 * yoe + yoe / 4 - yoe / 100);          // [0, 365]
  const int64_t mp = (5 * doy + 2) / 153;                                // [0, 11]
  *day = static_cast<int>(doy - (153 * mp + 2) / 5 + 1);
  *month = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  *year = yoe + era * 400 + (*month <= 2 ? 1 : 0);
}

}  // namespace

bool AppendUtcTime(std::string* out, double t_s) {
  if (!(t_s >= 0.0 && t_s < kMaxUtcTimeS)) return false;
  // t_s < 2.6e11 s: t_s * 1000 < 2.6e14 < 2^53, exact to well under a millisecond.
  const int64_t ms_total = static_cast<int64_t>(std::llround(t_s * 1000.0));
  if (ms_total >= static_cast<int64_t>(kMaxUtcTimeS) * 1000) return false;
  const int64_t seconds = ms_total / 1000;
  const int ms = static_cast<int>(ms_total % 1000);
  const int64_t days = seconds / 86400;
  const int second_of_day = static_cast<int>(seconds % 86400);
  int64_t year = 0;
  int month = 0, day = 0;
  CivilFromDays(days, &year, &month, &day);
  char buffer[40];
  const int n = std::snprintf(buffer, sizeof(buffer), "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ",
                              static_cast<int>(year), month, day, second_of_day / 3600,
                              second_of_day / 60 % 60, second_of_day % 60, ms);
  out->append(buffer, static_cast<size_t>(n));
  return true;
}

}  // namespace adsbtrack
