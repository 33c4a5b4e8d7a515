// adsbtrack gate: the CI accuracy regression gate (bench/gate/regression_gate.h).
#include <gflags/gflags.h>

#include <iostream>
#include <optional>

#include "bench/gate/regression_gate.h"
#include "core/util/errors.h"
#include "core/io/json.h"

DEFINE_string(baseline, "", "committed baseline results (bench/gate/baseline.json)");
DEFINE_string(repeat, "", "a second results.json of the same seed: must be identical");
DEFINE_double(tolerance_pct, 2.0, "allowed worsening of any method's total RMSE, percent");
DECLARE_string(results);

namespace adsbtrack {

int RunGateCommand() {
  if (FLAGS_results.empty()) throw UsageError("--results is required");
  if (FLAGS_baseline.empty()) throw UsageError("--baseline is required");
  if (!(FLAGS_tolerance_pct >= 0.0)) throw UsageError("--tolerance_pct must be >= 0");
  if (!(FLAGS_tolerance_pct <= 1000.0)) throw UsageError("--tolerance_pct must be <= 1000");
  const Json results = Json::ParseFile(FLAGS_results);
  const Json baseline = Json::ParseFile(FLAGS_baseline);
  ValidateResultsSummary(results, FLAGS_results);
  ValidateResultsSummary(baseline, FLAGS_baseline);
  std::optional<Json> repeat;
  if (!FLAGS_repeat.empty()) {
    repeat = Json::ParseFile(FLAGS_repeat);
    ValidateResultsSummary(*repeat, FLAGS_repeat);
  }
  bool ok = true;
  const std::vector<std::string> regressions =
      CompareWithBaseline(results, baseline, FLAGS_tolerance_pct);
  // Method names come from the documents: control characters in them are shown as \u00XX
  // (InputError::Printable), so that a line of the report is one line, not a terminal escape.
  for (const std::string& line : regressions) {
    std::cout << "gate: REGRESSION " << InputError::Printable(line) << "\n";
  }
  ok = ok && regressions.empty();
  if (!FLAGS_repeat.empty()) {
    const std::vector<std::string> differences =
        DifferencesIgnoringTimes(results, *repeat);
    for (size_t i = 0; i < differences.size() && i < 20; ++i) {
      std::cout << "gate: NOT DETERMINISTIC " << InputError::Printable(differences[i]) << "\n";
    }
    ok = ok && differences.empty();
  }
  for (const auto& [method, m] : results.Find("summary")->members()) {  // validated above
    std::cout << "gate: " << InputError::Printable(method) << " total RMSE "
              << JsonNumber(m.Find("rmse_total_m")->number()) << " m\n";
  }
  std::cout << (ok ? "gate: passed" : "gate: FAILED") << " (tolerance " << FLAGS_tolerance_pct
            << " %)\n";
  return ok ? 0 : 1;
}

}  // namespace adsbtrack
