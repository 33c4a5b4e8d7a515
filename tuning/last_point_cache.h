// A ceres::CostFunction that remembers its last residual + Jacobian evaluation and returns
// it when asked again for the Jacobian at the same parameters, bit for bit. Residual-only
// calls always go to the wrapped function (for autodiff, its double pass).
//
// Why: with bounds, Ceres' trust-region minimizer follows every step with a projected
// Armijo line search whose cubic interpolation evaluates the gradient at the trial point
// x + delta; when that step is accepted, the minimizer evaluates the cost at x + delta and
// then residuals and Jacobian there again. For the RMSE objective each Jacobian is a whole
// Jet<12> pass through the filter (~50 double passes), so the repeat doubled the cost of
// an iteration. Every answer is the wrapped function's (deterministic: same inputs, same
// bits), so a solve is unchanged to the last bit; only the repeated pass is skipped.
//
// Invariants: one parameter block; one solve at a time per instance (Solver::Options::
// num_threads = 1, as tuning/oracle.cc uses): the cache is not synchronised. A failed
// Jacobian evaluation (false) is not remembered.
#pragma once

#include <ceres/cost_function.h>

#include <memory>
#include <vector>

namespace adsbtrack {

class LastPointCache : public ceres::CostFunction {
 public:
  explicit LastPointCache(ceres::CostFunction* wrapped);  // takes ownership

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

  int cache_hits() const { return hits_; }

 private:
  std::unique_ptr<ceres::CostFunction> wrapped_;
  mutable std::vector<double> point_;      // where the stored pass was evaluated
  mutable std::vector<double> residuals_;  // its residuals
  mutable std::vector<double> jacobian_;   // its row-major num_residuals x parameter_size
  mutable bool has_point_ = false;
  mutable int hits_ = 0;
};

}  // namespace adsbtrack
