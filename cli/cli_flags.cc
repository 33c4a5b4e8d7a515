#include "cli/cli_flags.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <utility>

#include "core/util/errors.h"
#include "core/util/range_check.h"

DEFINE_string(input, "",
              "input file ('-': standard input): flight CSV, Cartesian CSV, OpenSky, SBS-1 or raw "
              "Mode S (AVR, Beast, t_s,message CSV) (tune: FILE[,FILE...])");
DEFINE_string(output, "", "output file (written to a temporary name, then renamed)");
DEFINE_string(params, "", "parameters JSON (docs/interfaces.md); default: the documented defaults");
DEFINE_string(format, "auto",
              "input format: auto | flight | cartesian | opensky | sbs | avr | beast | modes-csv");
DEFINE_double(central_meridian_deg, std::numeric_limits<double>::quiet_NaN(),
              "Gauss-Krueger central meridian; default: the first fix's longitude");
DEFINE_string(noise, "estimate",
              "filter, track, crossval: measurement noise R from each track's noise estimate "
              "(estimate), or "
              "from the aircraft's broadcast NACp/NUCp and NACv over it (broadcast; Mode S "
              "input only, docs/interfaces.md)");
DEFINE_double(gap_s, 30.0, "a gap between messages longer than this (s) re-initialises the track");
DEFINE_bool(strict, false, "treat the first bad input row as an error instead of skipping it");
DEFINE_string(origin, "file",
              "grid of x_m, y_m: file (one grid at the file's first fix, shared by every "
              "track) | track (each track's own grid, central meridian and origin at its "
              "first fix)");
DEFINE_string(altitude, "auto",
              "feeds: which altitude the messages get: auto (geometric where the message has "
              "it, else barometric, counted as a fallback) | geo (geometric only) | baro "
              "(barometric only); with geo or baro a message without it is dropped and counted "
              "(altitude_unavailable in --metrics), never given the other (SBS-1 is barometric "
              "only; Mode S geo: TC 20-22, or barometric + the velocity messages' GNSS-baro "
              "difference)");
DEFINE_string(connect, "",
              "track, filter: read the feed from this TCP address HOST:PORT (dump1090/readsb "
              "serve SBS-1 on port 30003, AVR on 30002, Beast on 30005); track: empty is "
              "standard input; filter: records until the peer closes the connection or "
              "SIGINT/SIGTERM, then filters the recording");
DEFINE_int32(max_reconnects, -1,
             "track, filter --connect: consecutive reconnect attempts that deliver nothing "
             "before giving up with exit status 1 (a connection that delivers data resets the "
             "count; < 0: until a stop signal)");
DEFINE_double(status_every_s, 10.0,
              "track, filter --connect: seconds between status lines in the log (0: none)");
DEFINE_string(dataset, "", "dataset manifest (dataset.json, docs/interfaces.md)");
DEFINE_int32(epochs, 15, "RNN training epochs");

namespace adsbtrack {

std::string NumberAsWritten(double value) {
  if (std::isnan(value)) return "unset";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  // The fewest significant digits that read back exactly.
  char buffer[40];
  int digits = 1;
  for (; digits < 17; ++digits) {
    std::snprintf(buffer, sizeof(buffer), "%.*e", digits - 1, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  std::snprintf(buffer, sizeof(buffer), "%.*e", digits - 1, value);
  // buffer is [-]d[.ddd]e(+|-)XX: split mantissa and exponent.
  const std::string text = buffer;
  const size_t e = text.find('e');
  std::string mantissa = text.substr(0, e);
  const int exponent = std::atoi(text.c_str() + e + 1);
  if (value != 0.0 && (exponent < -3 || exponent >= 6)) {
    return mantissa + "e" + std::to_string(exponent);
  }
  // Fixed notation with exactly the digits needed.
  const int decimals = std::max(0, digits - 1 - exponent);
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, value);
  return buffer;
}

void RequireFlagInRange(const char* name, double value, double lo, double hi) {
  RequireInRange(std::string("--") + name, value, lo, hi);
}

void ValidateGridAndGapFlags() {
  // Unset is the flag's default, NaN; a NaN the user wrote is a bad value, not "unset".
  CheckGridAndGap("--",
                  FlagIsDefault("central_meridian_deg")
                      ? std::nullopt
                      : std::optional<double>(FLAGS_central_meridian_deg),
                  FLAGS_gap_s);
}

bool GridPerTrackFromFlag() { return GridPerTrackFromOrigin("--", FLAGS_origin); }

namespace {
std::set<std::string>& GivenFlags() {
  static std::set<std::string> given;
  return given;
}
}  // namespace

void NoteFlagGiven(const std::string& name) { GivenFlags().insert(name); }

bool FlagIsDefault(const char* name) {
  gflags::GetCommandLineFlagInfoOrDie(name);  // a name no flag has is a programming error
  return GivenFlags().count(name) == 0;
}

std::vector<std::string> FileListFlag(const char* flag, const std::string& list) {
  const std::string name = std::string("--") + flag;
  std::vector<std::string> files;
  size_t begin = 0;
  bool standard_input = false;
  while (begin <= list.size()) {
    const size_t end = std::min(list.find(',', begin), list.size());
    std::string file = list.substr(begin, end - begin);
    if (file.empty()) throw UsageError(name + ": an empty file name in '" + list + "'");
    if (file == "-") {
      if (standard_input) throw UsageError(name + ": standard input (-) given twice");
      standard_input = true;
    }
    files.push_back(std::move(file));
    begin = end + 1;
  }
  return files;
}

void RequireOutputDirectory(const char* flag, const std::string& dir) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(dir, error);
  if (std::filesystem::exists(status) && !std::filesystem::is_directory(status)) {
    throw UsageError("--" + std::string(flag) + "=" + dir +
                     ": exists and is not a directory");
  }
}

}  // namespace adsbtrack
