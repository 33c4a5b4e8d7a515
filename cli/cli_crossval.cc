// adsbtrack crossval: the held-out-fix cross-validation on real recordings
// (bench/harness/crossval.h).
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <iostream>
#include <string>
#include <vector>

#include "bench/harness/crossval.h"
#include "bench/harness/crossval_report.h"
#include "cli/cli_flags.h"
#include "core/io/altitude_source.h"
#include "core/io/feed_format.h"
#include "core/io/file_guard.h"
#include "core/io/params_json.h"
#include "core/util/errors.h"

DEFINE_string(inputs, "", "crossval: recordings FILE[,FILE...] in any format filter reads");
DEFINE_double(single_aircraft_block_s, 120.0,
              "crossval: a file of one aircraft is bootstrapped by blocks of this many seconds "
              "of it (0: no interval for it)");
DEFINE_int32(hold_out_phase, 4,
             "crossval: the fixes i (0, 1, .. per aircraft) with i mod 5 equal to this are held "
             "out (4: the 5th, 10th, ..)");
DEFINE_bool(all_phases, false,
            "crossval: hold out every fix once, in 5 runs (--hold_out_phase=0..4), and pool "
            "their scores (five-fold); not with --hold_out_phase");
DECLARE_string(out);
DECLARE_uint64(seed);
DECLARE_int32(bootstrap_resamples);

namespace adsbtrack {

int RunCrossvalCommand() {
  if (FLAGS_inputs.empty()) throw UsageError("--inputs is required");
  if (FLAGS_out.empty()) throw UsageError("--out is required");
  ParseFeedFormat(FLAGS_format);
  ValidateGridAndGapFlags();
  RequireFlagInRange("bootstrap_resamples", FLAGS_bootstrap_resamples, 1, 1000000);
  RequireFlagInRange("single_aircraft_block_s", FLAGS_single_aircraft_block_s, 0.0, kMaxGapS);
  RequireFlagInRange("hold_out_phase", FLAGS_hold_out_phase, 0, kCrossvalHoldOutEvery - 1);
  if (FLAGS_all_phases && !FlagIsDefault("hold_out_phase")) {
    throw UsageError("--all_phases holds out every phase in turn: do not give --hold_out_phase");
  }
  RequireOutputDirectory("out", FLAGS_out);
  CrossvalOptions options;
  options.inputs = FileListFlag("inputs", FLAGS_inputs);
  options.out_dir = FLAGS_out;
  options.format = FLAGS_format;
  options.gap_s = FLAGS_gap_s;
  options.strict = FLAGS_strict;
  options.altitude = ParseAltitudeSource(FLAGS_altitude);
  options.noise_source = ParseNoiseSource(FLAGS_noise);
  options.seed = FLAGS_seed;
  options.bootstrap_resamples = FLAGS_bootstrap_resamples;
  options.single_aircraft_block_s = FLAGS_single_aircraft_block_s;
  options.hold_out_phase = FLAGS_hold_out_phase;
  options.all_phases = FLAGS_all_phases;
  std::vector<std::string> inputs = options.inputs;
  inputs.push_back(FLAGS_params);
  CheckCommandFiles(inputs, {});
  if (!FLAGS_params.empty()) {
    options.params = ReadImmParameters(FLAGS_params);
    options.params_source = FLAGS_params;
  }
  const Json document = RunCrossval(options);
  std::cout << CrossvalMarkdown(document);
  return 0;
}

}  // namespace adsbtrack
