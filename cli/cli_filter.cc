// adsbtrack filter: one filter over one flight, or over every aircraft segment of a feed (a
// file, standard input, or a TCP feed recorded first: cli/filter_connect.h).
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "cli/cli_flags.h"
#include "cli/filter_connect.h"
#include "core/util/errors.h"
#include "core/pipeline/filter_job.h"
#include "core/pipeline/filter_stream.h"
#include "core/io/altitude_source.h"
#include "core/io/atomic_file.h"
#include "core/io/estimate_export.h"
#include "core/io/file_guard.h"
#include "core/io/load_tracks.h"
#include "core/io/params_json.h"
#include "core/isa/isa.h"
#include "core/live/tcp_connect.h"
#include "core/rnn/model_file.h"

DEFINE_string(method, "imm",
              "raw | imm | rnn | adaptive | kf6d (the traffic library's KalmanFilter6D) | "
              "kf6d-smoother (its KalmanSmoother6D, backward index aligned)");
DEFINE_string(metrics, "", "write the error figures (with truth) and filter health to this JSON");
DEFINE_string(model, "", "RNN model file (for --method=rnn)");
DEFINE_bool(noise_estimate, true,
            "without --params (imm, adaptive): estimate the observation noise from each track "
            "(core/noise/track_noise_estimate.h); false: the documented default parameters");

DEFINE_bool(smooth, false,
            "imm, adaptive: smooth each segment (between restarts) with the fixed-interval "
            "IMM smoother (core/estimation/imm_smoother.h) and write the smoothed estimates");

DEFINE_string(kf6d_dt, "real",
              "kf6d, kf6d-smoother: the step between messages: real (the interval between "
              "them: F and Q built from it) | unit (1 s per message whatever the interval, as "
              "the traffic library's KalmanFilter6D; for comparing with traffic)");

DEFINE_string(export, "csv",
              "filter: what --output holds: csv (the estimate CSV) | geojson (a FeatureCollection, "
              "one LineString per track) | kml (a Placemark per track with its time span)");

namespace adsbtrack {

int RunFilterCommand() {
  const bool connect = !FLAGS_connect.empty();
  if (connect && !FLAGS_input.empty()) {
    throw UsageError("--input and --connect: give one (a file, or a TCP feed to record)");
  }
  if (!connect && FLAGS_input.empty()) throw UsageError("--input (or --connect) is required");
  ConnectOptions connect_options;
  if (connect) {
    std::string host, port;
    SplitHostPort(FLAGS_connect, &host, &port);
    RequireFlagInRange("max_reconnects", static_cast<double>(FLAGS_max_reconnects), -1.0, 1e6);
    RequireFlagInRange("status_every_s", FLAGS_status_every_s, 0.0, 86400.0);
    connect_options.address = FLAGS_connect;
    connect_options.format = ConnectFormatFromFlag(FLAGS_format);
    connect_options.max_reconnects = FLAGS_max_reconnects;
    connect_options.status_interval_s = FLAGS_status_every_s;
  }
  if (FLAGS_output.empty()) throw UsageError("--output is required");
  FilterRequest request;
  request.method = FLAGS_method;
  request.model_source = FLAGS_model;
  ValidateFilterMethod(FLAGS_method);
  if (FLAGS_method == "rnn" && FLAGS_model.empty()) {
    throw UsageError("--method=rnn needs --model=FILE");
  }
  ValidateGridAndGapFlags();
  const ExportFormat export_format = ParseExportFormat(FLAGS_export);
  const bool grid_per_track = GridPerTrackFromFlag();
  // --output=-: standard output, streamed (not written atomically).
  const bool to_stdout = FLAGS_output == "-";
  CheckCommandFiles({FLAGS_input, FLAGS_params, FLAGS_model},
                    {to_stdout ? std::string() : FLAGS_output, FLAGS_metrics});
  if (!FLAGS_params.empty()) {
    request.params = ReadImmParameters(FLAGS_params);
    request.params_source = "file " + FLAGS_params;
  }
  std::optional<rnn::RnnModel> model;
  if (FLAGS_method == "rnn") {
    model = rnn::LoadModel(FLAGS_model);
    request.model = &*model;
  }
  request.run.gap_s = FLAGS_gap_s;
  request.noise_estimate = FLAGS_noise_estimate;
  request.noise_source = ParseNoiseSource(FLAGS_noise);
  request.smooth = FLAGS_smooth;
  request.kf6d_dt = ParseKf6dDt(FLAGS_kf6d_dt);
  ValidateFilterRequest(request);
  request.isa = isa::IsaFromEnvironment();

  LoadOptions load_options;
  load_options.csv.strict = FLAGS_strict;
  if (std::isfinite(FLAGS_central_meridian_deg)) {
    load_options.grid.central_meridian_deg = FLAGS_central_meridian_deg;
  }
  load_options.gap_s = FLAGS_gap_s;
  load_options.grid_per_track = grid_per_track;
  load_options.altitude = ParseAltitudeSource(FLAGS_altitude);
  // Every input is read as a stream (core/pipeline/filter_stream.h, core/pipeline/feed_stream.h).
  std::unique_ptr<AtomicFile> output;
  if (!to_stdout) output = std::make_unique<AtomicFile>(FLAGS_output);
  std::ostream& destination = to_stdout ? std::cout : output->stream();
  std::optional<EstimateExport> exported;
  if (export_format != ExportFormat::kCsv) {
    exported.emplace(export_format, &destination, FLAGS_output);
  }
  std::ostream& estimates = exported ? *exported : destination;
  const FilterSummary summary =
      connect ? FilterConnectedFeed(connect_options, load_options, request, estimates)
              : FilterInput(FLAGS_input, FLAGS_format, load_options, request, estimates);
  if (exported) exported->Close();
  std::unique_ptr<AtomicFile> metrics_file;
  if (!FLAGS_metrics.empty()) {
    metrics_file = std::make_unique<AtomicFile>(FLAGS_metrics);
    WriteFilterMetricsJson(metrics_file->stream(), summary, request);
  }
  if (to_stdout) {
    std::cout.flush();
    if (!std::cout) throw std::runtime_error("cannot write the estimates to standard output");
  }
  CommitAll({output.get(), metrics_file.get()});  // both or neither
  const int non_finite_resets = summary.events.non_finite_resets;
  if (non_finite_resets > 0) {
    LOG(WARNING) << "filter: " << non_finite_resets
                 << " estimate(s) were not finite (time steps or sigmas too large); each "
                    "track was restarted at that message (non_finite_resets in --metrics)";
  }
  LOG(INFO) << "filter: " << FLAGS_method << " over " << summary.tracks
            << " track(s) written to " << FLAGS_output;
  return 0;
}

}  // namespace adsbtrack
