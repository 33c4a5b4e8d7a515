#include "core/io/feed_clock.h"

#include <algorithm>
#include <cmath>

namespace adsbtrack {

void FeedClock::Offer(double t_s) {
  if (!std::isfinite(t_s)) return;
  // sorted_[0, count_) holds recent_'s times in order: the oldest leaves, t_s comes in.
  double* const sorted_end = sorted_.data() + count_;
  if (count_ == kWindow) {
    double* const oldest = std::lower_bound(sorted_.data(), sorted_end, recent_[next_]);
    std::copy(oldest + 1, sorted_end, oldest);
    --count_;
  }
  double* const end = sorted_.data() + count_;
  double* const at = std::upper_bound(sorted_.data(), end, t_s);
  std::copy_backward(at, end, end + 1);
  *at = t_s;
  ++count_;
  recent_[next_] = t_s;
  next_ = (next_ + 1) % kWindow;
  const double median_s = sorted_[(count_ - 1) / 2];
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
