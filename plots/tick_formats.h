// Tick labels that are not plain numbers: UTC clock times on a time axis of UNIX seconds,
// and longitudes / latitudes in degrees on a map.
//
// Clock ticks: for an axis of UNIX seconds t_s (UTC, no leap seconds: every day is 86400 s)
// the step is the smallest of 1, 2, 5, 10, 15, 30 s, 1, 2, 5, 10, 15, 30 min, 1, 2, 3, 6,
// 12 h, 1 day at least (hi - lo) / target_count (the nice linear step below 1 s, whole
// days above one), and the ticks are the multiples of it: every tick is a round clock
// time, aligned to UTC midnight. Labels are "HH:MM:SS" ("HH:MM:SS.s" below a 1 s step,
// "YYYY-MM-DD" for steps of a day or more); the date goes in the axis label
// (UtcClockAxisLabel).
// Degree ticks: the linear ticks (ticks.h) of the degrees, labelled with as many decimals as
// the step needs and a hemisphere: "7.25 E", "0.5 W", "46.1 N", "0" on the equator or the
// prime meridian. (The Hershey fonts have no degree sign; the axis label says [deg].)
#pragma once

#include <string>

#include "plots/ticks.h"

namespace adsbtrack {
namespace plots {

enum class TickFormat {
  kNumber,     // FormatLinearTick / FormatLogTick
  kUtcClock,   // the value is UNIX seconds
  kLongitude,  // degrees east
  kLatitude,   // degrees north
};

// Earliest and latest t_s read as UNIX seconds for a clock axis (1990-01-01 and
// 2100-01-01 UTC): a recording's t_s outside them (a simulation's 0 .. 600 s) is drawn as
// plain seconds.
inline constexpr double kEarliestClockTime_s = 631152000.0;
inline constexpr double kLatestClockTime_s = 4102444800.0;
bool IsUnixClockTime(double t_s);

// Clock ticks for [lo_s, hi_s] (UNIX seconds) with about `target_count` intervals.
Ticks UtcClockTicks(double lo_s, double hi_s, int target_count);

// "HH:MM:SS" of t_s, with a tenth of a second when step_s < 1, "YYYY-MM-DD" when
// step_s >= 86400. t_s is rounded to the millisecond first (no 12:59:59 for 13:00:00).
std::string FormatClockTick(double t_s, double step_s);

// "YYYY-MM-DD" of t_s (UTC).
std::string UtcDate(double t_s);

// The x label of a clock axis over [lo_s, hi_s]: "time UTC on 2018-08-01 [HH:MM:SS]", or
// "time UTC, 2018-08-01 to 2018-08-02 [HH:MM:SS]" across midnight.
std::string UtcClockAxisLabel(double lo_s, double hi_s);

// A degree label as above; `positive` and `negative` are the hemisphere letters ('E',
// 'W' or 'N', 'S').
std::string FormatDegreeTick(double value_deg, double step_deg, char positive, char negative);

// The label of `value` on an axis of `format` whose ticks have step `step` (linear axes).
std::string FormatTick(TickFormat format, double value, double step);

}  // namespace plots
}  // namespace adsbtrack
