#include "core/pipeline/filter_stream.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "core/pipeline/block_filter.h"
#include "core/util/bounded_queue.h"
#include "core/pipeline/feed_stream.h"
#include "core/io/estimate_csv.h"
#include "core/track/metrics.h"
#include "core/noise/track_noise_estimate.h"
#include "core/track/track_gap.h"
#include "core/util/median.h"

namespace adsbtrack {
namespace {

struct StreamBlock {
  CsvTrackStream::Samples samples;
  FilterRun run;                           // one row per sample, once filtered
  const GaussKrugerGrid* grid = nullptr;   // the reader's, for the geodetic columns
  // The end (in samples) of each text block of block_bytes read into this block, in order:
  // one, or several while the head is read (StreamOptions::head_block_samples).
  std::vector<size_t> parts;
};
using BlockPtr = std::unique_ptr<StreamBlock>;

// The reader's blocks, reused once written: the pipeline allocates a fixed set of blocks
// whose vectors keep their capacity, instead of allocating and freeing a block's arrays on
// three threads per megabyte of input (which glibc's per-thread arenas turn into a heap
// that grows with the input; docs/performance.md).
class BlockPool {
 public:
  explicit BlockPool(size_t max_samples_per_block) : max_samples_(max_samples_per_block) {}
  BlockPtr Take() {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (free_.empty()) return std::make_unique<StreamBlock>();
    BlockPtr block = std::move(free_.back());
    free_.pop_back();
    return block;
  }
  // Keeps a block of at most max_samples_per_block samples' capacity (not the head).
  void Give(BlockPtr block) {
    if (block->samples.capacity() > max_samples_) return;
    block->samples.clear();
    block->parts.clear();
    block->run.rows.clear();
    block->run.sigmas.clear();
    const std::lock_guard<std::mutex> lock(mutex_);
    free_.push_back(std::move(block));
  }

 private:
  const size_t max_samples_;
  std::mutex mutex_;
  std::vector<BlockPtr> free_;
};

// Samples held by the pipeline: added by the reader, taken off by the writer.
class LiveSamples {
 public:
  void Add(size_t n) {
    const size_t now = live_.fetch_add(n) + n;
    size_t peak = peak_.load();
    while (now > peak && !peak_.compare_exchange_weak(peak, now)) {
    }
  }
  void Remove(size_t n) { live_.fetch_sub(n); }
  size_t peak() const { return peak_.load(); }

 private:
  std::atomic<size_t> live_{0};
  std::atomic<size_t> peak_{0};
};

// What the filter stage tells the writer with the first block.
struct StreamHead {
  EstimateColumns columns;
  std::optional<TrackNoiseEstimate> estimate;
  bool estimate_from_window = false;  // the track was longer than the window
};

// The filter stage: the head, its decisions, then every block through one BlockFilter.
// Returns the instruction set and the events.
class FilterStage {
 public:
  FilterStage(const FilterRequest& request, const StreamOptions& options,
              BoundedQueue<BlockPtr>* in, BoundedQueue<BlockPtr>* out, StreamHead* head_info)
      : request_(request), options_(options), in_(in), out_(out), head_info_(head_info) {}

