#include "plots/figures_loader.h"

#include <dlfcn.h>

#include <cstdlib>
#include <new>
#include <stdexcept>
#include <utility>

#include "core/util/errors.h"
#include "core/isa/isa.h"
#include "plots/figures_plugin.h"

namespace adsbtrack {
namespace {

std::vector<std::string> CandidatePaths() {
  if (const char* env = std::getenv("ADSBTRACK_FIGURES_PLUGIN"); env != nullptr && *env) {
    return {env};  // the user's choice is the only place tried
  }
  return isa::LibraryCandidatePaths(kAdsbtrackFiguresLibrary);
}

// The plugin's symbol `name`, the plugin loaded once per process (it stays loaded until
// exit).
void* LoadPluginSymbol(const char* name) {
  static void* handle = nullptr;
  std::string tried;
  if (handle == nullptr) {
    for (const std::string& path : CandidatePaths()) {
      void* candidate = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (candidate == nullptr) {
        const char* why = dlerror();
        tried += "\n  " + path + ": " + (why != nullptr ? why : "cannot load");
        continue;
      }
      if (dlsym(candidate, name) == nullptr) {
        tried += "\n  " + path + ": no symbol " + name;
        dlclose(candidate);
        continue;
      }
      handle = candidate;
      break;
    }
  }
  void* symbol = handle != nullptr ? dlsym(handle, name) : nullptr;
  if (symbol == nullptr) {
    throw std::runtime_error(
        "the figures need the OpenCV plugin libadsbtrack_figures.so (built with the "
        "adsbtrack target; set ADSBTRACK_FIGURES_PLUGIN to its path) with the symbol " +
        std::string(name) + "; tried:" + tried);
  }
  return symbol;
}

// The plugin's status as the exception it stood for (figures_plugin.h).
void ThrowForStatus(int status, const char* error) {
  if (status == 2) throw InputError(InputError::Formatted{}, error);
  if (status == 3) throw std::bad_alloc();
  if (status != 0) throw std::runtime_error(error);
}

void CollectPath(const char* path, void* context) {
  static_cast<std::vector<std::string>*>(context)->emplace_back(path);
}

}  // namespace

std::vector<std::string> WriteAllFiguresWithPlugin(const Json& results,
                                                   const std::string& results_dir,
                                                   const std::string& out_dir,
                                                   const std::string& results_name) {
  return WriteAllFiguresFromTextWithPlugin(results.Dump(0), results_dir, out_dir, results_name);
}

std::vector<std::string> WriteAllFiguresFromTextWithPlugin(const std::string& text,
                                                           const std::string& results_dir,
                                                           const std::string& out_dir,
                                                           const std::string& results_name) {
  const auto write_all =
      reinterpret_cast<AdsbtrackWriteAllFiguresV1>(LoadPluginSymbol(kAdsbtrackFiguresSymbol));
  std::vector<std::string> written;
  char error[4096] = {0};
  const int status = write_all(text.c_str(), results_dir.c_str(), out_dir.c_str(),
                               results_name.c_str(), &CollectPath, &written, error,
                               sizeof(error));
  ThrowForStatus(status, error);
  return written;
}

std::vector<std::string> WriteEstimateFiguresWithPlugin(const Json& request,
                                                        std::vector<std::string>* left_out,
                                                        size_t* left_out_count) {
  const auto write = reinterpret_cast<AdsbtrackWriteEstimateFiguresV2>(
      LoadPluginSymbol(kAdsbtrackEstimateFiguresSymbol));
  std::vector<std::string> written;
  char error[4096] = {0};
  const std::string text = request.Dump(0);
  std::vector<std::string> not_drawn;
  const int status = write(text.c_str(), &CollectPath, &written, &CollectPath, &not_drawn,
                           left_out_count, error, sizeof(error));
  ThrowForStatus(status, error);
  if (left_out != nullptr) *left_out = std::move(not_drawn);
  return written;
}

}  // namespace adsbtrack
