// The oracle ("perfect") and the joint-fit ("empirical") IMM-KF parameters: the constant
// Theta minimising the pooled total RMSE against the truth (tuning/rmse_objective.h),
// found by Ceres.
//
//   min over log-sigma in the box of tuning/log_sigma.h of
//       RMSE_total^2 = 1/(3N) sum over all truth rows of all tracks of |p_hat_k - p_true_k|^2
// One track gives its oracle parameters; several (all the steps of several flights pooled,
// each row weighted equally) give the joint fit that serves as the empirical parameters
// on other flights. The settings (trans, mu0, p0) are fixed to `initial.settings`.
//
// Method: multi-start (tuning/multi_start.h): the candidates are screened by one double
// evaluation each; Levenberg-Marquardt (DENSE_QR on the 3N x 12 Jacobian from
// ceres::Jet<double,12> through the filter) runs from the `starts` best on `threads`
// std::threads (per start: max_iterations, function_tolerance 1e-7, parameter_tolerance
// 1e-8; bounds by Ceres' projected line search with bisection); then a BFGS polish from
// the best start's end (tuning/bfgs_polish.h, polish_max_iterations), which converges where
// LM crawls: the residuals are large, so J^T J is a poor Hessian near the optimum. Before
// and after the polish, perturbation rounds (tuning/perturbation_cloud.h; at most
// perturbation_rounds each): a seeded cloud of perturbation_samples points, every sigma
// times a log-uniform factor up to perturbation_factor (1.5) either way, is evaluated in
// double, and while its best is lower than the current point LM restarts there. Where the
// surface is smooth the first cloud finds nothing lower and costs 64 double passes; where it is
// rough the local solvers stop on ridges that the cloud steps over (docs/design.md, "Evidence:
// tuning and speed"). Opt-in kicks (TuneOptions::kicks, basin hopping: Wales & Doye, J. Phys. Chem.
// A 101, 1997) then jump further: a cloud at kick_factor (10x) around
// the best point, the candidate design around the cloud's best, LM from the best screened
// one and the same descent, kept only when it ends lower. Opt-in final clouds
// (TuneOptions::final_cloud_samples, 256 in `tune`) then check the result against a denser
// cloud at perturbation_factor, restarting LM and the descent at its best while that is
// lower: the 64-point rounds miss lower regions that fill ~1 % of the 1.5x box.
// The reported rmse_after_m is RmseResiduals<double> at the written sigmas: the figure
// `adsbtrack filter --params` reproduces.
//
// With TuneOptions::observation_noise = kTrueColumns (the `oracle-tv` bound) each row's
// true noise replaces r_sigma (tuning/filter_pass.h) and only the six Q sigmas are solved
// (a SubsetManifold holds r_sigma at the start's in LM and in the polish; the candidates
// are deduplicated on Q).
//
// WARNING 1: the RMSE surface has poor local minima (a dominant CV or CJ mode); the
//            multi-start is a heuristic, not a guarantee of the global minimum.
// WARNING 2: throws std::invalid_argument when the pool has no truth row.
#pragma once

#include <vector>

#include "core/track/flight.h"
#include "core/estimation/noise_parameters.h"
#include "tuning/tune_result.h"

namespace adsbtrack {

TuneResult TuneOracle(const std::vector<CartesianTrack>& tracks, const ImmParameters& initial,
                      const TuneOptions& options);

}  // namespace adsbtrack
