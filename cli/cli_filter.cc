// adsbtrack filter: one filter over one flight, or over every aircraft segment of a feed.
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <cmath>
#include <memory>
#include <exception>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli/cli_flags.h"
#include "core/io/load_tracks.h"
#include "core/adaptive_noise.h"
#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/estimate_csv.h"
#include "core/io/file_guard.h"
#include "core/io/json.h"
#include "core/io/params_json.h"
#include "core/isa/imm_dispatch.h"
#include "core/kf6d.h"
#include "core/metrics.h"
#include "core/row_progress.h"
#include "core/rnn/model_file.h"
#include "core/rnn/rnn_noise_provider.h"
#include "core/track_filter.h"
#include "core/track_noise_estimate.h"

DEFINE_string(method, "imm",
              "raw | imm | rnn | adaptive | kf6d (the traffic library's KalmanFilter6D)");
DEFINE_string(metrics, "", "write the error figures (with truth) and filter health to this JSON");
DEFINE_string(model, "", "RNN model file (for --method=rnn)");
DEFINE_bool(noise_estimate, true,
            "without --params (imm, adaptive): estimate the observation noise from each track "
            "(core/track_noise_estimate.h); false: the documented default parameters");

namespace adsbtrack {
namespace {

// Returns the instruction set the IMM ran on (isa::RunConstantImm: only the constant-noise
// method has modules; the others run the portable code).
isa::Isa RunMethod(const std::string& method, isa::Isa requested_isa,
                   const CartesianTrack& track, const ImmParameters& params,
                   const RunOptions& options, const rnn::RnnModel* model, FilterRun* run,
                   RowProgress* progress) {
  if (method == "raw") {
    RunRaw(track, run, progress);
  } else if (method == "kf6d") {  // its R and Q come from the track itself (core/kf6d.h)
    RunKf6d(track, run, progress);
  } else if (method == "rnn") {  // the model carries its base sigmas and IMM settings
    rnn::RunRnnFilter(track, *model, rnn::ModelFeatureSet(*model, FLAGS_model),
                      rnn::TrainedImmSettings(*model, FLAGS_model), options, run, progress);
  } else if (method == "adaptive") {
    AdaptiveObservationNoise provider(params.noise, params.settings);
    RunImm(track, params.settings, options, &provider, run, progress);
  } else {
    return isa::RunConstantImm(requested_isa, track, params.settings, options, params.noise,
                               run, progress);
  }
  return isa::Isa::kPortable;
}

}  // namespace

int RunFilterCommand() {
  if (FLAGS_input.empty()) throw UsageError("--input is required");
  if (FLAGS_output.empty()) throw UsageError("--output is required");
  if (FLAGS_method != "raw" && FLAGS_method != "imm" && FLAGS_method != "adaptive" &&
      FLAGS_method != "rnn" && FLAGS_method != "kf6d") {
    throw UsageError("--method must be raw, imm, rnn, adaptive or kf6d (got '" + FLAGS_method +
                     "')");
  }
  ValidateGridAndGapFlags();
  CheckCommandFiles({FLAGS_input, FLAGS_params, FLAGS_model}, {FLAGS_output, FLAGS_metrics});
  const ImmParameters params =
      FLAGS_params.empty() ? ImmParameters() : ReadImmParameters(FLAGS_params);
  std::optional<rnn::RnnModel> model;
  if (FLAGS_method == "rnn") {
    if (FLAGS_model.empty()) throw UsageError("--method=rnn needs --model=FILE");
    model = rnn::LoadModel(FLAGS_model);
  }
  RunOptions options;
  options.gap_s = FLAGS_gap_s;
  const isa::Isa requested_isa = isa::IsaFromEnvironment();

  LoadOptions load_options;
  load_options.csv.strict = FLAGS_strict;
  if (std::isfinite(FLAGS_central_meridian_deg)) {
    load_options.grid.central_meridian_deg = FLAGS_central_meridian_deg;
  }
  load_options.gap_s = FLAGS_gap_s;
  LoadedTracks inputs = LoadTracks(FLAGS_input, FLAGS_format, load_options);
  // Two stages on two cores: a thread filters the tracks in order while this one formats
  // and writes each row as soon as it is published (core/row_progress.h). The file is the
  // same byte for byte as a sequential run's; only the wall time differs.
  const size_t n_tracks = inputs.tracks.size();
  std::vector<FilterRun> runs(n_tracks);
  std::vector<RowProgress> progress(n_tracks);
  std::exception_ptr filter_error;
  isa::Isa isa_used = isa::Isa::kPortable;
  std::vector<EstimateTrack> estimate_tracks;
  for (size_t i = 0; i < n_tracks; ++i) {
    estimate_tracks.push_back({&inputs.tracks[i], &runs[i],
                               inputs.grids[i] ? &*inputs.grids[i] : nullptr, &progress[i]});
  }
  // Without --params, the constant-noise methods take each track's own noise estimate.
  const bool estimate_noise = FLAGS_params.empty() && FLAGS_noise_estimate &&
                              (FLAGS_method == "imm" || FLAGS_method == "adaptive");
  std::vector<TrackNoiseEstimate> estimates;
  if (estimate_noise) {
    for (const CartesianTrack& track : inputs.tracks) estimates.push_back(EstimateTrackNoise(track));
  }
  AtomicFile output(FLAGS_output);
  {
    std::thread filter_thread([&] {
      size_t i = 0;
      try {
        for (; i < n_tracks; ++i) {
          ImmParameters track_params = params;
          if (estimate_noise) track_params.noise = estimates[i].noise;
          isa_used = RunMethod(FLAGS_method, requested_isa, inputs.tracks[i], track_params,
                               options, model ? &*model : nullptr, &runs[i], &progress[i]);
        }
      } catch (...) {
        filter_error = std::current_exception();
        for (; i < n_tracks; ++i) progress[i].Abort();
      }
    });
    try {
      WriteEstimateCsv(output.stream(), estimate_tracks, inputs.multi_aircraft);
    } catch (...) {
      filter_thread.join();  // the filter reads inputs and fills runs: never unwind past it
      if (filter_error) std::rethrow_exception(filter_error);
      throw;
    }
    filter_thread.join();
  }  // joined: every run is complete

  std::unique_ptr<AtomicFile> metrics_file;
  if (!FLAGS_metrics.empty()) {
    // All tracks pooled for the error figures; health counts summed.
    CartesianTrack pooled;
    FilterRun pooled_run;
    RunEvents events;
    for (size_t i = 0; i < inputs.tracks.size(); ++i) {
      pooled.samples.insert(pooled.samples.end(), inputs.tracks[i].samples.begin(),
                            inputs.tracks[i].samples.end());
      pooled_run.rows.insert(pooled_run.rows.end(), runs[i].rows.begin(), runs[i].rows.end());
      events.reinitialisations += runs[i].events.reinitialisations;
      events.divergence_resets += runs[i].events.divergence_resets;
      events.failed_updates += runs[i].events.failed_updates;
      events.gated_messages += runs[i].events.gated_messages;
      events.gated_model_updates += runs[i].events.gated_model_updates;
      events.non_finite_resets += runs[i].events.non_finite_resets;
    }
    Json json = ErrorMetricsToJson(ComputeErrorMetrics(pooled, pooled_run));
    json.Set("method", Json(FLAGS_method));
    // What the parameters were: a file, the documented defaults, or each track's estimate.
    if (!FLAGS_params.empty()) {
      json.Set("parameters", Json("file " + FLAGS_params));
    } else if (estimate_noise) {
      json.Set("parameters", Json("estimated from each track (core/track_noise_estimate.h)"));
      Json per_track = Json::Array();
      for (const TrackNoiseEstimate& estimate : estimates) {
        Json entry = Json::Object();
        entry.Set("sigma_vw", Json::ArrayOf(std::vector<double>(
                                  estimate.noise.sigma_vw.data(), estimate.noise.sigma_vw.data() + 3)));
        entry.Set("sigma_jw", Json::ArrayOf(std::vector<double>(
                                  estimate.noise.sigma_jw.data(), estimate.noise.sigma_jw.data() + 3)));
        entry.Set("r_sigma", Json::ArrayOf(std::vector<double>(
                                 estimate.noise.r_sigma.data(), estimate.noise.r_sigma.data() + 6)));
        per_track.Append(entry);
      }
      json.Set("estimated_noise", per_track);
    } else if (FLAGS_method == "imm" || FLAGS_method == "adaptive") {
      json.Set("parameters", Json("defaults"));
    }
    json.Set("isa", Json(isa::IsaName(isa_used)));
    json.Set("tracks", Json(static_cast<int>(inputs.tracks.size())));
    json.Set("messages", Json(static_cast<int>(pooled.samples.size())));
    json.Set("rows_read", Json(inputs.report.rows_read));
    json.Set("rows_skipped", Json(inputs.report.rows_skipped));
    json.Set("skipped_lines", Json::ArrayOf(inputs.report.skipped_lines));
    json.Set("duplicates_dropped", Json(inputs.report.duplicates));
    json.Set("out_of_order_dropped", Json(inputs.report.out_of_order));
    json.Set("gap_reinitialisations", Json(events.reinitialisations));
    json.Set("divergence_resets", Json(events.divergence_resets));
    json.Set("gated_messages", Json(events.gated_messages));
    json.Set("gated_model_updates", Json(events.gated_model_updates));
    json.Set("non_finite_resets", Json(events.non_finite_resets));
    json.Set("failed_updates", Json(events.failed_updates));
    metrics_file = std::make_unique<AtomicFile>(FLAGS_metrics);
    metrics_file->stream() << json.Dump();
  }
  CommitAll({&output, metrics_file.get()});  // both or neither
  int non_finite_resets = 0;
  for (const FilterRun& run : runs) non_finite_resets += run.events.non_finite_resets;
  if (non_finite_resets > 0) {
    LOG(WARNING) << "filter: " << non_finite_resets
                 << " estimate(s) were not finite (time steps or sigmas too large); each "
                    "track was restarted at that message (non_finite_resets in --metrics)";
  }
  LOG(INFO) << "filter: " << FLAGS_method << " over " << inputs.tracks.size()
            << " track(s) written to " << FLAGS_output;
  return 0;
}

}  // namespace adsbtrack
