#include "core/io/broadcast_log.h"

#include <gtest/gtest.h>

#include <vector>

namespace adsbtrack {
namespace {

BroadcastSigma Sigma(BroadcastCategory category, int value, double sigma) {
  BroadcastSigma s;
  s.category = category;
  s.value = value;
  s.sigma = sigma;
  return s;
}

BroadcastSigmas Position(int nac_p, double sigma_m) {
  BroadcastSigmas sigmas;
  sigmas.position = Sigma(BroadcastCategory::kNacp, nac_p, sigma_m);
  return sigmas;
}

TEST(BroadcastLog, TheCategoryInForceAtMostMessagesWins) {
  BroadcastLog log;
  log.Add("4b0000", 0.0, Position(9, 12.0));
  log.Add("4b0000", 1.0, Position(9, 12.0));  // no change: not logged
  log.Add("4b0000", 10.0, Position(7, 76.0));
  EXPECT_EQ(log.change_points(), 2u);
  const BroadcastSigmas early = log.ForTrack("4b0000", {1, 2, 3, 11});
  EXPECT_EQ(early.position.value, 9);
  const BroadcastSigmas late = log.ForTrack("4b0000", {9, 11, 12});
  EXPECT_EQ(late.position.value, 7);
  EXPECT_FALSE(late.velocity.known());
  // Another aircraft, or one never logged: nothing known.
  EXPECT_FALSE(log.ForTrack("4b0001", {1, 2}).position.known());
}

TEST(BroadcastLog, ATieGoesToTheLargerSigmaAndUnknownCounts) {
  BroadcastLog log;
  log.Add("a", 0.0, Position(9, 12.0));
  log.Add("a", 10.0, Position(7, 76.0));
  EXPECT_EQ(log.ForTrack("a", {1, 11}).position.value, 7);
  log.Add("b", 0.0, BroadcastSigmas());
  log.Add("b", 10.0, Position(9, 12.0));
  EXPECT_FALSE(log.ForTrack("b", {1, 2, 11}).position.known());  // unknown at 2 of 3
  EXPECT_EQ(log.ForTrack("b", {1, 11, 12}).position.value, 9);
}

TEST(BroadcastLog, ATimeSlightlyOutOfOrderIsLoggedInPlace) {
  BroadcastLog log;
  log.Add("a", 0.0, Position(9, 12.0));
  log.Add("a", 10.0, Position(9, 12.0));
  log.Add("a", 5.0, Position(6, 200.0));  // earlier than the last one heard
  EXPECT_EQ(log.ForTrack("a", {5.5, 6, 7}).position.value, 6);
  EXPECT_EQ(log.ForTrack("a", {1, 2, 3}).position.value, 9);
  // Before the first change point: the first one.
  EXPECT_EQ(log.ForTrack("a", {-3}).position.value, 9);
}

}  // namespace
}  // namespace adsbtrack
