// adsbtrack tune: Ceres finds constant IMM-KF parameters. One flight with truth gives its
// oracle ("perfect") parameters, several a joint fit over all their steps (the "empirical"
// parameters), --objective=likelihood a truth-free fit (tuning/oracle.h,
// tuning/likelihood_fit.h). Writes the parameters JSON that `filter --params` reads, with
// the solver's record under "comment". --list_outputs names the fits of a per-flight run
// (tuning/tune_job.h TuneOutputNames) without tuning.
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <cmath>
#include <iostream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cli/cli_flags.h"
#include "core/util/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/file_guard.h"
#include "core/io/json.h"
#include "core/isa/isa.h"
#include "core/io/load_tracks.h"
#include "core/io/params_json.h"
#include "tuning/rmse_objective.h"
#include "tuning/search_settings.h"
#include "tuning/tune_job.h"
#include "tuning/tune_result.h"

DEFINE_string(objective, "rmse",
              "tune: rmse (against the truth columns) | likelihood (innovation "
              "log-likelihood, no truth needed)");
DEFINE_int32(starts, 0,
             "tune: local solves from the best of the screened multi-start design; 0: 8 for rmse, "
             "2 for likelihood");
DEFINE_int32(threads, 2, "tune: threads running the local solves");
DEFINE_string(init, "", "tune: parameters JSON whose sigmas are an extra start (e.g. empirical)");
DEFINE_int32(max_iterations, 30,
             "tune, train's joint fit: solver iterations per start (likelihood: 4x this)");
DEFINE_int32(polish_iterations, 200,
             "tune, train's joint fit (rmse): iterations of the final solve from the best start");
DEFINE_int32(perturbation_rounds, 4,
             "tune, train's joint fit (rmse): clouds of --perturbation_samples points (every "
             "sigma times up to 1.5 either way) before and after the polish, each restarting "
             "LM at its best while that is lower; 0: none");
DEFINE_int32(perturbation_samples, 64,
             "tune, train's joint fit (rmse): points per perturbation cloud (each one double "
             "pass of the filter)");
// The command's descent adds two local kicks by default (TuneOptions' library default, which
// `bench` uses, has none): on the 20 flights of uav10 and uav10-harsh the per-flight oracles
// average 3.5469 m with them against 3.5638 m without (x86-64-v4 module), 15 lower and none
// higher, and uav10 flight06's oracle goes from 3.634 m, where 1 of issue #4's 40
// perturbations was lower (3.623 m), to 3.541 m, where none of 80 (two seeds) is.
DEFINE_int32(kicks, 2,
             "tune, train's joint fit (rmse): basin-hopping kicks after the descent (a cloud at "
             "--kick_factor around the best point, LM from the best candidate there and the "
             "same descent, kept when lower); 0: none");
DEFINE_double(kick_factor, 1.5,
              "tune, train's joint fit (rmse): the spread of a kick's cloud (every sigma times "
              "up to this either way); 10 jumps to far basins at ~3x the time");
DEFINE_int32(final_cloud_samples, 256,
             "tune, train's joint fit (rmse): points of each final cloud (every sigma times up "
             "to 1.5 either way) around the result after the kicks, restarting LM and the "
             "descent at its best while that is lower (at most --perturbation_rounds); 0: none");

DEFINE_bool(list_outputs, false,
            "tune: with --out=DIR, print as JSON the fit each --input file gets when tuned one "
            "by one (DIR/<name>.json: the file name without extension, with parent folders "
            "where two inputs share it; never summary.json) and tune nothing");
// --out is defined in cli_simulate.cc (one definition per program).
DECLARE_string(out);

