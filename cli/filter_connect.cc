#include "cli/filter_connect.h"

#include <signal.h>
#include <unistd.h>

#include <glog/logging.h>

#include <initializer_list>
#include <stdexcept>
#include <cstring>
#include <string>

#include "cli/stop_signals.h"
#include "core/live/feed_recorder.h"
#include "core/live/record_loop.h"
#include "core/pipeline/feed_stream.h"
#include "core/util/errors.h"

namespace adsbtrack {
namespace {

constexpr std::initializer_list<int> kStopSignals = {SIGINT, SIGTERM};

// Unblocks the stop signals and closes their descriptor on every way out.
class StopSignals {
 public:
  StopSignals() : fd_(BlockStopSignals(kStopSignals, false)) {}
  ~StopSignals() { Release(); }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  int fd() const { return fd_; }
  // The signal that stopped the recording (0: none), then the signals act as before.
  int Release() {
    if (fd_ < 0) return 0;
    const int signal_number = StopSignal(fd_);
    close(fd_);
    fd_ = -1;
    UnblockSignals(kStopSignals);
    return signal_number;
  }

 private:
  int fd_;
};

}  // namespace

LiveFormat ConnectFormatFromFlag(const std::string& text) {
  if (text == "auto") return LiveFormat::kAuto;
  if (text == "sbs") return LiveFormat::kSbs;
  if (text == "avr") return LiveFormat::kAvr;
  if (text == "beast") return LiveFormat::kBeast;
  throw UsageError("--connect: --format must be auto, sbs, avr or beast (the formats a "
                   "receiver serves over TCP; got '" + text + "')");
}

FilterSummary FilterConnectedFeed(const ConnectOptions& connect, const LoadOptions& load,
                                  const FilterRequest& request, std::ostream& out) {
  RecordingFile file;
  FeedRecorder recorder(connect.format, connect.address, &file, load.altitude);
  RecordOptions options;
  options.connect = connect.address;
  options.max_reconnects = connect.max_reconnects;
  options.status_interval_s = connect.status_interval_s;
  RecordResult result;
  int signal_number = 0;
  {
    StopSignals stop;
    options.stop_fd = stop.fd();
    result = RecordFeed(options, &recorder);
    signal_number = result.stopped ? stop.Release() : 0;
  }
  const RecordingCounts c = recorder.counts();
  std::string ended = "the peer closed the connection";
  if (result.stopped) {
    const char* name = signal_number > 0 ? sigabbrev_np(signal_number) : nullptr;
    ended = name != nullptr ? std::string("stopped by SIG") + name : "stopped";
  }
  if (result.gave_up) ended = "connection not had (" + result.why + ")";
  LOG(INFO) << "filter: recorded " << connect.address << " for " << result.seconds << " s, "
            << ended << "; " << result.connections << " connection(s), " << c.bytes_received
            << " bytes, format " << LiveFormatName(recorder.format());
  if (recorder.format() == LiveFormat::kAvr || recorder.format() == LiveFormat::kBeast) {
    LOG(INFO) << "filter: " << connect.address << ": " << c.messages << " Mode S messages ("
              << c.arrival_stamped << " timed by their arrival, no receiver counter), "
              << c.clock_reanchors << " clock re-anchor(s); not filtered: " << c.mode_ac
              << " Mode A/C, " << c.malformed << " malformed, " << c.garbage_bytes
              << " garbage bytes";
  }
  if (result.gave_up) {
    throw std::runtime_error(connect.address + ": " + result.why + "; " +
                             std::to_string(connect.max_reconnects) +
                             " consecutive reconnect(s) failed; nothing written");
  }
  if (c.bytes_received == 0 || recorder.format() == LiveFormat::kAuto) {
    throw std::runtime_error(connect.address + ": no feed data received (" + ended +
                             "); nothing written");
  }
  const FeedFormat format = recorder.file_format();
  CheckAltitudeForFormat(format, load.altitude);
  return FilterFeedStream(file.Read(), connect.address, format, load, request, out);
}

}  // namespace adsbtrack
