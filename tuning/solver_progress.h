// What the oracle (LM) and the likelihood fit (L-BFGS) share around a Ceres solve: wall
// time, and one progress line per iteration, `tune [LABEL] iteration N: COST, |g| G`, whose
// cost text each solver formats in its own unit (RMSE in metres, negative log-likelihood).
// The iteration lines are verbose (`--v=1`): a default `tune` prints one line per start,
// round, kick and cloud instead of 500-800 iteration lines.
#pragma once

#include <ceres/iteration_callback.h>
#include <glog/logging.h>

#include <chrono>
#include <functional>
#include <string>
#include <utility>

namespace adsbtrack {

inline double SecondsSince(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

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

}  // namespace adsbtrack
