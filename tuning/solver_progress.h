// What the oracle (LM) and the likelihood fit (L-BFGS) share around a Ceres solve: wall
// time, and one progress line per iteration, `tune [LABEL] iteration N: COST, |g| G`, whose
// cost text each solver formats in its own unit (RMSE in metres, negative log-likelihood).
// The iteration lines are verbose (`--v=1`): a default `tune` prints one line per start
// (when it ends, with an ETA for the multi-start: StartsEta), round, kick and cloud instead
// of 500-800 iteration lines.
#pragma once

#include <ceres/iteration_callback.h>
#include <glog/logging.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <mutex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tuning/multi_start.h"

namespace adsbtrack {

inline double SecondsSince(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// The multi-start's progress: Finish() counts one of `total` starts done and returns
// "k/N done, ETA T s", T = (wall time so far / starts done) x starts left (the starts run on
// a pool, so the wall time already reflects the threads). Thread-safe.
class StartsEta {
 public:
  explicit StartsEta(int total) : total_(total), begin_(std::chrono::steady_clock::now()) {}

  std::string Finish() {
    const std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    const double eta_s = SecondsSince(begin_) / done_ * (total_ - done_);
    std::ostringstream text;
    text.setf(std::ios::fixed);
    text.precision(0);
    text << done_ << "/" << total_ << " done, ETA " << eta_s << " s";
    return text.str();
  }

 private:
  std::mutex mutex_;
  int total_;
  int done_ = 0;
  std::chrono::steady_clock::time_point begin_;
};

class SolverProgressLogger : public ceres::IterationCallback {
 public:
  // cost_text(summary) is the cost part of the line, e.g. "rmse_total 3.59 m".
  SolverProgressLogger(std::string label,
                       std::function<std::string(const ceres::IterationSummary&)> cost_text)
      : label_(std::move(label)), cost_text_(std::move(cost_text)) {}

  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    VLOG(1) << "tune [" << label_ << "] iteration " << summary.iteration << ": "
              << cost_text_(summary) << ", |g| " << summary.gradient_max_norm
              << (summary.step_is_successful ? "" : " (step rejected)");
    return ceres::SOLVER_CONTINUE;
  }

 private:
  std::string label_;
  std::function<std::string(const ceres::IterationSummary&)> cost_text_;
};

// The cost part of an RMSE solve's line: its cost is half the sum of squares of a mean,
// 0.5 rmse^2 (the oracle's and the polish's PooledRmseFunction), so "rmse_total R m" with
// R = sqrt(2 cost).
inline std::string RmseCostText(const ceres::IterationSummary& summary) {
  std::ostringstream text;
  text << "rmse_total " << std::sqrt(2.0 * summary.cost) << " m";
  return text.str();
}

// How a multi-start's progress lines write its objective: "nll C" (the likelihood fit),
// "rmse_total R m" (the oracle).
struct StartCostText {
  const char* name;              // "nll", "rmse_total"
  const char* unit;              // after the value: "" or " m"
  double (*reported)(double);    // a Ceres cost as written: the NLL itself, sqrt(2 cost) m
};

// solves[s] = solve_from(candidates[selected[s]]) for every selected start, on `threads`
// threads (RunParallel). With `progress`: VLOG(1) "tune: start s/N [LABEL], NAME SCREENED
// UNIT" before each solve and LOG(INFO) "tune: start s/N [LABEL] NAME A -> B UNIT, I
// iterations, T s (StartsEta)" after it. `Solve` has a Ceres summary (initial_cost,
// final_cost, iterations) and time_s.
template <typename Solve, typename SolveFrom>
std::vector<Solve> SolveStarts(const std::vector<StartCandidate>& candidates,
                               const std::vector<size_t>& selected,
                               const std::vector<double>& screened, int threads, bool progress,
                               const StartCostText& cost, SolveFrom solve_from) {
  std::vector<Solve> solves(selected.size());
  StartsEta eta(static_cast<int>(selected.size()));
  RunParallel(static_cast<int>(selected.size()), threads, [&](int s) {
    const StartCandidate& start = candidates[selected[static_cast<size_t>(s)]];
    if (progress) {
      VLOG(1) << "tune: start " << s + 1 << "/" << selected.size() << " [" << start.label
              << "], " << cost.name << " " << screened[selected[static_cast<size_t>(s)]]
              << cost.unit;
    }
    Solve& solve = solves[static_cast<size_t>(s)];
    solve = solve_from(start);
    if (progress) {
      LOG(INFO) << "tune: start " << s + 1 << "/" << selected.size() << " [" << start.label
                << "] " << cost.name << " " << cost.reported(solve.summary.initial_cost)
                << " -> " << cost.reported(solve.summary.final_cost) << cost.unit << ", "
                << solve.summary.iterations.size() << " iterations, " << solve.time_s
                << " s (" << eta.Finish() << ")";
    }
  });
  return solves;
}

}  // namespace adsbtrack
