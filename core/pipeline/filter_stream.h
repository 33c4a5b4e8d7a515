// `filter` on a single-track input (a flight or Cartesian CSV) read as a stream: memory is
// bounded by a fixed window and a few blocks, not by the input's length, and a pipe works
// as a file does (one pass, no seeking).
//
// Pipeline: three threads joined by bounded queues (core/util/bounded_queue.h):
//   reader   CsvTrackStream::ReadBlock: ~block_bytes of text -> parsed, checked and
//            projected samples (core/io/flight_csv.h);
//   filter   the blocks of the first `window` samples (or all, when the input is shorter)
//            are held as the head; every block, the head's first, is filtered by one
//            BlockFilter (core/pipeline/block_filter.h), the head's as they arrive or, when the
//            noise is estimated from the head, once it is complete; the head is passed on
//            when it is complete, every later block as soon as it is filtered;
//   writer   the caller's thread formats each row (core/io/estimate_csv.h) and adds it to
//            the metrics' running sums (core/track/metrics.h), then frees the block.
// Samples held at any time: at most window + (2 queue_blocks + 5) blocks (merged ones while
// the head is read: head_block_samples), whatever the length of the input
// (StreamStats::peak_live_samples counts them; a test bounds it).
//
// Bytes. The head decides what needs more than one row:
//   - the noise estimate (no --params, imm and adaptive; core/noise/track_noise_estimate.h) is
//     the head's: for a track of at most `window` messages that is the whole track, as the
//     loaded path computes it; a longer track takes the estimate of its first `window`
//     messages, and the metrics say so (noise_estimate_window). The MAD's Gaussian
//     efficiency is 37 %, so its relative standard error is about 1.16 / sqrt(n): 0.37 %
//     at n = 10^5, well below the differences between receivers and aircraft. (A second
//     pass over the input would need a regular file; pipes must work.)
//   - the truth and noise columns of the estimate CSV are written when a row of the head
//     has truth or noise sigmas (the loaded path: any row of the track).
// So for inputs of at most `window` rows the estimate CSV and the metrics are the loaded
// path's bytes (FilterTracks, FilterMetricsJson); a test checks it on the test data.
//
// Methods that need the whole track (kf6d, kf6d-smoother, --smooth: IsBlockFilterable is
// false) hold the whole track: their memory is bounded by the track. Their noise estimate
// is the same head's (the blocks up to the one reaching `window`), so `filter` and
// `filter --smooth` of one track use the same noise.
#pragma once

#include <cstddef>
#include <ostream>
#include <string>

#include "core/pipeline/filter_job.h"
#include "core/io/flight_csv.h"
#include "core/io/load_tracks.h"
#include "core/track/filter_run.h"
#include "core/util/huge_page_allocator.h"

namespace adsbtrack {

struct StreamOptions {
  // The head: the noise estimate's and the optional columns' window, in messages.
  size_t window = 100000;
  size_t block_bytes = size_t{1} << 18;  // input text per block (~1200 flight CSV rows)
  // While the head is read, the reader puts consecutive text blocks of block_bytes into one
  // block as long as the next is expected to fit in this many samples (0: one text block a
  // block). The head is held whole anyway, and the default puts a block's rows in one 2 MB
  // huge page and its samples (at least 1 MB from 6,000 samples) in another
  // (core/util/huge_page_allocator.h): the head, all fresh memory, costs a few hundred page
  // faults instead of ~10^4 (a third of the process's CPU on 10^5 Cartesian rows). The head
  // ends where it would with one text block a block (StreamBlock::parts), so its decisions,
  // and the bytes out, do not depend on this.
  size_t head_block_samples =
      HugePageAllocator<EstimateRow>::kHugePageBytes / sizeof(EstimateRow);
  size_t queue_blocks = 4;               // blocks waiting between two stages
};

struct StreamStats {
  size_t peak_live_samples = 0;  // the most samples held by the pipeline at once
  size_t blocks = 0;             // blocks read
};

// Filters the track of `reader` and writes the estimate CSV to `out`.
FilterSummary FilterTrackStream(CsvTrackStream* reader, const FilterRequest& request,
                                std::ostream& out, const StreamOptions& options = {},
                                StreamStats* stats = nullptr);

// `filter`'s input, whatever it is: a flight or Cartesian CSV through FilterTrackStream,
// a feed with several aircraft (OpenSky, SBS-1) through FilterFeedStream
// (core/pipeline/feed_stream.h).
FilterSummary FilterInput(const std::string& path, const std::string& format,
                          const LoadOptions& load, const FilterRequest& request,
                          std::ostream& out, const StreamOptions& options = {});

}  // namespace adsbtrack
