#include "core/live/record_loop.h"

#include <poll.h>
#include <unistd.h>

#include <glog/logging.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <vector>

#include "core/live/feed_loop.h"  // kReadBytes
#include "core/live/loop_clock.h"

namespace adsbtrack {
namespace {

using Clock = LoopClock;

class Recording {
 public:
  Recording(const RecordOptions& options, FeedRecorder* recorder)
      : options_(options), recorder_(recorder), buffer_(kReadBytes) {}

  RecordResult Run() {
    const Clock::time_point start = Clock::now();
    last_status_ = start;
    Connections();
    recorder_->Finish(WallClockS());
    result_.seconds = SecondsBetween(start, Clock::now());
    return result_;
  }

 private:
  enum class End { kClosed, kError, kStopped };

  // The reconnect loop (reconnect_loop.h) over Read: a connection that delivers bytes resets
  // the failure count, and the peer closing it after it delivered ends the recording.
  void Connections() {
    const ReconnectOptions reconnect = ReconnectOptionsOf(options_, "filter", "recording");
    const auto session = [this](int fd, std::string* why) {
      const std::int64_t before = recorder_->counts().bytes_received;
      const End end = Read(fd, why);
      SessionEnd ended;
      ended.stopped = end == End::kStopped;
      ended.delivered = recorder_->counts().bytes_received > before;
      ended.finished = ended.delivered && end == End::kClosed;  // the feed ended
      if (end == End::kClosed && !ended.delivered) *why = "closed before sending anything";
      return ended;
    };
    static_cast<ReconnectResult&>(result_) = RunReconnectLoop(reconnect, session);
  }

  // Reads `fd` until the peer closes it, an error, or stop; *why says how it ended.
  End Read(int fd, std::string* why) {
    pollfd p[2] = {{fd, POLLIN, 0}, {options_.stop_fd, POLLIN, 0}};
    const nfds_t count = options_.stop_fd >= 0 ? 2 : 1;
    while (true) {
      const double wait_s = options_.status_interval_s > 0.0
                                ? options_.status_interval_s -
                                      SecondsBetween(last_status_, Clock::now())
                                : 3600.0;
      const int ready = poll(p, count, PollTimeoutMs(wait_s));
      if (ready < 0 && errno != EINTR) {
        *why = std::strerror(errno);
        recorder_->Cut(WallClockS());
        return End::kError;
      }
      if (count == 2 && (p[1].revents & POLLIN)) {
        *why = "stopped";
        return End::kStopped;
      }
      if (ready > 0 && (p[0].revents & (POLLIN | POLLHUP | POLLERR))) {
        const ssize_t n = read(fd, buffer_.data(), buffer_.size());
        if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
        if (n <= 0) {
          *why = n == 0 ? "connection closed by the peer" : std::strerror(errno);
          recorder_->Cut(WallClockS());
          return n == 0 ? End::kClosed : End::kError;
        }
        recorder_->Bytes(buffer_.data(), static_cast<std::size_t>(n), WallClockS());
      }
      if (options_.status_interval_s > 0.0 &&
          SecondsBetween(last_status_, Clock::now()) >= options_.status_interval_s) {
        const RecordingCounts c = recorder_->counts();
        LOG(INFO) << "filter: recording " << options_.connect << ": " << c.bytes_received
                  << " bytes, " << c.messages << " Mode S messages";
        last_status_ = Clock::now();
      }
    }
  }

  const RecordOptions& options_;
  FeedRecorder* recorder_;
  std::vector<char> buffer_;
  RecordResult result_;
  Clock::time_point last_status_;
};

}  // namespace

RecordResult RecordFeed(const RecordOptions& options, FeedRecorder* recorder) {
  Recording recording(options, recorder);
  return recording.Run();
}

}  // namespace adsbtrack
