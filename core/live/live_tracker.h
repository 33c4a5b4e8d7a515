// The live tracker: SBS-1 lines or raw Mode S bytes in, one estimate out per position
// message, at once.
//
// Per SBS-1 line (Line): the SBS parser and merge of core/io/sbs_merger.h (the file reader's
// rules, the same range checks). Raw Mode S (ModesBytes: AVR text or Beast binary, cut
// anywhere): core/io/modes/feed_decoder.h (framing, 12 MHz clock anchored at the first timed
// frame's arrival, CRC, CPR), then core/io/modes_record_router.h into the same
// position/velocity merge; a frame without a counter takes its bytes' arrival time. Each
// merged position goes to its aircraft's track:
//   - a new aircraft gets a Gauss-Krueger grid with its central meridian and origin at its
//     first fix (track_builder.h's MakeGrid without a dataset; the file reader instead
//     shares one grid per file), a provider and an ImmTrackStepper (core/track/imm_track_stepper.h);
//   - positions no aircraft could reach from the address's track, twice, go to a second
//     aircraft ICAO24#2 (core/io/address_twins.h), as in the segmenter;
//   - the aircraft's clock rule (Clocks, below; the segmenter's rule 1) rejects, holds or
//     passes each message;
//   - a passed one steps the stepper (gap, divergence and non-finite restarts as in RunImm;
//     a gap longer than gap_s re-initialises where `filter` would start a new segment) and
//     the estimate is appended to the output buffer (estimate_line.h).
// Methods: imm (constant parameters when given; without them the causal noise estimate of
// core/noise/online_track_noise.h, `filter`'s whole-track estimate re-made every 30 messages from
// the aircraft's last 600), adaptive (the given parameters or the documented defaults as
// its base), rnn (the model's base sigmas and IMM settings), raw (the observation). kf6d
// derives R and Q from the whole track and is not available live.
//
// Noise: with NoiseSource::kBroadcast (imm without --params only), the online estimate's R
// has its horizontal components replaced, message by message, by the aircraft's latest
// broadcast NACp/NUCp and NACv (core/noise/broadcast_noise.h): the categories in force when
// the message is merged, as a causal tracker knows them. SBS-1 carries no categories: there
// broadcast is the estimate.
// Clocks: per aircraft, core/io/aircraft_clock_guard.h with gap_s (a message more than gap_s
// ahead of or behind the aircraft's last is held until its next message confirms it: one
// bad time costs that message only; a step back of the feed's clock restarts each aircraft
// on the new clock, counted in clock_restarts). Feed-wide, the feed clock of
// core/io/feed_clock.h over every timed record (positions, velocities, identifications, of
// aircraft that never merge too), in arrival order: no minority of bad times moves it; its
// steps back are counted in clock_steps.
// Memory, O(min(aircraft in view, max_aircraft)): whenever the feed clock's elapsed time
// passes a whole second, every aircraft and merge entry last heard more than drop_after_s
// of elapsed feed time ago, and every Mode S decoder entry (CPR pair and reference) older
// than the clock's now - drop_after_s, is dropped (a held message counted as a clock
// outlier); its last estimate was written when it was made. A new aircraft beyond
// max_aircraft evicts the least recently heard one (aircraft_evicted), and the merge
// entries and the Mode S decoder's CPR entries are capped alike (merge_entries_evicted), so
// memory stays bounded whatever the addresses.
// WARNING 1: estimate x, y, z are in each aircraft's own grid; compare aircraft by lon/lat.
// WARNING 2: the feed clock is the messages' time, not the wall clock: an accelerated
//   replay ages aircraft out at replay speed, and a stalled feed drops nobody.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include <cstdint>
#include <vector>

#include "core/io/feed_clock.h"
#include "core/io/feed_report.h"
#include "core/io/modes/feed_decoder.h"
#include "core/io/modes_record_router.h"
#include "core/io/sbs_merger.h"
#include "core/live/estimate_line.h"
#include "core/live/live_counts.h"
#include "core/estimation/noise_parameters.h"
#include "core/noise/broadcast_noise.h"
#include "core/rnn/model_file.h"
#include "core/track/filter_run.h"

