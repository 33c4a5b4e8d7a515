// The work of `adsbtrack filter` on loaded tracks, shared by the command line and the
// Python module (python/), so both give the same estimates to the last bit:
//   - methods raw | imm | adaptive | rnn | kf6d | kf6d-smoother on every track, in order;
//   - with smooth, imm and adaptive write the IMM smoother's estimates (core/track/run_imm_smoother.h);
//   - without parameters, imm and adaptive take each track's own noise estimate
//     (core/noise/track_noise_estimate.h) unless noise_estimate is false (then the defaults);
//     with NoiseSource::kBroadcast each aircraft's broadcast categories are laid over it
//     (core/noise/broadcast_noise.h): the categories in force over most of the track's
//     messages (BroadcastLog::ForTrack), from LoadedTracks::broadcast here and from the feed
//     stream's log in core/pipeline/feed_stream.h, so both give the same estimates; inputs
//     without categories (every format but raw Mode S) keep the estimate (the metrics say so);
//   - the estimate CSV (core/io/estimate_csv.h) written while the tracks are filtered: a
//     thread filters, the caller's thread formats each row as soon as it is published
//     (core/util/row_progress.h); the bytes are a sequential run's.
#pragma once

#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "core/io/json.h"
#include "core/io/load_tracks.h"
#include "core/isa/isa.h"
#include "core/track/kf6d.h"
#include "core/track/metrics.h"
#include "core/estimation/noise_parameters.h"
#include "core/rnn/model_file.h"
#include "core/track/run_imm.h"
#include "core/noise/broadcast_noise.h"
#include "core/noise/track_noise_estimate.h"

namespace adsbtrack {

struct FilterRequest {
  std::string method = "imm";               // raw | imm | adaptive | rnn | kf6d
  std::optional<ImmParameters> params;      // none: each track's estimate, or the defaults
  std::string params_source;                // named in the metrics ("file P.json")
  const rnn::RnnModel* model = nullptr;     // method rnn
  std::string model_source;                 // named in model errors
  RunOptions run;
  bool noise_estimate = true;
  // kBroadcast: each track's estimate with the aircraft's broadcast categories over its
  // r_sigma (core/noise/broadcast_noise.h); imm and adaptive with the estimate only.
  NoiseSource noise_source = NoiseSource::kEstimate;
  isa::Isa isa = isa::Isa::kAuto;           // the constant-noise IMM's instruction set
  // imm, adaptive: each segment smoothed after it is filtered (core/track/run_imm_smoother.h);
  // the estimates written are the smoothed ones.
  bool smooth = false;
  // kf6d, kf6d-smoother: the real interval (default) or traffic's 1 s per message.
  Kf6dDt kf6d_dt = Kf6dDt::kReal;
};

struct FilterResult {
  std::vector<FilterRun> runs;                // one per track
  std::vector<TrackNoiseEstimate> estimates;  // one per track when the noise was estimated
  // With NoiseSource::kBroadcast: one per estimate, where each r_sigma came from.
  std::vector<NoiseOrigins> noise_origins;
  // One per track when the noise was estimated: null, or the track as filtered, without the
  // velocities that contradict its positions (EstimateCheckedTrackNoise).
  std::vector<std::shared_ptr<const CartesianTrack>> checked;
  isa::Isa isa_used = isa::Isa::kPortable;

  // The track the filter ran on: checked[i] when there is one, else `given`.
  const CartesianTrack& Filtered(size_t i, const CartesianTrack& given) const {
    return i < checked.size() && checked[i] ? *checked[i] : given;
  }
};

// What the --metrics document is made of, for loaded and streamed input alike: the error
// figures over every track in order (running sums, core/track/metrics.h), the health counts
// summed, and what the parameters were.
struct FilterSummary {
  ErrorMetrics errors;
  RunEvents events;                           // summed over the tracks
  int tracks = 0;
  long long messages = 0;                     // samples filtered, over every track
  // Tracks of one message: passed through (the estimate is the fix, its sigmas R's).
  int single_message_tracks = 0;
  ReadReport report;
  std::vector<TrackNoiseEstimate> estimates;  // one per track when the noise was estimated
  // With NoiseSource::kBroadcast: one per estimate, where each r_sigma came from (empty:
  // every component is the estimate's).
  std::vector<NoiseOrigins> noise_origins;
  // Nonzero: the noise estimate of a track longer than this came from its first this many
  // messages (the streaming reader's window, core/pipeline/filter_stream.h).
  size_t noise_estimate_window = 0;
  isa::Isa isa_used = isa::Isa::kPortable;
};

// Throws UsageError unless `method` is one of the five.
void ValidateFilterMethod(const std::string& method);
// Throws UsageError for an unknown method, rnn without a model, smooth with a method
// other than imm and adaptive, or broadcast noise without the track's estimate under it.
void ValidateFilterRequest(const FilterRequest& request);

// Whether the request estimates each track's noise: no parameters, imm or adaptive, and
// noise_estimate; or rnn with a model centred on the track (training.sigma_base "track",
// core/rnn/track_scaling.h), whose base is that estimate.
bool EstimatesTrackNoise(const FilterRequest& request);

// One track with the request's method into *run (RowProgress as RunImm's); returns the
// instruction set the IMM ran on.
isa::Isa FilterOneTrack(const FilterRequest& request, const CartesianTrack& track,
                        const ImmParameters& params, FilterRun* run, RowProgress* progress);

// Filters every track and writes the estimate CSV to `out`.
FilterResult FilterTracks(const LoadedTracks& inputs, const FilterRequest& request,
                          std::ostream& out);

// The --metrics document: error figures over all tracks pooled (with truth), what the
// parameters were, and the tracks' health counts.
Json FilterMetricsJson(const LoadedTracks& inputs, const FilterResult& result,
                       const FilterRequest& request);
FilterSummary SummariseFilter(const LoadedTracks& inputs, const FilterResult& result);
// One filtered track into the pooled figures: its rows added to *errors (the tracks in the
// estimate CSV's order make the loaded and streamed sums the same), its messages and
// events to *summary.
void AddTrackToSummary(const CartesianTrack& track, const FilterRun& run,
                       ErrorMetricsAccumulator* errors, FilterSummary* summary);
Json FilterMetricsJson(const FilterSummary& summary, const FilterRequest& request);
// Writes FilterMetricsJson(summary, request).Dump() to `out`, the estimated_noise entries
// dumped one at a time instead of held as one document (about 2 kB per track: 40 MB for a
// feed of 16,000 segments).
void WriteFilterMetricsJson(std::ostream& out, const FilterSummary& summary,
                            const FilterRequest& request);

}  // namespace adsbtrack
