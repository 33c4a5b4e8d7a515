// A synthetic SBS-1 (BaseStation) feed for the live tracker's tests and benchmarks:
// `aircraft` aircraft flying east at 100 m/s on a grid of start points near 47 N 8 E, one
// MSG,4 (velocity) then one MSG,3 (position) per aircraft and second of feed time, so
// every position merges with a fresh velocity: positions in = estimates out.
#pragma once

#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>

namespace adsbtrack::testing {

// 2023-11-14 22:13:20 UTC.
inline constexpr double kFeedStartS = 1.7e9;

// "YYYY/MM/DD,HH:MM:SS.fff" of UNIX seconds t_s (UTC), as dump1090 prints it.
inline std::string SbsDateTime(double t_s) {
  const double whole = std::floor(t_s);
  int ms = static_cast<int>(std::lround((t_s - whole) * 1000.0));
  std::time_t seconds = static_cast<std::time_t>(whole);
  if (ms == 1000) {
    ms = 0;
    ++seconds;
  }
  std::tm tm{};
  gmtime_r(&seconds, &tm);
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), "%04d/%02d/%02d,%02d:%02d:%02d.%03d", tm.tm_year + 1900,
                tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, ms);
  return buffer;
}

inline std::string SbsHex(int aircraft) {
  char buffer[16];
  std::snprintf(buffer, sizeof(buffer), "%06x", 0x400000 + (aircraft & 0x3fffff));
  return buffer;
}

inline std::string SbsPosition(const std::string& hex, double t_s, double lat_deg,
                               double lon_deg, double alt_ft) {
  const std::string when = SbsDateTime(t_s);
  char values[96];
  std::snprintf(values, sizeof(values), "%.0f,,,%.5f,%.5f", alt_ft, lat_deg, lon_deg);
  return "MSG,3,1,1," + hex + ",1," + when + "," + when + ",," + values + ",,,,,,0\n";
}

inline std::string SbsVelocity(const std::string& hex, double t_s, double speed_kt,
                               double track_deg, double vrate_fpm) {
  const std::string when = SbsDateTime(t_s);
  char values[64];
  std::snprintf(values, sizeof(values), "%.0f,%.0f,,,%.0f", speed_kt, track_deg, vrate_fpm);
  return "MSG,4,1,1," + hex + ",1," + when + "," + when + ",,," + values + ",,,,,0\n";
}

// The two lines of aircraft `a` at second `step` of the feed (t = start + step + a 1e-4 s).
inline std::string SbsAircraftSecond(int a, int step, double start_s = kFeedStartS) {
  const double t_s = start_s + step + 1e-4 * (a % 5000);
  const double lat_deg = 47.0 + 0.02 * (a % 50);
  const double lon_deg = 8.0 + 0.02 * ((a / 50) % 50) + step * 100.0 / 75800.0;
  const std::string hex = SbsHex(a);
  return SbsVelocity(hex, t_s, 194.0, 90.0, 0.0) +
         SbsPosition(hex, t_s, lat_deg, lon_deg, 30000.0 + 10.0 * (a % 7));
}

// `seconds` seconds of feed from `aircraft` aircraft (2 lines per aircraft and second).
inline std::string SbsFeed(int aircraft, int seconds, double start_s = kFeedStartS) {
  std::string feed;
  for (int step = 0; step < seconds; ++step) {
    for (int a = 0; a < aircraft; ++a) feed += SbsAircraftSecond(a, step, start_s);
  }
  return feed;
}

}  // namespace adsbtrack::testing
