#include "tuning/likelihood_fit.h"

#include <ceres/ceres.h>
#include <glog/logging.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <sstream>
#include <string>
#include <utility>

#include "tuning/likelihood_objective.h"
#include "tuning/multi_start.h"
#include "tuning/solver_options.h"
#include "tuning/solver_progress.h"
#include "tuning/rmse_objective.h"

namespace adsbtrack {
namespace {

struct LocalSolve {
  LogSigmaVector u;
  ceres::GradientProblemSolver::Summary summary;
  double time_s = 0.0;
};

LocalSolve SolveFrom(const std::vector<CartesianTrack>& tracks, const ImmSettings& settings,
                     const TuneOptions& options, const LogSigmaVector& start_log_sigma,
                     const std::string& label, bool log_summary = true) {
  const auto begin = std::chrono::steady_clock::now();
  LocalSolve solve;
  solve.u = LogSigmaToBox(start_log_sigma, options.bounds);
  ceres::GradientProblem problem(
      new ceres::AutoDiffFirstOrderFunction<NegativeLogLikelihood, kThetaSize>(
          new NegativeLogLikelihood(&tracks, settings, options.run, options.bounds)));
  SolverProgressLogger logger(label, [](const ceres::IterationSummary& summary) {
    std::ostringstream text;
    text << "nll " << summary.cost;
    return text.str();
  });
  SolverStop stop;
  stop.max_iterations = 4 * options.max_iterations;
  // The NLL is 10^4-10^5 nats on 10^3-10^4 messages: 1e-7 relative is about 0.01 nats,
  // far below what separates two parameter sets (docs/design.md, "Evidence: tuning and speed").
  stop.function_tolerance = 1e-7;
  stop.parameter_tolerance = 1e-10;
  stop.gradient_tolerance = 1e-8;
  ceres::GradientProblemSolver::Options solver =
      LineSearchOptions(ceres::LBFGS, stop, options.progress ? &logger : nullptr);
  solver.max_lbfgs_rank = 20;
  ceres::Solve(solver, problem, solve.u.data(), &solve.summary);
  solve.time_s = SecondsSince(begin);
  if (options.progress && log_summary) {
    LOG(INFO) << "tune [" << label << "] " << solve.summary.iterations.size()
              << " iterations, nll " << solve.summary.initial_cost << " -> "
              << solve.summary.final_cost << ", "
              << ceres::TerminationTypeToString(solve.summary.termination_type) << " ("
              << solve.summary.message << "), " << solve.time_s << " s";
  }
  return solve;
}

}  // namespace

TuneResult FitLikelihood(const std::vector<CartesianTrack>& tracks, const ImmParameters& initial,
                         const TuneOptions& options) {
  const auto begin = std::chrono::steady_clock::now();
  const ImmSettings& settings = initial.settings;
  const NegativeLogLikelihood nll(&tracks, settings, options.run, options.bounds);
  auto evaluate = [&](const NoiseParameters<double>& noise) {
    double cost = 0.0;
    return nll.Evaluate(noise, &cost) ? cost : std::numeric_limits<double>::infinity();
  };

  TuneResult result;
  result.objective = TuneObjective::kLikelihood;
  result.parameters = initial;
  result.tracks = static_cast<int>(tracks.size());
  result.truth_rows = TotalTruthRows(tracks);
  double initial_cost = 0.0;
  nll.Evaluate(initial.noise, &initial_cost, &result.steps);
  if (result.steps == 0) throw std::invalid_argument("FitLikelihood: no track has two samples");
  result.initial_objective = initial_cost;
  if (result.truth_rows > 0) {
    result.rmse_before_m = EvaluatePooledRmse(tracks, settings, options.run, initial.noise);
  }

  const std::vector<StartCandidate> candidates =
      CandidateStarts(initial.noise, options.init, options.bounds);
  std::vector<double> screened(candidates.size());
  for (size_t i = 0; i < candidates.size(); ++i) {
    screened[i] = evaluate(FromLogSigma(candidates[i].log_sigma.data()));
  }
  const std::vector<size_t> selected = SelectStarts(candidates, screened, options.starts);

  const StartCostText nll_text{"nll", "", [](double cost) { return cost; }};
  const std::vector<LocalSolve> solves = SolveStarts<LocalSolve>(
      candidates, selected, screened, options.threads, options.progress, nll_text,
      [&](const StartCandidate& start) {
        return SolveFrom(tracks, settings, options, start.log_sigma, start.label, false);
      });

  size_t best = 0;
  for (size_t s = 0; s < solves.size(); ++s) {
    const ceres::GradientProblemSolver::Summary& summary = solves[s].summary;
    StartReport report;
    report.label = candidates[selected[s]].label;
    report.initial_objective = summary.initial_cost;
    report.final_objective = summary.final_cost;
    report.iterations = static_cast<int>(summary.iterations.size());
    report.termination = std::string(ceres::TerminationTypeToString(summary.termination_type)) +
                         ": " + summary.message;
    report.time_s = solves[s].time_s;
    result.starts.push_back(report);
    result.iterations += report.iterations;
    if (summary.final_cost < solves[best].summary.final_cost) best = s;
  }
  result.best_start = candidates[selected[best]].label;
  result.termination = result.starts[best].termination;
  const LogSigmaVector log_sigma = BoxToLogSigma(solves[best].u, options.bounds);
  result.parameters.noise = FromLogSigma(log_sigma.data());
  result.final_objective = evaluate(result.parameters.noise);
  if (result.truth_rows > 0) {
    result.rmse_after_m =
        EvaluatePooledRmse(tracks, settings, options.run, result.parameters.noise);
  }
  result.time_s = SecondsSince(begin);
  return result;
}

}  // namespace adsbtrack