  void Run() {
    if (!IsBlockFilterable(request_)) {
      RunWholeTrack();
      return;
    }
    const bool estimate = EstimatesTrackNoise(request_);
    ImmParameters params = request_.params ? *request_.params : TrackDefaultParameters();
    // The head's restart gap (core/track/track_gap.h) and, when estimated, its noise are the
    // whole head's. Without an estimate the head's blocks are filtered while the rest of it
    // is read ("eagerly"), with the gap's floor: the gap is at least the floor, and a
    // restart depends on the gap only at an interval above the floor, so up to the first
    // such interval these rows are those of the head's gap. If the head's gap turns out
    // above the floor, the head is filtered again from its start.
    const double floor_s = request_.run.gap_s;
    std::unique_ptr<BlockFilter> filter;
    if (!estimate) filter = MakeBlockFilter(request_, params);
    bool eager = filter != nullptr;
    std::vector<BlockPtr> head;  // the first blocks, at least `window` samples when so many
    size_t head_samples = 0;
    size_t head_filtered = 0;    // head[0, head_filtered) are filtered
    std::vector<double> intervals_s;  // the head's positive intervals (MedianPositiveIntervalS)
    intervals_s.reserve(options_.window);
    bool have_t = false;
    double last_t_s = 0.0;
    size_t beyond_head = 0;  // samples of the last head block after the head's end
    bool ended = false;
    while (head_samples < options_.window) {
      BlockPtr block;
      if (eager && head_filtered < head.size()) {
        // Reading first: a block is filtered only while none waits.
        const auto result = in_->TryPop(&block);
        if (result == BoundedQueue<BlockPtr>::TryResult::kEmpty) {
          Filter(filter.get(), head[head_filtered++].get());
          continue;
        }
        if (result == BoundedQueue<BlockPtr>::TryResult::kEnd) {
          ended = true;
          break;
        }
      } else if (!in_->Pop(&block)) {
        ended = true;
        break;
      }
      // The head ends at the first text block that reaches the window; samples of the
      // block after that end are not the head's (its decisions see only the head).
      size_t end = block->samples.size();
      for (const size_t part_end : block->parts) {
        if (head_samples + part_end >= options_.window) {
          end = part_end;
          break;
        }
      }
      const CartesianSample* const samples = block->samples.data();
      NoteColumns(samples, end);
      for (size_t k = 0; k < block->samples.size(); ++k) {
        if (have_t) {
          const double dt_s = samples[k].t_s - last_t_s;
          if (k < end && dt_s > 0.0) intervals_s.push_back(dt_s);
          if (dt_s > floor_s) eager = false;
        }
        have_t = true;
        last_t_s = samples[k].t_s;
      }
      head_samples += end;
      beyond_head = block->samples.size() - end;
      head.push_back(std::move(block));
    }
    // A track that fills the window exactly is whole: look one block ahead to know.
    BlockPtr next;
    if (beyond_head == 0 && !ended && !in_->Pop(&next)) ended = true;
    if (estimate) {
      CartesianTrack track;  // a copy of the head, for its estimate only
      track.samples.reserve(head_samples + beyond_head);
      for (const BlockPtr& block : head) {
        track.samples.insert(track.samples.end(), block->samples.begin(), block->samples.end());
      }
      track.samples.resize(head_samples);
      CartesianTrack checked;
      head_info_->estimate =
          EstimateCheckedTrackNoise(track, request_.run.gap_s, &checked, &verdicts_);
      head_info_->estimate_from_window = !ended;
      params.noise = head_info_->estimate->noise;
      for (const BlockPtr& block : head) ScreenBlock(block.get());
    }
    const double gap_s =
        GapFromIntervalS(floor_s, intervals_s.empty() ? 0.0 : Median(&intervals_s));
    if (filter == nullptr || gap_s != floor_s) {
      FilterRequest request = request_;
      request.run.gap_s = gap_s;
      filter = MakeBlockFilter(request, params);
      head_filtered = 0;
    }
    // The reader threw "no usable row" before an empty head could get here. Each block goes
    // to the writer as soon as it is filtered.
    for (size_t i = 0; i < head.size(); ++i) {
      if (i >= head_filtered) Filter(filter.get(), head[i].get());
      if (i == 0) head_info_->columns.has_sigmas = head.front()->run.has_sigmas;
      if (!out_->Push(std::move(head[i]))) return;
    }
    BlockPtr block = std::move(next);
    while (block != nullptr || in_->Pop(&block)) {
      if (estimate) ScreenBlock(block.get());
      Filter(filter.get(), block.get());
      if (!out_->Push(std::move(block))) return;
      block = nullptr;
    }
  }

  isa::Isa isa() const { return isa_; }
  const RunEvents& events() const { return events_; }

 private:
  // kf6d, kf6d-smoother, --smooth: the whole track, one run over it. The noise estimate is
  // the block path's: that of the blocks up to the one that reaches the window.
  void RunWholeTrack() {
    BlockPtr whole = std::make_unique<StreamBlock>();
    CartesianTrack track;
    BlockPtr block;
    size_t head_samples = 0;  // samples of the blocks up to the one reaching the window
    while (in_->Pop(&block)) {
      whole->grid = block->grid;
      const size_t base = track.samples.size();
      track.samples.insert(track.samples.end(), block->samples.begin(), block->samples.end());
      for (const size_t part_end : block->parts) {  // the text blocks, as StreamBlock::parts
        if (head_samples < options_.window) head_samples = base + part_end;
      }
    }
    track.geodetic = whole->grid != nullptr;
    NoteColumns(track.samples.data(), track.samples.size());
    ImmParameters params = request_.params ? *request_.params : TrackDefaultParameters();
    if (EstimatesTrackNoise(request_)) {
      CartesianTrack checked;
      if (head_samples < track.samples.size()) {
        CartesianTrack head;
        head.geodetic = track.geodetic;
        head.samples.assign(track.samples.begin(),
                            track.samples.begin() + static_cast<std::ptrdiff_t>(head_samples));
        head_info_->estimate =
            EstimateCheckedTrackNoise(head, request_.run.gap_s, &checked, &verdicts_);
        head_info_->estimate_from_window = true;
      } else {
        head_info_->estimate =
            EstimateCheckedTrackNoise(track, request_.run.gap_s, &checked, &verdicts_);
      }
      for (size_t k = 0; k < track.samples.size(); ++k) Screen(k, &track.samples[k]);
      params.noise = request_.smooth ? SmootherNoise(*head_info_->estimate)
                                     : head_info_->estimate->noise;
    }
    isa_ = FilterOneTrack(request_, track, params, &whole->run, nullptr);
    events_ = whole->run.events;
    head_info_->columns.has_sigmas = whole->run.has_sigmas;
    whole->samples = std::move(track.samples);
    out_->Push(std::move(whole));
  }

