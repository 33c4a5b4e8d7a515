// tuning/search_settings: the checks name the setting with the caller's prefix, in the
// documented order, and every setting reaches its TuneOptions field.
#include "tuning/search_settings.h"

#include <gtest/gtest.h>

#include <string>

#include "core/util/errors.h"
#include "tuning/tune_result.h"

namespace adsbtrack {
namespace {

std::string Message(const SearchSettings& settings, const std::string& prefix) {
  try {
    CheckSearchSettings(settings, prefix);
  } catch (const UsageError& error) {
    return error.what();
  }
  return "";
}

TEST(SearchSettings, TheDefaultsPass) { EXPECT_EQ(Message(SearchSettings(), "--"), ""); }

TEST(SearchSettings, AnOutOfRangeSettingIsNamedWithThePrefix) {
  SearchSettings settings;
  settings.perturbation_samples = 0.0;
  EXPECT_EQ(Message(settings, "--"), "--perturbation_samples must be in [1, 100000] (got 0)");
  EXPECT_EQ(Message(settings, ""), "perturbation_samples must be in [1, 100000] (got 0)");
  settings.max_iterations = 20000.0;  // checked first
  EXPECT_EQ(Message(settings, ""), "max_iterations must be in [1, 10000] (got 20000)");
}

TEST(SearchSettings, KickFactorMustExceedOne) {
  SearchSettings settings;
  settings.kick_factor = 1.0;
  EXPECT_EQ(Message(settings, "--"), "--kick_factor must be > 1");
  settings.kick_factor = 2e6;
  EXPECT_EQ(Message(settings, ""), "kick_factor must be in [1, 1000000] (got 2000000)");
}

TEST(SearchSettings, EverySettingReachesItsOption) {
  SearchSettings settings;
  settings.max_iterations = 11;
  settings.polish_iterations = 12;
  settings.perturbation_rounds = 13;
  settings.perturbation_samples = 14;
  settings.kicks = 15;
  settings.kick_factor = 1.6;
  settings.final_cloud_samples = 17;
  TuneOptions options;
  ApplySearchSettings(settings, &options);
  EXPECT_EQ(options.max_iterations, 11);
  EXPECT_EQ(options.polish_max_iterations, 12);
  EXPECT_EQ(options.perturbation_rounds, 13);
  EXPECT_EQ(options.perturbation_samples, 14);
  EXPECT_EQ(options.kicks, 15);
  EXPECT_EQ(options.kick_factor, 1.6);
  EXPECT_EQ(options.final_cloud_samples, 17);
}

}  // namespace
}  // namespace adsbtrack
