// `filter --connect=HOST:PORT`: records a receiver's TCP feed (core/live/record_loop.h)
// until the peer closes the connection or SIGINT / SIGTERM, then runs the filter over the
// recording as over a file of its format (SBS-1, or the Mode S `t_s,message` CSV the AVR and
// Beast bytes were turned into, core/live/feed_recorder.h).
// Signals: SIGINT and SIGTERM are blocked while recording and read from a signalfd
// (cli/stop_signals.h): the first ends the recording; once it has ended they are unblocked,
// so a signal during the filter ends the process as for any filter (no partial output,
// core/io/temporary_files.h). Every other terminating signal ends the process at any time.
#pragma once

#include <ostream>
#include <string>

#include "core/io/load_tracks.h"
#include "core/live/feed_input.h"
#include "core/pipeline/filter_job.h"

namespace adsbtrack {

struct ConnectOptions {
  std::string address;      // HOST:PORT
  LiveFormat format = LiveFormat::kAuto;
  int max_reconnects = -1;
  double status_interval_s = 10.0;
};

// `--format` for a TCP feed: auto, sbs, avr or beast; anything else is a UsageError.
LiveFormat ConnectFormatFromFlag(const std::string& text);

// Records, then filters and writes the estimates to `out`. Throws std::runtime_error when
// the feed cannot be had after the reconnects or nothing was received, InputError when the
// format cannot be told or the recording holds nothing usable (as for a file).
FilterSummary FilterConnectedFeed(const ConnectOptions& connect, const LoadOptions& load,
                                  const FilterRequest& request, std::ostream& out);

}  // namespace adsbtrack
