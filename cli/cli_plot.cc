// adsbtrack plot --results=DIR/results.json --out=DIR
// Redraws the benchmark figures from saved results, off-screen, as PNG
// (plots/results_figures.h lists the figures and the fields read).
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cli/cli_flags.h"
#include "core/errors.h"
#include "core/io/json.h"
#include "plots/figures_loader.h"

DEFINE_string(results, "", "results.json written by `adsbtrack bench`");
// --out is defined in cli_simulate.cc (one definition per program).
DECLARE_string(out);

namespace adsbtrack {

int RunPlotCommand() {
  if (FLAGS_results.empty()) throw UsageError("--results=DIR/results.json is required");
  if (FLAGS_out.empty()) throw UsageError("--out=DIR is required");
  RequireOutputDirectory("out", FLAGS_out);
  if (!std::filesystem::is_regular_file(FLAGS_results)) {
    throw InputError(FLAGS_results, 0, "", "cannot open");
  }
  const Json results = Json::ParseFile(FLAGS_results);
  const std::string results_dir =
      std::filesystem::absolute(FLAGS_results).parent_path().string();
  const std::vector<std::string> written =
      WriteAllFiguresWithPlugin(results, results_dir, FLAGS_out, FLAGS_results);
  for (const std::string& path : written) LOG(INFO) << "plot: wrote " << path;
  return 0;
}

}  // namespace adsbtrack
