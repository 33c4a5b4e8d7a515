// IMM smoother cost (core/imm_smoother.h): the backward pass alone per step, and
// `filter --smooth`'s whole run (recording forward pass + backward pass) over a
// 10^4-step flight, against the forward filter alone on the same flight.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "core/imm_smoother.h"
#include "core/track_smoother.h"

namespace adsbtrack {
namespace {

// 1 Hz with 10 % jitter, 25 m/s, a slow sinusoidal turn; noise 10 m / 0.5 m/s.
CartesianTrack SyntheticTrack(int steps) {
  std::mt19937_64 rng(1);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> jitter(0.9, 1.1);
  CartesianTrack track;
  Eigen::Vector3d p(0.0, 0.0, 500.0), v(25.0, 0.0, 0.0);
  double t_s = 0.0;
  for (int k = 0; k < steps; ++k) {
    const double dt = k == 0 ? 0.0 : jitter(rng);
    t_s += dt;
    const double turn = 0.05 * std::sin(t_s / 60.0) * dt;
    v = Eigen::Vector3d(std::cos(turn) * v.x() - std::sin(turn) * v.y(),
                        std::sin(turn) * v.x() + std::cos(turn) * v.y(), v.z());
    p += v * dt;
    CartesianSample s;
    s.t_s = t_s;
    for (int i = 0; i < 3; ++i) {
      s.obs(i) = p(i) + 10.0 * normal(rng);
      s.obs(i + 3) = v(i) + 0.5 * normal(rng);
    }
    track.samples.push_back(s);
  }
  return track;
}

constexpr int kSteps = 10000;

void BM_ImmSmootherBackwardPass(benchmark::State& state) {
  const CartesianTrack track = SyntheticTrack(kSteps);
  const ImmParameters params;
  ConstantNoise inner(params.noise);
  SmootherRecorder<ConstantNoise> recorder(&inner, track);
  RunImm(track, params.settings, RunOptions(), &recorder);
  std::vector<ImmSmoothedState<double>> smoothed;
  for (auto _ : state) {
    ImmSmooth(params.settings, recorder.steps(), &smoothed);
    benchmark::DoNotOptimize(smoothed.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * kSteps);
}
BENCHMARK(BM_ImmSmootherBackwardPass)->Unit(benchmark::kMillisecond);

void BM_FilterSmoothFlight10k(benchmark::State& state) {
  const CartesianTrack track = SyntheticTrack(kSteps);
  const ImmParameters params;
  for (auto _ : state) {
    ConstantNoise provider(params.noise);
    FilterRun run;
    RunImmSmoother(track, params.settings, RunOptions(), &provider, &run);
    benchmark::DoNotOptimize(run.rows.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * kSteps);
}
BENCHMARK(BM_FilterSmoothFlight10k)->Unit(benchmark::kMillisecond);

void BM_FilterFlight10k(benchmark::State& state) {
  const CartesianTrack track = SyntheticTrack(kSteps);
  const ImmParameters params;
  for (auto _ : state) {
    ConstantNoise provider(params.noise);
    const FilterRun run = RunImm(track, params.settings, RunOptions(), &provider);
    benchmark::DoNotOptimize(run.rows.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * kSteps);
}
BENCHMARK(BM_FilterFlight10k)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace adsbtrack

BENCHMARK_MAIN();