namespace adsbtrack {
namespace {

SearchSettings SearchFlags() {
  SearchSettings settings;
  settings.max_iterations = FLAGS_max_iterations;
  settings.polish_iterations = FLAGS_polish_iterations;
  settings.perturbation_rounds = FLAGS_perturbation_rounds;
  settings.perturbation_samples = FLAGS_perturbation_samples;
  settings.kicks = FLAGS_kicks;
  settings.kick_factor = FLAGS_kick_factor;
  settings.final_cloud_samples = FLAGS_final_cloud_samples;
  return settings;
}

}  // namespace

void ValidateIterationFlags() { CheckSearchSettings(SearchFlags(), "--"); }

void ApplySearchFlags(TuneOptions* options) { ApplySearchSettings(SearchFlags(), options); }

int RunTuneCommand() {
  if (FLAGS_input.empty()) throw UsageError("--input is required (CSV[,CSV...])");
  if (FLAGS_list_outputs) {
    if (FLAGS_out.empty()) throw UsageError("--list_outputs needs --out=DIR");
    if (!FLAGS_output.empty()) throw UsageError("--list_outputs and --output exclude one another");
    std::cout << TuneOutputsJson(FileListFlag("input", FLAGS_input), FLAGS_out).Dump();
    return 0;
  }
  if (!FLAGS_out.empty()) throw UsageError("--out goes with --list_outputs (a fit is --output)");
  if (FLAGS_output.empty()) throw UsageError("--output is required");
  if (FLAGS_objective != "rmse" && FLAGS_objective != "likelihood") {
    throw UsageError("--objective must be rmse or likelihood (got '" + FLAGS_objective + "')");
  }
  RequireFlagInRange("starts", FLAGS_starts, 0, 1000);
  RequireFlagInRange("threads", FLAGS_threads, 1, 1024);
  ValidateIterationFlags();
  ValidateGridAndGapFlags();
  const TuneObjective objective =
      FLAGS_objective == "rmse" ? TuneObjective::kRmse : TuneObjective::kLikelihood;
  const std::vector<std::string> files = FileListFlag("input", FLAGS_input);
  {
    std::vector<std::string> inputs = files;
    inputs.push_back(FLAGS_params);
    inputs.push_back(FLAGS_init);
    CheckCommandFiles(inputs, {OutputFileOf(FLAGS_output)});
  }
  std::optional<ImmParameters> params;
  if (!FLAGS_params.empty()) params = ReadImmParameters(FLAGS_params);

  TuneOptions options;
  options.starts = FLAGS_starts;
  options.threads = FLAGS_threads;
  ApplySearchFlags(&options);
  options.run.gap_s = FLAGS_gap_s;
  options.isa = isa::IsaFromEnvironment();  // the oracle's Jet passes (tuning/rmse_dispatch.h)
  if (!FLAGS_init.empty()) options.init = ReadImmParameters(FLAGS_init).noise;

  LoadOptions load_options;
  load_options.csv.strict = FLAGS_strict;
  if (std::isfinite(FLAGS_central_meridian_deg)) {
    load_options.grid.central_meridian_deg = FLAGS_central_meridian_deg;
  }
  load_options.gap_s = FLAGS_gap_s;
  std::vector<CartesianTrack> tracks;
  Json inputs = Json::Array();
  for (const std::string& file : files) {
    LoadedTracks loaded = LoadTracks(file, FLAGS_format, load_options);
    LOG(INFO) << "tune: " << file << ": " << loaded.tracks.size() << " track(s), "
              << TotalTruthRows(loaded.tracks) << " rows with truth";
    AddTuneInput(std::move(loaded), file, objective, &tracks);
    inputs.Append(Json(file));
  }

  LOG(INFO) << "tune: " << FLAGS_objective << " over " << tracks.size() << " track(s) from "
            << files.size() << " file(s), "
            << (options.starts > 0 ? options.starts : DefaultStarts(objective))
            << " start(s) on " << options.threads << " thread(s)";
  const TuneResult result = RunTune(tracks, files.front(), objective, params, options);
  const Json info = TuneRecord(result, "tune", inputs, files.size(), FLAGS_gap_s);
  WriteImmParameters(FLAGS_output, result.parameters, info);
  LOG(INFO) << "tune: " << TuneObjectiveName(result.objective) << " " << result.initial_objective
            << " -> " << result.final_objective << ", rmse_total " << result.rmse_before_m
            << " -> " << result.rmse_after_m << " m, " << result.iterations << " iterations, "
            << result.time_s << " s, best start [" << result.best_start << "], "
            << result.termination << ", from the " << result.base << "; wrote "
            << FLAGS_output;
  for (const std::string& sigma : result.at_bounds) {
    LOG(WARNING) << "tune: " << sigma << " ended on its bound: the "
                 << TuneObjectiveName(result.objective)
                 << " does not determine it inside the box (tuning/log_sigma.h), so its value is "
                    "the bound's, not the data's; see \"at_bounds\" in " << FLAGS_output;
  }
  return 0;
}

}  // namespace adsbtrack
