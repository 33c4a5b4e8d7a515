// Held-out-fix cross-validation (`adsbtrack crossval`): a benchmark on real recordings,
// which carry no truth, scored at real fixes. ADS-B positions are GNSS fixes good to a few
// metres, so the distance from a method's estimate to a fix it never saw measures the
// method, plus the fix's own few metres, on the recording's real noise.
//
// Protocol, per input file:
//   1. Fixes. The file is read by the project's readers (format detection, bad and
//      on-ground rows, segmentation at gap_s, short segments: core/io/load_tracks.h). A fix
//      is one message they keep: one distinct position time of its aircraft (OpenSky's
//      lastposupdate, the rows repeating it being one fix; the SBS MSG,3 time). An aircraft
//      is an icao24 (a flight or Cartesian CSV is one aircraft); its fixes are numbered
//      i = 0, 1, .. in time order over all its segments.
//   2. Split. An aircraft with at least kCrossvalMinFixes fixes holds out the fixes with
//      i mod kCrossvalHoldOutEvery = hold_out_phase (by default 4: the 5th, 10th, ..); every
//      other fix, and every fix of a smaller aircraft, is kept. With all_phases the protocol
//      runs once per phase 0 .. kCrossvalHoldOutEvery - 1 and each file's scores are pooled
//      (MergeCrossvalScores): every fix of such an aircraft is held out once, a five-fold
//      cross-validation whose resampling units are still the aircraft.
//   3. Methods run on the kept fixes alone, segmented again by the readers' segmenter
//      (core/io/feed_segmenter.h) as a file of just those rows would be, through the filter
//      job (core/pipeline/filter_job.h). Each aircraft is projected into one Gauss-Krueger
//      grid whose central meridian and origin are its first fix (core/track/track_builder.h).
//   4. Scoring. A held-out fix at t_h whose aircraft has kept fixes a (the last before t_h)
//      and b (the first after) with t_b - t_a <= kCrossvalMaxBracketS is scored for every
//      method; others are counted as unscored. With p, v a method's horizontal grid
//      position and velocity estimates at the kept times (raw: the kept fixes and their
//      reported velocities),
//        offline (raw-interp, smoothers): p(t_h) = p_a + (t_h - t_a)/(t_b - t_a) (p_b - p_a)
//        online (raw-extrap, filters):    p(t_h) = p_a + (t_h - t_a) v_a
//      A method without a finite estimate at a (or b) is scored there by the raw method of
//      its kind, and counted as a fallback. The error is the horizontal distance, metres,
//      on the WGS84 ellipsoid (GeographicLib's geodesic) between the held-out fix and
//      p(t_h) mapped back from the aircraft's grid; for Cartesian input, the distance in
//      its own x-y frame.
//   5. Statistics (crossval_report.h writes them): per file and pooled over the files, the
//      RMS and the median of the errors, and the difference of mean squares against the
//      raw method of the same kind, D = (1/N) sum_h (e_h^2 - e_h,raw^2) [m^2], with a
//      paired percentile-bootstrap interval resampling aircraft (CrossvalDifference).
//
// WARNING 1: kf6d and kf6d-smoother step by the real interval (core/track/kf6d.h,
//   Kf6dDt::kReal), not traffic's 1 s per message: on the protocol's sparser data traffic's
//   step would leave them behind.
// WARNING 2: holding out every 5th fix doubles one interval in five: the protocol measures
//   the methods on a recording sparser than the original (the restart gap, 4 x the median
//   interval at least, core/track/track_gap.h, keeps such tracks together).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bench/harness/bootstrap.h"
#include "core/estimation/noise_parameters.h"
#include "core/io/feed_format.h"
#include "core/io/json.h"
#include "core/io/load_tracks.h"
#include "core/pipeline/filter_job.h"
#include "core/track/flight.h"
#include "core/track/geodesy.h"

