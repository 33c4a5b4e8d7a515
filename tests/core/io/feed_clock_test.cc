// Issue 34, class 6: the feed clock no minority of bad times can move.
#include "core/io/feed_clock.h"

#include <gtest/gtest.h>

namespace adsbtrack {
namespace {

TEST(RobustnessClock, FeedClockIgnoresThirtyOneFarFutureTimesInARow) {
  FeedClock clock(30.0);
  double t_s = 1000.0;
  for (int i = 0; i < 200; ++i) clock.Offer(t_s += 0.1);
  const double before_s = clock.now_s();
  for (int i = 0; i < 31; ++i) clock.Offer(t_s + 86400.0);
  EXPECT_LE(clock.now_s(), t_s);
  EXPECT_GE(clock.now_s(), before_s);
  for (int i = 0; i < 100; ++i) clock.Offer(t_s += 0.1);
  EXPECT_LE(clock.now_s(), t_s);
  EXPECT_EQ(clock.steps_back(), 0);
}

TEST(RobustnessClock, FeedClockStepsBackOnceAndElapsedNeverFalls) {
  FeedClock clock(30.0);
  double t_s = 5000.0;
  for (int i = 0; i < 600; ++i) clock.Offer(t_s += 1.0);
  const double elapsed_s = clock.elapsed_s();
  EXPECT_NEAR(elapsed_s, 599.0 - 31.0, 1.0);  // the median lags half the window
  t_s -= 3600.0;
  for (int i = 0; i < 600; ++i) {
    clock.Offer(t_s += 1.0);
    EXPECT_GE(clock.elapsed_s(), elapsed_s);
  }
  EXPECT_EQ(clock.steps_back(), 1);
  EXPECT_NEAR(clock.now_s(), t_s - 31.0, 1.0);
  // The window refills on the new clock before it advances again: about 63 s unseen.
  EXPECT_NEAR(clock.elapsed_s(), elapsed_s + 600.0 - 63.0, 2.0);
}

}  // namespace
}  // namespace adsbtrack
