// The work of `adsbtrack filter` on loaded tracks, shared by the command line and the
// Python module (python/), so both give the same estimates to the last bit:
//   - methods raw | imm | adaptive | rnn | kf6d | kf6d-smoother on every track, in order;
//   - with smooth, imm and adaptive write the IMM smoother's estimates (core/track_smoother.h);
//   - without parameters, imm and adaptive take each track's own noise estimate
//     (core/track_noise_estimate.h) unless noise_estimate is false (then the defaults);
//   - the estimate CSV (core/io/estimate_csv.h) written while the tracks are filtered: a
//     thread filters, the caller's thread formats each row as soon as it is published
//     (core/row_progress.h); the bytes are a sequential run's.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "core/io/json.h"
#include "core/io/load_tracks.h"
#include "core/isa/isa.h"
#include "core/noise_parameters.h"
#include "core/rnn/model_file.h"
#include "core/track_filter.h"
#include "core/track_noise_estimate.h"

namespace adsbtrack {

struct FilterRequest {
  std::string method = "imm";               // raw | imm | adaptive | rnn | kf6d
  std::optional<ImmParameters> params;      // none: each track's estimate, or the defaults
  std::string params_source;                // named in the metrics ("file P.json")
  const rnn::RnnModel* model = nullptr;     // method rnn
  std::string model_source;                 // named in model errors
  RunOptions run;
  bool noise_estimate = true;
  isa::Isa isa = isa::Isa::kAuto;           // the constant-noise IMM's instruction set
  // imm, adaptive: each segment smoothed after it is filtered (core/track_smoother.h);
  // the estimates written are the smoothed ones.
  bool smooth = false;
};

struct FilterResult {
  std::vector<FilterRun> runs;                // one per track
  std::vector<TrackNoiseEstimate> estimates;  // one per track when the noise was estimated
  isa::Isa isa_used = isa::Isa::kPortable;
};

// Throws UsageError unless `method` is one of the five.
void ValidateFilterMethod(const std::string& method);
// Throws UsageError for an unknown method, rnn without a model, or smooth with a method
// other than imm and adaptive.
void ValidateFilterRequest(const FilterRequest& request);

// Filters every track and writes the estimate CSV to `out`.
FilterResult FilterTracks(const LoadedTracks& inputs, const FilterRequest& request,
                          std::ostream& out);

// The --metrics document: error figures over all tracks pooled (with truth), what the
// parameters were, and the tracks' health counts.
Json FilterMetricsJson(const LoadedTracks& inputs, const FilterResult& result,
                       const FilterRequest& request);

}  // namespace adsbtrack
