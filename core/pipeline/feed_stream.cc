#include "core/pipeline/feed_stream.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include "core/util/bounded_queue.h"
#include "core/util/errors.h"
#include "core/io/estimate_csv.h"
#include "core/io/opensky_reader.h"
#include "core/io/sbs_reader.h"
#include "core/io/segment_spool.h"
#include "core/io/modes_reader.h"
#include "core/track/metrics.h"
#include "core/track/track_builder.h"
#include "core/noise/broadcast_noise.h"
#include "core/noise/track_noise_estimate.h"

namespace adsbtrack {
namespace {

// One segment read back, projected and filtered.
struct SegmentJob {
  CartesianTrack track;
  FilterRun run;
  std::optional<GaussKrugerGrid> grid;
  std::optional<TrackNoiseEstimate> estimate;
  std::optional<NoiseOrigins> origins;  // --noise=broadcast
};
using JobPtr = std::unique_ptr<SegmentJob>;

// Segments read back and not yet written.
class LiveSegments {
 public:
  void Add() {
    const size_t now = live_.fetch_add(1) + 1;
    size_t peak = peak_.load();
    while (now > peak && !peak_.compare_exchange_weak(peak, now)) {
    }
  }
  void Remove() { live_.fetch_sub(1); }
  size_t peak() const { return peak_.load(); }

