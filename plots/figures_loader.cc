#include "plots/figures_loader.h"

#include <dlfcn.h>

#include <cstdlib>
#include <stdexcept>

#include "core/errors.h"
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

// The entry point, resolved once per process; the module stays loaded until exit.
AdsbtrackWriteAllFiguresV1 LoadPlugin() {
  static AdsbtrackWriteAllFiguresV1 entry = nullptr;
  if (entry != nullptr) return entry;
  std::string tried;
  for (const std::string& path : CandidatePaths()) {
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      const char* why = dlerror();
      tried += "\n  " + path + ": " + (why != nullptr ? why : "cannot load");
      continue;
    }
    void* symbol = dlsym(handle, kAdsbtrackFiguresSymbol);
    if (symbol == nullptr) {
      tried += "\n  " + path + ": no symbol " + kAdsbtrackFiguresSymbol;
      dlclose(handle);
      continue;
    }
    entry = reinterpret_cast<AdsbtrackWriteAllFiguresV1>(symbol);
    return entry;
  }
  throw std::runtime_error(
      "the figures need the OpenCV plugin libadsbtrack_figures.so (built with the "
      "adsbtrack target; set ADSBTRACK_FIGURES_PLUGIN to its path); tried:" + tried);
}

void CollectPath(const char* path, void* context) {
  static_cast<std::vector<std::string>*>(context)->emplace_back(path);
}

}  // namespace

std::vector<std::string> WriteAllFiguresWithPlugin(const Json& results,
                                                   const std::string& results_dir,
                                                   const std::string& out_dir,
                                                   const std::string& results_name) {
  const AdsbtrackWriteAllFiguresV1 write_all = LoadPlugin();
  std::vector<std::string> written;
  char error[4096] = {0};
  const std::string text = results.Dump(0);
  const int status = write_all(text.c_str(), results_dir.c_str(), out_dir.c_str(),
                               results_name.c_str(), &CollectPath, &written, error,
                               sizeof(error));
  if (status == 2) throw InputError(InputError::Formatted{}, error);
  if (status != 0) throw std::runtime_error(error);
  return written;
}

}  // namespace adsbtrack
