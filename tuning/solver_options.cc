#include "tuning/solver_options.h"

namespace adsbtrack {
namespace {

// What the two kinds of Ceres options share: the stop, silence and the progress callback.
template <typename Options>
void SetStopAndProgress(const SolverStop& stop, ceres::IterationCallback* progress,
                        Options* solver) {
  solver->max_num_iterations = stop.max_iterations;
  solver->function_tolerance = stop.function_tolerance;
  solver->parameter_tolerance = stop.parameter_tolerance;
  solver->gradient_tolerance = stop.gradient_tolerance;
  solver->logging_type = ceres::SILENT;
  if (progress != nullptr) solver->callbacks.push_back(progress);
}

}  // namespace

ceres::Solver::Options LevenbergMarquardtOptions(const SolverStop& stop,
                                                 ceres::IterationCallback* progress) {
  ceres::Solver::Options solver;
  solver.minimizer_type = ceres::TRUST_REGION;
  solver.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.num_threads = 1;
  solver.minimizer_progress_to_stdout = false;
  // With bounds, Ceres follows every trust-region step with a projected Armijo line search.
  // Its default cubic interpolation asks for the gradient at each trial point, a whole Jet
  // pass; bisection needs costs only (double passes). Without the line search
  // (max_num_line_search_step_size_iterations = 0) a start costs less, but the best of the
  // starts ends higher: its shorter steps find better basins (docs/design.md, "Evidence:
  // tuning and speed").
  solver.line_search_interpolation_type = ceres::BISECTION;
  SetStopAndProgress(stop, progress, &solver);
  return solver;
}

ceres::GradientProblemSolver::Options LineSearchOptions(ceres::LineSearchDirectionType direction,
                                                        const SolverStop& stop,
                                                        ceres::IterationCallback* progress) {
  ceres::GradientProblemSolver::Options solver;
  solver.line_search_direction_type = direction;
  solver.line_search_type = ceres::WOLFE;
  SetStopAndProgress(stop, progress, &solver);
  return solver;
}

}  // namespace adsbtrack
