#include "tuning/search_settings.h"

#include "core/util/errors.h"
#include "core/util/range_check.h"
#include "tuning/tune_result.h"

namespace adsbtrack {

void CheckSearchSettings(const SearchSettings& settings, const std::string& prefix) {
  RequireInRange(prefix + "max_iterations", settings.max_iterations, 1, 10000);
  RequireInRange(prefix + "polish_iterations", settings.polish_iterations, 1, 100000);
  RequireInRange(prefix + "perturbation_rounds", settings.perturbation_rounds, 0, 100);
  RequireInRange(prefix + "perturbation_samples", settings.perturbation_samples, 1, 100000);
  RequireInRange(prefix + "kicks", settings.kicks, 0, 100);
  RequireInRange(prefix + "final_cloud_samples", settings.final_cloud_samples, 0, 100000);
  if (!(settings.kick_factor > 1.0)) throw UsageError(prefix + "kick_factor must be > 1");
  RequireInRange(prefix + "kick_factor", settings.kick_factor, 1.0, 1e6);
}

void ApplySearchSettings(const SearchSettings& settings, TuneOptions* options) {
  options->max_iterations = static_cast<int>(settings.max_iterations);
  options->polish_max_iterations = static_cast<int>(settings.polish_iterations);
  options->perturbation_rounds = static_cast<int>(settings.perturbation_rounds);
  options->perturbation_samples = static_cast<int>(settings.perturbation_samples);
  options->kicks = static_cast<int>(settings.kicks);
  options->kick_factor = settings.kick_factor;
  options->final_cloud_samples = static_cast<int>(settings.final_cloud_samples);
}

}  // namespace adsbtrack