  void NoteColumns(const CartesianSample* samples, size_t n) {
    EstimateColumns& columns = head_info_->columns;
    for (size_t k = 0; k < n; ++k) {
      columns.has_truth = columns.has_truth || samples[k].has_truth;
      columns.has_noise = columns.has_noise || samples[k].has_noise_sigma;
    }
  }

  // The velocity check's verdicts (EstimateCheckedTrackNoise, core/noise/velocity_consistency.h)
  // on the k-th sample of the track: a sample of the estimated head loses the components the
  // check left out; one past the head loses those the head found untrusted, counted in the
  // estimate's contradicted counts.
  void Screen(size_t k, CartesianSample* sample) {
    if (k < verdicts_.left_out.size()) {
      LeaveOutComponents(verdicts_.left_out[k], &sample->obs);
      return;
    }
    const unsigned char left_out =
        LeaveOutComponents(UntrustedBits(verdicts_.counts), &sample->obs);
    ContradictedVelocities& counts = head_info_->estimate->contradicted;
    counts.horizontal += (left_out & kHorizontalVelocityBit) != 0;
    counts.vertical += (left_out & kVerticalRateBit) != 0;
  }
  // Screen over a block's samples, the next in the track's order.
  void ScreenBlock(StreamBlock* block) {
    for (CartesianSample& sample : block->samples) Screen(screened_++, &sample);
  }

  void Filter(BlockFilter* filter, StreamBlock* block) {
    filter->Run(block->samples.data(), block->samples.size(), &block->run);
    isa_ = filter->isa();
    events_ = filter->events();
  }

  const FilterRequest& request_;
  const StreamOptions& options_;
  BoundedQueue<BlockPtr>* in_;
  BoundedQueue<BlockPtr>* out_;
  StreamHead* head_info_;
  isa::Isa isa_ = isa::Isa::kPortable;
  RunEvents events_;
  VelocityVerdicts verdicts_;  // the head's velocity check (empty without an estimate)
  size_t screened_ = 0;        // samples Screen has seen, in track order
};

// Runs `body` on a thread whose exception closes `out` (and cancels `in`); always joined.
class StageThread {
 public:
  template <class Body>
  StageThread(Body body, BoundedQueue<BlockPtr>* in, BoundedQueue<BlockPtr>* out)
      : thread_([body, in, out] {
          try {
            body();
            out->Close();
          } catch (...) {
            if (in != nullptr) in->Cancel();
            out->Close(std::current_exception());
          }
        }) {}
  ~StageThread() { Join(); }
  StageThread(const StageThread&) = delete;
  StageThread& operator=(const StageThread&) = delete;
  void Join() {
    if (thread_.joinable()) thread_.join();
  }

