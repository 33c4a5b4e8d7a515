#include "core/io/modes/tick_clock.h"

#include <cmath>

namespace adsbtrack::modes {
namespace {

constexpr std::uint64_t kHalfRange = std::uint64_t{1} << 47;

}  // namespace

TickClock::TickClock(double reanchor_after_s) : reanchor_after_s_(reanchor_after_s) {}

void TickClock::Anchor(std::uint64_t ticks, double arrival_t_s) {
  anchored_ = true;
  anchor_t_s_ = arrival_t_s;
  last_ticks_ = ticks;
  ticks_since_anchor_ = 0;
}

void TickClock::Resume(double threshold_s) { resume_threshold_s_ = threshold_s; }

double TickClock::Time(std::uint64_t ticks_12mhz, double arrival_t_s) {
  const std::uint64_t ticks = ticks_12mhz & kTickMask;
  const double resume_threshold_s = resume_threshold_s_;
  resume_threshold_s_ = std::numeric_limits<double>::infinity();
  const double arrival_step_s = arrival_t_s - last_arrival_t_s_;
  last_arrival_t_s_ = arrival_t_s;
  if (!anchored_) {
    Anchor(ticks, arrival_t_s);
    return arrival_t_s;
  }
  // The step modulo 2^48, as a signed number in [-2^47, 2^47).
  const std::uint64_t step = (ticks - last_ticks_) & kTickMask;
  const std::int64_t signed_step = step >= kHalfRange
                                       ? static_cast<std::int64_t>(step) - (std::int64_t{1} << 48)
                                       : static_cast<std::int64_t>(step);
  if (signed_step > 0 && ticks < last_ticks_) ++wraps_;
  if (signed_step < 0 && ticks > last_ticks_) --wraps_;
  ticks_since_anchor_ += signed_step;
  last_ticks_ = ticks;
  const double t_s = anchor_t_s_ + static_cast<double>(ticks_since_anchor_) / kTicksPerSecond;
  const double counter_step_s = static_cast<double>(signed_step) / kTicksPerSecond;
  if (std::fabs(t_s - arrival_t_s) > reanchor_after_s_ ||
      std::fabs(counter_step_s - arrival_step_s) > resume_threshold_s) {
    ++reanchors_;
    Anchor(ticks, arrival_t_s);
    return arrival_t_s;
  }
  return t_s;
}

}  // namespace adsbtrack::modes
