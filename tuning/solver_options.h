// The Ceres settings of the project's three solves, built in one place so that they differ
// only where the solves do:
//   - LevenbergMarquardtOptions: the oracle's and the joint fit's bounded least squares
//     (tuning/oracle.h): trust region, Levenberg-Marquardt, dense QR, bisection in the
//     projected line search that follows a step into the bounds;
//   - LineSearchOptions: the BFGS polish (tuning/bfgs_polish.h) and the likelihood fit's
//     L-BFGS (tuning/likelihood_fit.h): a Wolfe line search in the given direction.
// Both: silent (progress goes through `progress`, tuning/solver_progress.h, when not null)
// and deterministic (one evaluation thread: Ceres sums the residual blocks per thread in a
// scheduling-dependent order, which would make a solve, and the CI determinism gate, depend
// on timing).
#pragma once

#include <ceres/gradient_problem_solver.h>
#include <ceres/iteration_callback.h>
#include <ceres/solver.h>

namespace adsbtrack {

// When a solve stops: its iteration budget and Ceres' three relative tolerances.
struct SolverStop {
  int max_iterations = 50;
  double function_tolerance = 1e-6;
  double parameter_tolerance = 1e-8;
  double gradient_tolerance = 1e-10;
};

ceres::Solver::Options LevenbergMarquardtOptions(const SolverStop& stop,
                                                 ceres::IterationCallback* progress);

// `direction`: ceres::BFGS or ceres::LBFGS (with its default rank; the caller may set
// max_lbfgs_rank).
ceres::GradientProblemSolver::Options LineSearchOptions(ceres::LineSearchDirectionType direction,
                                                        const SolverStop& stop,
                                                        ceres::IterationCallback* progress);

}  // namespace adsbtrack
