#include "tuning/oracle.h"

#include <ceres/ceres.h>
#include <glog/logging.h>

#include <chrono>
#include <cstdint>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <sstream>
#include <string>
#include <utility>

#include "tuning/bfgs_polish.h"
#include "tuning/multi_start.h"
#include "tuning/perturbation_cloud.h"
#include "tuning/solver_progress.h"
#include "tuning/rmse_objective.h"

namespace adsbtrack {
namespace {

// Positions of r_sigma in Theta's flat order (core/noise_parameters.h).
std::vector<int> ObservationSigmaIndices() {
  std::vector<int> indices;
  for (int i = kThetaSize - kObsDim; i < kThetaSize; ++i) indices.push_back(i);
  return indices;
}

// With kTrueColumns only Q is solved: the candidates take the base r_sigma and those that
// then repeat an earlier one (the "factor q*1 r*G" starts) are dropped.
std::vector<StartCandidate> QOnlyCandidates(std::vector<StartCandidate> candidates,
                                            const NoiseParameters<double>& base) {
  const LogSigmaVector base_log = ToLogSigma(base);
  std::vector<StartCandidate> kept;
  for (StartCandidate& candidate : candidates) {
    candidate.log_sigma.tail<kObsDim>() = base_log.tail<kObsDim>();
    bool repeated = false;
    for (const StartCandidate& earlier : kept) {
      repeated = repeated || earlier.log_sigma == candidate.log_sigma;
    }
    if (!repeated) kept.push_back(std::move(candidate));
  }
  return kept;
}

struct LocalSolve {
  LogSigmaVector log_sigma;
  ceres::Solver::Summary summary;
  double time_s = 0.0;
};

// One LM solve from `log_sigma`; every track with truth is one residual block.
LocalSolve SolveFrom(const std::vector<CartesianTrack>& tracks, const ImmSettings& settings,
                     const TuneOptions& options, double residual_scale,
                     const LogSigmaVector& start, const std::string& label) {
  const auto begin = std::chrono::steady_clock::now();
  LocalSolve solve;
  solve.log_sigma = start;
  ceres::Problem problem;
  for (const CartesianTrack& track : tracks) {
    if (CountTruthRows(track) == 0) continue;
    problem.AddResidualBlock(NewRmseCostFunction(&track, settings, options.run, residual_scale,
                                                 options.observation_noise),
                             nullptr, solve.log_sigma.data());
  }
  for (int i = 0; i < kThetaSize; ++i) {
    problem.SetParameterLowerBound(solve.log_sigma.data(), i, options.bounds.lower(i));
    problem.SetParameterUpperBound(solve.log_sigma.data(), i, options.bounds.upper(i));
  }
  if (options.observation_noise == ObservationNoiseSource::kTrueColumns) {
    problem.SetManifold(solve.log_sigma.data(),
                        new ceres::SubsetManifold(kThetaSize, ObservationSigmaIndices()));
  }
  ceres::Solver::Options solver;
  solver.minimizer_type = ceres::TRUST_REGION;
  solver.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  solver.linear_solver_type = ceres::DENSE_QR;
  // One evaluation thread: Ceres sums the blocks' costs per thread in a scheduling-dependent
  // order, which would make the solve (and the CI determinism gate) depend on timing.
  solver.num_threads = 1;
  solver.logging_type = ceres::SILENT;
  solver.minimizer_progress_to_stdout = false;
  solver.max_num_iterations = options.max_iterations;
  solver.function_tolerance = 1e-7;
  solver.parameter_tolerance = 1e-8;
  solver.gradient_tolerance = 1e-14;
  // With bounds, Ceres follows every trust-region step with a projected Armijo line search.
  // Its default cubic interpolation asks for the gradient at each trial point, a whole Jet
  // pass: 87 Jacobians for 31 iterations on the benchmark flight. Bisection needs costs
  // only (double passes); the same start took 0.80 instead of 1.36 s and ended lower.
  solver.line_search_interpolation_type = ceres::BISECTION;
  SolverProgressLogger logger(label, [](const ceres::IterationSummary& summary) {
    std::ostringstream text;
    text << "rmse_total " << std::sqrt(2.0 * summary.cost) << " m";
    return text.str();
  });
  if (options.progress) {
    solver.callbacks.push_back(&logger);
  }
  ceres::Solve(solver, &problem, &solve.summary);
  solve.time_s = SecondsSince(begin);
  if (options.progress) {
    LOG(INFO) << "tune [" << label << "] " << solve.summary.iterations.size() << " iterations, "
              << "rmse_total " << std::sqrt(2.0 * solve.summary.initial_cost) << " -> "
              << std::sqrt(2.0 * solve.summary.final_cost) << " m, "
              << ceres::TerminationTypeToString(solve.summary.termination_type) << " ("
              << solve.summary.message << "), " << solve.time_s << " s";
  }
  return solve;
}

std::string Termination(const ceres::Solver::Summary& summary) {
  return std::string(ceres::TerminationTypeToString(summary.termination_type)) + ": " +
         summary.message;
}

StartReport Report(const std::string& label, const LocalSolve& solve) {
  StartReport report;
  report.label = label;
  report.initial_objective = std::sqrt(2.0 * solve.summary.initial_cost);
  report.final_objective = std::sqrt(2.0 * solve.summary.final_cost);
  report.iterations = static_cast<int>(solve.summary.iterations.size());
  report.termination = Termination(solve.summary);
  report.time_s = solve.time_s;
  return report;
}

}  // namespace

TuneResult TuneOracle(const std::vector<CartesianTrack>& tracks, const ImmParameters& initial,
                      const TuneOptions& options) {
  const auto begin = std::chrono::steady_clock::now();
  const int truth_rows = TotalTruthRows(tracks);
  if (truth_rows == 0) throw std::invalid_argument("TuneOracle: no row with truth");
  const double residual_scale = 1.0 / std::sqrt(3.0 * truth_rows);
  const ImmSettings& settings = initial.settings;

  TuneResult result;
  result.objective = TuneObjective::kRmse;
  result.parameters = initial;
  result.tracks = static_cast<int>(tracks.size());
  result.truth_rows = truth_rows;
  const ObservationNoiseSource source = options.observation_noise;
  result.rmse_before_m =
      EvaluatePooledRmse(tracks, settings, options.run, initial.noise, source);
  result.initial_objective = result.rmse_before_m;

  // Screening: one double evaluation per candidate.
  std::vector<StartCandidate> candidates =
      CandidateStarts(initial.noise, options.init, options.bounds);
  if (source == ObservationNoiseSource::kTrueColumns) {
    candidates = QOnlyCandidates(std::move(candidates), initial.noise);
  }
  std::vector<double> screened(candidates.size());
  for (size_t i = 0; i < candidates.size(); ++i) {
    screened[i] = EvaluatePooledRmse(tracks, settings, options.run,
                                     FromLogSigma(candidates[i].log_sigma.data()), source);
  }
  const std::vector<size_t> selected = SelectStarts(candidates, screened, options.starts);

  std::vector<LocalSolve> solves(selected.size());
  RunParallel(static_cast<int>(selected.size()), options.threads, [&](int s) {
    const StartCandidate& start = candidates[selected[static_cast<size_t>(s)]];
    if (options.progress) {
      LOG(INFO) << "tune: start " << s + 1 << "/" << selected.size() << " [" << start.label
                << "], rmse_total " << screened[selected[static_cast<size_t>(s)]] << " m";
    }
    solves[static_cast<size_t>(s)] = SolveFrom(tracks, settings, options, residual_scale,
                                               start.log_sigma, start.label);
  });

  size_t best = 0;
  for (size_t s = 0; s < solves.size(); ++s) {
    result.starts.push_back(Report(candidates[selected[s]].label, solves[s]));
    result.iterations += result.starts.back().iterations;
    if (solves[s].summary.final_cost < solves[best].summary.final_cost) best = s;
  }
  result.best_start = candidates[selected[best]].label;

  LogSigmaVector theta = solves[best].log_sigma;
  double rmse_m = EvaluatePooledRmse(tracks, settings, options.run,
                                     FromLogSigma(theta.data()), source);
  // Perturbation rounds (tuning/perturbation_cloud.h): while the best of a cloud around theta
  // is lower, LM restarts there; at most options.perturbation_rounds per phase, one phase
  // before the polish and one after it. Round r = 1, 2, ... (counted over both phases) draws
  // with seed r.
  int round = 0;
  auto perturb = [&](const char* phase, bool after_polish) {
    for (int r = 0; r < options.perturbation_rounds; ++r) {
      ++round;
      PerturbationCloudOptions cloud;
      cloud.samples = options.perturbation_samples;
      cloud.max_factor = options.perturbation_factor;
      cloud.seed = static_cast<std::uint64_t>(round);
      cloud.threads = options.threads;
      cloud.observation_noise = source;
      if (source == ObservationNoiseSource::kTrueColumns) cloud.held = ObservationSigmaIndices();
      const CloudBest lower = BestOfPerturbationCloud(tracks, settings, options.run,
                                                      options.bounds, theta, cloud);
      if (options.progress) {
        LOG(INFO) << "tune: perturbation round " << round << " (" << phase << "): best of "
                  << cloud.samples << " at x" << cloud.max_factor << " " << lower.rmse_m
                  << " m against " << rmse_m << " m";
      }
      if (!(lower.rmse_m < rmse_m)) return;
      const std::string label = "perturbation " + std::to_string(round);
      const LocalSolve solve =
          SolveFrom(tracks, settings, options, residual_scale, lower.log_sigma, label);
      result.starts.push_back(Report(label, solve));
      result.iterations += result.starts.back().iterations;
      const double solved_m = EvaluatePooledRmse(tracks, settings, options.run,
                                                 FromLogSigma(solve.log_sigma.data()), source);
      const bool solved_lower = solved_m < lower.rmse_m;  // false for NaN
      theta = solved_lower ? solve.log_sigma : lower.log_sigma;
      rmse_m = solved_lower ? solved_m : lower.rmse_m;
      result.best_start = label;
      if (after_polish) result.termination = label + ", LM " + Termination(solve.summary);
    }
  };
  perturb("before the polish", false);

  BfgsPolishOptions polish;
  polish.max_iterations = options.polish_max_iterations;
  polish.threads = options.threads;
  polish.progress = options.progress;
  polish.label = "polish " + result.best_start;
  polish.observation_noise = source;
  if (source == ObservationNoiseSource::kTrueColumns) polish.held = ObservationSigmaIndices();
  const BfgsPolishResult polished = PolishWithBfgs(tracks, settings, options.run,
                                                   residual_scale, options.bounds, theta, polish);
  result.iterations += polished.iterations;
  result.termination = polished.termination;
  const double polished_m = EvaluatePooledRmse(tracks, settings, options.run,
                                               FromLogSigma(polished.log_sigma.data()), source);
  if (polished_m <= rmse_m) {
    theta = polished.log_sigma;
    rmse_m = polished_m;
  }
  perturb("after the polish", true);

  result.parameters.noise = FromLogSigma(theta.data());
  result.rmse_after_m =
      EvaluatePooledRmse(tracks, settings, options.run, result.parameters.noise, source);
  result.final_objective = result.rmse_after_m;
  result.time_s = SecondsSince(begin);
  return result;
}

}  // namespace adsbtrack
