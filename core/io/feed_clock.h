// The feed clock: one robust "now" for a multi-aircraft feed, taken from the times of its
// timed records (positions, velocities, identifications) in arrival order, so that no
// minority of bad times can move it.
//
// Rule, per record time t (finite, in arrival order):
//   m    = the lower median of the last kWindow record times (of all records while fewer);
//   now  = m at the first record; afterwards now = m whenever m > now (the clock only
//          advances, to a time more than half of the recent records have reached);
//   a step back: m < now - step_s. The feed's own clock stepped (a receiver restarted, a
//          local clock at a DST change): now = m, counted in steps_back();
//   elapsed, from 0 at the first record, advances with every advance of now and is left
//          unchanged by a step back: the monotone feed time in which silence is measured.
// So fewer than kWindow / 2 + 1 records (32) with far-off times, in a row or interleaved
// with good ones in any window of kWindow, never move now; the cost is a lag of about half
// the window's records behind the newest time (a few ms in a busy feed, 32 records in a
// feed of one aircraft).
// Cost: O(log kWindow) comparisons and at most kWindow moves of a double per record (the
// window is kept sorted).
//
// WARNING 1: the clock is the messages' time, not the wall clock: a stalled feed stops it.
// WARNING 2: a step back is seen once half the window is on the new clock; per aircraft the
//   step is handled by core/io/aircraft_clock_guard.h, which needs no feed clock.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "core/track/flight.h"

namespace adsbtrack {

class FeedClock {
 public:
  static constexpr std::size_t kWindow = 63;

  // step_s > 0: how far the median must fall below now to be a step back, s.
  explicit FeedClock(double step_s) : step_s_(step_s) {}

  void Offer(double t_s);

  double now_s() const { return now_s_; }          // NaN before the first record
  double elapsed_s() const { return elapsed_s_; }  // NaN before the first record
  int64_t steps_back() const { return steps_back_; }

 private:
  double step_s_;
  std::array<double, kWindow> recent_{};
  std::array<double, kWindow> sorted_{};  // recent_'s times, ascending
  std::size_t count_ = 0;  // records in recent_, at most kWindow
  std::size_t next_ = 0;   // where the next record goes
  double now_s_ = kNaN;
  double elapsed_s_ = kNaN;
  int64_t steps_back_ = 0;
};

}  // namespace adsbtrack
