#include "cli/cli_flags.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include "core/errors.h"

DEFINE_string(input, "", "input file: flight CSV, Cartesian CSV, OpenSky or SBS (tune: CSV[,CSV...])");
DEFINE_string(output, "", "output file (written to a temporary name, then renamed)");
DEFINE_string(params, "", "parameters JSON (INTERFACES.md); default: the documented defaults");
DEFINE_string(format, "auto", "input format: auto | flight | cartesian | opensky | sbs");
DEFINE_double(central_meridian_deg, std::numeric_limits<double>::quiet_NaN(),
              "Gauss-Krueger central meridian; default: the first fix's longitude");
DEFINE_double(gap_s, 30.0, "a gap between messages longer than this (s) re-initialises the track");
DEFINE_bool(strict, false, "treat the first bad input row as an error instead of skipping it");
DEFINE_string(dataset, "", "dataset manifest (dataset.json, INTERFACES.md)");
DEFINE_int32(epochs, 15, "RNN training epochs");

namespace adsbtrack {

void RequireFlagInRange(const char* name, double value, double lo, double hi) {
  if (value >= lo && value <= hi) return;  // false for NaN
  std::ostringstream message;
  message << "--" << name << " must be in [" << lo << ", " << hi << "] (got " << value << ")";
  throw UsageError(message.str());
}

void ValidateGridAndGapFlags() {
  if (!std::isnan(FLAGS_central_meridian_deg)) {
    RequireFlagInRange("central_meridian_deg", FLAGS_central_meridian_deg, -180.0, 180.0);
  }
  if (!(FLAGS_gap_s > 0.0)) throw UsageError("--gap_s must be > 0");
  RequireFlagInRange("gap_s", FLAGS_gap_s, 0.0, kMaxGapS);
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
