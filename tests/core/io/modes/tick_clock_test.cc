#include "core/io/modes/tick_clock.h"

#include <gtest/gtest.h>

namespace adsbtrack::modes {
namespace {

constexpr double kT0 = 1457996400.0;
constexpr std::uint64_t kWrap = std::uint64_t{1} << 48;

TEST(TickClock, AnchorsTheCounterAtTheFirstArrival) {
  TickClock clock;
  EXPECT_FALSE(clock.anchored());
  EXPECT_DOUBLE_EQ(clock.Time(5'000'000, kT0 + 0.25), kT0 + 0.25);
  EXPECT_TRUE(clock.anchored());
  // Later frames follow the counter, whatever their arrival time says.
  EXPECT_NEAR(clock.Time(5'000'000 + 12'000'000, kT0 + 3.0), kT0 + 1.25, 1e-6);
  EXPECT_NEAR(clock.Time(5'000'000 + 6, kT0 + 3.0), kT0 + 0.25 + 0.5e-6, 1e-6);
}

TEST(TickClock, SlightlyOutOfOrderFramesStepBack) {
  TickClock clock;
  clock.Time(120'000'000, kT0);
  EXPECT_NEAR(clock.Time(120'000'000 + 24'000'000, kT0), kT0 + 2.0, 1e-6);
  EXPECT_NEAR(clock.Time(120'000'000 + 12'000'000, kT0), kT0 + 1.0, 1e-6);
  EXPECT_EQ(clock.wraps(), 0);
}

TEST(TickClock, UnwrapsThe48BitCounter) {
  TickClock clock;
  const std::uint64_t before_wrap = kWrap - 6'000'000;  // 0.5 s before the wrap
  EXPECT_DOUBLE_EQ(clock.Time(before_wrap, kT0), kT0);
  EXPECT_NEAR(clock.Time(6'000'000, kT0), kT0 + 1.0, 1e-6);  // 0.5 s after it
  EXPECT_EQ(clock.wraps(), 1);
  EXPECT_NEAR(clock.Time(kWrap - 1, kT0), kT0 + 0.5 - 1.0 / 12e6, 1e-6);  // back over it
  EXPECT_EQ(clock.wraps(), 0);
  EXPECT_NEAR(clock.Time(18'000'000, kT0), kT0 + 2.0, 1e-6);
  EXPECT_EQ(clock.wraps(), 1);
  // Bits above 48 are ignored.
  EXPECT_NEAR(clock.Time(kWrap + 30'000'000, kT0), kT0 + 3.0, 1e-6);
}

TEST(TickClock, ReanchorsWhenTheCounterStraysFromArrivalTimes) {
  TickClock clock(5.0);
  clock.Time(1'000'000'000, kT0);
  EXPECT_NEAR(clock.Time(1'000'000'000 + 12'000'000, kT0 + 1.1), kT0 + 1.0, 1e-6);
  // The receiver restarted: its counter is back near zero, 100 s before the anchor.
  EXPECT_DOUBLE_EQ(clock.Time(12'000, kT0 + 2.0), kT0 + 2.0);
  EXPECT_EQ(clock.reanchors(), 1);
  EXPECT_NEAR(clock.Time(12'000 + 12'000'000, kT0 + 3.2), kT0 + 3.0, 1e-6);
}

TEST(TickClock, NeverReanchorsByDefault) {
  TickClock clock;
  clock.Time(0, kT0);
  EXPECT_NEAR(clock.Time(12'000'000ull * 3600, kT0), kT0 + 3600.0, 1e-6);  // replayed file
  EXPECT_EQ(clock.reanchors(), 0);
}

TEST(TickClock, ResumeKeepsAContinuingCounterAndReanchorsARestartedOne) {
  TickClock clock;
  clock.Time(120'000'000, kT0);
  clock.Time(120'000'000 + 12'000'000, kT0 + 1.0);  // kT0 + 1
  // Cut, 3 s outage: the same receiver's counter has run on 3 s too: the clock runs on.
  clock.Resume(5.0);
  EXPECT_NEAR(clock.Time(120'000'000 + 48'000'000, kT0 + 4.0), kT0 + 4.0, 1e-6);
  EXPECT_EQ(clock.reanchors(), 0);
  // A restarted receiver: its counter starts again near 0, far behind: re-anchored at arrival.
  clock.Resume(5.0);
  EXPECT_DOUBLE_EQ(clock.Time(1'200'000, kT0 + 6.0), kT0 + 6.0);
  EXPECT_EQ(clock.reanchors(), 1);
  EXPECT_NEAR(clock.Time(1'200'000 + 12'000'000, kT0 + 99.0), kT0 + 7.0, 1e-6);
  // Only the first frame after Resume is checked: without it, any step is the counter's.
  EXPECT_NEAR(clock.Time(1'200'000 + 2 * 12'000'000, kT0 + 500.0), kT0 + 8.0, 1e-6);
  EXPECT_EQ(clock.reanchors(), 1);
}

TEST(TickClock, ResumeAfterAReplayCutKeepsTheCountersTimes) {
  TickClock clock;
  clock.Time(0x1000, kT0);
  clock.Time(0x1000 + 600 * 12'000'000ULL, kT0 + 0.01);  // a replay: 600 s in 10 ms
  clock.Resume(5.0);
  // Reconnected 0.5 s later, the replay goes on at the next frame, 0.5 s of counter on.
  EXPECT_NEAR(clock.Time(0x1000 + 600 * 12'000'000ULL + 6'000'000, kT0 + 0.51),
              kT0 + 600.5, 1e-6);
  EXPECT_EQ(clock.reanchors(), 0);
}

}  // namespace
}  // namespace adsbtrack::modes
