// The oracle's final local solve: dense BFGS (ceres::GradientProblemSolver, Wolfe line
// search) on the pooled objective of tuning/rmse_objective.h,
//   f(theta) = 1/2 sum r^2 = RMSE_total^2 / 2,     g = J^T r,
// with r and J from the same Jet<double, 12> pass through the filter as the LM starts
// (NewRmseCostFunction, one per track; no second derivative code).
//
// Why not Levenberg-Marquardt here: the residuals are the position errors themselves
// (RMSE ~4 m at the optimum), so the Gauss-Newton Hessian J^T J misses the term
// sum_i r_i Hess(r_i), and LM converges linearly with a poor rate near the optimum. BFGS
// learns the whole Hessian from gradient differences (superlinear).
// Why not BFGS from the starts too: far from a minimum it is the slower and the worse
// (both: docs/design.md, "Evidence: tuning and speed").
//
// Bounds (tuning/log_sigma.h), which a line search minimizer does not take: a component on
// its bound at the start stays there (a SubsetManifold holds it, as do `held` components),
// and a trial point outside the box is an invalid evaluation, after which the line search
// contracts the step. A component that reaches a bound during the polish therefore
// approaches it from inside.
//
// Threads: the tracks of a pool are evaluated on `threads` std::threads and summed in
// track order, so the result does not depend on the thread count.
#pragma once

#include <string>
#include <vector>

#include "core/track/flight.h"
#include "core/isa/isa.h"
#include "core/estimation/noise_parameters.h"
#include "core/track/run_imm.h"
#include "tuning/filter_pass.h"
#include "tuning/log_sigma.h"

namespace adsbtrack {

struct BfgsPolishOptions {
  int max_iterations = 200;
  int threads = 1;
  bool progress = false;            // LOG(INFO) per iteration, as the LM solves
  std::string label = "polish";
  std::vector<int> held;            // components of theta held at the start (e.g. r_sigma)
  ObservationNoiseSource observation_noise = ObservationNoiseSource::kTheta;
  isa::Isa isa = isa::Isa::kPortable;  // of the Jet passes (tuning/rmse_dispatch.h)
};

struct BfgsPolishResult {
  LogSigmaVector log_sigma;         // the best point reached (the start if nothing better)
  double initial_cost = 0.0;        // f at the start
  double final_cost = 0.0;          // f at log_sigma
  int iterations = 0;
  int gradient_evaluations = 0;
  bool converged = false;           // a Ceres tolerance (not the iteration limit) ended it
  std::string termination;          // "CONVERGENCE: ..." as the LM reports
  double time_s = 0.0;
};

// residual_scale = 1 / sqrt(3 N_pool) (tuning/rmse_objective.h); tracks without truth add
// nothing. Throws std::invalid_argument if `start` is outside `bounds` (or NaN); where the
// filter diverges at `start` it returns the start, NaN costs and a FAILURE termination.
BfgsPolishResult PolishWithBfgs(const std::vector<CartesianTrack>& tracks,
                                const ImmSettings& settings, const RunOptions& run,
                                double residual_scale, const LogSigmaBounds& bounds,
                                const LogSigmaVector& start, const BfgsPolishOptions& options);

}  // namespace adsbtrack
