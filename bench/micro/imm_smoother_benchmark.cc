// IMM smoother cost (core/estimation/imm_smoother.h): the backward pass alone per step, with
// the bytes the recorded store keeps per message as a counter, and `filter --smooth`'s
// whole run (recording forward pass + backward pass) over a 10^4-step flight, against the
// forward filter alone on the same flight.
#include <benchmark/benchmark.h>

#include <vector>

#include "bench/micro/benchmark_track.h"
#include "core/estimation/imm_smoother.h"
#include "core/track/run_imm_smoother.h"

namespace adsbtrack {
namespace {

constexpr int kSteps = 10000;

// The backward pass over the recorded store, writing the rows (SmoothSegments); counter
// `store_bytes_per_step`: what the store keeps per message (ImmSmootherStore::BytesUsed).
void BM_ImmSmootherBackwardPass(benchmark::State& state) {
  const CartesianTrack track = SyntheticTrack(kSteps);
  const ImmParameters params;
  ConstantNoise inner(params.noise);
  SmootherRecorder<ConstantNoise> recorder(&inner, track);
  FilterRun run;
  RunImm(track, params.settings, RunOptions(), &recorder, &run);
  recorder.mutable_store()->ShrinkToFit();
  for (auto _ : state) {
    SmoothSegments(track, params.settings, recorder.store(), &run);
    benchmark::DoNotOptimize(run.rows.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * kSteps);
  state.counters["store_bytes_per_step"] =
      static_cast<double>(recorder.store().BytesUsed()) / kSteps;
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
