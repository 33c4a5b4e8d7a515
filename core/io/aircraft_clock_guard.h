// Per aircraft, in arrival order: which of its messages continue its track, which start it
// afresh on a clock that stepped back, and which are off its clock (one bad time), decided
// by the aircraft's own next message. The one time rule of the feed segmenter (`filter`, the
// Python module; core/io/feed_segmenter.h) and the live tracker (core/live/live_tracker.h).
//
// Rule, with L the time of the aircraft's last kept message and g its gap (the interval
// past which its track would restart), for a message at t:
//   - no L (first message), or L < t <= L + g: kept (kContinue);
//   - t == L: kDuplicate; L - g <= t < L: kOutOfOrder;
//   - t > L + g (ahead: a silence, or a bad future time) or t < L - g (behind: a step back,
//     or a bad past time): held, and judged by the aircraft's next message at t2, which
//     confirms it when it is off L's clock on the same side, refutes it when it is not:
//       ahead,  t2 > L + g: confirmed, the held message is kept (kContinue; the caller's gap
//               rule restarts the track), then t2 is judged;
//       behind, t2 < L - g: confirmed, a step back of the aircraft's clock: the held
//               message starts the aircraft afresh (kRestart), then t2 is judged;
//       otherwise refuted: the held message is dropped (kOutlier), then t2 is judged.
//   - Release (the end of the input): a held message ahead is kept (kContinue), one behind
//     is kOutOfOrder, as without the guard.
// So one bad time costs one message (the bad one), never the aircraft's following
// messages; a step back of the whole feed loses nothing (each aircraft restarts at its
// second message on the new clock); sorted input is never held behind, and ahead only
// until its next message.
// Memory: one held message per aircraft at most.
#pragma once

#include <cmath>

#include "core/track/flight.h"

namespace adsbtrack {

enum class ClockVerdict { kContinue, kRestart, kDuplicate, kOutOfOrder, kOutlier };

class AircraftClockGuard {
 public:
  // Calls take(message, verdict) for 0, 1 or 2 messages, in order; a kept one (kContinue,
  // kRestart) is the aircraft's last from then on.
  template <class Take>
  void Offer(const AdsbMessage& message, double gap_s, Take&& take) {
    if (held_) {
      held_ = false;
      const double t2 = message.t_s;
      const bool ahead = held_message_.t_s > last_t_s_;
      if (ahead && t2 > last_t_s_ + gap_s) {
        Keep(held_message_, ClockVerdict::kContinue, take);
      } else if (!ahead && t2 < last_t_s_ - gap_s) {
        Keep(held_message_, ClockVerdict::kRestart, take);
      } else {
        take(held_message_, ClockVerdict::kOutlier);
      }
    }
    Judge(message, gap_s, take);
  }

  // End of the input: a held message is judged without its confirmation.
  template <class Take>
  void Release(Take&& take) {
    if (!held_) return;
    held_ = false;
    if (held_message_.t_s > last_t_s_) {
      Keep(held_message_, ClockVerdict::kContinue, take);
    } else {
      take(held_message_, ClockVerdict::kOutOfOrder);
    }
  }

  bool held() const { return held_; }
  const AdsbMessage& held_message() const { return held_message_; }
  // Forgets a held message (the aircraft is dropped; the caller counts it).
  void DropHeld() { held_ = false; }
  double last_t_s() const { return last_t_s_; }

 private:
  template <class Take>
  void Judge(const AdsbMessage& message, double gap_s, Take& take) {
    const double t = message.t_s;
    if (std::isnan(last_t_s_)) {
      Keep(message, ClockVerdict::kContinue, take);
    } else if (t == last_t_s_) {
      take(message, ClockVerdict::kDuplicate);
    } else if (t > last_t_s_ + gap_s || t < last_t_s_ - gap_s) {
      held_ = true;
      held_message_ = message;
    } else if (t < last_t_s_) {
      take(message, ClockVerdict::kOutOfOrder);
    } else {
      Keep(message, ClockVerdict::kContinue, take);
    }
  }
  template <class Take>
  void Keep(const AdsbMessage& message, ClockVerdict verdict, Take& take) {
    last_t_s_ = message.t_s;
    take(message, verdict);
  }

  double last_t_s_ = kNaN;
  bool held_ = false;
  AdsbMessage held_message_;
};

}  // namespace adsbtrack
