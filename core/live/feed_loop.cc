#include "core/live/feed_loop.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <glog/logging.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "core/live/loop_clock.h"
#include "core/live/reconnect_loop.h"
#include "core/util/errors.h"

namespace adsbtrack {
namespace {

using Clock = LoopClock;

// Writes all of `data` to `fd`. A pipe or socket output is non-blocking (Loop's
// constructor): while its reader does not take the bytes, the write waits in poll(2), and once
// `stop_fd` is readable it waits at most kStalledOutputS more, then gives up (the stop must not
// hang on a reader that never reads).
void WriteAll(int fd, const std::string& data, int stop_fd) {
  const char* p = data.data();
  std::size_t left = data.size();
  bool stopping = false;
  Clock::time_point deadline{};
  while (left > 0) {
    const ssize_t n = write(fd, p, left);
    if (n >= 0) {
      p += n;
      left -= static_cast<std::size_t>(n);
      continue;
    }
    if (errno == EINTR) continue;
    if (errno != EAGAIN && errno != EWOULDBLOCK) {
      throw std::runtime_error(std::string("cannot write the estimates: ") +
                               std::strerror(errno));
    }
    pollfd fds[2] = {{fd, POLLOUT, 0}, {stop_fd, POLLIN, 0}};
    const nfds_t count = stop_fd >= 0 && !stopping ? 2 : 1;
    double wait_s = 1.0;
    if (stopping) wait_s = SecondsBetween(Clock::now(), deadline);
    if (stopping && wait_s <= 0.0) {
      throw std::runtime_error("the output's reader took nothing for " +
                               std::to_string(static_cast<int>(kStalledOutputS)) +
                               " s after the stop signal: " + std::to_string(left) +
                               " bytes of estimates not written");
    }
    const int ready = poll(fds, count, PollTimeoutMs(wait_s));
    if (ready < 0 && errno != EINTR) {
      throw std::runtime_error(std::string("cannot write the estimates: ") +
                               std::strerror(errno));
    }
    if (count == 2 && (fds[1].revents & POLLIN)) {
      stopping = true;
      deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                    std::chrono::duration<double>(kStalledOutputS));
    }
  }
}

class Loop {
 public:
  Loop(const FeedLoopOptions& options, LiveTracker* tracker, std::string* out)
      : options_(options), tracker_(tracker), out_(out),
        input_(options.input_format, tracker,
               options.input_fd >= 0 ? std::string("stdin") : options.connect),
        buffer_(kReadBytes) {
    last_flush_ = last_status_ = Clock::now();
    struct stat info {};
    if (fstat(options_.output_fd, &info) == 0 && (S_ISFIFO(info.st_mode) || S_ISSOCK(info.st_mode))) {
      output_flags_ = fcntl(options_.output_fd, F_GETFL);
      if (output_flags_ >= 0) fcntl(options_.output_fd, F_SETFL, output_flags_ | O_NONBLOCK);
    }
  }
  ~Loop() {
    if (output_flags_ >= 0) fcntl(options_.output_fd, F_SETFL, output_flags_);
  }
  Loop(const Loop&) = delete;
  Loop& operator=(const Loop&) = delete;

  FeedLoopResult Run() {
    if (options_.input_fd >= 0) {
      ++result_.connections;
      Read(options_.input_fd);
    } else {
      Feed();
    }
    tracker_->Finish();
    Flush();
    WritePreamble();  // an input without estimates still gets its header
    result_.counts = tracker_->counts();
    result_.input_format = input_.format();
    LOG(INFO) << "track: final: " << Status();
    return result_;
  }

