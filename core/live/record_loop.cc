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

#include "core/live/feed_loop.h"
#include "core/live/loop_clock.h"
#include "core/live/tcp_connect.h"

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

  void Connections() {
    std::string host, port;
    SplitHostPort(options_.connect, &host, &port);
    double backoff_s = options_.initial_backoff_s;
    for (int failures = 0;; ++failures) {
      std::string why;
      bool stopped = false;
      const int fd = ConnectTcp(host, port, options_.stop_fd, &why, &stopped);
      if (stopped) {
        result_.stopped = true;
        return;
      }
      if (fd >= 0) {
        ++result_.connections;
        LOG(INFO) << "filter: recording " << options_.connect;
        const std::int64_t before = recorder_->counts().bytes_received;
        const End end = Read(fd, &why);
        close(fd);
        result_.why = why;
        if (end == End::kStopped) {
          result_.stopped = true;
          return;
        }
        const bool delivered = recorder_->counts().bytes_received > before;
        if (delivered && end == End::kClosed) return;  // the feed ended
        if (delivered) {
          backoff_s = options_.initial_backoff_s;
          failures = 0;
        }
        if (end == End::kClosed) why = "closed before sending anything";
      }
      result_.why = why;
      if (options_.max_reconnects >= 0 && failures >= options_.max_reconnects) {
        LOG(ERROR) << "filter: " << options_.connect << ": " << why << "; "
                   << options_.max_reconnects << " consecutive reconnect(s) failed, giving up";
        result_.gave_up = true;
        return;
      }
      ++result_.reconnect_attempts;
      LOG(WARNING) << "filter: " << options_.connect << ": " << why << "; retry "
                   << (failures + 1) << " in " << backoff_s << " s";
      if (WaitForStop(backoff_s)) {
        result_.stopped = true;
        return;
      }
      backoff_s = std::min(2.0 * backoff_s, options_.max_backoff_s);
    }
  }

  // True when the stop descriptor is readable within `seconds`.
  bool WaitForStop(double seconds) {
    const Clock::time_point until =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(
                           std::chrono::duration<double>(seconds));
    while (true) {
      const double left_s = SecondsBetween(Clock::now(), until);
      if (left_s <= 0.0) return false;
      pollfd p{options_.stop_fd, POLLIN, 0};
      const int ready = poll(&p, options_.stop_fd >= 0 ? 1 : 0, PollTimeoutMs(left_s));
      if (ready > 0) return true;
      if (ready < 0 && errno != EINTR) return false;
    }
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
