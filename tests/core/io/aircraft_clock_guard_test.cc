// Issue 34, class 6: per aircraft, one bad time costs its own message; a step back of the
// clock restarts the aircraft without a loss.
#include "core/io/aircraft_clock_guard.h"

#include <gtest/gtest.h>

#include <utility>
#include <vector>

namespace adsbtrack {
namespace {

using Taken = std::vector<std::pair<double, ClockVerdict>>;

Taken Verdicts(const std::vector<double>& times, double gap_s = 30.0) {
  AircraftClockGuard guard;
  Taken taken;
  const auto take = [&](const AdsbMessage& m, ClockVerdict v) { taken.emplace_back(m.t_s, v); };
  for (const double t_s : times) {
    AdsbMessage m;
    m.t_s = t_s;
    guard.Offer(m, gap_s, take);
  }
  guard.Release(take);
  return taken;
}

constexpr ClockVerdict kGo = ClockVerdict::kContinue;

TEST(RobustnessClock, OneFutureTimeCostsOnlyItsOwnMessage) {
  EXPECT_EQ(Verdicts({1, 2, 86400, 3, 4}),
            (Taken{{1, kGo}, {2, kGo}, {86400, ClockVerdict::kOutlier}, {3, kGo}, {4, kGo}}));
}

TEST(RobustnessClock, OnePastTimeCostsOnlyItsOwnMessage) {
  EXPECT_EQ(Verdicts({5000, 5001, 1000, 5002}),
            (Taken{{5000, kGo}, {5001, kGo}, {1000, ClockVerdict::kOutlier}, {5002, kGo}}));
}

TEST(RobustnessClock, AStepBackRestartsTheAircraftAndKeepsEveryMessage) {
  EXPECT_EQ(Verdicts({5000, 5001, 1400, 1401, 1402}),
            (Taken{{5000, kGo}, {5001, kGo}, {1400, ClockVerdict::kRestart}, {1401, kGo},
                   {1402, kGo}}));
}

TEST(RobustnessClock, ASilenceIsKeptOnceTheNextMessageFollows) {
  EXPECT_EQ(Verdicts({1, 2, 500, 501}), (Taken{{1, kGo}, {2, kGo}, {500, kGo}, {501, kGo}}));
  // The last message, after a silence: kept at the end of the input.
  EXPECT_EQ(Verdicts({1, 2, 500}), (Taken{{1, kGo}, {2, kGo}, {500, kGo}}));
}

TEST(RobustnessClock, SmallDisorderIsStillOutOfOrderAndDuplicate) {
  EXPECT_EQ(Verdicts({10, 11, 11, 5, 12}),
            (Taken{{10, kGo}, {11, kGo}, {11, ClockVerdict::kDuplicate},
                   {5, ClockVerdict::kOutOfOrder}, {12, kGo}}));
}

}  // namespace
}  // namespace adsbtrack
