#include "core/io/feed_clock.h"

#include <algorithm>
#include <cmath>

namespace adsbtrack {

void FeedClock::Offer(double t_s) {
  if (!std::isfinite(t_s)) return;
  recent_[next_] = t_s;
  next_ = (next_ + 1) % kWindow;
  if (count_ < kWindow) ++count_;
  std::copy(recent_.begin(), recent_.begin() + count_, scratch_.begin());
  const std::size_t middle = (count_ - 1) / 2;
  std::nth_element(scratch_.begin(), scratch_.begin() + middle, scratch_.begin() + count_);
  const double median_s = scratch_[middle];
  if (std::isnan(now_s_)) {
    now_s_ = median_s;
    elapsed_s_ = 0.0;
  } else if (median_s > now_s_) {
    elapsed_s_ += median_s - now_s_;
    now_s_ = median_s;
  } else if (median_s < now_s_ - step_s_) {
    ++steps_back_;
    now_s_ = median_s;
  }
}

}  // namespace adsbtrack
