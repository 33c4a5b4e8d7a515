// adsbtrack track: live tracking of an SBS-1, AVR or Beast feed (standard input or
// --connect=HOST:PORT), one estimate per position as soon as it is processed (core/live/).
#include <gflags/gflags.h>
#include <glog/logging.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <initializer_list>
#include <iostream>
#include <optional>
#include <string>

#include "cli/cli_flags.h"
#include "cli/stop_signals.h"
#include "core/io/altitude_source.h"
#include "core/util/errors.h"
#include "core/io/file_guard.h"
#include "core/io/params_json.h"
#include "core/live/feed_input.h"
#include "core/live/feed_loop.h"
#include "core/live/live_tracker.h"
#include "core/rnn/model_file.h"

DECLARE_string(method);
DECLARE_string(model);
DEFINE_string(input_format, "auto",
              "track: the feed's format: auto (detected from its first bytes) | sbs (SBS-1, "
              "port 30003) | avr (AVR text, port 30002) | beast (Beast binary, port 30005)");
DEFINE_double(drop_after_s, 300.0,
              "track: an aircraft silent for longer than this (feed seconds) is dropped");
DEFINE_int32(max_aircraft, 10000,
             "track: most aircraft held at once (and merge entries); a new one beyond evicts "
             "the least recently heard");

