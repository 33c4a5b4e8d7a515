#include "core/noise/velocity_consistency.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace adsbtrack {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegPerRad = 180.0 / kPi;

// An angle in (-pi, pi].
double Wrap(double angle_rad) {
  angle_rad = std::remainder(angle_rad, 2.0 * kPi);
  return angle_rad <= -kPi ? angle_rad + 2.0 * kPi : angle_rad;
}

// How far direction r lies outside the shorter arc from a to a + delta (|delta| <= pi), rad;
// 0 inside it.
double OutsideArc(double a, double delta, double r) {
  double x = Wrap(r - a);
  if (delta < 0.0) {
    x = -x;
    delta = -delta;
  }
  if (x >= 0.0 && x <= delta) return 0.0;
  return std::min(std::fabs(x), std::fabs(Wrap(x - delta)));
}

// One neighbour's chord to message k: valid when the neighbour is in k's segment and within
// the checked interval.
struct Chord {
  bool valid = false;
  double dt_s = 0.0;
  Eigen::Vector3d v_mps = Eigen::Vector3d::Zero();  // displacement / dt (from earlier to later)
  double length_m = 0.0;                            // horizontal
};

Chord ChordBetween(const CartesianSample& earlier, const CartesianSample& later, double gap_s) {
  Chord chord;
  chord.dt_s = later.t_s - earlier.t_s;
  if (!(chord.dt_s > 0.0 && chord.dt_s <= gap_s && chord.dt_s <= kCheckMaxIntervalS)) {
    return chord;
  }
  const Eigen::Vector3d d = later.obs.head<3>() - earlier.obs.head<3>();
  chord.valid = true;
  chord.v_mps = d / chord.dt_s;
  chord.length_m = d.head<2>().norm();
  return chord;
}