namespace adsbtrack {

// Lines longer than this (SBS lines are about 100-150 bytes) are rejected unread.
inline constexpr std::size_t kMaxLineBytes = 4096;
// track --max_aircraft's default: at most about 370 MB of aircraft with full online noise
// windows (core/noise/online_track_noise.h: 600 + 60 messages, 37.0 KB an aircraft).
inline constexpr std::size_t kDefaultMaxAircraft = 10000;
// A Mode S stream taken up again after a cut: its first timed frame re-anchors the receiver
// clock when its counter step from the last frame differs from its arrival step by more than
// this (a restarted receiver, or another one; core/io/modes/tick_clock.h, Resume), s.
inline constexpr double kModesResumeReanchorS = 5.0;

struct LiveTrackOptions {
  std::string method = "imm";       // raw | imm | adaptive | rnn
  ImmParameters params = TrackDefaultParameters();  // imm, adaptive
  bool params_given = false;        // false: imm estimates the noise online
  const rnn::RnnModel* model = nullptr;  // rnn
  std::string model_source;
  RunOptions run;                   // gap_s, divergence_steps
  double drop_after_s = 300.0;      // silence before an aircraft is dropped, feed seconds
  // Most aircraft (and merge entries) held at once; beyond, the least recently heard goes.
  size_t max_aircraft = kDefaultMaxAircraft;
  SbsReadOptions sbs;               // velocity age, warning caps
  EstimateFormat format = EstimateFormat::kCsv;
  NoiseSource noise_source = NoiseSource::kEstimate;
};

// Throws UsageError for an unknown or unavailable method, rnn without a model, a
// non-positive drop_after_s / gap_s / max_aircraft, or broadcast noise other than over imm's online
// estimate.
void ValidateLiveTrackOptions(const LiveTrackOptions& options);

class AircraftTable;  // live_tracker.cc

class LiveTracker : private SbsMessageSink {
 public:
  // Estimates are appended to `*out`; the caller writes and clears it. `name` labels the
  // line warnings ("-" or HOST:PORT).
  LiveTracker(const LiveTrackOptions& options, const std::string& name, std::string* out);
  const LiveTrackOptions& options() const { return options_; }
  ~LiveTracker() override;

  // The CSV header line (empty for jsonl): write it once before the first estimate.
  std::string Preamble() const;

  // One line without its '\n' (a trailing '\r' is removed here). Never throws for bad input.
  void Line(std::string_view text);
  // A line cut off by a disconnect or the end of input (non-empty), or one longer than
  // kMaxLineBytes: counted as rejected.
  void RejectPartialLine();
  void RejectLongLine();
  // The next bytes of a raw Mode S stream, received at arrival_t_s (UNIX seconds); one
  // framing for the tracker's life (std::logic_error otherwise). Never throws for bad input.
  void ModesBytes(modes::Framing framing, const std::uint8_t* data, std::size_t size,
                  double arrival_t_s);
  // The Mode S stream was cut (a lost connection, the end of input): a frame cut short is
  // rejected (malformed), a last AVR line without line end is read, and the next connection's
  // first timed frame may re-anchor the clock (kModesResumeReanchorS).
  void ModesCut(double arrival_t_s);
  // End of the input: every waiting position is tracked without a velocity
  // (velocity_unavailable).
  void Finish();

  LiveCounts counts() const;
  // The buffer estimates are appended to (the constructor's `out`).
  std::string* output() const { return out_; }
  size_t aircraft_in_view() const;
  // Entries of the position/velocity merges (SBS-1 and Mode S): aircraft heard, merged or not.
  size_t merge_entries() const;
  // Entries of the Mode S decoder (CPR pairs and references), at most max_aircraft.
  size_t modes_decoder_entries() const;
  double feed_clock_s() const { return clock_.now_s(); }

 private:
  void Message(std::string_view icao24, const AdsbMessage& message) override;
  void Sweep();
  void FoldReport();
  void RouteRecords();
  void AddModesCounts(LiveCounts* c) const;

  LiveTrackOptions options_;
  std::string* out_;
  FeedReport report_;  // the merger's counts since the last fold into base_
  LiveCounts base_;    // the merger's counts folded from report_ (64-bit)
  LiveCounts own_;     // the tracker's own counts
  std::unique_ptr<SbsLineMerger> merger_;
  std::unique_ptr<ModesRecordRouter> modes_router_;  // the Mode S records' merge
  std::unique_ptr<modes::FeedDecoder> modes_feed_;   // made by the first ModesBytes
  modes::Framing modes_framing_ = modes::Framing::kBeast;
  std::vector<modes::Record> records_;               // reused between reads
  int modes_record_index_ = 0;                       // AdsbMessage::source_line; saturates
  BroadcastSigmas current_broadcast_;                // of the record being routed
  std::unique_ptr<AircraftTable> table_;
  EstimateLineWriter writer_;
  FeedClock clock_;
  double last_sweep_s_ = kNaN;  // the clock's elapsed time at the last sweep
  int line_number_ = 0;  // for warnings; saturates
};

}  // namespace adsbtrack