namespace adsbtrack {

inline constexpr int kCrossvalHoldOutEvery = 5;
inline constexpr int kCrossvalMinFixes = 10;
inline constexpr double kCrossvalMaxBracketS = 60.0;

struct CrossvalOptions {
  std::vector<std::string> inputs;
  std::string out_dir;
  std::string format = "auto";  // as filter --format, for every input
  double gap_s = 30.0;          // the readers' segments and the filters' restarts
  bool strict = false;
  // Feeds: the altitude the readers give (core/io/altitude_source.h), as filter --altitude.
  AltitudeSource altitude = AltitudeSource::kGeometricElseBarometric;
  // filter and filter-smooth: kBroadcast lays the aircraft's broadcast categories over each
  // track's estimate, as `filter --noise=broadcast` (raw Mode S inputs carry them).
  NoiseSource noise_source = NoiseSource::kEstimate;
  std::optional<ImmParameters> params;  // adds the methods params and params-smooth
  std::string params_source;
  // Which fixes of five are held out: i mod kCrossvalHoldOutEvery == this, in
  // [0, kCrossvalHoldOutEvery). The other phases measure the protocol's own spread.
  int hold_out_phase = kCrossvalHoldOutEvery - 1;
  // Every phase in turn, the scores pooled (the header, step 2); hold_out_phase unused.
  bool all_phases = false;
  std::uint64_t seed = 2024;            // the bootstrap's resampling
  int bootstrap_resamples = 10000;
  // A set of fixes (a file, or the pool) from a single aircraft cannot be resampled by
  // aircraft: it is resampled by blocks of this many seconds of the aircraft's time
  // (block k holds the fixes with floor((t_h - t_first_fix) / block_s) = k); 0: no
  // interval for such a set.
  double single_aircraft_block_s = 120.0;
};

enum class CrossvalKind { kOffline, kOnline };
const char* CrossvalKindName(CrossvalKind kind);  // "offline" | "online"

struct CrossvalMethod {
  std::string name;
  CrossvalKind kind = CrossvalKind::kOnline;
  bool raw = false;       // the kept fixes themselves; `request` unused
  FilterRequest request;  // the filter job's request otherwise
  std::string definition;  // one line for the report
};

// Offline: raw-interp, filter-smooth (filter --smooth), kf6d-smoother[, params-smooth];
// online: raw-extrap, filter (the default imm), kf6d[, params]. params and params-smooth
// (filter --params=FILE without and with --smooth) only with options.params. Every filter
// restarts at gaps above options.gap_s.
std::vector<CrossvalMethod> CrossvalMethods(const CrossvalOptions& options);

struct CrossvalHeldOut {
  double t_s = kNaN;
  int source_line = 0;
  Eigen::Vector2d p_m = Eigen::Vector2d::Zero();  // in the aircraft's grid (or frame)
  double lat_deg = kNaN, lon_deg = kNaN;           // WGS84; NaN for Cartesian input
};

struct CrossvalAircraft {
  std::string icao24;                   // empty for a flight or Cartesian CSV
  std::optional<GaussKrugerGrid> grid;  // none for Cartesian input
  int fixes = 0;
  double first_t_s = kNaN;              // its first fix, kept or held out
  std::vector<CartesianSample> kept;    // in time order, in the grid
  std::vector<CrossvalHeldOut> held_out;
};

// One file split for the protocol: its aircraft, and the kept fixes as the methods get them.
struct CrossvalSplit {
  std::string source;
  FeedFormat format = FeedFormat::kAuto;
  std::vector<CrossvalAircraft> aircraft;  // in the reader's order (icao24)
  LoadedTracks kept;                       // every method's whole input
  std::vector<size_t> kept_track_aircraft;  // kept.tracks[i] is of aircraft[this[i]]
};

// Reads `path` and splits it (steps 1-3 above). Throws InputError (the readers' errors) and
// UsageError for a bad format.
CrossvalSplit SplitForCrossval(const std::string& path, const CrossvalOptions& options);

// The scores of one file: one entry per scored held-out fix, every method's error there.
struct CrossvalScores {
  std::string source;
  std::string format;
  int aircraft = 0;
  int aircraft_holding_out = 0;  // with at least kCrossvalMinFixes fixes
  int fixes = 0;
  int held_out = 0;
  int unscored_without_neighbour = 0;  // no kept fix before or after
  int unscored_wide_bracket = 0;       // t_b - t_a > kCrossvalMaxBracketS
  int kept_tracks = 0;                 // segments the methods ran on
  std::vector<std::string> methods;
  std::vector<CrossvalKind> kinds;
  // Per scored fix: its aircraft (index in the split) and t_h - t_first_fix of it (s).
  std::vector<int> fix_aircraft;
  std::vector<double> fix_offset_s;
  std::vector<std::vector<double>> error_m;  // [method][scored fix]
  std::vector<int> fallbacks;                // [method]
};

// Runs every method on split.kept and scores them (step 4). Throws InputError when no
// held-out fix can be scored.
CrossvalScores ScoreCrossval(const CrossvalSplit& split,
                             const std::vector<CrossvalMethod>& methods);

// One file's scores at several hold-out phases of one split (the same file and options), as
// one: the scored fixes, errors, fallbacks, held-out and unscored counts and kept tracks
// summed over the phases; aircraft, fixes and methods those of any phase. Throws
// std::logic_error when the phases' aircraft or methods differ.
CrossvalScores MergeCrossvalScores(const std::vector<CrossvalScores>& phases);

// The difference of mean squares against a reference over a set of scored fixes,
//   D = sum_u S_u / sum_u N_u,   S_u = sum_{h in u} (e_h^2 - r_h^2),  N_u = |u|,
// with its percentile-bootstrap interval over the resampling units u (aircraft, or blocks,
// CrossvalOptions::single_aircraft_block_s). D is a ratio; it is bootstrapped through its
// linearisation (the influence values of a ratio estimator),
//   v_u = D + n (S_u - D N_u) / N        (n units, N = sum_u N_u; the mean of v is D),
// whose resampled mean D + sum_{u drawn} (S_u - D N_u) / N is the resampled ratio to first
// order (the resample's fix count replaced by N), so that BootstrapMean applies as it is.
// The same seed for every method: all are judged on the same resampled units.
struct CrossvalDifference {
  double mean_m2 = kNaN;
  bool has_interval = false;  // at least 2 units
  BootstrapInterval interval;
  int units = 0;
};
CrossvalDifference DifferenceOfMeanSquares(const std::vector<double>& error_m,
                                           const std::vector<double>& reference_m,
                                           const std::vector<int>& unit, int resamples,
                                           std::uint64_t seed);

// Runs the protocol on every input and writes out_dir/crossval.json and crossval.md
// together (crossval_report.h). Returns the document.
Json RunCrossval(const CrossvalOptions& options);

}  // namespace adsbtrack
