// IMM-KF throughput: one CV+CJ IMM step, and filtering a 10^5-step flight through the
// same runner `adsbtrack filter` uses. Target: >= 1,000,000 steps/s on one core.
#include <benchmark/benchmark.h>

#include <random>

#include "core/imm_filter.h"
#include "core/isa/imm_dispatch.h"
#include "core/track_filter.h"

namespace adsbtrack {
namespace {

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

void BM_ImmStep(benchmark::State& state) {
  const CartesianTrack track = SyntheticTrack(4096);
  const NoiseParameters<double> noise;
  ImmFilter<double> filter;
  filter.Initialize(track.samples[0].obs, noise);
  size_t k = 1;
  for (auto _ : state) {
    const ImmStepInfo<double> info = filter.Step(1.0, track.samples[k].obs, noise);
    benchmark::DoNotOptimize(info);
    benchmark::DoNotOptimize(filter.state().data());
    if (++k == track.samples.size()) k = 1;
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_ImmStep);

void BM_FilterFlight100k(benchmark::State& state) {
  const CartesianTrack track = SyntheticTrack(100000);
  const ImmParameters params;
  for (auto _ : state) {
    ConstantNoise provider(params.noise);
    const FilterRun run = RunImm(track, params.settings, RunOptions(), &provider);
    benchmark::DoNotOptimize(run.rows.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(track.samples.size()));
}
BENCHMARK(BM_FilterFlight100k)->Unit(benchmark::kMillisecond);

// The same run as `adsbtrack filter --method=imm` does it: on the best instruction set this
// CPU runs (core/isa/imm_dispatch.h; ADSBTRACK_ISA chooses). The label says which ran.
void BM_FilterFlight100kDispatched(benchmark::State& state) {
  const CartesianTrack track = SyntheticTrack(100000);
  const ImmParameters params;
  const isa::Isa requested = isa::IsaFromEnvironment();
  isa::Isa used = isa::Isa::kPortable;
  for (auto _ : state) {
    FilterRun run;
    used = isa::RunConstantImm(requested, track, params.settings, RunOptions(), params.noise,
                               &run);
    benchmark::DoNotOptimize(run.rows.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(track.samples.size()));
  state.SetLabel(isa::IsaName(used));
}
BENCHMARK(BM_FilterFlight100kDispatched)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace adsbtrack

BENCHMARK_MAIN();
