#include "core/live/reconnect_loop.h"

#include <poll.h>
#include <unistd.h>

#include <glog/logging.h>

#include <algorithm>
#include <cerrno>
#include <chrono>

#include "core/live/loop_clock.h"
#include "core/live/tcp_connect.h"

namespace adsbtrack {

bool WaitForStop(int stop_fd, double seconds) {
  const LoopClock::time_point until =
      LoopClock::now() + std::chrono::duration_cast<LoopClock::duration>(
                             std::chrono::duration<double>(seconds));
  while (true) {
    const double left_s = SecondsBetween(LoopClock::now(), until);
    if (left_s <= 0.0) return false;
    pollfd p{stop_fd, POLLIN, 0};
    const int ready = poll(&p, stop_fd >= 0 ? 1 : 0, PollTimeoutMs(left_s));
    if (ready > 0) return true;
    if (ready < 0 && errno != EINTR) return false;
  }
}

ReconnectResult RunReconnectLoop(const ReconnectOptions& options,
                                 const std::function<SessionEnd(int fd, std::string* why)>& session,
                                 const std::function<void()>& before_wait) {
  ReconnectResult result;
  std::string host, port;
  SplitHostPort(options.connect, &host, &port);
  double backoff_s = options.initial_backoff_s;
  for (int failures = 0;; ++failures) {
    std::string why;
    bool stopped = false;
    const int fd = ConnectTcp(host, port, options.stop_fd, &why, &stopped);
    if (stopped) {
      result.stopped = true;
      return result;
    }
    if (fd >= 0) {
      ++result.connections;
      LOG(INFO) << options.command << ": " << options.connected << " " << options.connect;
      const SessionEnd end = session(fd, &why);
      close(fd);
      result.why = why;
      if (end.stopped) {
        result.stopped = true;
        return result;
      }
      if (end.finished) return result;
      if (end.delivered) {
        backoff_s = options.initial_backoff_s;
        failures = 0;
      }
    }
    result.why = why;
    if (options.max_reconnects >= 0 && failures >= options.max_reconnects) {
      LOG(ERROR) << options.command << ": " << options.connect << ": " << why << "; "
                 << options.max_reconnects << " consecutive reconnect(s) failed, giving up";
      result.gave_up = true;
      return result;
    }
    ++result.reconnect_attempts;
    LOG(WARNING) << options.command << ": " << options.connect << ": " << why << "; retry "
                 << (failures + 1) << " in " << backoff_s << " s";
    if (before_wait) before_wait();
    if (WaitForStop(options.stop_fd, backoff_s)) {
      result.stopped = true;
      return result;
    }
    backoff_s = std::min(2.0 * backoff_s, options.max_backoff_s);
  }
}

}  // namespace adsbtrack
