#include "plots/tick_formats.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>

namespace adsbtrack {
namespace plots {
namespace {

constexpr double kDay_s = 86400.0;

// The broken-down UTC time of t_s rounded to the millisecond, and the tenths.
struct ClockTime {
  std::tm tm{};
  int tenths = 0;
};

ClockTime ToClock(double t_s) {
  const double ms = std::round(t_s * 1000.0);
  const double whole_s = std::floor(ms / 1000.0);
  ClockTime clock;
  clock.tenths = static_cast<int>((ms - whole_s * 1000.0) / 100.0);
  const std::time_t seconds = static_cast<std::time_t>(whole_s);
  gmtime_r(&seconds, &clock.tm);
  return clock;
}

std::string Date(const std::tm& tm) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%04d-%02d-%02d", tm.tm_year + 1900, tm.tm_mon + 1,
                tm.tm_mday);
  return buffer;
}

}  // namespace

bool IsUnixClockTime(double t_s) {
  return t_s >= kEarliestClockTime_s && t_s <= kLatestClockTime_s;
}

Ticks UtcClockTicks(double lo_s, double hi_s, int target_count) {
  const double span = hi_s - lo_s;
  if (!(span > 0.0) || !std::isfinite(span) || span < 2.0) {
    return LinearTicks(lo_s, hi_s, target_count);  // below 2 s: decimals of a second
  }
  static const double kSteps_s[] = {1,    2,    5,    10,   15,    30,    60,    120,   300,
                                    600,  900,  1800, 3600, 7200,  10800, 21600, 43200, kDay_s};
  const double wanted = span / std::max(1, target_count);
  double step = 0.0;
  for (double candidate : kSteps_s) {
    if (candidate >= wanted) {
      step = candidate;
      break;
    }
  }
  if (step == 0.0) step = kDay_s * std::ceil(wanted / kDay_s);
  Ticks ticks;
  ticks.step = step;
  ticks.major = MultiplesOfStep(lo_s, hi_s, step);
  return ticks.major.size() >= 2 ? ticks : LinearTicks(lo_s, hi_s, target_count);
}

std::string FormatClockTick(double t_s, double step_s) {
  if (!std::isfinite(t_s)) return "";
  const ClockTime clock = ToClock(t_s);
  if (step_s >= kDay_s) return Date(clock.tm);
  char buffer[32];
  if (step_s < 1.0) {
    std::snprintf(buffer, sizeof(buffer), "%02d:%02d:%02d.%d", clock.tm.tm_hour, clock.tm.tm_min,
                  clock.tm.tm_sec, clock.tenths);
  } else {
    std::snprintf(buffer, sizeof(buffer), "%02d:%02d:%02d", clock.tm.tm_hour, clock.tm.tm_min,
                  clock.tm.tm_sec);
  }
  return buffer;
}

std::string UtcDate(double t_s) { return std::isfinite(t_s) ? Date(ToClock(t_s).tm) : ""; }

std::string UtcClockAxisLabel(double lo_s, double hi_s) {
  const std::string first = UtcDate(lo_s), last = UtcDate(hi_s);
  if (first == last) return "time UTC on " + first + " [HH:MM:SS]";
  return "time UTC, " + first + " to " + last + " [HH:MM:SS]";
}

std::string FormatDegreeTick(double value_deg, double step_deg, char positive, char negative) {
  const std::string magnitude = FormatLinearTick(std::fabs(value_deg), step_deg);
  if (magnitude.find_first_not_of("0.") == std::string::npos) return "0";
  return magnitude + " " + (value_deg > 0.0 ? positive : negative);
}

std::string FormatTick(TickFormat format, double value, double step) {
  switch (format) {
    case TickFormat::kUtcClock:
      return FormatClockTick(value, step);
    case TickFormat::kLongitude:
      return FormatDegreeTick(value, step, 'E', 'W');
    case TickFormat::kLatitude:
      return FormatDegreeTick(value, step, 'N', 'S');
    case TickFormat::kNumber:
      break;
  }
  return FormatLinearTick(value, step);
}

}  // namespace plots
}  // namespace adsbtrack