// The half turn x (rad) of a constant-rate, constant-speed arc whose chord is `ratio` times
// its length: sin(x) / x = ratio, x in [0, pi] (0 for ratio >= 1: the chord is as long as
// the path, no turn shows; pi for ratio <= 0). sin(x) / x falls monotonically on [0, pi]:
// bisection, 60 halvings (to 3e-18 rad).
double HalfTurnRad(double ratio) {
  if (!(ratio < 1.0)) return 0.0;
  if (!(ratio > 0.0)) return kPi;
  double lo = 0.0, hi = kPi;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (std::sin(mid) / mid > ratio ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

enum class Verdict { kNotTested, kConsistent, kContradicted };

Verdict Of(bool contradicted) {
  return contradicted ? Verdict::kContradicted : Verdict::kConsistent;
}

// The header's horizontal test at one message with its chords (at least one valid).
Verdict HorizontalVerdict(const Eigen::Vector2d& reported_mps, const Chord& back,
                            const Chord& forward, double sigma_p_m) {
  const double speed_mps = reported_mps.norm();
  if (speed_mps < kCheckMinSpeedMps) return Verdict::kNotTested;
  const double min_length_m = kCheckChordSigmas * std::sqrt(2.0) * sigma_p_m;
  double sigma_angle_rad = 0.0;
  double extra_deg = 0.0;
  const Chord* chords[2] = {&back, &forward};
  for (const Chord* c : chords) {
    if (!c->valid) continue;
    if (c->length_m < min_length_m || c->v_mps.head<2>().norm() < kCheckMinSpeedMps) {
      return Verdict::kNotTested;
    }
    sigma_angle_rad = std::max(sigma_angle_rad, std::sqrt(2.0) * sigma_p_m / c->length_m);
  }
  // The turn each chord shows by being shorter than the path the reported speed flies
  // (the header's half turn).
  double half_turn_deg[2] = {0.0, 0.0};
  for (int i = 0; i < 2; ++i) {
    if (!chords[i]->valid) continue;
    half_turn_deg[i] = HalfTurnRad(chords[i]->v_mps.head<2>().norm() / speed_mps) * kDegPerRad;
  }
  const Chord& first = back.valid ? back : forward;
  const Chord& last = forward.valid ? forward : back;
  if (back.valid && forward.valid) {
    // The track turns by half_turn_b + half_turn_f from one chord's direction to the other's;
    // beyond kCheckMaxArcDeg the shorter arc between them may not be the way it turned.
    if (half_turn_deg[0] + half_turn_deg[1] > kCheckMaxArcDeg) return Verdict::kNotTested;
  } else {
    extra_deg = std::max(kCheckTurnRateDegPerS * first.dt_s / 2.0,
                         std::max(half_turn_deg[0], half_turn_deg[1]));
  }
  const double a = std::atan2(first.v_mps.y(), first.v_mps.x());
  const double delta = Wrap(std::atan2(last.v_mps.y(), last.v_mps.x()) - a);
  if (std::fabs(delta) * kDegPerRad > kCheckMaxArcDeg) return Verdict::kNotTested;
  const double r = std::atan2(reported_mps.y(), reported_mps.x());
  const double margin_deg =
      kCheckTrackMarginDeg + extra_deg + kCheckChordSigmas * sigma_angle_rad * kDegPerRad;
  return Of(OutsideArc(a, delta, r) * kDegPerRad > margin_deg);
}

// The header's vertical test.
Verdict VerticalVerdict(double reported_mps, const Chord& back, const Chord& forward,
                          double sigma_z_m) {
  double low = std::numeric_limits<double>::infinity(), high = -low;
  double dt_s = std::numeric_limits<double>::infinity();
  for (const Chord* c : {&back, &forward}) {
    if (!c->valid) continue;
    low = std::min(low, c->v_mps.z());
    high = std::max(high, c->v_mps.z());
    dt_s = std::min(dt_s, c->dt_s);
  }
  double tolerance_mps =
      kCheckVerticalMarginMps + kCheckChordSigmas * std::sqrt(2.0) * sigma_z_m / dt_s;
  if (!(back.valid && forward.valid)) tolerance_mps += kCheckVerticalAccelerationMps2 * dt_s;
  return Of(reported_mps < low - tolerance_mps || reported_mps > high + tolerance_mps);
}

}  // namespace

VelocityVerdicts FindContradictedVelocities(const CartesianTrack& track, double sigma_p_m,
                                            double sigma_z_m, double gap_s) {
  VelocityVerdicts verdicts;
  const auto& samples = track.samples;
  const size_t n = samples.size();
  verdicts.left_out.assign(n, 0);
  if (n < 2) return verdicts;
  // Each message judged on the reported values alone (bit 0: horizontal, bit 1: vertical).
  std::vector<unsigned char> contradicted(n, 0);
  int tested[2] = {0, 0}, against[2] = {0, 0};
  for (size_t k = 0; k < n; ++k) {
    const Chord back = k > 0 ? ChordBetween(samples[k - 1], samples[k], gap_s) : Chord();
    const Chord forward = k + 1 < n ? ChordBetween(samples[k], samples[k + 1], gap_s) : Chord();
    if (!back.valid && !forward.valid) continue;
    const Vector6d& obs = samples[k].obs;
    const Verdict verdict[2] = {
        obs.segment<2>(3).allFinite()
            ? HorizontalVerdict(obs.segment<2>(3), back, forward, sigma_p_m)
            : Verdict::kNotTested,
        std::isfinite(obs(5)) ? VerticalVerdict(obs(5), back, forward, sigma_z_m)
                              : Verdict::kNotTested};
    for (int c = 0; c < 2; ++c) {
      if (verdict[c] == Verdict::kNotTested) continue;
      ++tested[c];
      if (verdict[c] == Verdict::kContradicted) {
        ++against[c];
        contradicted[k] |= static_cast<unsigned char>(1u << c);
      }
    }
  }
  // A source whose velocities contradict the positions this often is broken (a wrapped
  // heading column): none of its values is trusted.
  bool untrusted[2];
  for (int c = 0; c < 2; ++c) {
    untrusted[c] = tested[c] >= kCheckMinTestedForVerdict &&
                   against[c] >= kCheckUntrustedFraction * tested[c];
  }
  ContradictedVelocities& counts = verdicts.counts;
  counts.untrusted_horizontal = untrusted[0];
  counts.untrusted_vertical = untrusted[1];
  for (size_t k = 0; k < n; ++k) {
    const Vector6d& obs = samples[k].obs;
    if (std::isfinite(obs(3)) &&
        (untrusted[0] || (contradicted[k] & kHorizontalVelocityBit) != 0)) {
      verdicts.left_out[k] |= kHorizontalVelocityBit;
      ++counts.horizontal;
    }
    if (std::isfinite(obs(5)) && (untrusted[1] || (contradicted[k] & kVerticalRateBit) != 0)) {
      verdicts.left_out[k] |= kVerticalRateBit;
      ++counts.vertical;
    }
  }
  return verdicts;
}

unsigned char LeaveOutComponents(unsigned char bits, Vector6d* obs) {
  unsigned char finite = 0;
  if ((bits & kHorizontalVelocityBit) != 0) {
    if (obs->segment<2>(3).array().isFinite().any()) finite |= kHorizontalVelocityBit;
    (*obs)(3) = (*obs)(4) = kNaN;
  }
  if ((bits & kVerticalRateBit) != 0) {
    if (std::isfinite((*obs)(5))) finite |= kVerticalRateBit;
    (*obs)(5) = kNaN;
  }
  return finite;
}

unsigned char UntrustedBits(const ContradictedVelocities& counts) {
  return static_cast<unsigned char>((counts.untrusted_horizontal ? kHorizontalVelocityBit : 0) |
                                    (counts.untrusted_vertical ? kVerticalRateBit : 0));
}

void LeaveOutVelocities(const VelocityVerdicts& verdicts, CartesianTrack* track) {
  for (size_t k = 0; k < track->samples.size(); ++k) {
    LeaveOutComponents(verdicts.left_out[k], &track->samples[k].obs);
  }
}

ContradictedVelocities DropContradictedVelocities(CartesianTrack* track, double sigma_p_m,
                                                  double sigma_z_m, double gap_s) {
  const VelocityVerdicts verdicts =
      FindContradictedVelocities(*track, sigma_p_m, sigma_z_m, gap_s);
  LeaveOutVelocities(verdicts, track);
  return verdicts.counts;
}

}  // namespace adsbtrack