 private:
  std::thread thread_;
};

}  // namespace

FilterSummary FilterTrackStream(CsvTrackStream* reader, const FilterRequest& request,
                                std::ostream& out, const StreamOptions& options,
                                StreamStats* stats) {
  ValidateFilterRequest(request);
  const bool block_filterable = IsBlockFilterable(request);
  LiveSamples live;
  size_t blocks_read = 0;
  BoundedQueue<BlockPtr> read_queue(options.queue_blocks);
  BoundedQueue<BlockPtr> filtered_queue(options.queue_blocks);
  StreamHead head;
  // A usable row is at least 14 bytes ("0,0,0,0,0,0,0\n"), so a block holds fewer than
  // block_bytes / 8 samples; the head's larger arrays are freed, never pooled.
  BlockPool pool(std::max<size_t>(options.block_bytes / 8, 1024));
  FilterStage filter_stage(request, options, &read_queue, &filtered_queue, &head);
  FilterSummary summary;
  {
    // Declared in this order, joined in the reverse: the filter before the reader.
    StageThread reader_thread(
        [&] {
          size_t samples_read = 0;
          size_t part_samples = 0;  // the most samples of one text block so far
          while (true) {
            BlockPtr block = pool.Take();
            const size_t merge_samples =
                samples_read < options.window ? options.head_block_samples : 0;
            // Room for the parts to come at once, so that the samples go on huge pages.
            if (merge_samples > 0) block->samples.reserve(merge_samples);
            bool more = true;
            do {  // one text block, or while merging, as many as are expected to fit
              const size_t before = block->samples.size();
              more = reader->ReadBlock(options.block_bytes, &block->samples);
              part_samples = std::max(part_samples, block->samples.size() - before);
              block->parts.push_back(block->samples.size());
            } while (more && block->samples.size() + part_samples <= merge_samples);
            samples_read += block->samples.size();
            // The block's rows, when they need fresh memory, are touched here: the page
            // faults (and huge-page clearing) are the reader's, which waits on the filter,
            // not the filter's, the pipeline's slowest stage (10^5 Cartesian rows: 0.18
            // against 0.27 s wall). BlockFilter::Run assigns them. (A whole-track method
            // fills rows of its own.)
            if (block_filterable && block->run.rows.capacity() < block->samples.size()) {
              block->run.rows.resize(block->samples.size());
            }
            block->grid = reader->grid();
            blocks_read += block->parts.size();
            if (!block->samples.empty()) {
              live.Add(block->samples.size());
              if (!read_queue.Push(std::move(block))) return;
            }
            if (!more) return;
          }
        },
        nullptr, &read_queue);
    StageThread filter_thread([&] { filter_stage.Run(); }, &read_queue, &filtered_queue);
    try {
      ErrorMetricsAccumulator errors;
      // Rows go to the stream in blocks of ~1 MB, as WriteEstimateCsv writes them.
      constexpr size_t kOutputBytes = size_t{1} << 20;
      std::string text;
      text.reserve(kOutputBytes + 4096);
      bool header_written = false;
      int segment = -1;  // as WriteEstimateCsv counts it: the first row, then every restart
      bool first_row = true;
      BlockPtr block;
      while (filtered_queue.Pop(&block)) {
        const EstimateColumns& columns = head.columns;  // set before the first Push
        if (!header_written) {
          out << EstimateCsvHeader(false, columns.has_sigmas, columns.has_truth,
                                   columns.has_noise)
              << "\n";
          header_written = true;
        }
        const FilterRun& run = block->run;
        for (size_t k = 0; k < block->samples.size(); ++k) {
          if (text.size() >= kOutputBytes) {
            out.write(text.data(), static_cast<std::streamsize>(text.size()));
            text.clear();
          }
          if (first_row || run.rows[k].reinitialised) ++segment;
          first_row = false;
          AppendEstimateLine(&text, columns, std::string(), run.rows[k], block->samples[k],
                             block->grid, run.has_sigmas ? run.sigmas[k].data() : nullptr,
                             segment);
          errors.Add(block->samples[k], run.rows[k]);
        }
        summary.messages += static_cast<long long>(block->samples.size());
        live.Remove(block->samples.size());
        pool.Give(std::move(block));
      }
      out.write(text.data(), static_cast<std::streamsize>(text.size()));
      summary.errors = errors.Result();
    } catch (...) {
      filtered_queue.Cancel();
      read_queue.Cancel();
      throw;  // the stage threads are joined by their destructors
    }
  }
  summary.events = filter_stage.events();
  summary.isa_used = filter_stage.isa();
  summary.tracks = 1;
  summary.report = reader->report();
  if (head.estimate) {
    summary.estimates.push_back(*head.estimate);
    if (head.estimate_from_window) summary.noise_estimate_window = options.window;
  }
  if (stats != nullptr) {
    stats->peak_live_samples = live.peak();
    stats->blocks = blocks_read;
  }
  return summary;
}

FilterSummary FilterInput(const std::string& path, const std::string& format,
                          const LoadOptions& load, const FilterRequest& request,
                          std::ostream& out, const StreamOptions& options) {
  PeekableInput input(path);
  const FeedFormat resolved = ResolveInputFormat(&input, format);
  CheckAltitudeForFormat(resolved, load.altitude);
  if (resolved == FeedFormat::kFlight || resolved == FeedFormat::kCartesian) {
    CsvTrackStream reader(input.stream(), path,
                          resolved == FeedFormat::kFlight ? CsvTrackStream::Kind::kFlight
                                                          : CsvTrackStream::Kind::kCartesian,
                          load.csv, load.grid);
    return FilterTrackStream(&reader, request, out, options);
  }
  return FilterFeedStream(input.stream(), path, resolved, load, request, out);
}

}  // namespace adsbtrack