 private:
  // Connect, read, and on loss back off and reconnect (reconnect_loop.h), until stopped or
  // out of attempts: a connection that delivers a line resets the failure count, and the
  // estimates so far are flushed before each backoff.
  void Feed() {
    const ReconnectOptions reconnect = ReconnectOptionsOf(options_, "track", "connected to");
    const ReconnectResult ended = RunReconnectLoop(
        reconnect,
        [this](int fd, std::string* why) {
          const int64_t before = tracker_->counts().lines_in;
          *why = Read(fd);
          SessionEnd end;
          end.stopped = result_.stopped;
          end.delivered = tracker_->counts().lines_in > before;
          return end;
        },
        [this] { Flush(); });
    result_.connections = ended.connections;
    result_.reconnect_attempts = ended.reconnect_attempts;
    result_.stopped = result_.stopped || ended.stopped;
    result_.gave_up = ended.gave_up;
    if (ended.gave_up) result_.why = ended.why;
  }

  // Reads `fd` until its end, an error or stop; returns why it ended.
  std::string Read(int fd) {
    pollfd p[2] = {{fd, POLLIN, 0}, {options_.stop_fd, POLLIN, 0}};
    const nfds_t count = options_.stop_fd >= 0 ? 2 : 1;
    while (true) {
      const Clock::time_point now = Clock::now();
      double wait_s = options_.status_interval_s > 0.0
                          ? options_.status_interval_s - SecondsBetween(last_status_, now)
                          : 3600.0;
      if (!out_->empty()) {
        wait_s = std::min(wait_s, options_.flush_interval_s - SecondsBetween(last_flush_, now));
      }
      const int ready = poll(p, count, PollTimeoutMs(wait_s));
      if (ready < 0 && errno != EINTR) return std::strerror(errno);
      if (count == 2 && (p[1].revents & POLLIN)) {
        result_.stopped = true;
        input_.Cut(WallClockS());
        return "stopped";
      }
      if (ready > 0 && (p[0].revents & (POLLIN | POLLHUP | POLLERR))) {
        const ssize_t n = read(fd, buffer_.data(), buffer_.size());
        if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
        if (n <= 0) {
          const std::string why = n == 0 ? "end of input" : std::strerror(errno);
          input_.Cut(WallClockS());
          return why;
        }
        const Clock::time_point read_at = Clock::now();
        const int64_t before = tracker_->counts().estimates_out;
        input_.Bytes(buffer_.data(), static_cast<std::size_t>(n), WallClockS());
        const int64_t made = tracker_->counts().estimates_out - before;
        if (made > 0) unwritten_.emplace_back(read_at, made);
        result_.peak_aircraft = std::max(result_.peak_aircraft, tracker_->aircraft_in_view());
        const bool idle = static_cast<std::size_t>(n) < buffer_.size();
        if (idle || out_->size() >= (std::size_t{1} << 20) ||
            SecondsBetween(last_flush_, Clock::now()) >= options_.flush_interval_s) {
          Flush();
        }
      } else if (!out_->empty() &&
                 SecondsBetween(last_flush_, Clock::now()) >= options_.flush_interval_s) {
        Flush();
      }
      if (options_.status_interval_s > 0.0 &&
          SecondsBetween(last_status_, Clock::now()) >= options_.status_interval_s) {
        LOG(INFO) << "track: " << Status();
        last_status_ = Clock::now();
        interval_latency_.Clear();
        interval_lines_ = tracker_->counts().lines_in;
      }
    }
  }

  // The header, once, before the first estimate: not before, so that a feed refused at its
  // first bytes (feed_input.h) leaves the output empty.
  void WritePreamble() {
    if (preamble_written_) return;
    preamble_written_ = true;
    if (options_.truncate_output_at_first_write && ftruncate(options_.output_fd, 0) != 0) {
      throw std::runtime_error(std::string("cannot truncate the output: ") +
                               std::strerror(errno));
    }
    WriteAll(options_.output_fd, tracker_->Preamble(), options_.stop_fd);
  }

  void Flush() {
    if (!out_->empty()) {
      WritePreamble();
      WriteAll(options_.output_fd, *out_, options_.stop_fd);
      out_->clear();
    }
    last_flush_ = Clock::now();
    for (const auto& [read_at, made] : unwritten_) {
      const double latency_s = SecondsBetween(read_at, last_flush_);
      if (options_.latency != nullptr) options_.latency->Add(latency_s, made);
      interval_latency_.Add(latency_s, made);
    }
    unwritten_.clear();
  }

