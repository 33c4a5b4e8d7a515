// Reported velocities that contradict the track's own positions, found before filtering and
// left out (set NaN: unobserved, core/estimation/imm_filter.h) on their own components, the
// positions kept. A velocity that is stale (repeated after a turn), wrapped (a heading column
// stored as a signed byte: 295 deg read as 39) or from another source is not noise about the
// truth; fused, it pulls the estimate off the fixes.
//
// Horizontal, at message k (grid frame, both neighbours in k's segment: no restart gap), with
// the chords b = (p_k - p_{k-1}) / dt_b and f = (p_{k+1} - p_k) / dt_f:
//   - on a turn of constant rate the true track at t_k lies between the chords' directions,
//     so the reported track is contradicted when it lies outside the arc from dir(b) to dir(f)
//     (the shorter way round) by more than
//       kCheckTrackMarginDeg + kCheckChordSigmas sigma_angle,  sigma_angle = sqrt(2) sigma_p / |chord dt|
//     (rad, the chord direction's noise from the position noise sigma_p; the larger of the two);
//   - at a segment's first or last message the one chord, with the turn of the interval
//     allowed on top: the larger of a standard-rate turn's, kCheckTurnRateDegPerS dt / 2, and
//     the half turn x the chord itself shows;
//   - the half turn of a chord: on an arc of constant rate and speed that turns by 2x, the
//     chord is sin(x) / x of the path, and the track at either end is x off the chord's
//     direction. With the path the reported speed flies over dt, sin(x) / x = |chord| /
//     (|v_reported| dt). An aircraft circling over a fire, seen every 20 s, turns 100 deg and
//     more between fixes: its chords are 15 % shorter than its path and its reported tracks
//     55 deg off them, and they are right;
//   - at an interior message the track turns by x_b + x_f from one chord's direction to the
//     other's: beyond kCheckMaxArcDeg the shorter arc between them may not be the way it
//     turned, and the message is not tested;
//   - not tested (cannot be told): reported speed or a chord's speed below kCheckMinSpeedMps, a
//     chord shorter than kCheckChordSigmas sqrt(2) sigma_p (its direction is noise), chords more
//     than kCheckMaxArcDeg apart (a turn too fast for the interval: a glider's thermal at 8 s), an
//     interval longer than kCheckMaxIntervalS.
// Vertical: the reported rate is contradicted when it lies outside [min(b_z, f_z),
// max(b_z, f_z)] by more than kCheckVerticalMarginMps + kCheckChordSigmas sqrt(2) sigma_z / dt (the
// shorter interval; one chord at the ends, with kCheckVerticalAccelerationMps2 dt on top).
//
// A track whose tested velocities (at least kCheckMinTestedForVerdict) are contradicted at
// kCheckUntrustedFraction of them or more has a broken velocity source: every velocity of
// that component (horizontal or vertical) is left out.
//
// sigma_p, sigma_z are the track's fitted position noise (core/noise/track_noise_estimate.h):
// where the positions are noisy the chords say nothing and the test is silent.
#pragma once

#include <vector>

#include "core/track/flight.h"

namespace adsbtrack {

inline constexpr double kCheckTrackMarginDeg = 30.0;
inline constexpr double kCheckChordSigmas = 4.0;
inline constexpr double kCheckTurnRateDegPerS = 3.0;  // a standard-rate turn
inline constexpr double kCheckMinSpeedMps = 20.0;
inline constexpr double kCheckMaxArcDeg = 90.0;
inline constexpr double kCheckMaxIntervalS = 30.0;
inline constexpr double kCheckVerticalMarginMps = 8.0;
inline constexpr double kCheckVerticalAccelerationMps2 = 1.0;
inline constexpr double kCheckUntrustedFraction = 0.2;
inline constexpr int kCheckMinTestedForVerdict = 10;

struct ContradictedVelocities {
  int horizontal = 0;  // messages whose (vx, vy) were set NaN
  int vertical = 0;    // messages whose vz was set NaN
  bool untrusted_horizontal = false;  // every horizontal velocity left out (header)
  bool untrusted_vertical = false;
  bool any() const { return horizontal > 0 || vertical > 0; }
};

// The velocity components of a track that contradict its positions (above) and how many.
struct VelocityVerdicts {
  ContradictedVelocities counts;
  std::vector<unsigned char> left_out;  // per message: bit 0 (vx, vy), bit 1 vz
};

// The verdicts on `track`, given the position sigmas sigma_p (horizontal) and sigma_z
// (vertical, m) and the restart gap gap_s (s). A component already NaN is not left out again
// and not counted.
VelocityVerdicts FindContradictedVelocities(const CartesianTrack& track, double sigma_p_m,
                                            double sigma_z_m, double gap_s);

// The bits of VelocityVerdicts::left_out.
inline constexpr unsigned char kHorizontalVelocityBit = 1u;  // vx, vy
inline constexpr unsigned char kVerticalRateBit = 2u;        // vz

// Sets NaN the velocity components of `obs` that `bits` names; returns the bits of those that
// were finite (left out now, not before).
unsigned char LeaveOutComponents(unsigned char bits, Vector6d* obs);
// The bits of the velocities `counts` found untrusted (every one of the track's left out).
unsigned char UntrustedBits(const ContradictedVelocities& counts);

// Sets NaN the components `verdicts` (of this track) leaves out.
void LeaveOutVelocities(const VelocityVerdicts& verdicts, CartesianTrack* track);

// Both, in place; the counts.
ContradictedVelocities DropContradictedVelocities(CartesianTrack* track, double sigma_p_m,
                                                  double sigma_z_m, double gap_s);

}  // namespace adsbtrack
