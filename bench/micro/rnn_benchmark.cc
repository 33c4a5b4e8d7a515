// Cost of the noise-parameter network per measurement: one LSTM step (every measurement) and
// FC/PReLU/heads (once per window), in double and float. Argument: the hidden size (paper: 128;
// I = 6, F = 64).
//   build-*/bin/rnn_benchmark [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <random>
#include <type_traits>
#include <vector>

#include "core/rnn/network.h"

namespace adsbtrack::rnn {
namespace {

template <typename Scalar>
std::vector<VectorX<Scalar>> RandomInputs(int input_dim, int count) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<VectorX<Scalar>> inputs;
  for (int k = 0; k < count; ++k) {
    VectorX<Scalar> x(input_dim);
    for (int i = 0; i < input_dim; ++i) x(i) = static_cast<Scalar>(normal(rng));
    inputs.push_back(x);
  }
  return inputs;
}

template <typename Scalar>
NetworkWeightsT<Scalar> MakeWeights(const NetworkShape& shape) {
  const NetworkWeights w = InitialiseWeights(shape, 1);
  if constexpr (std::is_same_v<Scalar, float>) {
    return CastToFloat(w);
  } else {
    return w;
  }
}

NetworkShape ShapeOf(const benchmark::State& bench) {
  NetworkShape shape;
  shape.hidden = static_cast<int>(bench.range(0));
  return shape;
}

// A benchmark's network (its hidden size the argument), 64 inputs to cycle through and the
// initial state.
template <typename Scalar>
struct LstmSetup {
  explicit LstmSetup(const benchmark::State& bench)
      : shape(ShapeOf(bench)),
        w(MakeWeights<Scalar>(shape)),
        inputs(RandomInputs<Scalar>(shape.input_dim, 64)),
        state(InitialState<Scalar>(shape)) {}
  NetworkShape shape;
  NetworkWeightsT<Scalar> w;
  std::vector<VectorX<Scalar>> inputs;
  LstmStateT<Scalar> state;
};

// The per-measurement cost: one LSTM step without allocation.
template <typename Scalar>
void BM_LstmStepInto(benchmark::State& bench) {
  LstmSetup<Scalar> run(bench);
  LstmWorkspaceT<Scalar> workspace;
  size_t k = 0;
  for (auto _ : bench) {
    StepInto(run.w, run.inputs[k++ % run.inputs.size()], &run.state, &workspace);
    benchmark::DoNotOptimize(run.state.h.data());
    benchmark::ClobberMemory();
  }
}

// The allocating convenience form.
template <typename Scalar>
void BM_LstmStep(benchmark::State& bench) {
  LstmSetup<Scalar> run(bench);
  size_t k = 0;
  for (auto _ : bench) {
    run.state = Step(run.w, run.state, run.inputs[k++ % run.inputs.size()]);
    benchmark::DoNotOptimize(run.state.h.data());
    benchmark::ClobberMemory();
  }
}

// FC, PReLU and the three heads (once per window of tau = 3 measurements).
template <typename Scalar>
void BM_Heads(benchmark::State& bench) {
  LstmSetup<Scalar> run(bench);
  LstmWorkspaceT<Scalar> workspace;
  StepInto(run.w, run.inputs[0], &run.state, &workspace);
  for (auto _ : bench) {
    OutputVector<Scalar> u = Heads(run.w, run.state.h);
    benchmark::DoNotOptimize(u.data());
    benchmark::ClobberMemory();
  }
}

BENCHMARK_TEMPLATE(BM_LstmStepInto, double)->Arg(128)->Arg(32);
BENCHMARK_TEMPLATE(BM_LstmStepInto, float)->Arg(128)->Arg(32);
BENCHMARK_TEMPLATE(BM_LstmStep, double)->Arg(128);
BENCHMARK_TEMPLATE(BM_LstmStep, float)->Arg(128);
BENCHMARK_TEMPLATE(BM_Heads, double)->Arg(128);
BENCHMARK_TEMPLATE(BM_Heads, float)->Arg(128);

}  // namespace
}  // namespace adsbtrack::rnn

BENCHMARK_MAIN();
