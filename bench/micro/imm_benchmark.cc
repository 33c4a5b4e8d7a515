// IMM-KF throughput: one CV+CJ IMM step, and filtering a 10^5-step flight through the
// same runner `adsbtrack filter` uses. Target: >= 1,000,000 steps/s on one core.
#include <benchmark/benchmark.h>

#include <array>

#include "bench/micro/benchmark_track.h"
#include "core/estimation/imm_filter.h"
#include "core/isa/imm_dispatch.h"
#include "core/noise/online_track_noise.h"
#include "core/track/run_imm.h"
#include "core/noise/track_noise_estimate.h"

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

// The live default's provider over a 10^4-step flight (core/noise/online_track_noise.h): per
// step, the filter, and every 30 steps the noise estimate over the last 600 messages.
void BM_OnlineDefault10k(benchmark::State& state) {
  const CartesianTrack track = SyntheticTrack(10000);
  const ImmParameters params;
  for (auto _ : state) {
    OnlineTrackNoise provider(params.noise);
    const FilterRun run = RunImm(track, params.settings, RunOptions(), &provider);
    benchmark::DoNotOptimize(run.rows.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(track.samples.size()));
}
BENCHMARK(BM_OnlineDefault10k)->Unit(benchmark::kMillisecond);

// `filter`'s default preparation of a 1500-message track: the noise estimate and the check of
// its velocities against its positions (EstimateCheckedTrackNoise).
void BM_DefaultPreparation1500(benchmark::State& state) {
  const CartesianTrack input = SyntheticTrack(1500);
  for (auto _ : state) {
    CartesianTrack checked;
    const TrackNoiseEstimate estimate = EstimateCheckedTrackNoise(input, 30.0, &checked);
    benchmark::DoNotOptimize(estimate.noise.r_sigma.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(input.samples.size()));
}
BENCHMARK(BM_DefaultPreparation1500)->Unit(benchmark::kMicrosecond);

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