namespace adsbtrack {
namespace {

// The signals that stop `track` (cli/stop_signals.h): INT, TERM and HUP are requests to stop
// (exit status 0); QUIT, ALRM, USR1, USR2 and XCPU stop it too, with exit status 128 + the
// signal's number. SIGXFSZ is blocked, so a write past `ulimit -f` fails with EFBIG.
constexpr std::initializer_list<int> kStopSignals = {SIGINT,  SIGTERM, SIGHUP,  SIGQUIT,
                                                     SIGALRM, SIGUSR1, SIGUSR2, SIGXCPU};

}  // namespace

int RunTrackCommand() {
  LiveTrackOptions options;
  options.method = FLAGS_method;
  options.model_source = FLAGS_model;
  options.format = ParseEstimateFormat(FLAGS_format == "auto" ? "csv" : FLAGS_format);
  if (FLAGS_output.empty()) throw UsageError("--output is required (a file, or - for stdout)");
  ValidateGridAndGapFlags();
  RequireFlagInRange("status_every_s", FLAGS_status_every_s, 0.0, 86400.0);
  RequireFlagInRange("max_reconnects", static_cast<double>(FLAGS_max_reconnects), -1.0, 1e6);
  RequireFlagInRange("max_aircraft", static_cast<double>(FLAGS_max_aircraft), 1.0, 1e7);
  if (!FLAGS_connect.empty()) {
    std::string host, port;
    SplitHostPort(FLAGS_connect, &host, &port);
  }
  if (!FLAGS_params.empty()) {
    options.params = ReadImmParameters(FLAGS_params);
    options.params_given = true;
  }
  std::optional<rnn::RnnModel> model;
  if (FLAGS_method == "rnn" && !FLAGS_model.empty()) {
    model = rnn::LoadModel(FLAGS_model);
    options.model = &*model;
  }
  options.run.gap_s = FLAGS_gap_s;
  options.drop_after_s = FLAGS_drop_after_s;
  options.max_aircraft = static_cast<size_t>(FLAGS_max_aircraft);
  options.sbs.feed.max_gap_s = FLAGS_gap_s;
  options.sbs.altitude = ParseAltitudeSource(FLAGS_altitude);
  options.noise_source = ParseNoiseSource(FLAGS_noise);
  ValidateLiveTrackOptions(options);
  const LiveFormat input_format = ParseLiveFormat(FLAGS_input_format);
  // --input_format=auto: checked once the feed's format is detected (feed_input.h).
  RequireAltitudeForLiveFormat(input_format, options.sbs.altitude);

  FeedLoopOptions loop;
  loop.connect = FLAGS_connect;
  loop.input_fd = FLAGS_connect.empty() ? STDIN_FILENO : -1;
  loop.max_reconnects = FLAGS_max_reconnects;
  loop.status_interval_s = FLAGS_status_every_s;
  loop.input_format = input_format;
  // Built before the output is opened: a model or method it refuses leaves no file behind.
  std::string out;
  LiveTracker tracker(options, FLAGS_connect.empty() ? "stdin" : FLAGS_connect, &out);
  // A live output is a stream (tail -f, a pipe): written as it grows, not renamed at the end.
  // Standard input, --params and --model are inputs of this process (read above); the output
  // is opened without truncation and checked against them. A regular file is emptied just
  // before the loop's first write, its header, which a run that is not refused always writes
  // (a feed refused at its first bytes leaves the file as it was).
  if (FLAGS_connect.empty()) RegisterInputDescriptor(STDIN_FILENO);
  int output_fd = STDOUT_FILENO;
  bool output_is_file = false;
  if (FLAGS_output != "-") {
    output_fd = open(FLAGS_output.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
    if (output_fd < 0) {
      throw InputError(FLAGS_output, 0, "", std::string("cannot open: ") + std::strerror(errno));
    }
    try {
      CheckStreamOutput(FLAGS_output, output_fd);
    } catch (...) {
      close(output_fd);
      throw;
    }
    struct stat info {};
    output_is_file = fstat(output_fd, &info) == 0 && S_ISREG(info.st_mode);
  } else {
    CheckStreamOutput("-", output_fd);
  }
  loop.output_fd = output_fd;
  loop.truncate_output_at_first_write = output_is_file;
  signal(SIGPIPE, SIG_IGN);  // a closed reader is EPIPE from write(2): an error, not a kill
  loop.stop_fd = BlockStopSignals(kStopSignals, true);

  const FeedLoopResult result = RunFeedLoop(loop, &tracker);
  if (output_fd != STDOUT_FILENO && close(output_fd) != 0) {
    throw std::runtime_error("cannot close " + FLAGS_output + ": " + std::strerror(errno));
  }
  const int signal_number = result.stopped ? StopSignal(loop.stop_fd) : 0;
  close(loop.stop_fd);
  if (!result.counts.Balanced()) {
    LOG(ERROR) << "track: the counts do not add up: " << result.counts.Summary();
    return 1;
  }
  std::string ended = "input ended";
  if (result.stopped) {
    const char* name = signal_number > 0 ? sigabbrev_np(signal_number) : nullptr;
    ended = name != nullptr ? std::string("stopped by SIG") + name : "stopped by a signal";
  }
  if (result.gave_up) ended = "connection lost and not regained (" + result.why + ")";
  LOG(INFO) << "track: " << ended << "; " << result.connections << " connection(s), peak "
            << result.peak_aircraft << " aircraft in view; input "
            << LiveFormatName(result.input_format);
  if (options.noise_source == NoiseSource::kBroadcast &&
      (result.input_format == LiveFormat::kSbs ||
       result.counts.broadcast_position_sigmas + result.counts.broadcast_velocity_sigmas == 0)) {
    LOG(INFO) << "track: --noise=broadcast: no aircraft broadcast an accuracy category (SBS-1 "
                 "carries none): every sigma was the online estimate's";
  }
  const std::string hint = LiveFeedHint(result.input_format, result.counts);
  if (!hint.empty()) {
    LOG(WARNING) << "track: " << hint;
    std::cerr << "track: " << hint << "\n";
  }
  if (result.gave_up) {
    std::cerr << "track: " << FLAGS_connect << ": " << result.why << "; "
              << FLAGS_max_reconnects << " consecutive reconnect(s) failed\n";
    return 1;
  }
  if (signal_number == SIGINT || signal_number == SIGTERM || signal_number == SIGHUP) return 0;
  if (signal_number > 0) return 128 + signal_number;
  return 0;
}

}  // namespace adsbtrack
