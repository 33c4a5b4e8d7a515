// adsbtrack plot --results=DIR/results.json --out=DIR
// adsbtrack plot --estimates=EST.csv [--input=RAW] [--track=ICAO24[:SEGMENT]]
//                [--max_tracks=20] [--units=si|aviation|fl] [--map=lonlat|enu] --out=DIR
// Redraws the benchmark figures from saved results (plots/results_figures.h), or draws the
// figures of any filtered recording per aircraft, an overview map and index.html
// (plots/estimate_figures.h); off-screen, PNG.
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/cli_flags.h"
#include "core/io/altitude_source.h"
#include "core/util/errors.h"
#include "core/io/json.h"
#include "plots/figures_loader.h"

DEFINE_string(results, "", "results.json written by `adsbtrack bench`");
DEFINE_string(estimates, "",
              "an estimate CSV, as filter, track and bench write it; the figures of each of "
              "its tracks");
DEFINE_string(track, "",
              "with --estimates: only this track, ICAO24 or ICAO24:SEGMENT (a file without "
              "icao24: track:SEGMENT)");
DEFINE_int32(max_tracks, 20,
             "with --estimates: at most this many aircraft, those with the most rows "
             "(messages) (1-50)");
DEFINE_string(units, "si",
              "with --estimates: si (m, m/s), aviation (altitude ft, speed kt, vertical "
              "rate ft/min, map distances NM) or fl (aviation with the altitude in flight "
              "levels, alt_m / 30.48 m: a true FL for a barometric altitude, filter "
              "--altitude=baro)");
DEFINE_string(map, "lonlat",
              "with --estimates: the map axes, lonlat (degrees, equirectangular) or enu (km "
              "east and north of a named origin); input without lon_deg/lat_deg: the grid");
// --out is defined in cli_simulate.cc (one definition per program).
DECLARE_string(out);

namespace adsbtrack {
namespace {

// plot reads its files twice (the aircraft, then the rows of those drawn), so each must be
// a regular file; the reason a path is not one, as `filter`'s readers give it.
void RequireRegularFile(const std::string& path) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (!std::filesystem::exists(status)) throw InputError(path, 0, "", "no such file");
  if (std::filesystem::is_directory(status)) {
    throw InputError(path, 0, "", "is a directory, not a file");
  }
  if (!std::filesystem::is_regular_file(status)) {
    throw InputError(path, 0, "", "not a regular file (a FIFO or a device): plot reads its "
                                  "files twice");
  }
}

// The left-out aircraft the warning names (index.html lists them all).
constexpr size_t kNamedLeftOut = 10;

int PlotEstimates() {
  RequireFlagInRange("max_tracks", FLAGS_max_tracks, 1, 50);
  if (FLAGS_units != "si" && FLAGS_units != "aviation" && FLAGS_units != "fl") {
    throw UsageError("--units must be si, aviation or fl, not '" + FLAGS_units + "'");
  }
  if (FLAGS_map != "lonlat" && FLAGS_map != "enu") {
    throw UsageError("--map must be lonlat or enu, not '" + FLAGS_map + "'");
  }
  ValidateGridAndGapFlags();
  GridPerTrackFromFlag();  // validates --origin
  for (const std::string& path : {FLAGS_estimates, FLAGS_input}) {
    if (!path.empty()) RequireRegularFile(path);
  }
  Json request = Json::Object();
  request.Set("estimates", Json(FLAGS_estimates));
  request.Set("input", Json(FLAGS_input));
  request.Set("format", Json(FLAGS_format));
  request.Set("origin", Json(FLAGS_origin));
  if (std::isfinite(FLAGS_central_meridian_deg)) {
    request.Set("central_meridian_deg", Json(FLAGS_central_meridian_deg));
  }
  request.Set("gap_s", Json(FLAGS_gap_s));
  ParseAltitudeSource(FLAGS_altitude);  // validates --altitude
  request.Set("altitude", Json(FLAGS_altitude));
  request.Set("track", Json(FLAGS_track));
  request.Set("max_tracks", Json(FLAGS_max_tracks));
  request.Set("units", Json(FLAGS_units));
  request.Set("map", Json(FLAGS_map));
  request.Set("out", Json(FLAGS_out));
  std::vector<std::string> left_out;
  size_t left_out_count = 0;
  const std::vector<std::string> written =
      WriteEstimateFiguresWithPlugin(request, &left_out, &left_out_count);
  for (const std::string& path : written) LOG(INFO) << "plot: wrote " << path;
  if (left_out_count > 0) {
    std::string names;
    for (size_t i = 0; i < left_out.size() && i < kNamedLeftOut; ++i) {
      names += (i == 0 ? "" : ", ") + left_out[i];
    }
    if (left_out_count > kNamedLeftOut) names += ", ...";
    LOG(WARNING) << "plot: " << left_out_count << " more aircraft not drawn (--max_tracks="
                 << FLAGS_max_tracks << " keeps those with the most rows; index.html names "
                 << "the longest 1000; choose one with --track=ICAO24[:SEGMENT]): " << names;
  }
  return 0;
}

}  // namespace

int RunPlotCommand() {
  if (FLAGS_results.empty() == FLAGS_estimates.empty()) {
    throw UsageError("plot needs one of --results=DIR/results.json and --estimates=EST.csv");
  }
  if (FLAGS_out.empty()) throw UsageError("--out=DIR is required");
  RequireOutputDirectory("out", FLAGS_out);
  if (!FLAGS_estimates.empty()) return PlotEstimates();
  if (!FLAGS_input.empty() || !FLAGS_track.empty()) {
    throw UsageError("--input and --track go with --estimates, not --results");
  }
  RequireRegularFile(FLAGS_results);
  // The text as read (bounded, core/io/json.h): the plugin keeps only what the figures
  // read of it, and its messages give the file's lines.
  const std::string results = ReadJsonText(FLAGS_results);
  const std::string results_dir =
      std::filesystem::absolute(FLAGS_results).parent_path().string();
  const std::vector<std::string> written =
      WriteAllFiguresFromTextWithPlugin(results, results_dir, FLAGS_out, FLAGS_results);
  for (const std::string& path : written) LOG(INFO) << "plot: wrote " << path;
  return 0;
}

}  // namespace adsbtrack
