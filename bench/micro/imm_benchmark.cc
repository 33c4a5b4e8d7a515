// IMM-KF throughput: one CV+CJ IMM step, and filtering a 10^5-step flight through the
// same runner `adsbtrack filter` uses. Target: >= 1,000,000 steps/s on one core.
#include <benchmark/benchmark.h>

#include "bench/micro/benchmark_track.h"
#include "core/imm_filter.h"
#include "core/isa/imm_dispatch.h"
#include "core/track_filter.h"

namespace adsbtrack {
namespace {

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
