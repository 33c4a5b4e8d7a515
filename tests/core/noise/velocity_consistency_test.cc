#include "core/noise/velocity_consistency.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace adsbtrack {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A level turn at speed_mps and turn_deg_per_s (0: straight), fixes every dt_s (alternating
// dt_s -+ jitter_s) with position noise sigma_p_m, the reported velocity the true one.
CartesianTrack Turn(double speed_mps, double turn_deg_per_s, double dt_s, double sigma_p_m,
                    int n, double jitter_s = 0.0, unsigned seed = 1) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  const double omega = turn_deg_per_s * kPi / 180.0;
  CartesianTrack track;
  double t = 0.0, x = 0.0, y = 0.0, heading = 0.3;
  for (int k = 0; k < n; ++k) {
    CartesianSample s;
    s.t_s = t;
    s.obs << x + sigma_p_m * normal(rng), y + sigma_p_m * normal(rng), 3000.0 + normal(rng),
        speed_mps * std::cos(heading), speed_mps * std::sin(heading), 0.0;
    track.samples.push_back(s);
    const double dt = dt_s + (k % 2 == 0 ? -jitter_s : jitter_s);
    // Exact arc (or line) over dt.
    if (omega == 0.0) {
      x += speed_mps * dt * std::cos(heading);
      y += speed_mps * dt * std::sin(heading);
    } else {
      const double radius = speed_mps / omega;
      x += radius * (std::sin(heading + omega * dt) - std::sin(heading));
      y -= radius * (std::cos(heading + omega * dt) - std::cos(heading));
    }
    heading += omega * dt;
    t += dt;
  }
  return track;
}

// Turns the reported horizontal velocity of message k by angle_deg.
void Rotate(CartesianTrack* track, size_t k, double angle_deg) {
  const double a = angle_deg * kPi / 180.0;
  const double vx = track->samples[k].obs(3), vy = track->samples[k].obs(4);
  track->samples[k].obs(3) = std::cos(a) * vx - std::sin(a) * vy;
  track->samples[k].obs(4) = std::sin(a) * vx + std::cos(a) * vy;
}

TEST(VelocityConsistency, TrueVelocitiesOfStraightAndTurningFlightAreKept) {
  for (const double turn : {0.0, 3.0, 6.0}) {
    for (const double jitter : {0.0, 2.0}) {
      CartesianTrack track = Turn(70.0, turn, 5.0, 5.0, 200, jitter);
      const ContradictedVelocities dropped = DropContradictedVelocities(&track, 5.0, 1.0, 30.0);
      EXPECT_EQ(dropped.horizontal, 0) << turn << " deg/s, jitter " << jitter;
      EXPECT_EQ(dropped.vertical, 0);
    }
  }
}

// A heading column stored as a signed byte reads 295 deg as 39: 104 deg off.
// An aircraft circling at 10 deg/s (50 m/s, a 290 m radius: a fire-fighter over a fire),
// seen 12 and 32 s apart in turn: the 32-s chords are beyond the checked interval, so every
// message is judged on its 12-s chord alone, across which it turns 120 deg. The chord is
// sin(60 deg) / (pi / 3) = 83 % of the path and the true track at its ends is 60 deg off its
// direction, beyond the 30 deg margin and a standard-rate turn's 18 deg: only the half turn
// the chord shows keeps the true velocities. A reversed velocity is still left out.
TEST(VelocityConsistency, TrueVelocitiesOfATightTurnSeenSeldomAreKept) {
  CartesianTrack track = Turn(50.0, 10.0, 22.0, 5.0, 60, 10.0);
  CartesianTrack wrong = track;
  const ContradictedVelocities kept = DropContradictedVelocities(&track, 5.0, 1.0, 60.0);
  EXPECT_EQ(kept.horizontal, 0);
  Rotate(&wrong, 20, 180.0);
  const ContradictedVelocities dropped = DropContradictedVelocities(&wrong, 5.0, 1.0, 60.0);
  EXPECT_EQ(dropped.horizontal, 1);
  EXPECT_FALSE(std::isfinite(wrong.samples[20].obs(3)));
}

TEST(VelocityConsistency, AWrappedHeadingIsLeftOutAndItsPositionKept) {
  CartesianTrack track = Turn(70.0, 1.0, 5.0, 5.0, 100);
  const CartesianTrack original = track;
  for (size_t k = 20; k < 30; ++k) Rotate(&track, k, -104.0);
  const ContradictedVelocities dropped = DropContradictedVelocities(&track, 5.0, 1.0, 30.0);
  EXPECT_EQ(dropped.horizontal, 10);
  EXPECT_FALSE(dropped.untrusted_horizontal);
  for (size_t k = 0; k < track.samples.size(); ++k) {
    const bool wrapped = k >= 20 && k < 30;
    EXPECT_EQ(std::isnan(track.samples[k].obs(3)), wrapped) << k;
    EXPECT_EQ(std::isnan(track.samples[k].obs(4)), wrapped) << k;
    EXPECT_EQ(track.samples[k].obs.head<3>(), original.samples[k].obs.head<3>());
  }
}

TEST(VelocityConsistency, AStaleVerticalRateIsLeftOut) {
  CartesianTrack track = Turn(230.0, 0.0, 1.0, 5.0, 100);
  for (size_t k = 40; k < 45; ++k) track.samples[k].obs(5) = -84.0;  // level at 10 km
  const ContradictedVelocities dropped = DropContradictedVelocities(&track, 5.0, 1.0, 30.0);
  EXPECT_EQ(dropped.vertical, 5);
  EXPECT_EQ(dropped.horizontal, 0);
  EXPECT_TRUE(std::isnan(track.samples[42].obs(5)));
  EXPECT_TRUE(std::isfinite(track.samples[42].obs(3)));
}

// Where the chords cannot tell (a glider's thermal, 18 deg/s at fixes 8 s apart: 144 deg
// between fixes; or positions noisier than the distance flown), nothing is left out.
TEST(VelocityConsistency, WhatThePositionsCannotTellIsLeftAlone) {
  CartesianTrack thermal = Turn(25.0, 18.0, 8.0, 5.0, 100);
  for (size_t k = 0; k < thermal.samples.size(); k += 3) Rotate(&thermal, k, 104.0);
  EXPECT_EQ(DropContradictedVelocities(&thermal, 5.0, 1.0, 30.0).horizontal, 0);
  CartesianTrack noisy = Turn(70.0, 0.0, 1.0, 200.0, 100);
  for (size_t k = 0; k < noisy.samples.size(); k += 3) Rotate(&noisy, k, 104.0);
  EXPECT_EQ(DropContradictedVelocities(&noisy, 200.0, 1.0, 30.0).horizontal, 0);
}

// A source contradicted at a fifth of its tested messages or more is not trusted at all.
TEST(VelocityConsistency, ASourceContradictedThisOftenIsNotTrustedAtAll) {
  CartesianTrack track = Turn(70.0, 1.0, 5.0, 5.0, 100);
  for (size_t k = 0; k < track.samples.size(); k += 4) Rotate(&track, k, 104.0);
  const ContradictedVelocities dropped = DropContradictedVelocities(&track, 5.0, 1.0, 30.0);
  EXPECT_TRUE(dropped.untrusted_horizontal);
  EXPECT_FALSE(dropped.untrusted_vertical);
  EXPECT_EQ(dropped.horizontal, 100);
  for (const CartesianSample& s : track.samples) EXPECT_TRUE(std::isnan(s.obs(3)));
}

}  // namespace
}  // namespace adsbtrack
