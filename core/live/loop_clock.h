// The clocks of the live loops (feed_loop.h for `track`, record_loop.h for `filter
// --connect`): steady time for timeouts and backoff, the wall clock (UNIX seconds) for
// arrival times, and poll(2)'s timeout.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>

namespace adsbtrack {

using LoopClock = std::chrono::steady_clock;

// b - a in seconds.
inline double SecondsBetween(LoopClock::time_point a, LoopClock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// The wall clock, UNIX seconds.
inline double WallClockS() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// poll(2)'s timeout for `seconds`: whole milliseconds rounded up, 0 for none or NaN, at
// most one hour.
inline int PollTimeoutMs(double seconds) {
  if (!(seconds > 0.0)) return 0;
  return static_cast<int>(std::min(std::ceil(seconds * 1000.0), 3.6e6));
}

}  // namespace adsbtrack
