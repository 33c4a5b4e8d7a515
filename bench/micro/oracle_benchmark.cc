// Cost of the oracle tuning on a 1000-step synthetic flight (tuning/synthetic_track.h):
//   BM_RmseObjectiveDouble    one double evaluation of the RMSE residuals (screening)
//   BM_RmseJacobian           one residual + 3N x 12 Jacobian evaluation (Jet<double, 12>)
//   BM_OracleSolve            one whole oracle solve, TuneOracle with the default design
//                             (screening, --starts local LM solves, polish) on one thread
//   BM_OracleOneStart         the same with one start and no polish: screening and a single
//                             local LM solve (what one solve costs; not the oracle's design)
//   BM_LikelihoodTune         `tune --objective=likelihood` on 1500-6000 messages
//   ...Dispatched             the same as `adsbtrack tune` runs them: the Jet passes in the
//                             best module this CPU runs (tuning/rmse_dispatch.h;
//                             ADSBTRACK_ISA chooses; the label says which); the others
//                             are the portable code, TuneOptions' default
// Target: BM_OracleSolve <= 1 s on one core.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/isa/isa.h"
#include "tuning/oracle.h"
#include "tuning/rmse_dispatch.h"
#include "tuning/rmse_objective.h"
#include "tuning/synthetic_track.h"
#include "tuning/tune_job.h"

namespace adsbtrack {
namespace {

std::vector<CartesianTrack> Flight(int steps) {
  SyntheticTrackOptions options;
  options.steps = steps;
  return {MakeSyntheticTrack(options)};
}

void BM_RmseObjectiveDouble(benchmark::State& state) {
  const std::vector<CartesianTrack> tracks = Flight(static_cast<int>(state.range(0)));
  const ImmParameters params;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        EvaluatePooledRmse(tracks, params.settings, RunOptions(), params.noise));
  }
}
BENCHMARK(BM_RmseObjectiveDouble)->Arg(1000)->Unit(benchmark::kMillisecond);

void RunJacobianBenchmark(benchmark::State& state, isa::Isa requested) {
  const std::vector<CartesianTrack> tracks = Flight(static_cast<int>(state.range(0)));
  const ImmParameters params;
  const int n = TotalTruthRows(tracks);
  const isa::Isa used = isa::ResolveRmseIsa(requested);
  std::unique_ptr<ceres::CostFunction> cost(isa::NewRmseCostFunctionOn(
      used, &tracks[0], params.settings, RunOptions(), 1.0 / std::sqrt(3.0 * n)));
  const LogSigmaVector log_sigma = ToLogSigma(params.noise);
  const double* parameters[] = {log_sigma.data()};
  std::vector<double> residuals(static_cast<size_t>(cost->num_residuals()));
  std::vector<double> jacobian(residuals.size() * kThetaSize);
  double* jacobians[] = {jacobian.data()};
  for (auto _ : state) {
    benchmark::DoNotOptimize(cost->Evaluate(parameters, residuals.data(), jacobians));
  }
  state.SetLabel(isa::IsaName(used));
}

void BM_RmseJacobian(benchmark::State& state) { RunJacobianBenchmark(state, isa::Isa::kPortable); }
BENCHMARK(BM_RmseJacobian)->Arg(1000)->Unit(benchmark::kMillisecond);

void BM_RmseJacobianDispatched(benchmark::State& state) {
  RunJacobianBenchmark(state, isa::IsaFromEnvironment());
}
BENCHMARK(BM_RmseJacobianDispatched)->Arg(1000)->Unit(benchmark::kMillisecond);

// TuneOracle on the synthetic flight with `options` (one thread, no progress lines); the
// final RMSE and the solver iterations become counters.
void RunOracleBenchmark(benchmark::State& state, TuneOptions options) {
  const std::vector<CartesianTrack> tracks = Flight(static_cast<int>(state.range(0)));
  options.threads = 1;
  options.progress = false;
  double rmse_m = 0.0;
  int iterations = 0;
  std::string used;
  for (auto _ : state) {
    const TuneResult result = TuneOracle(tracks, ImmParameters(), options);
    rmse_m = result.rmse_after_m;
    iterations = result.iterations;
    used = result.isa;
  }
  state.counters["rmse_total_m"] = rmse_m;
  state.counters["iterations"] = iterations;
  state.SetLabel(used);
}

void BM_OracleSolve(benchmark::State& state) { RunOracleBenchmark(state, TuneOptions()); }
BENCHMARK(BM_OracleSolve)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_OracleSolveDispatched(benchmark::State& state) {
  TuneOptions options;
  options.isa = isa::IsaFromEnvironment();
  RunOracleBenchmark(state, options);
}
BENCHMARK(BM_OracleSolveDispatched)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_OracleOneStart(benchmark::State& state) {
  TuneOptions options;
  options.starts = 1;
  options.polish_max_iterations = 0;
  options.perturbation_rounds = 0;
  RunOracleBenchmark(state, options);
}
BENCHMARK(BM_OracleOneStart)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(3);

// `tune --objective=likelihood` without parameters as the command runs it (RunTune: the
// design around the track's noise estimate, DefaultStarts = 2 local L-BFGS solves on 2
// threads), wall time; the truth columns are ignored by the fit. Target: <= 5 s at 1500
// messages, linear in the messages.
void BM_LikelihoodTune(benchmark::State& state) {
  const std::vector<CartesianTrack> tracks = Flight(static_cast<int>(state.range(0)));
  TuneOptions options;
  options.starts = 0;
  options.threads = 2;
  options.progress = false;
  int iterations = 0;
  for (auto _ : state) {
    iterations = RunTune(tracks, "synthetic", TuneObjective::kLikelihood, std::nullopt, options)
                     .iterations;
  }
  state.counters["iterations"] = iterations;
}
BENCHMARK(BM_LikelihoodTune)
    ->Arg(1500)
    ->Arg(3000)
    ->Arg(6000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(2);

}  // namespace
}  // namespace adsbtrack

BENCHMARK_MAIN();
