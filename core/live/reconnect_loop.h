// The connect, read, back off and reconnect loop of `track --connect` (feed_loop.h) and
// `filter --connect` (record_loop.h): connects to HOST:PORT (tcp_connect.h), hands each
// connection to the caller's session, and after a loss waits 0.5 s, 1 s, 2 s ... (doubling
// from initial_backoff_s, at most max_backoff_s) before the next attempt.
//
// Invariant: the failure count is the number of consecutive attempts that delivered nothing
// (a connect refused or failed, a session that reports no delivery); a session that delivers
// resets it and the backoff, so max_reconnects bounds an outage, not the run. Past
// max_reconnects (>= 0; < 0: no bound) the loop logs an ERROR and ends with gave_up.
// The log lines, with P = command and A = connect:
//   INFO    "P: <connected> A"                                   on each connect
//   WARNING "P: A: <why>; retry N in B s"                        before each backoff
//   ERROR   "P: A: <why>; M consecutive reconnect(s) failed, giving up"
#pragma once

#include <functional>
#include <string>

namespace adsbtrack {

struct ReconnectOptions {
  std::string connect;    // HOST:PORT
  std::string command;    // the log lines' prefix: "track", "filter"
  std::string connected;  // the INFO line's verb on a connect: "connected to", "recording"
  int max_reconnects = -1;  // consecutive failed attempts allowed; < 0: until stopped
  double initial_backoff_s = 0.5;
  double max_backoff_s = 30.0;
  int stop_fd = -1;  // readable: stop (never read here)
};

// The reconnect fields of a loop's options (FeedLoopOptions, RecordOptions: connect,
// max_reconnects, initial_backoff_s, max_backoff_s, stop_fd) with the log lines' words.
template <typename LoopOptions>
ReconnectOptions ReconnectOptionsOf(const LoopOptions& loop, const char* command,
                                    const char* connected) {
  ReconnectOptions options;
  options.connect = loop.connect;
  options.command = command;
  options.connected = connected;
  options.max_reconnects = loop.max_reconnects;
  options.initial_backoff_s = loop.initial_backoff_s;
  options.max_backoff_s = loop.max_backoff_s;
  options.stop_fd = loop.stop_fd;
  return options;
}

// How one connection ended, as its session says.
struct SessionEnd {
  bool delivered = false;  // data came: the failure count and the backoff start again
  bool stopped = false;    // the stop descriptor ended it: the loop ends
  bool finished = false;   // the feed is over: the loop ends without a reconnect
};

struct ReconnectResult {
  bool stopped = false;  // ended by the stop descriptor
  bool gave_up = false;  // max_reconnects consecutive attempts delivered nothing
  std::string why;       // how the last connection or attempt ended
  int connections = 0;   // successful connects
  int reconnect_attempts = 0;
};

// Runs until a session is stopped or finished, the stop descriptor is readable during a
// connect or a backoff, or the attempts run out. session(fd, &why) reads the connected socket
// (the loop closes it afterwards) and says how it ended; before_wait, when given, runs before
// each backoff. Throws UsageError for a malformed address.
ReconnectResult RunReconnectLoop(const ReconnectOptions& options,
                                 const std::function<SessionEnd(int fd, std::string* why)>& session,
                                 const std::function<void()>& before_wait = {});

// True when `stop_fd` is readable within `seconds`; false once they have passed (at once for
// seconds <= 0; stop_fd < 0 only waits).
bool WaitForStop(int stop_fd, double seconds);

}  // namespace adsbtrack
