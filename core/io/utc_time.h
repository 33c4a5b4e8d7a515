// UNIX time as ISO 8601 UTC text with milliseconds, 2018-05-30T16:59:58.707Z: the estimate
// CSV's time_utc and the map exports' times (core/io/estimate_csv.h, estimate_export.h).
//
// t_s is rounded to the nearest millisecond (halves away from zero); the calendar is the
// proleptic Gregorian one, without leap seconds (as UNIX time). Defined for
// 0 <= t_s < kMaxUtcTimeS (1970-01-01T00:00:00.000Z to 9999-12-31T23:59:59.999Z);
// anything else, NaN included, has no text.
#pragma once

#include <string>

namespace adsbtrack {

inline constexpr double kMaxUtcTimeS = 253402300800.0;  // 10000-01-01T00:00:00Z

// Appends the text (24 bytes) to *out; nothing outside the range above. Returns whether
// it appended.
bool AppendUtcTime(std::string* out, double t_s);

}  // namespace adsbtrack
