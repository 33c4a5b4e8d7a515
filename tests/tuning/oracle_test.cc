// The oracle and the joint fit, judged by independent runs of RunImm + ComputeErrorMetrics.
#include "tuning/oracle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "core/noise/adaptive_noise.h"
#include "core/io/load_tracks.h"
#include "core/track/metrics.h"
#include "core/track/run_imm.h"
#include "tuning/synthetic_track.h"

namespace adsbtrack {
namespace {

constexpr std::uint64_t kCloudSeed = 20240611;

// RMSE_total over the pool by the filter path `adsbtrack filter` uses.
double FilterRmse(const std::vector<CartesianTrack>& tracks, const ImmParameters& params) {
  double sum_squared = 0.0;
  int n = 0;
  for (const CartesianTrack& track : tracks) {
    ConstantNoise provider(params.noise);
    const ErrorMetrics m =
        ComputeErrorMetrics(track, RunImm(track, params.settings, RunOptions(), &provider));
    sum_squared += 3.0 * m.n * m.rmse_total_m * m.rmse_total_m;
    n += m.n;
  }
  return std::sqrt(sum_squared / (3.0 * n));
}

CartesianTrack Flight(int steps, double sigma_pos_m, double turn_rate_dps, std::uint64_t seed) {
  SyntheticTrackOptions options;
  options.steps = steps;
  options.sigma_pos_m.setConstant(sigma_pos_m);
  options.turn_rate_dps = turn_rate_dps;
  options.position_seed = seed;
  options.velocity_seed = seed + 1000;
  return MakeSyntheticTrack(options);
}

TuneOptions QuietOptions() {
  TuneOptions options;
  options.progress = false;
  return options;
}

// Every sigma of `oracle` times exp(u), u ~ U(-log 1.5, log 1.5), 40 times (seeded): no
// perturbed set may filter `tracks` to a lower RMSE than the oracle's (`rmse_m`).
void ExpectNotBeatenByPerturbationCloud(const std::vector<CartesianTrack>& tracks,
                                        const ImmParameters& oracle, double rmse_m) {
  std::mt19937_64 rng(kCloudSeed);
  std::uniform_real_distribution<double> log_factor(-std::log(1.5), std::log(1.5));
  for (int trial = 0; trial < 40; ++trial) {
    ImmParameters perturbed = oracle;
    Eigen::Matrix<double, kThetaSize, 1> flat = perturbed.noise.Flat();
    for (int i = 0; i < kThetaSize; ++i) flat(i) *= std::exp(log_factor(rng));
    perturbed.noise = NoiseParameters<double>::FromFlat(flat);
    EXPECT_GE(FilterRmse(tracks, perturbed), rmse_m * (1.0 - 1e-9)) << "trial " << trial;
  }
}

// `tune --input=data/<file>` as the command loads and tunes it (defaults), judged by the
// filter path: the reported RMSE is the filter's, below `bound_m`, and not beaten by the cloud.
void ExpectCommittedFlightOracle(const std::string& file, double bound_m) {
  const std::string path = std::string(ADSBTRACK_SOURCE_DIR) + "/data/" + file;
  const std::vector<CartesianTrack> tracks = LoadTracks(path, "auto", LoadOptions()).tracks;
  ASSERT_EQ(tracks.size(), 1u);
  const TuneResult oracle = TuneOracle(tracks, ImmParameters(), QuietOptions());
  const double oracle_rmse = FilterRmse(tracks, oracle.parameters);
  EXPECT_NEAR(oracle.rmse_after_m, oracle_rmse, 1e-9 * oracle_rmse);
  EXPECT_LT(oracle_rmse, bound_m);
  ExpectNotBeatenByPerturbationCloud(tracks, oracle.parameters, oracle_rmse);
}

TEST(Oracle, IsNotBeatenByAPerturbationCloud) {
  const std::vector<CartesianTrack> tracks = {Flight(500, 20.0, 3.0, 11)};
  const TuneResult oracle = TuneOracle(tracks, ImmParameters(), QuietOptions());
  const double oracle_rmse = FilterRmse(tracks, oracle.parameters);
  EXPECT_NEAR(oracle.rmse_after_m, oracle_rmse, 1e-9 * oracle_rmse);
  EXPECT_LT(oracle_rmse, FilterRmse(tracks, ImmParameters()));
  ExpectNotBeatenByPerturbationCloud(tracks, oracle.parameters, oracle_rmse);
}

// Issue #4's acceptance check on the committed dataset's test flight, as `tune
// --input=data/uav10/flight10.csv` loads and tunes it (defaults), judged by the filter path.
// Measured: oracle 3.59288 m, best of the 40 perturbed sets 3.6082 m.
TEST(Oracle, CommittedTestFlightIsNotBeatenByAPerturbationCloud) {
  ExpectCommittedFlightOracle("uav10/flight10.csv", 3.7);  // bench's empirical: 3.88 m
}

// A flight whose RMSE surface is rough (uav10-harsh flight07: gated outliers, dropped and
// jittered messages): last-bit differences pick other basins. This fit (the portable Jet
// passes) ends at 4.418 m, `tune --input=data/uav10-harsh/flight07.csv` (x86-64-v4 passes) at
// 4.329 m; with the perturbation rounds (tuning/perturbation_cloud.h) in the fit, this cloud
// does not beat it.
TEST(Oracle, RoughSurfaceFlightIsNotBeatenByAPerturbationCloud) {
  ExpectCommittedFlightOracle("uav10-harsh/flight07.csv", 4.50);
}

TEST(Oracle, ReportsTheSolverRecord) {
  const std::vector<CartesianTrack> tracks = {Flight(300, 15.0, 3.0, 5)};
  TuneOptions options = QuietOptions();
  options.starts = 2;
  const TuneResult result = TuneOracle(tracks, ImmParameters(), options);
  // The two LM starts, then one record per perturbation round that restarted LM.
  ASSERT_GE(result.starts.size(), 2u);
  for (size_t s = 2; s < result.starts.size(); ++s) {
    EXPECT_EQ(result.starts[s].label.rfind("perturbation ", 0), 0u) << result.starts[s].label;
  }
  EXPECT_GT(result.iterations, 0);
  EXPECT_GT(result.time_s, 0.0);
  EXPECT_FALSE(result.termination.empty());
  EXPECT_LE(result.rmse_after_m, result.rmse_before_m);
  for (const StartReport& start : result.starts) {
    EXPECT_GE(start.final_objective, result.rmse_after_m * (1.0 - 1e-9)) << start.label;
  }
  const Json json = TuneResultToJson(result);
  ASSERT_NE(json.Find("rmse_total_m"), nullptr);
  EXPECT_DOUBLE_EQ(json.Find("rmse_total_m")->number(), result.rmse_after_m);
}

// Kicks (opt-in basin hopping) are kept only when they end lower: with the same seeds, N + 1
// kicks repeat the N and add one, so the result can only go down as kicks are added. On
// this flight the second kick ends higher (3.604 against 3.567 m), so keeping it
// unconditionally fails here.
TEST(Oracle, KicksKeepOnlyLowerBasins) {
  const std::vector<CartesianTrack> tracks = {Flight(150, 15.0, 3.0, 11)};
  TuneOptions options = QuietOptions();
  options.starts = 1;
  options.max_iterations = 10;
  options.polish_max_iterations = 5;
  options.perturbation_rounds = 1;
  double previous_m = std::numeric_limits<double>::infinity();
  for (int kicks = 0; kicks <= 2; ++kicks) {
    options.kicks = kicks;
    const TuneResult result = TuneOracle(tracks, ImmParameters(), options);
    EXPECT_LE(result.rmse_after_m, previous_m) << kicks << " kicks";
    EXPECT_NEAR(result.rmse_after_m, FilterRmse(tracks, result.parameters),
                1e-9 * result.rmse_after_m);
    int kick_solves = 0;
    for (const StartReport& start : result.starts) {
      kick_solves += start.label.rfind("kick ", 0) == 0;
    }
    EXPECT_EQ(kick_solves, kicks);
    previous_m = result.rmse_after_m;
  }
}

// Final clouds (opt-in; `tune` draws 256 points) restart LM and the descent where a denser
// cloud around the result is lower. A crippled design (one LM start of 3 iterations, a
// one-iteration polish, one-point rounds) ends far from a minimum; a 64-point final cloud
// must then take it lower, record its LM solve, and report the RMSE the filter gives.
TEST(Oracle, FinalCloudsRestartTheDescentWhereTheyAreLower) {
  const std::vector<CartesianTrack> tracks = {Flight(150, 15.0, 3.0, 11)};
  TuneOptions options = QuietOptions();
  options.starts = 1;
  options.max_iterations = 3;
  options.polish_max_iterations = 1;
  options.perturbation_rounds = 1;
  options.perturbation_samples = 1;
  const TuneResult without = TuneOracle(tracks, ImmParameters(), options);
  options.final_cloud_samples = 64;
  const TuneResult with = TuneOracle(tracks, ImmParameters(), options);
  EXPECT_LT(with.rmse_after_m, without.rmse_after_m * (1.0 - 1e-6));
  EXPECT_NEAR(with.rmse_after_m, FilterRmse(tracks, with.parameters), 1e-9 * with.rmse_after_m);
  int final_solves = 0;
  for (const StartReport& start : with.starts) {
    final_solves += start.label.rfind("final cloud ", 0) == 0;
  }
  EXPECT_EQ(final_solves, 1);  // at most perturbation_rounds final clouds
  EXPECT_EQ(with.best_start.rfind("final cloud 1", 0), 0u) << with.best_start;
  for (const StartReport& start : without.starts) {
    EXPECT_NE(start.label.rfind("final cloud ", 0), 0u) << start.label;
  }
}

// Margin: the joint fit's mean RMSE over its training flights may exceed the mean of the
// flights' own oracles by at most 15 % (these three flights differ threefold in
// observation noise, 10 / 20 / 30 m, so no single Theta suits all: measured 11 %); and it minimises the pooled RMSE, so no single
// flight's oracle does better on the pool.
TEST(JointFit, IsCloseToTheIndividualOraclesOnItsTrainingFlights) {
  const std::vector<CartesianTrack> flights = {Flight(400, 10.0, 2.0, 21),
                                               Flight(400, 20.0, 3.0, 22),
                                               Flight(400, 30.0, 4.0, 23)};
  const TuneResult joint = TuneOracle(flights, ImmParameters(), QuietOptions());
  EXPECT_NEAR(joint.rmse_after_m, FilterRmse(flights, joint.parameters),
              1e-9 * joint.rmse_after_m);
  double oracle_mean = 0.0, joint_mean = 0.0;
  for (const CartesianTrack& flight : flights) {
    const std::vector<CartesianTrack> one = {flight};
    const TuneResult oracle = TuneOracle(one, ImmParameters(), QuietOptions());
    oracle_mean += FilterRmse(one, oracle.parameters) / 3.0;
    joint_mean += FilterRmse(one, joint.parameters) / 3.0;
    EXPECT_GE(FilterRmse(flights, oracle.parameters), joint.rmse_after_m * (1.0 - 1e-9));
  }
  EXPECT_LE(joint_mean, 1.15 * oracle_mean);
  EXPECT_GE(joint_mean, oracle_mean * (1.0 - 1e-3));
}

// The `oracle-tv` fit (kTrueColumns), under noise that grows sixfold along the flight: only
// Q moves, it improves on its start, and its RMSE is what RunImm with
// TrueObservationNoise gives. (It is not asserted to beat the constant oracle: here it does
// not, 6.65 against 6.04 m with 400 steps and the default design. The RMSE-optimal R also
// absorbs the models' mismatch with the turns, so the true R is not the best one.)
TEST(OracleTv, FitsOnlyQGivenTheTrueNoise) {
  SyntheticTrackOptions track_options;
  track_options.steps = 300;
  track_options.sigma_pos_m << 8.0, 8.0, 10.0;
  track_options.sigma_vel_mps.setConstant(0.5);
  track_options.noise_scale_last = 6.0;
  track_options.position_seed = 31;
  track_options.velocity_seed = 32;
  const std::vector<CartesianTrack> tracks = {MakeSyntheticTrack(track_options)};
  TuneOptions options = QuietOptions();
  options.starts = 1;
  options.max_iterations = 15;
  options.polish_max_iterations = 15;
  const TuneResult oracle = TuneOracle(tracks, ImmParameters(), options);
  options.observation_noise = ObservationNoiseSource::kTrueColumns;
  const TuneResult tv = TuneOracle(tracks, oracle.parameters, options);

  for (int i = 0; i < kObsDim; ++i) {  // held constant (up to the log round trip)
    EXPECT_NEAR(tv.parameters.noise.r_sigma(i), oracle.parameters.noise.r_sigma(i),
                1e-12 * oracle.parameters.noise.r_sigma(i));
  }
  auto true_noise_rmse = [&](const ImmParameters& params) {
    TrueObservationNoise provider(params.noise);
    return ComputeErrorMetrics(tracks[0],
                               RunImm(tracks[0], params.settings, RunOptions(), &provider))
        .rmse_total_m;
  };
  const double tv_rmse = true_noise_rmse(tv.parameters);
  EXPECT_NEAR(tv.rmse_after_m, tv_rmse, 1e-9 * tv_rmse);
  EXPECT_LT(tv_rmse, true_noise_rmse(oracle.parameters));
  EXPECT_NE(tv.parameters.noise.sigma_vw, oracle.parameters.noise.sigma_vw);
}

TEST(Oracle, RejectsAPoolWithoutTruth) {
  CartesianTrack track = Flight(50, 10.0, 3.0, 1);
  for (CartesianSample& sample : track.samples) sample.has_truth = false;
  EXPECT_THROW(TuneOracle({track}, ImmParameters(), QuietOptions()), std::invalid_argument);
}

}  // namespace
}  // namespace adsbtrack
