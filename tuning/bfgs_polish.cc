#include "tuning/bfgs_polish.h"

#include <ceres/ceres.h>
#include <glog/logging.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <utility>

#include "tuning/multi_start.h"
#include "tuning/rmse_dispatch.h"
#include "tuning/rmse_objective.h"
#include "tuning/solver_options.h"
#include "tuning/solver_progress.h"

namespace adsbtrack {
namespace {

// f = 1/2 sum over the pool's tracks of |r_t|^2 and g = sum_t J_t^T r_t; false outside the
// box or where the filter diverged (a non-finite residual), which Ceres' line search treats
// as an invalid trial step.
class PooledRmseFunction : public ceres::FirstOrderFunction {
 public:
  PooledRmseFunction(const std::vector<CartesianTrack>& tracks, const ImmSettings& settings,
                     const RunOptions& run, double residual_scale, ObservationNoiseSource source,
                     const LogSigmaBounds& bounds, int threads, isa::Isa isa)
      : bounds_(bounds), threads_(threads) {
    for (const CartesianTrack& track : tracks) {
      if (CountTruthRows(track) == 0) continue;
      blocks_.emplace_back();
      Block& block = blocks_.back();
      block.cost.reset(
          isa::NewRmseCostFunctionOn(isa, &track, settings, run, residual_scale, source));
      block.residuals.resize(static_cast<size_t>(block.cost->num_residuals()));
      block.jacobian.resize(block.residuals.size() * kThetaSize);
    }
  }

  int NumParameters() const override { return kThetaSize; }

  bool Evaluate(const double* log_sigma, double* cost, double* gradient) const override {
    if (!InsideBounds(log_sigma, bounds_)) return false;
    gradient_evaluations_ += gradient != nullptr ? 1 : 0;
    RunParallel(static_cast<int>(blocks_.size()), threads_, [&](int b) {
      Block& block = blocks_[static_cast<size_t>(b)];
      double* jacobians[] = {block.jacobian.data()};
      const double* parameters[] = {log_sigma};
      block.ok = block.cost->Evaluate(parameters, block.residuals.data(),
                                      gradient != nullptr ? jacobians : nullptr);
    });
    // Summed in track order: the same bits on any thread count.
    double sum_squared = 0.0;
    LogSigmaVector g = LogSigmaVector::Zero();
    for (const Block& block : blocks_) {
      if (!block.ok) return false;
      const Eigen::Map<const Eigen::VectorXd> r(block.residuals.data(),
                                                static_cast<Eigen::Index>(block.residuals.size()));
      sum_squared += r.squaredNorm();
      if (gradient != nullptr) {
        const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, kThetaSize, Eigen::RowMajor>>
            jacobian(block.jacobian.data(), r.size(), kThetaSize);
        g.noalias() += jacobian.transpose() * r;
      }
    }
    *cost = 0.5 * sum_squared;
    if (!std::isfinite(*cost) || !g.allFinite()) return false;
    if (gradient != nullptr) std::copy(g.data(), g.data() + kThetaSize, gradient);
    return true;
  }

  int gradient_evaluations() const { return gradient_evaluations_; }

 private:
  struct Block {
    std::unique_ptr<ceres::CostFunction> cost;
    std::vector<double> residuals;
    std::vector<double> jacobian;  // row-major num_residuals x 12
    bool ok = false;
  };
  LogSigmaBounds bounds_;
  int threads_;
  mutable std::vector<Block> blocks_;
  mutable int gradient_evaluations_ = 0;
};

}  // namespace

BfgsPolishResult PolishWithBfgs(const std::vector<CartesianTrack>& tracks,
                                const ImmSettings& settings, const RunOptions& run,
                                double residual_scale, const LogSigmaBounds& bounds,
                                const LogSigmaVector& start, const BfgsPolishOptions& options) {
  const auto begin = std::chrono::steady_clock::now();
  BfgsPolishResult result;
  result.log_sigma = start;
  if (!InsideBounds(start.data(), bounds)) {
    throw std::invalid_argument("PolishWithBfgs: start outside the bounds");
  }
  std::vector<int> constant;  // the `held` components and those on a bound, ascending
  for (int i = 0; i < kThetaSize; ++i) {
    const bool held = std::find(options.held.begin(), options.held.end(), i) !=
                      options.held.end();
    if (held || start(i) == bounds.lower(i) || start(i) == bounds.upper(i)) {
      constant.push_back(i);
    }
  }

  auto function = std::make_unique<PooledRmseFunction>(
      tracks, settings, run, residual_scale, options.observation_noise, bounds, options.threads,
      options.isa);
  double start_cost = 0.0;
  if (!function->Evaluate(start.data(), &start_cost, nullptr)) {
    result.initial_cost = result.final_cost = std::numeric_limits<double>::quiet_NaN();
    result.termination = "FAILURE: the objective is not finite at the start";
    result.time_s = SecondsSince(begin);
    return result;
  }
  result.initial_cost = result.final_cost = start_cost;
  if (static_cast<int>(constant.size()) == kThetaSize || options.max_iterations <= 0) {
    result.converged = options.max_iterations > 0;
    result.termination = result.converged ? "CONVERGENCE: every component held"
                                          : "NO_CONVERGENCE: no polish iterations allowed";
    result.time_s = SecondsSince(begin);
    return result;
  }
  // The problem owns the function and the manifold; `pooled` stays valid while it lives.
  PooledRmseFunction* pooled = function.get();
  ceres::Manifold* manifold =
      constant.empty() ? nullptr : new ceres::SubsetManifold(kThetaSize, constant);
  ceres::GradientProblem problem(function.release(), manifold);

  SolverProgressLogger logger(options.label, RmseCostText);
  SolverStop stop;
  stop.max_iterations = options.max_iterations;
  stop.function_tolerance = 1e-12;
  stop.parameter_tolerance = 1e-10;
  stop.gradient_tolerance = 1e-9;
  const ceres::GradientProblemSolver::Options solver =
      LineSearchOptions(ceres::BFGS, stop, options.progress ? &logger : nullptr);

  LogSigmaVector x = start;
  ceres::GradientProblemSolver::Summary summary;
  ceres::Solve(solver, problem, x.data(), &summary);
  result.iterations = static_cast<int>(summary.iterations.size());
  result.gradient_evaluations = pooled->gradient_evaluations();
  result.converged = summary.termination_type == ceres::CONVERGENCE;
  result.termination = std::string(ceres::TerminationTypeToString(summary.termination_type)) +
                       ": " + summary.message;
  // x is re-evaluated rather than trusting summary.final_cost, which Ceres leaves at -1
  // when the line search fails numerically; the start stays unless x is in the box, finite
  // and lower.
  double end_cost = 0.0;
  if (pooled->Evaluate(x.data(), &end_cost, nullptr) && end_cost < start_cost) {
    result.log_sigma = x;
    result.final_cost = end_cost;
  }
  result.time_s = SecondsSince(begin);
  if (options.progress) {
    LOG(INFO) << "tune [" << options.label << "] " << result.iterations << " iterations ("
              << result.gradient_evaluations << " gradients), rmse_total "
              << std::sqrt(2.0 * result.initial_cost) << " -> "
              << std::sqrt(2.0 * result.final_cost) << " m, " << result.termination << ", "
              << result.time_s << " s";
  }
  return result;
}

}  // namespace adsbtrack
