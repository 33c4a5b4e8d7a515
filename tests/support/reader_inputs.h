// Synthetic inputs for the file readers' tests and benchmarks (core/io/opensky_reader.h,
// core/io/sbs_reader.h): one OpenSky state-vector row, and the two bulk texts whose read
// count the unit tests check and whose read time bench/micro/reader_benchmark.cc measures.
#pragma once

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

namespace adsbtrack::testing {

inline constexpr char kOpenSkyHeader[] =
    "time,icao24,lat,lon,velocity,heading,vertrate,callsign,onground,alert,spi,squawk,"
    "baroaltitude,geoaltitude,lastposupdate,lastcontact\n";

// One row; the state-vector `time` is lastposupdate rounded up, as OpenSky writes it.
inline std::string OpenSkyRow(const std::string& icao24, double lastposupdate_s, double lat_deg,
                              double lon_deg, const std::string& onground = "false",
                              const std::string& geoaltitude = "1050.0") {
  std::ostringstream row;
  row.precision(10);
  row << std::ceil(lastposupdate_s + 0.01) << "," << icao24 << "," << lat_deg << "," << lon_deg
      << ",100.0,90.0,-1.5,CALL,";
  row << onground << ",false,false,1000,1000.0," << geoaltitude << "," << lastposupdate_s << ","
      << lastposupdate_s + 0.3 << "\n";
  return row.str();
}

// The header and `rows` rows of four aircraft in turn, one row each 1 s of lastposupdate:
// every row is a message (no repeat, no gap), one flight per aircraft.
inline std::string OpenSkyBulkText(int rows) {
  std::string text = kOpenSkyHeader;
  text.reserve(140u * static_cast<size_t>(rows));
  const char* const icao[] = {"aaaaaa", "bbbbbb", "cccccc", "dddddd"};
  for (int i = 0; i < rows; ++i) {
    text += OpenSkyRow(icao[i % 4], 1.0e9 + i, 52.0 + 1e-6 * i, 5.0 + 1e-6 * i);
  }
  return text;
}

// `lines` dump1090 lines, one each 50 ms from 2016/01/27 17:20:00 (10^5 lines cross into the
// next hour), alternating MSG,4 (velocity) and MSG,3 (position) of five aircraft, each pair
// from one aircraft: every MSG,3 merges into a message, lines / 2 in all, one flight each.
inline std::string SbsBulkText(int lines) {
  std::string text;
  text.reserve(110u * static_cast<size_t>(lines));
  const char* const hex[] = {"AAAAAA", "BBBBBB", "CCCCCC", "DDDDDD", "EEEEEE"};
  char buffer[200];
  for (int i = 0; i < lines; ++i) {
    const int t_ms = 50 * i;
    const int whole = t_ms / 1000;
    const int ms = t_ms % 1000;
    const int h = 17 + whole / 3600, m = whole / 60 % 60, s = whole % 60;
    if (i % 2 == 0) {
      std::snprintf(buffer, sizeof(buffer),
                    "MSG,4,1,1,%s,1,2016/01/27,%02d:%02d:%02d.%03d,2016/01/27,"
                    "%02d:%02d:%02d.%03d,,,420,90,,,64,,,,,0\r\n",
                    hex[(i / 2) % 5], h, m, s, ms, h, m, s, ms);
    } else {
      std::snprintf(buffer, sizeof(buffer),
                    "MSG,3,1,1,%s,1,2016/01/27,%02d:%02d:%02d.%03d,2016/01/27,"
                    "%02d:%02d:%02d.%03d,,35000,,,52.%05d,5.%05d,,,,,,0\r\n",
                    hex[(i / 2) % 5], h, m, s, ms, h, m, s, ms, i % 100000, i % 100000);
    }
    text += buffer;
  }
  return text;
}

}  // namespace adsbtrack::testing
