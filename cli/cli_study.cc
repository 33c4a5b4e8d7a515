// adsbtrack study: simulated test, validation and nested training sets, every method per
// training size and noise regime, bootstrap intervals (bench/harness/study.h).
#include <gflags/gflags.h>

#include <cerrno>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/harness/study.h"
#include "bench/harness/study_report.h"
#include "cli/cli_flags.h"
#include "core/util/errors.h"
#include "core/rnn/rnn_noise_provider.h"

DEFINE_uint64(test_seed, 1000, "study: the test set's simulation seed (never --seed or --seed + 1)");
DEFINE_int32(test_count, 40, "study: test flights (--quick: 6)");
DEFINE_int32(val_count, 10, "study: validation flights, the RNN's model selection (--quick: 2)");
DEFINE_string(train_sizes, "7,30,100,300",
              "study: nested training-set sizes, comma-separated (--quick: 3,6)");
DEFINE_string(noise_scales, "0.3,1,3",
              "study: noise regimes, each the preset's sigmas times this (--quick: 1)");
DEFINE_string(test_preset, "", "study: the test flights' preset (default: --preset): a shifted test set");
DEFINE_int32(bootstrap_resamples, 10000, "study: bootstrap resamples of each interval");
DEFINE_bool(list_tasks, false,
            "study: print the task graph as JSON (id, kind, after, cores, done) and run nothing");
DEFINE_string(task, "",
              "study: run this one task (an id from --list_tasks) if its output is missing");
DEFINE_bool(merge_only, false,
            "study: merge finished tasks into study.json, study.md and the figures; refuses "
            "when a task output is missing");
DECLARE_string(out);
DECLARE_uint64(seed);
DECLARE_int32(threads);
DECLARE_bool(quick);
DECLARE_string(preset);
DECLARE_string(features);
DECLARE_int32(batch_flights);

namespace adsbtrack {
namespace {

std::vector<double> ParseList(const char* flag, const std::string& text) {
  std::vector<double> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || errno != 0) {
      throw UsageError(std::string("--") + flag + ": '" + item + "' is not a number");
    }
    values.push_back(value);
  }
  if (values.empty()) throw UsageError(std::string("--") + flag + " is empty");
  return values;
}

}  // namespace

int RunStudyCommand() {
  if (FLAGS_out.empty()) throw UsageError("--out=DIR is required");
  RequireOutputDirectory("out", FLAGS_out);
  RequireFlagInRange("threads", FLAGS_threads, 1, 1024);
  RequireFlagInRange("epochs", FLAGS_epochs, 1, 100000);
  StudyOptions options;
  options.out_dir = FLAGS_out;
  options.seed = FLAGS_seed;
  options.test_seed = FLAGS_test_seed;
  options.quick = FLAGS_quick;
  options.test_count = FLAGS_quick && FlagIsDefault("test_count") ? 6 : FLAGS_test_count;
  options.val_count = FLAGS_quick && FlagIsDefault("val_count") ? 2 : FLAGS_val_count;
  const std::string sizes =
      FLAGS_quick && FlagIsDefault("train_sizes") ? "3,6" : FLAGS_train_sizes;
  const std::string scales =
      FLAGS_quick && FlagIsDefault("noise_scales") ? "1" : FLAGS_noise_scales;
  options.train_sizes.clear();
  for (double size : ParseList("train_sizes", sizes)) {
    if (size != static_cast<double>(static_cast<int>(size))) {
      throw UsageError("--train_sizes: " + JsonNumber(size) + " is not a whole number");
    }
    options.train_sizes.push_back(static_cast<int>(size));
  }
  options.noise_scales = ParseList("noise_scales", scales);
  options.preset = FLAGS_preset;
  options.test_preset = FLAGS_test_preset;
  options.epochs = FLAGS_epochs;
  try {
    options.features = rnn::FeatureSetName(rnn::ParseFeatureSet(FLAGS_features));
  } catch (const std::invalid_argument& error) {
    throw UsageError(std::string("--features: ") + error.what());
  }
  RequireFlagInRange("batch_flights", FLAGS_batch_flights, 0, 1000000);
  options.batch_flights = FLAGS_batch_flights;
  options.threads = FLAGS_threads;
  options.bootstrap_resamples = FLAGS_bootstrap_resamples;
  if (static_cast<int>(FLAGS_list_tasks) + static_cast<int>(!FLAGS_task.empty()) +
          static_cast<int>(FLAGS_merge_only) > 1) {
    throw UsageError("--list_tasks, --task and --merge_only exclude one another");
  }
  if (FLAGS_list_tasks) {
    std::cout << StudyTasksJson(options).Dump() << "\n";
    return 0;
  }
  if (!FLAGS_task.empty()) {
    RunStudyTask(options, FLAGS_task);
    return 0;
  }
  const Json study = FLAGS_merge_only ? MergeStudyOutputs(options) : RunStudy(options);
  std::cout << StudyMarkdown(study);
  return 0;
}

}  // namespace adsbtrack
