// libadsbtrack_figures.so: WriteAllFigures and WriteEstimateFigures behind the C interface
// of figures_plugin.h.
#include "plots/figures_plugin.h"

#include <cstring>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include "core/io/altitude_source.h"
#include "core/util/errors.h"
#include "core/io/json.h"
#include "plots/estimate_figures.h"
#include "plots/results_figures.h"

namespace {

void CopyMessage(const char* message, char* error, size_t error_size) {
  if (error == nullptr || error_size == 0) return;
  std::strncpy(error, message, error_size - 1);
  error[error_size - 1] = '\0';
}

// Runs `write` (returning the paths written), reports each path, and turns exceptions into
// the interface's statuses: 2 for bad input or usage, 3 for out of memory, 1 for anything
// else.
template <class Write>
int Guarded(Write write, AdsbtrackFigureWritten written, void* context, char* error,
            size_t error_size) {
  try {
    const std::vector<std::string> paths = write();
    if (written != nullptr) {
      for (const std::string& path : paths) written(path.c_str(), context);
    }
    return 0;
  } catch (const adsbtrack::InputError& e) {
    CopyMessage(e.what(), error, error_size);
    return 2;
  } catch (const adsbtrack::UsageError& e) {
    CopyMessage(e.what(), error, error_size);
    return 2;
  } catch (const std::bad_alloc&) {
    CopyMessage("out of memory", error, error_size);
    return 3;
  } catch (const std::exception& e) {
    CopyMessage(e.what(), error, error_size);
    return 1;
  } catch (...) {
    CopyMessage("unknown error while drawing the figures", error, error_size);
    return 1;
  }
}

}  // namespace

extern "C" __attribute__((visibility("default"))) int adsbtrack_write_all_figures_v1(
    const char* results_json, const char* results_dir, const char* out_dir,
    const char* results_name, AdsbtrackFigureWritten written, void* context, char* error,
    size_t error_size) {
  return Guarded(
      [&] {
        const adsbtrack::Json results = adsbtrack::Json::Parse(
            results_json, results_name, adsbtrack::plots::ResultsFiguresKeep());
        return adsbtrack::plots::WriteAllFigures(results, results_dir, out_dir, results_name);
      },
      written, context, error, error_size);
}

namespace {

// The request of adsbtrack_write_estimate_figures_v1 and _v2 (figures_plugin.h).
adsbtrack::plots::EstimateFigureRequest ParseEstimateRequest(const char* request_json) {
  const adsbtrack::Json json = adsbtrack::Json::Parse(request_json, "plot request");
  adsbtrack::plots::EstimateFigureRequest request;
  request.estimates_path = json.Find("estimates")->string();
  request.input_path = json.Find("input")->string();
  request.input_format = json.Find("format")->string();
  request.load.grid_per_track = json.Find("origin")->string() == "track";
  if (const adsbtrack::Json* meridian = json.Find("central_meridian_deg")) {
    request.load.grid.central_meridian_deg = meridian->number();
  }
  request.load.gap_s = json.Find("gap_s")->number();
  if (const adsbtrack::Json* altitude = json.Find("altitude")) {
    request.load.altitude = adsbtrack::ParseAltitudeSource(altitude->string());
  }
  request.track = json.Find("track")->string();
  request.max_tracks = static_cast<int>(json.Find("max_tracks")->number());
  if (const adsbtrack::Json* units = json.Find("units")) {
    request.units = adsbtrack::plots::ParseUnitSystem(units->string());
  }
  if (const adsbtrack::Json* map = json.Find("map")) {
    request.map = adsbtrack::plots::ParseMapKind(map->string());
  }
  request.out_dir = json.Find("out")->string();
  return request;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) int adsbtrack_write_estimate_figures_v2(
    const char* request_json, AdsbtrackFigureWritten written, void* context,
    AdsbtrackFigureWritten left_out, void* left_out_context, size_t* left_out_count, char* error,
    size_t error_size) {
  return Guarded(
      [&] {
        adsbtrack::plots::LeftOutReport not_drawn;
        std::vector<std::string> paths =
            adsbtrack::plots::WriteEstimateFigures(ParseEstimateRequest(request_json), &not_drawn);
        if (left_out_count != nullptr) *left_out_count = not_drawn.count;
        if (left_out != nullptr) {
          for (const adsbtrack::plots::LeftOutAircraft& aircraft : not_drawn.named) {
            const std::string line = (aircraft.icao24.empty() ? "track" : aircraft.icao24) + " (" +
                                     std::to_string(aircraft.rows) + " rows)";
            left_out(line.c_str(), left_out_context);
          }
        }
        return paths;
      },
      written, context, error, error_size);
}

extern "C" __attribute__((visibility("default"))) int adsbtrack_write_estimate_figures_v1(
    const char* request_json, AdsbtrackFigureWritten written, void* context, size_t* skipped,
    char* error, size_t error_size) {
  return Guarded(
      [&] {
        adsbtrack::plots::LeftOutReport not_drawn;
        std::vector<std::string> paths =
            adsbtrack::plots::WriteEstimateFigures(ParseEstimateRequest(request_json), &not_drawn);
        if (skipped != nullptr) *skipped = not_drawn.count;
        return paths;
      },
      written, context, error, error_size);
}