 private:
  std::atomic<size_t> live_{0};
  std::atomic<size_t> peak_{0};
};

// Pass 1: the feed through its reader into the spool; the kept segments in loaded order.
std::vector<FeedSegment> ReadFeed(std::istream& in, const std::string& name, FeedFormat format,
                                  const LoadOptions& load, SegmentSpool* spool,
                                  FeedReport* report, SegmenterStats* stats,
                                  BroadcastLog* log) {
  switch (format) {
    case FeedFormat::kOpenSky: {
      const OpenSkyReadOptions opensky = FeedReaderOptionsFor<OpenSkyReadOptions>(load);
      return ReadOpenSkySegments(in, name, opensky, spool, report, stats);
    }
    case FeedFormat::kSbs: {
      const SbsReadOptions sbs = FeedReaderOptionsFor<SbsReadOptions>(load);
      return ReadSbsSegments(in, name, sbs, spool, report, stats);
    }
    case FeedFormat::kAvr:
    case FeedFormat::kBeast:
    case FeedFormat::kModesCsv: {
      const SbsReadOptions modes = FeedReaderOptionsFor<SbsReadOptions>(load);
      return ReadModesSegments(in, name, format, modes, spool, report, stats, log);
    }
    default:
      throw std::logic_error("FilterFeedStream: not a feed format");
  }
}

// What pass 2's workers share: the spool (read by one at a time), the file's grid (known
// before they start) and the count of tracks given their own grid.
struct SegmentSource {
  SegmentSpool* spool;
  std::mutex spool_mutex;
  std::optional<GaussKrugerGrid> file_grid;
  std::atomic<int> own_grids{0};
};

// One of pass 2's workers: the segments i with i mod kFilterWorkers == worker, in order, as
// LoadTracks + FilterTracks treat them, each pushed to `out` once filtered.
void FilterSegments(const std::vector<FeedSegment>& segments, size_t worker,
                    const std::string& name, FeedFormat format, const LoadOptions& load,
                    const FilterRequest& request, SegmentSource* source,
                    const BroadcastLog& log, LiveSegments* live, BoundedQueue<JobPtr>* out,
                    isa::Isa* isa_used) {
  const bool estimate_noise = EstimatesTrackNoise(request);
  const ImmParameters params = request.params ? *request.params : TrackDefaultParameters();
  Flight flight;
  flight.source = name;
  flight.velocity_form = VelocityForm::kGroundSpeedTrackVrate;
  flight.unix_time = FormatHasUnixTime(format);
  std::vector<double> times_s;
  for (size_t i = worker; i < segments.size(); i += kFilterWorkers) {
    const FeedSegment& segment = segments[i];
    JobPtr job = std::make_unique<SegmentJob>();
    flight.icao24 = segment.icao24;
    {
      const std::lock_guard<std::mutex> lock(source->spool_mutex);
      source->spool->Read(segment.id, &flight.messages);
    }
    // One grid per file at the first flight's first fix, or one per track (AddFlights).
    bool own = false;
    job->grid = load.grid_per_track ? MakeGrid(flight, load.grid)
                                    : GridForTrack(*source->file_grid, flight, &own);
    source->own_grids += own;
    job->track = ToCartesianTrack(flight, *job->grid);
    BroadcastSigmas broadcast;
    if (request.noise_source == NoiseSource::kBroadcast) {
      times_s.clear();
      for (const AdsbMessage& m : flight.messages) times_s.push_back(m.t_s);
      broadcast = log.ForTrack(segment.icao24, times_s);
    }
    flight.messages = FeedMessages();
    ImmParameters track_params = params;
    if (estimate_noise) {
      CartesianTrack checked;
      job->estimate = EstimateCheckedTrackNoise(job->track, request.run.gap_s, &checked);
      if (job->estimate->contradicted.any()) job->track = std::move(checked);
      if (request.noise_source == NoiseSource::kBroadcast) {
        job->origins = ApplyBroadcastSigmas(broadcast, &*job->estimate);
      }
      track_params.noise = request.smooth ? SmootherNoise(*job->estimate) : job->estimate->noise;
    }
    *isa_used = FilterOneTrack(request, job->track, track_params, &job->run, nullptr);
    live->Add();
    if (!out->Push(std::move(job))) return;
  }
}

}  // namespace

FilterSummary FilterFeedStream(std::istream& in, const std::string& name, FeedFormat format,
                               const LoadOptions& load, const FilterRequest& request,
                               std::ostream& out, FeedStreamStats* stats) {
  ValidateFilterRequest(request);
  SegmentSpool spool;
  FeedReport feed;
  SegmenterStats segmenter_stats;
  BroadcastLog broadcast_log;  // filled by the Mode S formats only
  const std::vector<FeedSegment> segments =
      ReadFeed(in, name, format, load, &spool, &feed, &segmenter_stats, &broadcast_log);

  FilterSummary summary;
  summary.report = FeedReadReport(feed, load.altitude);
  summary.tracks = static_cast<int>(segments.size());
  LiveSegments live;
  SegmentSource source;
  source.spool = &spool;
  if (!segments.empty() && !load.grid_per_track) {
    // The file's grid: the first segment's first fix (LoadTracks), before the workers.
    Flight first;
    first.icao24 = segments.front().icao24;
    spool.Read(segments.front().id, &first.messages);
    source.file_grid = MakeGrid(first, load.grid);
  }
  // The segments on kFilterWorkers threads, segment i on worker i mod kFilterWorkers, each
  // worker's in order into its own queue; the writer takes segment i from queue i mod
  // kFilterWorkers, so the rows come in the segments' order whatever the workers' pace.
  std::array<isa::Isa, kFilterWorkers> isa_used{};
  std::vector<std::unique_ptr<BoundedQueue<JobPtr>>> queues;
  std::vector<std::thread> workers;
  const auto cancel_and_join = [&] {
    for (auto& queue : queues) queue->Cancel();
    for (std::thread& worker : workers) worker.join();
  };
  for (size_t w = 0; w < kFilterWorkers; ++w) {
    queues.push_back(std::make_unique<BoundedQueue<JobPtr>>(kQueueSegments));
  }
  for (size_t w = 0; w < kFilterWorkers; ++w) {
    workers.emplace_back([&, w] {
      BoundedQueue<JobPtr>& queue = *queues[w];
      try {
        FilterSegments(segments, w, name, format, load, request, &source, broadcast_log, &live,
                       &queue, &isa_used[w]);
        queue.Close();
      } catch (...) {
        queue.Close(std::current_exception());
      }
    });
  }
  try {
    ErrorMetricsAccumulator errors;  // the tracks pooled in order, as SummariseFilter
    // Rows go to the stream in blocks of ~1 MB, as WriteEstimateCsv writes them.
    constexpr size_t kOutputBytes = size_t{1} << 20;
    std::string text;
    text.reserve(kOutputBytes + 4096);
    std::optional<EstimateColumns> columns;
    std::string previous_icao24;
    int segment_counter = 0;  // per icao24: its tracks are consecutive in this order
    JobPtr job;
    for (size_t i = 0; i < segments.size(); ++i) {
      if (!queues[i % kFilterWorkers]->Pop(&job)) {
        throw std::logic_error("FilterFeedStream: a worker ended before its segments");
      }
      const FilterRun& run = job->run;
      const CartesianTrack& track = job->track;
      if (!columns) {
        // Feeds carry neither truth nor noise columns; has_sigmas is the method's.
        columns = EstimateColumns{true, run.has_sigmas, false, false, track.unix_time};
        out << EstimateCsvHeader(true, run.has_sigmas, false, false) << "\n";
      } else if (run.has_sigmas != columns->has_sigmas) {
        throw std::logic_error("FilterFeedStream: tracks disagree on the sigma columns");
      }
      if (track.icao24 != previous_icao24) segment_counter = 0;
      previous_icao24 = track.icao24;
      int segment = -1;
      for (size_t k = 0; k < track.samples.size(); ++k) {
        if (text.size() >= kOutputBytes) {
          out.write(text.data(), static_cast<std::streamsize>(text.size()));
          text.clear();
        }
        if (k == 0 || run.rows[k].reinitialised) segment = segment_counter++;
        AppendEstimateLine(&text, *columns, track.icao24, run.rows[k], track.samples[k],
                           &*job->grid, run.has_sigmas ? run.sigmas[k].data() : nullptr,
                           segment);
      }
      AddTrackToSummary(track, run, &errors, &summary);
      if (job->estimate) summary.estimates.push_back(*job->estimate);
      if (job->origins) summary.noise_origins.push_back(*job->origins);
      if (stats != nullptr) {
        stats->peak_segment_messages =
            std::max(stats->peak_segment_messages, track.samples.size());
      }
      job.reset();
      live.Remove();
    }
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    summary.errors = errors.Result();
  } catch (...) {
    cancel_and_join();  // they read the spool and the segments: never unwind past them
    throw;
  }
  for (std::thread& worker : workers) worker.join();
  LogOwnGrids(source.own_grids);
  summary.isa_used = isa_used[0];
  if (stats != nullptr) {
    stats->segmenter = segmenter_stats;
    stats->segments = segments.size();
    stats->peak_live_segments = live.peak();
    stats->spool_bytes = spool.bytes();
  }
  return summary;
}

}  // namespace adsbtrack
