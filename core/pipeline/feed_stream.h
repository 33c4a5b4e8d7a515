// `filter` on a feed with several aircraft (OpenSky state vectors, SBS-1) read as a
// stream: memory is bounded by the aircraft in view and a few fixed buffers, not by the
// input's length, and a pipe works as a file does (one pass, no seeking).
//
// Two passes over the messages, one over the text:
//   1. reading (the caller's thread): the reader (core/io/opensky_reader.h,
//      core/io/sbs_reader.h) parses, checks and merges the input line by line, and the
//      segmenter (core/io/feed_segmenter.h) holds only the open buffers of the aircraft
//      in view; the rest goes to a temporary spool file (core/io/segment_spool.h), 64
//      bytes a message, with an index of runs per segment. Bad rows, --strict errors,
//      duplicates, out-of-order times and short segments are the loaded readers', in file
//      order, since they are the same code.
//   2. filtering, once the input has ended: the kept segments in the loaded path's order
//      (icao24, then start time), on kFilterWorkers threads: segment i on worker
//      i mod kFilterWorkers, which reads it back, projects it (the file's grid is the first
//      segment's first fix, as LoadTracks makes it, or each segment's own with
//      grid_per_track), estimates its noise (most of the time on a real recording: the
//      leave-one-out fit) and filters it; the caller's thread takes segment i from that
//      worker's queue, formats its rows (core/io/estimate_csv.h) and adds them to the
//      metrics' running sums in the same order as SummariseFilter, then frees it. Each
//      segment is computed alone, so the bytes are those of one worker. At most
//      kMaxLiveSegments segments are alive.
// With --noise=broadcast the Mode S readers log every aircraft's accuracy categories over time
// (core/io/broadcast_log.h) in pass 1, and in pass 2 each segment's noise estimate takes the
// categories in force at the most of its messages (core/noise/broadcast_noise.h); other
// formats log nothing, so their estimates stay as they are.
// The file's grid is only known once every segment is cut (it is the fix of the smallest
// icao24's first segment), and each segment's noise estimate is a MAD over the whole
// segment: hence a segment is filtered whole, after the input, and the estimate CSV and
// metrics are the loaded path's bytes (FilterTracks + FilterMetricsJson; a test checks
// it). Memory: the open buffers of the aircraft in view (at most
// FeedSegmenter::kSpillMessages each), the SBS merge state and a record per address heard
// (about 300 bytes), an index entry per segment, and the segments being filtered.
#pragma once

#include <cstddef>
#include <istream>
#include <ostream>
#include <string>

#include "core/pipeline/filter_job.h"
#include "core/io/feed_format.h"
#include "core/io/feed_segmenter.h"
#include "core/io/load_tracks.h"

namespace adsbtrack {

struct FeedStreamStats {
  SegmenterStats segmenter;          // the reading pass's buffers
  size_t segments = 0;               // kept segments filtered
  size_t peak_live_segments = 0;     // the most segments read back and not yet written
  size_t peak_segment_messages = 0;  // the longest segment
  uint64_t spool_bytes = 0;
};

// Pass 2's threads, and the segments waiting between each of them and the writer.
inline constexpr size_t kFilterWorkers = 2;
inline constexpr size_t kQueueSegments = 2;
// Per worker its queue and the one it is filtering, and the one being written.
inline constexpr size_t kMaxLiveSegments = kFilterWorkers * (kQueueSegments + 1) + 1;

// Filters every segment of the feed `in` (format kOpenSky or kSbs; `name` in messages)
// and writes the estimate CSV to `out`.
FilterSummary FilterFeedStream(std::istream& in, const std::string& name, FeedFormat format,
                               const LoadOptions& load, const FilterRequest& request,
                               std::ostream& out, FeedStreamStats* stats = nullptr);

}  // namespace adsbtrack
