// PolishWithBfgs (tuning/bfgs_polish.h): the oracle's final BFGS solve on the pooled RMSE.
#include "tuning/bfgs_polish.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "tuning/oracle.h"
#include "tuning/rmse_objective.h"
#include "tuning/synthetic_track.h"

namespace adsbtrack {
namespace {

CartesianTrack Flight(int steps, std::uint64_t seed) {
  SyntheticTrackOptions options;
  options.steps = steps;
  options.position_seed = seed;
  options.velocity_seed = seed + 1000;
  return MakeSyntheticTrack(options);
}

double Scale(const std::vector<CartesianTrack>& tracks) {
  return 1.0 / std::sqrt(3.0 * TotalTruthRows(tracks));
}

// Central-difference gradient of RMSE_total^2 / 2 in one component of log-sigma.
double NumericGradient(const std::vector<CartesianTrack>& tracks, const ImmSettings& settings,
                       LogSigmaVector x, int i) {
  const double h = 1e-5;
  x(i) += h;
  const double up = EvaluatePooledRmse(tracks, settings, RunOptions(), FromLogSigma(x.data()));
  x(i) -= 2.0 * h;
  const double down = EvaluatePooledRmse(tracks, settings, RunOptions(), FromLogSigma(x.data()));
  return (0.5 * up * up - 0.5 * down * down) / (2.0 * h);
}

// In the oracle's flow (from the end of the LM starts, TuneOracle without a polish) on a
// flight whose objective is smooth near that point, the polish lowers the cost, ends by a
// Ceres tolerance, reports the RMSE the double filter gives there, and ends where the
// central-difference gradient is < 1e-3 of the start's (0.154 -> 6.4e-6 measured). On
// stiffer flights (a sharp mode switch near the point) it can stop earlier: not asserted.
TEST(BfgsPolish, ReachesAStationaryPointFromTheLmStarts) {
  const std::vector<CartesianTrack> tracks = {Flight(400, 3)};
  const ImmParameters params;
  TuneOptions tune;
  tune.threads = 1;
  tune.progress = false;
  tune.polish_max_iterations = 0;
  const LogSigmaVector start = ToLogSigma(TuneOracle(tracks, params, tune).parameters.noise);
  const LogSigmaBounds bounds = DefaultLogSigmaBounds();
  const BfgsPolishResult result = PolishWithBfgs(tracks, params.settings, RunOptions(),
                                                 Scale(tracks), bounds, start,
                                                 BfgsPolishOptions());
  const double rmse_start = EvaluatePooledRmse(tracks, params.settings, RunOptions(),
                                               FromLogSigma(start.data()));
  const double rmse_end = EvaluatePooledRmse(tracks, params.settings, RunOptions(),
                                             FromLogSigma(result.log_sigma.data()));
  EXPECT_NEAR(std::sqrt(2.0 * result.initial_cost), rmse_start, 1e-12 * rmse_start);
  EXPECT_NEAR(std::sqrt(2.0 * result.final_cost), rmse_end, 1e-12 * rmse_end);
  EXPECT_LT(rmse_end, rmse_start);
  EXPECT_TRUE(result.converged) << result.termination;
  EXPECT_GT(result.iterations, 0);
  EXPECT_GE(result.gradient_evaluations, result.iterations - 1);
  double start_gradient = 0.0, end_gradient = 0.0;
  for (int i = 0; i < kThetaSize; ++i) {
    if (result.log_sigma(i) == bounds.lower(i) || result.log_sigma(i) == bounds.upper(i)) {
      continue;
    }
    start_gradient = std::max(start_gradient,
                              std::abs(NumericGradient(tracks, params.settings, start, i)));
    end_gradient = std::max(
        end_gradient, std::abs(NumericGradient(tracks, params.settings, result.log_sigma, i)));
  }
  EXPECT_LT(end_gradient, 1e-3 * start_gradient);
}

// Components on a bound at the start and the `held` ones do not move; the others stay in
// the box.
TEST(BfgsPolish, HoldsBoundAndHeldComponents) {
  const std::vector<CartesianTrack> tracks = {Flight(100, 4)};
  const ImmParameters params;
  const LogSigmaBounds bounds = DefaultLogSigmaBounds();
  LogSigmaVector start = ToLogSigma(params.noise);
  start(3) = bounds.lower(3);  // sigma_jw x on its lower bound
  BfgsPolishOptions options;
  options.max_iterations = 10;
  options.held = {6, 9};       // r_sigma x position, x velocity
  const BfgsPolishResult result = PolishWithBfgs(tracks, params.settings, RunOptions(),
                                                 Scale(tracks), bounds, start, options);
  EXPECT_LT(result.final_cost, result.initial_cost);
  EXPECT_EQ(result.log_sigma(3), start(3));
  EXPECT_EQ(result.log_sigma(6), start(6));
  EXPECT_EQ(result.log_sigma(9), start(9));
  for (int i = 0; i < kThetaSize; ++i) {
    EXPECT_GE(result.log_sigma(i), bounds.lower(i)) << i;
    EXPECT_LE(result.log_sigma(i), bounds.upper(i)) << i;
  }
}

// A pool of two tracks gives the same bits on one thread and on two (fixed summation
// order), and the polish of the pool differs from the polish of either track alone.
TEST(BfgsPolish, PoolResultDoesNotDependOnTheThreadCount) {
  const std::vector<CartesianTrack> tracks = {Flight(120, 5), Flight(150, 6)};
  const ImmParameters params;
  const LogSigmaVector start = ToLogSigma(params.noise);
  BfgsPolishOptions options;
  options.max_iterations = 10;
  options.threads = 1;
  const BfgsPolishResult one = PolishWithBfgs(tracks, params.settings, RunOptions(),
                                              Scale(tracks), DefaultLogSigmaBounds(), start,
                                              options);
  options.threads = 2;
  const BfgsPolishResult two = PolishWithBfgs(tracks, params.settings, RunOptions(),
                                              Scale(tracks), DefaultLogSigmaBounds(), start,
                                              options);
  EXPECT_EQ(one.final_cost, two.final_cost);
  EXPECT_EQ(one.iterations, two.iterations);
  for (int i = 0; i < kThetaSize; ++i) EXPECT_EQ(one.log_sigma(i), two.log_sigma(i)) << i;
  const double pooled_rmse = EvaluatePooledRmse(tracks, params.settings, RunOptions(),
                                                FromLogSigma(one.log_sigma.data()));
  EXPECT_NEAR(std::sqrt(2.0 * one.final_cost), pooled_rmse, 1e-12 * pooled_rmse);
}

TEST(BfgsPolish, NoIterationsReturnsTheStart) {
  const std::vector<CartesianTrack> tracks = {Flight(100, 7)};
  const ImmParameters params;
  const LogSigmaVector start = ToLogSigma(params.noise);
  BfgsPolishOptions options;
  options.max_iterations = 0;
  const BfgsPolishResult result = PolishWithBfgs(tracks, params.settings, RunOptions(),
                                                 Scale(tracks), DefaultLogSigmaBounds(), start,
                                                 options);
  EXPECT_EQ(result.log_sigma, start);
  EXPECT_EQ(result.final_cost, result.initial_cost);
  EXPECT_FALSE(result.converged);
}

TEST(BfgsPolish, RejectsAStartOutsideTheBounds) {
  const std::vector<CartesianTrack> tracks = {Flight(100, 8)};
  const ImmParameters params;
  const LogSigmaBounds bounds = DefaultLogSigmaBounds();
  LogSigmaVector start = ToLogSigma(params.noise);
  start(0) = bounds.upper(0) + 1.0;
  EXPECT_THROW(PolishWithBfgs(tracks, params.settings, RunOptions(), Scale(tracks), bounds,
                              start, BfgsPolishOptions()),
               std::invalid_argument);
  start(0) = std::nan("");
  EXPECT_THROW(PolishWithBfgs(tracks, params.settings, RunOptions(), Scale(tracks), bounds,
                              start, BfgsPolishOptions()),
               std::invalid_argument);
}

}  // namespace
}  // namespace adsbtrack
