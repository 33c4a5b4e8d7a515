// What the live tracker (live_tracker.h) did with every line it was given, as 64-bit
// counts (a feed at 10^5 lines/s passes 2^31 in six hours).
//
// Accounting invariant, at any moment between two lines:
//   lines_in = estimates_out + velocity_records + ignored() + rejected() + pending_positions
// lines_in counts every data line (not blank, not a '#' comment), a partial line at a
// disconnect or at the end of input and an over-long line included. velocity_records are
// the usable MSG,4 lines: their values ride on the estimates of the positions they merge
// with. pending_positions are MSG,3 lines waiting for a velocity (at most one per
// aircraft); Finish() tracks each without one (velocity_unavailable); one whose aircraft is
// dropped or evicted first is a positions_without_velocity reject.
// Raw Mode S (AVR, Beast): lines_in counts every AVR line that is not blank and every Beast
// frame (Mode A/C and malformed ones included); a decoded message that gives no record is
// ignored (a format the tracker does not read: modes_outcomes of IsUnusedModesOutcome) or
// rejected (bad CRC, no CPR pair, ...), by its outcome (core/io/modes/outcome.h); the
// records go the SBS lines' way (core/io/modes_record_router.h): velocity_records,
// ignored_records (identifications, status, airspeed velocities) or positions.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "core/io/feed_report.h"
#include "core/io/modes/outcome.h"

namespace adsbtrack {

// A Mode S outcome that is a valid message the tracker does not read (DF 0/4/5/11/...,
// surface and other type codes, subtypes, ADS-B versions 3-7, a velocity without its
// horizontal components): ignored, not rejected.
bool IsUnusedModesOutcome(modes::Outcome outcome);

struct LiveCounts {
  int64_t lines_in = 0;
  int64_t estimates_out = 0;
  int64_t velocity_records = 0;
  // ignored: valid records the tracker does not use
  int64_t ignored_records = 0;   // MSG,1/2/5/6/7/8, SEL, ID, AIR, STA, CLK
  int64_t on_ground = 0;         // MSG,3 flagged on the ground
  // rejected, by reason
  std::array<int64_t, kSkipReasonCount> skipped{};  // malformed fields (SkipReason)
  int64_t positions_without_velocity = 0;
  int64_t duplicates = 0;        // same time as the aircraft's previous estimate
  int64_t out_of_order = 0;      // earlier than the aircraft's previous estimate
  int64_t unprojectable = 0;     // no finite image in the aircraft's grid
  int64_t filter_failures = 0;   // not finite even after a restart: the track was dropped
  int64_t clock_outliers = 0;    // off the aircraft's clock, refuted by its next message
  int64_t partial_lines = 0;     // no line end before a disconnect or the end of input
  int64_t long_lines = 0;        // longer than kMaxLineBytes: discarded up to its line end
  int64_t pending_positions = 0;
  // Mode S: frames or lines without a record, by outcome (the record outcomes stay 0);
  // Mode A/C replies (ignored); malformed AVR lines and Beast frames (rejected).
  std::array<int64_t, modes::kOutcomeCount> modes_outcomes{};
  int64_t mode_ac = 0;
  int64_t malformed_frames = 0;
  // health, not part of the invariant
  int64_t blank_lines = 0;       // blank or '#' lines, not data
  int64_t aircraft_started = 0;
  int64_t aircraft_dropped = 0;  // silent for longer than drop_after_s
  int64_t aircraft_evicted = 0;  // the least recently heard, for a new one beyond max_aircraft
  int64_t merge_entries_evicted = 0;  // likewise, of the position/velocity merge and the
                                      // Mode S decoder's CPR entries
  int64_t clock_restarts = 0;    // aircraft restarted on a clock that stepped back
  int64_t clock_steps = 0;       // steps back of the feed clock (core/io/feed_clock.h)
  int64_t address_twins = 0;     // second aircraft found on an address (address_twins.h)
  int64_t velocity_unavailable = 0;  // positions tracked without a velocity (no fresh one)
  // Messages whose velocity (or vertical rate) was left out: the aircraft's recent velocities
  // contradict its positions (core/noise/online_track_noise.h)
  int64_t untrusted_velocities = 0;
  int64_t reinitialisations = 0, divergence_resets = 0, non_finite_resets = 0;
  int64_t physical_limit_resets = 0;
  int64_t initiation_restarts = 0;
  int64_t gated_messages = 0;
  // Components (x, y, z; vx, vy, vz) an update left out while it fused the rest of the
  // message: the fields the gross-field gate found beyond the gate on their own
  // (core/estimation/imm_filter.h step 2c), and the per-component outlier test's (2b)
  int64_t rejected_components = 0;
  int64_t garbage_bytes = 0;       // Beast: bytes outside any frame (core/io/modes/beast.h)
  // --noise=broadcast: estimates whose horizontal position / velocity sigma was broadcast
  int64_t broadcast_position_sigmas = 0, broadcast_velocity_sigmas = 0;

  int64_t ignored() const;
  int64_t rejected() const;
  // True when the invariant above holds.
  bool Balanced() const {
    return lines_in ==
           estimates_out + velocity_records + ignored() + rejected() + pending_positions;
  }
  // "in 120 out 55 velocity 50 ignored 5 rejected 10 (not a number 3, partial line 1, ...)
  //  pending 0": every term of the invariant, reasons with a zero count left out.
  std::string Summary() const;
};

// "; filter: gap restarts 3, divergence resets 1, gated 12, components left out 2": the
// filters' restarts, gated messages and left-out components (RunEvents,
// core/track/filter_run.h), each left out when zero; empty when all are.
std::string FilterHealth(const LiveCounts& counts);

}  // namespace adsbtrack
