// The whole-track smoother driver (core/track/run_imm_smoother.h): rows written from the
// packed store equal, bit for bit, the vector smoother (ImmSmooth) over the same forward
// pass, across restarts, gated outliers and a provider whose noise changes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/estimation/imm_smoother.h"
#include "core/track/run_imm_smoother.h"

namespace adsbtrack {
namespace {

// 1 Hz, 40 m/s with a turn from 150 s, a 100 s gap at 250 s, and every 37th message 500 m
// off (gated).
CartesianTrack MakeTrack() {
  std::mt19937_64 rng(9);
  std::normal_distribution<double> normal;
  CartesianTrack track;
  Eigen::Vector3d p(0.0, 0.0, 800.0), v(40.0, 0.0, 0.0);
  double t_s = 0.0;
  for (int k = 0; k < 400; ++k) {
    if (k > 0) {
      const double dt_s = k == 250 ? 100.0 : 1.0;
      const double turn = k > 150 && k < 200 ? 0.03 * dt_s : 0.0;
      v = Eigen::Vector3d(std::cos(turn) * v.x() - std::sin(turn) * v.y(),
                          std::sin(turn) * v.x() + std::cos(turn) * v.y(), v.z());
      p += v * dt_s;
      t_s += dt_s;
    }
    CartesianSample s;
    s.t_s = t_s;
    s.has_truth = true;
    s.truth << p, v;
    for (int i = 0; i < 3; ++i) {
      // Outliers: every 74th message is another aircraft's (every component off: gated
      // whole), 37 messages later one has a bad position only (left out by the
      // gross-field gate, its velocity fused).
      s.obs(i) = p(i) + 10.0 * normal(rng) + (k % 37 == 20 ? 500.0 : 0.0);
      s.obs(i + 3) = v(i) + 1.0 * normal(rng) + (k % 74 == 20 ? 300.0 : 0.0);
    }
    track.samples.push_back(s);
  }
  return track;
}

// The velocity process noise steps up every 50 messages: one noise run each.
class SteppedNoise {
 public:
  static constexpr bool kReportsSigmas = false;
  const NoiseParameters<double>& NoiseFor(size_t k, const CartesianSample&) {
    noise_ = NoiseParameters<double>();
    noise_.sigma_vw.setConstant(0.5 + 0.1 * static_cast<double>(k / 50));
    return noise_;
  }
  void Observe(size_t, const CartesianSample&, const ImmFilter<double>&) {}
  void Reset() {}

 private:
  NoiseParameters<double> noise_;
};

// Records the full inputs as the vector smoother takes them.
class VectorRecorder {
 public:
  static constexpr bool kReportsSigmas = false;
  VectorRecorder(SteppedNoise* inner, const CartesianTrack& track) : inner_(inner), track_(track) {}
  const NoiseParameters<double>& NoiseFor(size_t k, const CartesianSample& s) {
    steps.emplace_back();
    steps.back().noise = inner_->NoiseFor(k, s);
    steps.back().dt_s = k == 0 ? 0.0 : s.t_s - track_.samples[k - 1].t_s;
    return steps.back().noise;
  }
  void Observe(size_t, const CartesianSample&, const ImmFilter<double>& filter) {
    steps.back().filtered = filter.filter_state();
  }
  void Reset() {}
  std::vector<ImmSmootherInput<double>> steps;

 private:
  SteppedNoise* inner_;
  const CartesianTrack& track_;
};

TEST(RunImmSmoother, RowsEqualTheVectorSmootherBitForBit) {
  const CartesianTrack track = MakeTrack();
  ImmSettings settings;
  settings.gross_field_gate = true;
  SteppedNoise noise;
  FilterRun smoothed;
  RunImmSmoother(track, settings, RunOptions(), &noise, &smoothed);

  VectorRecorder recorder(&noise, track);
  FilterRun reference;
  RunImm(track, settings, RunOptions(), &recorder, &reference);
  ASSERT_GE(reference.events.gated_messages, 5);
  ASSERT_GE(reference.events.rejected_position_components, 5);
  ASSERT_EQ(reference.events.reinitialisations, 1);
  size_t begin = 0;
  int segments = 0;
  while (begin < track.samples.size()) {
    size_t end = begin + 1;
    while (end < track.samples.size() && !reference.rows[end].reinitialised) ++end;
    const std::vector<ImmSmootherInput<double>> segment(recorder.steps.begin() + begin,
                                                        recorder.steps.begin() + end);
    std::vector<ImmSmoothedState<double>> states;
    ImmSmooth(settings, segment, &states);
    for (size_t k = begin; k < end; ++k) {
      const ImmSmoothedState<double>& s = states[k - begin];
      EXPECT_EQ(smoothed.rows[k].state, s.x.head<6>()) << k;
      EXPECT_EQ(smoothed.rows[k].variance, s.p.diagonal().head<6>()) << k;
      EXPECT_EQ(smoothed.rows[k].mu, s.mu) << k;
      // The forward filter's own fields are kept.
      EXPECT_EQ(smoothed.rows[k].gated, reference.rows[k].gated) << k;
    }
    begin = end;
    ++segments;
  }
  EXPECT_EQ(segments, 2);
  // The filter mirrors every covariance it outputs (prediction and update), gated steps and
  // restarts included, so the store keeps no strict lower triangle: 960 bytes per step and
  // one noise run per 50 messages.
  SmootherRecorder<SteppedNoise> packed(&noise, track);
  RunImm(track, settings, RunOptions(), &packed);
  EXPECT_EQ(packed.store().asymmetric_steps(), 0u);
  EXPECT_EQ(packed.store().noise_runs(), 8u);
}

}  // namespace
}  // namespace adsbtrack
