// `filter --connect=HOST:PORT`: records a receiver's TCP feed (feed_recorder.h) until the
// feed ends or a stop is requested; `filter` then runs over the recording.
//
// One thread, one poll(2) over {socket, stop}:
//   - every read goes to the recorder with the wall clock at its return as its arrival time;
//   - the peer closing a connection that delivered bytes ends the recording (a receiver
//     that shuts down, a replay server at its end);
//   - a connection refused or failed, one closed before it delivered anything, and one lost
//     to an error (reset, timeout) after delivering are retried after 0.5 s, 1 s, 2 s ...
//     (at most max_backoff_s), the recorder told of the cut; max_reconnects bounds the
//     consecutive attempts that deliver nothing (a connection that delivers resets the
//     count; < 0: no bound), as `track --max_reconnects` (feed_loop.h; both run the loop of
//     reconnect_loop.h); past it the result says gave_up;
//   - the stop descriptor readable (the CLI's signalfd for SIGINT and SIGTERM, a test's
//     pipe) ends the recording with what was received;
//   - every status_interval_s a status line goes to the log: bytes and messages recorded.
#pragma once

#include <cstdint>
#include <string>

#include "core/live/feed_recorder.h"
#include "core/live/reconnect_loop.h"

namespace adsbtrack {

struct RecordOptions {
  std::string connect;      // HOST:PORT
  int max_reconnects = -1;  // consecutive failed attempts allowed; < 0: until stopped
  double initial_backoff_s = 0.5;
  double max_backoff_s = 30.0;
  double status_interval_s = 10.0;  // <= 0: none
  int stop_fd = -1;                 // readable: stop (never read here)
};

// The reconnect loop's result (stopped, gave_up, why, connections, reconnect_attempts) and
// the recording's length.
struct RecordResult : ReconnectResult {
  double seconds = 0.0;  // wall-clock duration of the recording
};

// Records until the feed ends, the attempts run out, or stop; calls recorder->Finish at the
// end. Throws UsageError for a malformed address, InputError when the recorder cannot tell
// the format (feed_input.h), std::runtime_error when the recording cannot be written.
RecordResult RecordFeed(const RecordOptions& options, FeedRecorder* recorder);

}  // namespace adsbtrack
