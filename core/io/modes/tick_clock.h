// UNIX time from a receiver's free-running 12 MHz counter (the 48-bit timestamp of Beast
// frames and AVR '@' lines). The counter has no epoch, so the clock anchors it to the
// arrival time of the first frame it sees:
//   t_s = t_arrival0_s + (counter - counter0) / 12e6,
// with the counter unwrapped across its 48-bit wrap (2^48 ticks = 23.5e6 s, 271 days): a
// step of the raw counter is read as the signed difference modulo 2^48 nearest zero, so a
// frame slightly out of order steps back and a wrap steps forward.
//
// Times between frames are then as precise as the receiver's counter (1/12 us; a double
// UNIX time near 2e9 s resolves 0.24 us) and free of the network's jitter; the absolute
// time carries the first arrival's latency.
//
// WARNING 1: a receiver restart resets its counter. With `reanchor_after_s` set (finite),
//   a frame whose counter time strays further than that from its arrival time re-anchors
//   the clock at that frame (counted in reanchors()); by default the clock never re-anchors,
//   which suits replayed files whose arrival times are not real.
// Resume: a stream cut and taken up again (a new TCP connection) may come from a receiver
//   that restarted (its counter from 0), or from another one. After Resume(threshold_s) the
//   next frame re-anchors the clock (counted in reanchors()) when its counter step from the
//   last frame, in seconds, differs from its arrival step by more than threshold_s; otherwise
//   the clock runs on, so a receiver that merely dropped the connection, or a replay resumed
//   where it was cut, keeps its precise, monotonic times.
// WARNING 2: a counter of 0 and the mlat-server's synthetic 0xFF004D4C4154 ("MLAT") are not
//   times: the framing readers report them as no counter (avr.h, beast.h).
#pragma once

#include <cstdint>
#include <limits>

namespace adsbtrack::modes {

inline constexpr double kTicksPerSecond = 12e6;
inline constexpr std::uint64_t kTickMask = (std::uint64_t{1} << 48) - 1;

class TickClock {
 public:
  explicit TickClock(double reanchor_after_s = std::numeric_limits<double>::infinity());

  // The time of a frame whose counter reads `ticks_12mhz` (48 bits) and which arrived at
  // `arrival_t_s` (UNIX seconds).
  double Time(std::uint64_t ticks_12mhz, double arrival_t_s);

  // The next frame re-anchors when its counter step and arrival step differ by more than
  // threshold_s (see Resume above).
  void Resume(double threshold_s);

  bool anchored() const { return anchored_; }
  int wraps() const { return wraps_; }
  int reanchors() const { return reanchors_; }

 private:
  void Anchor(std::uint64_t ticks, double arrival_t_s);

  double reanchor_after_s_;
  double resume_threshold_s_ = std::numeric_limits<double>::infinity();  // next frame only
  bool anchored_ = false;
  double anchor_t_s_ = 0.0;
  std::uint64_t last_ticks_ = 0;
  double last_arrival_t_s_ = 0.0;
  std::int64_t ticks_since_anchor_ = 0;  // unwrapped
  int wraps_ = 0;
  int reanchors_ = 0;
};

}  // namespace adsbtrack::modes