  std::string Status() {
    const LiveCounts c = tracker_->counts();
    const Clock::time_point now = Clock::now();
    std::ostringstream s;
    s << c.Summary() << "; aircraft " << tracker_->aircraft_in_view() << " (dropped "
      << c.aircraft_dropped;
    if (c.aircraft_evicted > 0) s << ", evicted " << c.aircraft_evicted;
    s << ")";
    if (c.merge_entries_evicted > 0) s << "; merge entries evicted " << c.merge_entries_evicted;
    if (c.clock_steps > 0) s << "; feed clock steps back " << c.clock_steps;
    if (c.clock_restarts > 0) s << "; clock restarts " << c.clock_restarts;
    if (c.address_twins > 0) s << "; addresses with two aircraft " << c.address_twins;
    if (c.velocity_unavailable > 0) s << "; without velocity " << c.velocity_unavailable;
    if (c.untrusted_velocities > 0) {
      s << "; untrusted velocities left out " << c.untrusted_velocities;
    }
    if (c.garbage_bytes > 0) s << "; garbage " << c.garbage_bytes << " bytes";
    s << FilterHealth(c);
    if (c.broadcast_position_sigmas + c.broadcast_velocity_sigmas > 0) {
      s << "; broadcast sigmas: position " << c.broadcast_position_sigmas << ", velocity "
        << c.broadcast_velocity_sigmas;
    }
    const double interval_s = SecondsBetween(last_status_, now);
    if (interval_s > 0.0) {
      s << "; " << static_cast<int64_t>((c.lines_in - interval_lines_) / interval_s)
        << " lines/s";
    }
    s << std::fixed << std::setprecision(2);
    if (interval_latency_.count() > 0) {
      s << "; lag p99 " << interval_latency_.Quantile(0.99) * 1e3 << " ms";
    }
    if (std::isfinite(tracker_->feed_clock_s())) {
      s << "; feed age " << std::setprecision(1) << WallClockS() - tracker_->feed_clock_s()
        << " s";
    }
    return s.str();
  }

  const FeedLoopOptions& options_;
  LiveTracker* tracker_;
  std::string* out_;
  LiveFeedInput input_;
  std::vector<char> buffer_;
  FeedLoopResult result_;
  bool preamble_written_ = false;
  int output_flags_ = -1;  // the output descriptor's flags before O_NONBLOCK, or -1
  Clock::time_point last_flush_, last_status_;
  std::vector<std::pair<Clock::time_point, int64_t>> unwritten_;  // reads not yet written
  LatencyHistogram interval_latency_;
  int64_t interval_lines_ = 0;
};

}  // namespace

void LatencyHistogram::Add(double latency_s, int64_t count) {
  const double bin = std::floor(latency_s / kBinS);
  const int index = bin >= kBins ? kBins : std::max(0, static_cast<int>(bin));
  bins_[index] += count;
  count_ += count;
  max_s_ = std::max(max_s_, latency_s);
}

double LatencyHistogram::Quantile(double q) const {
  if (count_ == 0) return std::nan("");
  const double target = q * static_cast<double>(count_);
  int64_t seen = 0;
  for (int i = 0; i <= kBins; ++i) {
    seen += bins_[i];
    if (static_cast<double>(seen) >= target) return i == kBins ? max_s_ : (i + 1) * kBinS;
  }
  return max_s_;
}

void LatencyHistogram::Clear() {
  std::fill(bins_.begin(), bins_.end(), 0);
  count_ = 0;
  max_s_ = 0.0;
}

FeedLoopResult RunFeedLoop(const FeedLoopOptions& options, LiveTracker* tracker) {
  if (options.input_fd < 0 && options.connect.empty()) {
    throw UsageError("the live tracker needs standard input or --connect=HOST:PORT");
  }
  std::string* out = tracker->output();
  Loop loop(options, tracker, out);
  return loop.Run();
}

}  // namespace adsbtrack
