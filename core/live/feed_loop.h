// The live tracker's I/O: bytes from standard input or a TCP feed, in its format
// (feed_input.h: SBS-1 lines, AVR text, Beast binary, or detected), to the tracker,
// estimates to an output descriptor, with a flush deadline, reconnects and a stop signal.
//
// One thread, one poll(2) over {input, stop}:
//   - a read takes what the socket holds (up to kReadBytes) and hands it, with the wall
//     clock at its return as the bytes' arrival time, to LiveFeedInput: complete SBS lines go
//     to LiveTracker::Line, the unterminated tail waits for the next read (a tail longer than
//     kMaxLineBytes is rejected and discarded up to its line end); raw Mode S bytes go to
//     LiveTracker::ModesBytes, a frame split across reads completed by the next;
//   - the estimate CSV's header goes out with the first estimates (or at the end when there
//     are none); the estimates are written (write(2), all of them) when the read left the input empty
//     (a short read: the tracker is idle), and otherwise at least every flush_interval_s;
//   - end of input or an error on a TCP feed: the cut-off tail is rejected as a partial
//     line (a cut Beast frame as a malformed frame), and the address is tried again after 0.5 s, 1 s, 2 s ... (at most
//     max_backoff_s), until max_reconnects consecutive attempts have delivered no line
//     (< 0: until stopped; a connection that delivers data resets the count and the backoff);
//     then the result says gave_up (the loop of reconnect_loop.h). Each loss and retry is
//     logged. Standard input ends at its end;
//   - a pipe or socket output is written non-blocking: a reader that takes nothing keeps the
//     loop waiting, and after a stop at most kStalledOutputS more, then RunFeedLoop throws;
//   - the stop descriptor readable (the CLI's signalfd for SIGINT / SIGTERM, a test's pipe)
//     ends the loop: the tracker finishes, everything is written, the final status logged;
//   - every status_interval_s a status line goes to the log (LOG(INFO)): the counts of
//     live_counts.h, aircraft in view, the rate, the read -> written latency p99 of the
//     interval and the feed's age (wall clock minus the newest message time).
// Latency is measured per read: from the return of the read(2) that delivered a line to
// the return of the write(2) that carried its estimate.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/live/feed_input.h"
#include "core/live/live_counts.h"
#include "core/live/live_tracker.h"
#include "core/live/tcp_connect.h"

namespace adsbtrack {

inline constexpr std::size_t kReadBytes = std::size_t{1} << 18;

// Read -> written latencies in 10 us bins up to 100 ms (and one overflow bin).
class LatencyHistogram {
 public:
  static constexpr double kBinS = 1e-5;
  static constexpr int kBins = 10000;
  LatencyHistogram() : bins_(kBins + 1, 0) {}
  void Add(double latency_s, int64_t count);
  int64_t count() const { return count_; }
  // The q-quantile (0 < q <= 1) in seconds, as the upper edge of its bin; NaN when empty.
  double Quantile(double q) const;
  double max_s() const { return max_s_; }
  void Clear();

 private:
  std::vector<int64_t> bins_;
  int64_t count_ = 0;
  double max_s_ = 0.0;
};

struct FeedLoopOptions {
  int input_fd = -1;          // >= 0: read this descriptor (standard input), no reconnects
  std::string connect;        // otherwise HOST:PORT
  int max_reconnects = -1;    // consecutive failed attempts allowed; < 0: until stopped
  LiveFormat input_format = LiveFormat::kSbs;
  double initial_backoff_s = 0.5;
  double max_backoff_s = 30.0;
  double flush_interval_s = 0.1;
  double status_interval_s = 10.0;  // <= 0: only the final status line
  int output_fd = 1;
  // A regular file given as the output: emptied (ftruncate) just before the first bytes
  // are written, so that a feed refused at its first bytes leaves what it held.
  bool truncate_output_at_first_write = false;
  int stop_fd = -1;           // readable: stop (never read here)
  LatencyHistogram* latency = nullptr;  // optional: every estimate's read -> written time
};

// How long a stop waits for a stalled output reader before the loop gives up (s).
inline constexpr double kStalledOutputS = 5.0;

struct FeedLoopResult {
  LiveCounts counts;
  bool stopped = false;       // ended by the stop descriptor
  bool gave_up = false;       // TCP: max_reconnects consecutive attempts delivered nothing
  std::string why;            // with gave_up: the last attempt's error
  int connections = 0;        // successful connects (1 for standard input)
  int reconnect_attempts = 0;
  size_t peak_aircraft = 0;
  LiveFormat input_format = LiveFormat::kAuto;  // as read (kAuto: nothing to detect from)
};

// Runs until the input ends (standard input; TCP with reconnects exhausted) or stop.
// Throws std::runtime_error when the output cannot be written (a closed pipe: EPIPE; the
// caller ignores SIGPIPE), InputError when the format cannot be detected (feed_input.h).
FeedLoopResult RunFeedLoop(const FeedLoopOptions& options, LiveTracker* tracker);

}  // namespace adsbtrack
