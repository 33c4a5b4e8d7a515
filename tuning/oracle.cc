#include "tuning/oracle.h"

#include <ceres/ceres.h>
#include <glog/logging.h>

#include <chrono>
#include <cstdint>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include "tuning/bfgs_polish.h"
#include "tuning/multi_start.h"
#include "tuning/perturbation_cloud.h"
#include "tuning/rmse_dispatch.h"
#include "tuning/solver_options.h"
#include "tuning/solver_progress.h"
#include "tuning/rmse_objective.h"

namespace adsbtrack {
namespace {

// The components of Theta every stage holds constant: with kTrueColumns the positions of
// r_sigma in Theta's flat order (core/estimation/noise_parameters.h), otherwise none.
std::vector<int> HeldSigmas(ObservationNoiseSource source) {
  std::vector<int> indices;
  if (source != ObservationNoiseSource::kTrueColumns) return indices;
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
                     const LogSigmaVector& start, const std::string& label,
                     bool log_summary = true) {
  const auto begin = std::chrono::steady_clock::now();
  LocalSolve solve;
  solve.log_sigma = start;
  ceres::Problem problem;
  for (const CartesianTrack& track : tracks) {
    if (CountTruthRows(track) == 0) continue;
    problem.AddResidualBlock(isa::NewRmseCostFunctionOn(options.isa, &track, settings,
                                                        options.run, residual_scale,
                                                        options.observation_noise),
                             nullptr, solve.log_sigma.data());
  }
  for (int i = 0; i < kThetaSize; ++i) {
    problem.SetParameterLowerBound(solve.log_sigma.data(), i, options.bounds.lower(i));
    problem.SetParameterUpperBound(solve.log_sigma.data(), i, options.bounds.upper(i));
  }
  const std::vector<int> held = HeldSigmas(options.observation_noise);
  if (!held.empty()) {
    problem.SetManifold(solve.log_sigma.data(), new ceres::SubsetManifold(kThetaSize, held));
  }
  SolverProgressLogger logger(label, RmseCostText);
  SolverStop stop;
  stop.max_iterations = options.max_iterations;
  stop.function_tolerance = 1e-7;
  stop.parameter_tolerance = 1e-8;
  stop.gradient_tolerance = 1e-14;
  const ceres::Solver::Options solver =
      LevenbergMarquardtOptions(stop, options.progress ? &logger : nullptr);
  ceres::Solve(solver, &problem, &solve.summary);
  solve.time_s = SecondsSince(begin);
  if (options.progress && log_summary) {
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

// The oracle's stages over one pool: screening, LM solves, the descent (perturbation
// rounds, polish, rounds) and the clouds, recording every LM solve and iteration in the
// TuneResult. Perturbation rounds are numbered over the whole solve (round r draws with
// seed r); kick k's cloud draws with seed kKickSeedBase + k.
class OracleSearch {
 public:
  static constexpr std::uint64_t kKickSeedBase = 1000;
  static constexpr std::uint64_t kFinalSeedBase = 2000;

  OracleSearch(const std::vector<CartesianTrack>& tracks, const ImmSettings& settings,
               const TuneOptions& options, double residual_scale, TuneResult* result)
      : tracks_(tracks), settings_(settings), options_(options),
        residual_scale_(residual_scale), result_(result) {}

  double Rmse(const LogSigmaVector& theta) const {
    return EvaluatePooledRmse(tracks_, settings_, options_.run, FromLogSigma(theta.data()),
                              options_.observation_noise);
  }

  // The candidates of tuning/multi_start.h around `base`, each screened by one double pass
  // (`screened`, in candidate order); `selected` gets the indices of the `count` best.
  std::vector<StartCandidate> Candidates(const NoiseParameters<double>& base,
                                         const std::optional<NoiseParameters<double>>& init,
                                         int count, std::vector<double>* screened,
                                         std::vector<size_t>* selected) const {
    std::vector<StartCandidate> candidates = CandidateStarts(base, init, options_.bounds);
    if (options_.observation_noise == ObservationNoiseSource::kTrueColumns) {
      candidates = QOnlyCandidates(std::move(candidates), base);
    }
    screened->assign(candidates.size(), kNaN);
    for (size_t i = 0; i < candidates.size(); ++i) (*screened)[i] = Rmse(candidates[i].log_sigma);
    *selected = SelectStarts(candidates, *screened, count);
    return candidates;
  }

  LocalSolve Lm(const LogSigmaVector& start, const std::string& label) {
    LocalSolve solve = SolveFrom(tracks_, settings_, options_, residual_scale_, start, label);
    Record(label, solve);
    return solve;
  }

  // From the end of an LM solve: perturbation rounds, the BFGS polish, perturbation rounds.
  // Returns the best point reached and its RMSE; `label` names where it came from.
  std::pair<LogSigmaVector, double> Descend(LogSigmaVector theta, std::string* label) {
    double rmse_m = Rmse(theta);
    Perturb("before the polish", false, &theta, &rmse_m, label);
    BfgsPolishOptions polish;
    polish.max_iterations = options_.polish_max_iterations;
    polish.threads = options_.threads;
    polish.progress = options_.progress;
    polish.label = "polish " + *label;
    polish.observation_noise = options_.observation_noise;
    polish.isa = options_.isa;
    polish.held = HeldSigmas(options_.observation_noise);
    const BfgsPolishResult polished = PolishWithBfgs(tracks_, settings_, options_.run,
                                                     residual_scale_, options_.bounds, theta,
                                                     polish);
    result_->iterations += polished.iterations;
    termination_ = polished.termination;
    const double polished_m = Rmse(polished.log_sigma);
    if (polished_m <= rmse_m) {
      theta = polished.log_sigma;
      rmse_m = polished_m;
    }
    Perturb("after the polish", true, &theta, &rmse_m, label);
    return {theta, rmse_m};
  }

  // A cloud of `samples` points around theta at `factor` (seeded), its best.
  CloudBest Cloud(const LogSigmaVector& theta, double factor, std::uint64_t seed,
                  int samples) const {
    PerturbationCloudOptions cloud;
    cloud.samples = samples;
    cloud.max_factor = factor;
    cloud.seed = seed;
    cloud.threads = options_.threads;
    cloud.observation_noise = options_.observation_noise;
    cloud.held = HeldSigmas(options_.observation_noise);
    return BestOfPerturbationCloud(tracks_, settings_, options_.run, options_.bounds, theta,
                                   cloud);
  }

  // Where LM from a cloud's best point (below the current RMSE) lands: the lower of LM's end
  // and that point, since on a rough surface LM may end higher than it began.
  struct Landing {
    LogSigmaVector theta;
    double rmse_m;
    ceres::Solver::Summary lm;
  };
  Landing LmFromCloud(const CloudBest& lower, const std::string& label) {
    LocalSolve solve = Lm(lower.log_sigma, label);
    const double solved_m = Rmse(solve.log_sigma);
    if (solved_m < lower.rmse_m) {  // false for NaN
      return {solve.log_sigma, solved_m, std::move(solve.summary)};
    }
    return {lower.log_sigma, lower.rmse_m, std::move(solve.summary)};
  }

  // Adds a local solve to the result's record (starts, iterations).
  void Record(const std::string& label, const LocalSolve& solve) {
    result_->starts.push_back(Report(label, solve));
    result_->iterations += result_->starts.back().iterations;
  }

  const std::string& termination() const { return termination_; }

 private:
  // Perturbation rounds (tuning/perturbation_cloud.h): while the best of a cloud around theta
  // is lower, LM restarts there; at most perturbation_rounds.
  void Perturb(const char* phase, bool after_polish, LogSigmaVector* theta, double* rmse_m,
               std::string* label) {
    for (int r = 0; r < options_.perturbation_rounds; ++r) {
      ++round_;
      const CloudBest lower = Cloud(*theta, options_.perturbation_factor,
                                    static_cast<std::uint64_t>(round_),
                                    options_.perturbation_samples);
      if (options_.progress) {
        LOG(INFO) << "tune: perturbation round " << round_ << " (" << phase << "): best of "
                  << options_.perturbation_samples << " at x" << options_.perturbation_factor
                  << " " << lower.rmse_m << " m against " << *rmse_m << " m";
      }
      if (!(lower.rmse_m < *rmse_m)) return;
      *label = "perturbation " + std::to_string(round_);
      const Landing landing = LmFromCloud(lower, *label);
      *theta = landing.theta;
      *rmse_m = landing.rmse_m;
      if (after_polish) termination_ = *label + ", LM " + Termination(landing.lm);
    }
  }

  const std::vector<CartesianTrack>& tracks_;
  const ImmSettings& settings_;
  const TuneOptions& options_;
  double residual_scale_;
  TuneResult* result_;
  int round_ = 0;
  std::string termination_;
};

// The best point of the search so far: where it is, its pooled RMSE (m), the stage that
// reached it and the termination of its last solve.
struct SearchPoint {
  LogSigmaVector theta;
  double rmse_m = kNaN;
  std::string label;
  std::string termination;
};

// Multi-start: screening, then LM from the `starts` best on `threads` threads (the solves
// recorded in start order, so the record does not depend on the threads), then the descent
// from the lowest LM end.
SearchPoint MultiStart(const std::vector<CartesianTrack>& tracks, const ImmParameters& initial,
                       const TuneOptions& options, double residual_scale,
                       OracleSearch* search) {
  const ImmSettings& settings = initial.settings;
  std::vector<double> screened;
  std::vector<size_t> selected;
  const std::vector<StartCandidate> candidates =
      search->Candidates(initial.noise, options.init, options.starts, &screened, &selected);
  const StartCostText rmse_text{"rmse_total", " m",
                                [](double cost) { return std::sqrt(2.0 * cost); }};
  const std::vector<LocalSolve> solves = SolveStarts<LocalSolve>(
      candidates, selected, screened, options.threads, options.progress, rmse_text,
      [&](const StartCandidate& start) {
        return SolveFrom(tracks, settings, options, residual_scale, start.log_sigma,
                         start.label, false);
      });
  size_t best = 0;
  for (size_t s = 0; s < solves.size(); ++s) {
    search->Record(candidates[selected[s]].label, solves[s]);
    if (solves[s].summary.final_cost < solves[best].summary.final_cost) best = s;
  }
  SearchPoint point;
  point.label = candidates[selected[best]].label;
  std::tie(point.theta, point.rmse_m) = search->Descend(solves[best].log_sigma, &point.label);
  point.termination = search->termination();
  return point;
}

// Kicks (basin hopping; opt-in): a cloud at kick_factor around the best point, the
// candidate design of tuning/multi_start.h around the cloud's best, one LM start from the
// best screened candidate and the descent above; kept when it ends lower.
void Kick(const TuneOptions& options, OracleSearch* search, SearchPoint* point) {
  for (int k = 1; k <= options.kicks; ++k) {
    const CloudBest kick = search->Cloud(point->theta, options.kick_factor,
                                         OracleSearch::kKickSeedBase + k,
                                         options.perturbation_samples);
    if (!std::isfinite(kick.rmse_m)) break;
    std::vector<double> kick_screened;
    std::vector<size_t> kick_selected;
    const std::vector<StartCandidate> kick_candidates =
        search->Candidates(FromLogSigma(kick.log_sigma.data()), std::nullopt, 1, &kick_screened,
                           &kick_selected);
    std::string kick_label = "kick " + std::to_string(k) + " " +
                             kick_candidates[kick_selected[0]].label;
    if (options.progress) {
      LOG(INFO) << "tune: kick " << k << ": best of " << options.perturbation_samples << " at x"
                << options.kick_factor << " " << kick.rmse_m << " m; LM from ["
                << kick_label << "] " << kick_screened[kick_selected[0]] << " m";
    }
    const LocalSolve solve =
        search->Lm(kick_candidates[kick_selected[0]].log_sigma, kick_label);
    const auto [kick_theta, kick_rmse_m] = search->Descend(solve.log_sigma, &kick_label);
    if (options.progress) {
      LOG(INFO) << "tune: kick " << k << " ends at " << kick_rmse_m << " m against "
                << point->rmse_m << " m";
    }
    if (kick_rmse_m < point->rmse_m) {
      point->theta = kick_theta;
      point->rmse_m = kick_rmse_m;
      point->label = kick_label;
      point->termination = search->termination();
    }
  }
}

// Final clouds (opt-in): final_cloud_samples points at perturbation_factor around the
// result, seeded kFinalSeedBase + f; from a lower best, LM, then the descent from the
// lower of LM's end and the cloud's point, which is then the result.
void FinalClouds(const TuneOptions& options, OracleSearch* search, SearchPoint* point) {
  for (int f = 1; f <= options.perturbation_rounds && options.final_cloud_samples > 0; ++f) {
    const CloudBest lower = search->Cloud(point->theta, options.perturbation_factor,
                                          OracleSearch::kFinalSeedBase + f,
                                          options.final_cloud_samples);
    if (options.progress) {
      LOG(INFO) << "tune: final cloud " << f << ": best of " << options.final_cloud_samples
                << " at x" << options.perturbation_factor << " " << lower.rmse_m
                << " m against " << point->rmse_m << " m";
    }
    if (!(lower.rmse_m < point->rmse_m)) break;
    std::string final_label = "final cloud " + std::to_string(f);
    std::tie(point->theta, point->rmse_m) =
        search->Descend(search->LmFromCloud(lower, final_label).theta, &final_label);
    point->label = final_label;
    point->termination = search->termination();
  }
}

}  // namespace

TuneResult TuneOracle(const std::vector<CartesianTrack>& tracks, const ImmParameters& initial,
                      const TuneOptions& requested_options) {
  const auto begin = std::chrono::steady_clock::now();
  // kAuto resolved once, so that every residual block of every solve runs the same code.
  TuneOptions options = requested_options;
  options.isa = isa::ResolveRmseIsa(requested_options.isa);
  const int truth_rows = TotalTruthRows(tracks);
  if (truth_rows == 0) throw std::invalid_argument("TuneOracle: no row with truth");
  // Residuals e / sqrt(3 N): the LM cost 1/2 sum r^2 is half the pooled MSE, so
  // sqrt(2 cost) is the pooled RMSE (m).
  const double residual_scale = 1.0 / std::sqrt(3.0 * truth_rows);

  TuneResult result;
  result.objective = TuneObjective::kRmse;
  result.parameters = initial;
  result.tracks = static_cast<int>(tracks.size());
  result.truth_rows = truth_rows;
  result.isa = isa::IsaName(options.isa);
  result.rmse_before_m = EvaluatePooledRmse(tracks, initial.settings, options.run,
                                            initial.noise, options.observation_noise);
  result.initial_objective = result.rmse_before_m;
  OracleSearch search(tracks, initial.settings, options, residual_scale, &result);

  SearchPoint point = MultiStart(tracks, initial, options, residual_scale, &search);
  Kick(options, &search, &point);
  FinalClouds(options, &search, &point);

  result.best_start = point.label;
  result.termination = point.termination;
  result.parameters.noise = FromLogSigma(point.theta.data());
  // Every stage sets rmse_m by EvaluatePooledRmse at theta itself (OracleSearch::Rmse or
  // the cloud's own evaluation), so it is the figure `filter --params` reproduces.
  result.rmse_after_m = point.rmse_m;
  result.final_objective = result.rmse_after_m;
  result.time_s = SecondsSince(begin);
  return result;
}

}  // namespace adsbtrack
