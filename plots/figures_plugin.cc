// libadsbtrack_figures.so: WriteAllFigures behind the C interface of figures_plugin.h.
#include "plots/figures_plugin.h"

#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/io/json.h"
#include "plots/results_figures.h"

namespace {

void CopyMessage(const char* message, char* error, size_t error_size) {
  if (error == nullptr || error_size == 0) return;
  std::strncpy(error, message, error_size - 1);
  error[error_size - 1] = '\0';
}

}  // namespace

extern "C" __attribute__((visibility("default"))) int adsbtrack_write_all_figures_v1(
    const char* results_json, const char* results_dir, const char* out_dir,
    const char* results_name, AdsbtrackFigureWritten written, void* context, char* error,
    size_t error_size) {
  try {
    const adsbtrack::Json results = adsbtrack::Json::Parse(results_json, results_name);
    const std::vector<std::string> paths =
        adsbtrack::plots::WriteAllFigures(results, results_dir, out_dir, results_name);
    if (written != nullptr) {
      for (const std::string& path : paths) written(path.c_str(), context);
    }
    return 0;
  } catch (const adsbtrack::InputError& e) {
    CopyMessage(e.what(), error, error_size);
    return 2;
  } catch (const std::exception& e) {
    CopyMessage(e.what(), error, error_size);
    return 1;
  } catch (...) {
    CopyMessage("unknown error while drawing the figures", error, error_size);
    return 1;
  }
}
