// The oracle search's settings as a user writes them, checked and applied in one place for
// tune's flags (and train's joint fit's, cli/cli_tune.cc) and adsbtrack.tune's keywords
// (python/adsbtrack_module.cc).
#pragma once

#include <string>

namespace adsbtrack {

struct TuneOptions;  // tuning/tune_result.h

// Doubles: a Python keyword may be any integer, and is checked before it becomes an int.
// The defaults are TuneOptions'.
struct SearchSettings {
  double max_iterations = 30.0;
  double polish_iterations = 200.0;
  double perturbation_rounds = 4.0;
  double perturbation_samples = 64.0;
  double kicks = 0.0;
  double kick_factor = 10.0;
  double final_cloud_samples = 0.0;
};

// Throws UsageError unless max_iterations is in [1, 10000], polish_iterations in [1, 100000],
// perturbation_rounds in [0, 100], perturbation_samples in [1, 100000], kicks in [0, 100],
// final_cloud_samples in [0, 100000] and kick_factor in (1, 1e6], in that order, each named
// `prefix` + its name ("--" for the flags, "" for the keywords). The upper bounds keep a typo
// from asking for days of solving: each is 10-100x the default.
void CheckSearchSettings(const SearchSettings& settings, const std::string& prefix);

// Checked `settings` into `options` (polish_iterations is polish_max_iterations).
void ApplySearchSettings(const SearchSettings& settings, TuneOptions* options);

}  // namespace adsbtrack
