// Track-level robustness of RunImm: outliers, gaps, divergence, and the providers.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <thread>

#include "core/noise/adaptive_noise.h"
#include "core/io/estimate_csv.h"
#include "core/track/metrics.h"
#include "core/track/run_imm.h"

namespace adsbtrack {
namespace {

// 1 Hz, 30 m/s, a 3 deg/s turn between 300 s and 360 s; noise 10 m / 0.5 m/s.
CartesianTrack MakeTrack(int steps, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  CartesianTrack track;
  Eigen::Vector3d p(0.0, 0.0, 500.0), v(30.0, 0.0, 0.0);
  for (int k = 0; k < steps; ++k) {
    if (k > 0) {
      const double turn = (k >= 300 && k < 360) ? 3.0 * M_PI / 180.0 : 0.0;
      v = Eigen::Vector3d(std::cos(turn) * v.x() - std::sin(turn) * v.y(),
                          std::sin(turn) * v.x() + std::cos(turn) * v.y(), v.z());
      p += v;
    }
    CartesianSample s;
    s.t_s = k;
    s.has_truth = true;
    s.truth << p, v;
    for (int i = 0; i < 3; ++i) {
      s.obs(i) = p(i) + 10.0 * normal(rng);
      s.obs(i + 3) = v(i) + 0.5 * normal(rng);
    }
    s.has_noise_sigma = true;
    s.noise_sigma_h_m = 10.0;
    s.noise_sigma_v_m = 10.0;
    s.noise_sigma_vel_mps = 0.5;
    track.samples.push_back(s);
  }
  return track;
}

ImmParameters Tuned() {
  ImmParameters p;
  p.noise.sigma_vw.setConstant(0.5);
  p.noise.sigma_jw.setConstant(0.05);
  p.noise.r_sigma << 10, 10, 10, 0.5, 0.5, 0.5;
  return p;
}

FilterRun RunConstant(const CartesianTrack& track, const ImmParameters& p) {
  ConstantNoise provider(p.noise);
  return RunImm(track, p.settings, RunOptions(), &provider);
}

// The one restart rule: first sample, gap (too long, negative or NaN dt, ahead of
// divergence), divergence.
TEST(RestartAt, NamesWhySampleKRestartsTheTrack) {
  CartesianTrack track = MakeTrack(6, 1);
  track.samples[2].t_s = 40.0;  // dt 39 s > gap_s 30 s
  for (size_t k = 3; k < 6; ++k) track.samples[k].t_s = 40.0 + static_cast<double>(k);
  track.samples[4].t_s = 41.0;  // dt -2 s
  track.samples[5].t_s = std::numeric_limits<double>::quiet_NaN();
  const RunOptions options;  // gap_s 30, divergence_steps 5
  EXPECT_EQ(RestartAt(track, 0, 0, options), Restart::kFirst);
  EXPECT_EQ(RestartAt(track, 1, 0, options), Restart::kNone);
  EXPECT_EQ(RestartAt(track, 1, options.divergence_steps - 1, options), Restart::kNone);
  EXPECT_EQ(RestartAt(track, 1, options.divergence_steps, options), Restart::kDivergence);
  EXPECT_EQ(RestartAt(track, 2, options.divergence_steps, options), Restart::kGap);
  EXPECT_EQ(RestartAt(track, 3, 0, options), Restart::kNone);
  EXPECT_EQ(RestartAt(track, 4, 0, options), Restart::kGap);
  EXPECT_EQ(RestartAt(track, 5, 0, options), Restart::kGap);
}

// An estimate CSV of several 1 MB blocks (core/io/estimate_csv.cc): every row once, in
// order, with the same field count, and the last row as a one-row file writes it.
TEST(EstimateCsv, ManyBlocksKeepEveryRowInOrder) {
  const CartesianTrack track = MakeTrack(30000, 4);
  const FilterRun run = RunConstant(track, Tuned());
  std::ostringstream whole;
  WriteEstimateCsv(whole, {{&track, &run, nullptr}}, false);
  const std::string text = whole.str();
  ASSERT_GT(text.size(), size_t{3} << 20);
  std::istringstream lines(text);
  std::string line;
  ASSERT_TRUE(std::getline(lines, line));  // header
  const size_t fields = static_cast<size_t>(std::count(line.begin(), line.end(), ','));
  int rows = 0;
  while (std::getline(lines, line)) {
    ASSERT_EQ(static_cast<size_t>(std::count(line.begin(), line.end(), ',')), fields) << rows;
    ASSERT_EQ(std::stod(line.substr(0, line.find(','))), track.samples[rows].t_s) << rows;
    ++rows;
  }
  EXPECT_EQ(rows, 30000);
  // The last row's text equals that of a one-row file of the same estimate.
  CartesianTrack last;
  last.samples = {track.samples.back()};
  FilterRun last_run;
  last_run.rows = {run.rows.back()};
  std::ostringstream one;
  WriteEstimateCsv(one, {{&last, &last_run, nullptr}}, false);
  const std::string one_text = one.str();
  const std::string last_row = one_text.substr(one_text.find('\n') + 1);
  EXPECT_EQ(text.substr(text.size() - last_row.size()), last_row);
}

// `filter`'s two stages: the estimate CSV written while another thread is still filling the
// runs is the sequential file byte for byte; a filling thread that aborts makes the writer
// throw, not hang.
TEST(EstimateCsv, WrittenBehindAConcurrentFilterIsTheSequentialFile) {
  CartesianTrack first = MakeTrack(5000, 7);
  CartesianTrack second = MakeTrack(3000, 8);
  first.icao24 = "a1b2c3";
  second.icao24 = "d4e5f6";
  const ImmParameters p = Tuned();
  auto run_adaptive = [&p](const CartesianTrack& track, FilterRun* run, RowProgress* progress) {
    AdaptiveObservationNoise provider(p.noise, p.settings);  // with sigma columns
    RunImm(track, p.settings, RunOptions(), &provider, run, progress);
  };
  FilterRun expected[2];
  run_adaptive(first, &expected[0], nullptr);
  run_adaptive(second, &expected[1], nullptr);
  ASSERT_TRUE(expected[0].has_sigmas);
  auto write = [](const std::vector<EstimateTrack>& tracks, bool with_icao24) {
    std::ostringstream out;
    WriteEstimateCsv(out, tracks, with_icao24);
    return out.str();
  };
  const std::string one_track = write({{&first, &expected[0], nullptr}}, false);
  const std::string two_tracks =
      write({{&first, &expected[0], nullptr}, {&second, &expected[1], nullptr}}, true);

  {  // as `filter` runs: RunImm publishing every kPublishEvery rows
    FilterRun run;
    RowProgress progress;
    std::thread filler([&] { run_adaptive(first, &run, &progress); });
    EXPECT_EQ(write({{&first, &run, nullptr, &progress}}, false), one_track);
    filler.join();
  }
  {  // a filler slower than the writer, so every row is read right after it is published
    FilterRun runs[2];
    RowProgress progress[2];
    std::thread filler([&] {
      for (int i = 0; i < 2; ++i) {
        runs[i].has_sigmas = true;
        runs[i].rows.resize(expected[i].rows.size());
        runs[i].sigmas.resize(expected[i].sigmas.size());
        for (size_t k = 0; k < expected[i].rows.size(); ++k) {
          runs[i].rows[k] = expected[i].rows[k];
          runs[i].sigmas[k] = expected[i].sigmas[k];
          if ((k + 1) % 10 == 0) progress[i].Publish(k + 1);
          if (k % 400 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        progress[i].Publish(expected[i].rows.size());
      }
    });
    EXPECT_EQ(write({{&first, &runs[0], nullptr, &progress[0]},
                     {&second, &runs[1], nullptr, &progress[1]}},
                    true),
              two_tracks);
    filler.join();
  }
  {
    FilterRun partial;
    RowProgress aborted;
    std::thread failing([&] {
      run_adaptive(first, &partial, nullptr);
      aborted.Publish(first.samples.size() / 2);
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      aborted.Abort();
    });
    EXPECT_THROW(write({{&first, &partial, nullptr, &aborted}}, false), FilterAborted);
    failing.join();
  }
}

TEST(RunImm, TwoKilometreOutlierMovesTheEstimateLessThanFiftyMetresAndRecovers) {
  const CartesianTrack clean = MakeTrack(600, 1);
  CartesianTrack spoiled = clean;
  spoiled.samples[200].obs(0) += 2000.0;
  spoiled.samples[420].obs(2) += 2000.0;  // and one in altitude, after the turn
  const ImmParameters p = Tuned();
  const FilterRun a = RunConstant(clean, p);
  const FilterRun b = RunConstant(spoiled, p);
  for (int k : {200, 420}) {
    for (int j = k; j < k + 10; ++j) {
      const double shift = (b.rows[j].state.head<3>() - a.rows[j].state.head<3>()).norm();
      EXPECT_LT(shift, 50.0) << "step " << j;
    }
    // Within 5 s the runs agree to a quarter of the 10 m noise sigma (the one message
    // missing from the spoiled run is all that still separates them).
    EXPECT_LT((b.rows[k + 5].state.head<3>() - a.rows[k + 5].state.head<3>()).norm(), 2.5);
  }
  EXPECT_EQ(b.events.gated_messages, 2);
  EXPECT_EQ(b.events.divergence_resets, 0);
  // With the gross-field gate (imm_filter.h step 2c) each spoiled field alone is left out
  // (the horizontal fix, x and y; the altitude) and the rest of its message fused.
  ImmParameters gated_by_field = p;
  gated_by_field.settings.gross_field_gate = true;
  const FilterRun c = RunConstant(spoiled, gated_by_field);
  EXPECT_EQ(c.events.gated_messages, 0);
  EXPECT_EQ(c.events.rejected_position_components, 3);
  EXPECT_EQ(c.events.divergence_resets, 0);
  for (int k : {200, 420}) {
    for (int j = k; j < k + 10; ++j) {
      EXPECT_LT((c.rows[j].state.head<3>() - a.rows[j].state.head<3>()).norm(), 50.0) << j;
    }
  }
}

TEST(RunImm, LongGapReinitialisesInsteadOfPredictingAcross) {
  CartesianTrack track = MakeTrack(600, 2);
  for (size_t k = 250; k < track.samples.size(); ++k) track.samples[k].t_s += 900.0;
  const ImmParameters p = Tuned();
  const FilterRun run = RunConstant(track, p);
  EXPECT_EQ(run.events.reinitialisations, 1);
  EXPECT_TRUE(run.rows[250].reinitialised);
  // After the gap the track is as good as a fresh start: within a few sigma in 10 s.
  for (size_t k = 255; k < 270; ++k) {
    EXPECT_LT((run.rows[k].state.head<3>() - track.samples[k].truth.head<3>()).norm(), 40.0);
  }
  const ErrorMetrics m = ComputeErrorMetrics(track, run);
  EXPECT_LT(m.rmse_total_m, 8.0);
}

TEST(RunImm, PersistentRejectionResetsTheTrack) {
  CartesianTrack track = MakeTrack(400, 3);
  // The aircraft "jumps" 5 km (a position source switch): every later message is gated
  // until the divergence rule restarts the track on the new position.
  for (size_t k = 100; k < track.samples.size(); ++k) {
    track.samples[k].obs(1) += 5000.0;
    track.samples[k].truth(1) += 5000.0;
  }
  const FilterRun run = RunConstant(track, Tuned());
  EXPECT_EQ(run.events.divergence_resets, 1);
  EXPECT_TRUE(run.rows[100 + RunOptions().divergence_steps].reinitialised);
  EXPECT_LT((run.rows[150].state.head<3>() - track.samples[150].truth.head<3>()).norm(), 30.0);
  // With the gross-field gate the fix is left out one message in two and the rest fused:
  // those messages count toward the divergence rule, which restarts the track as early.
  ImmParameters by_field = Tuned();
  by_field.settings.gross_field_gate = true;
  const FilterRun gated = RunConstant(track, by_field);
  EXPECT_GT(gated.events.rejected_position_components, 0);
  EXPECT_EQ(gated.events.divergence_resets, 1);
  EXPECT_TRUE(gated.rows[100 + RunOptions().divergence_steps].reinitialised);
  EXPECT_LT((gated.rows[150].state.head<3>() - track.samples[150].truth.head<3>()).norm(), 30.0);
}

// A bad first fix (5 km off, a position source glitch): the tentative track gates the next
// message and starts again there, instead of holding the bad start for divergence_steps
// messages; a start without a velocity whose second fix lies beyond any aircraft's reach
// starts again the same way.
TEST(RunImm, ABadFirstFixIsNotFollowed) {
  CartesianTrack track = MakeTrack(200, 3);
  track.samples[0].obs(1) += 5000.0;
  const FilterRun run = RunConstant(track, Tuned());
  EXPECT_EQ(run.events.initiation_restarts, 1);
  EXPECT_EQ(run.events.divergence_resets, 0);
  EXPECT_TRUE(run.rows[1].reinitialised);
  for (size_t k = 1; k < 20; ++k) {
    EXPECT_LT((run.rows[k].state.head<3>() - track.samples[k].truth.head<3>()).norm(), 60.0)
        << k;
  }
  CartesianTrack unobserved = MakeTrack(200, 3);
  for (CartesianSample& s : unobserved.samples) s.obs.tail<3>().setConstant(kNaN);
  unobserved.samples[0].obs(1) += 5000.0;
  const FilterRun positions = RunConstant(unobserved, Tuned());
  EXPECT_EQ(positions.events.initiation_restarts, 1);
  EXPECT_TRUE(positions.rows[1].reinitialised);
  const FilterRun clean = RunConstant(MakeTrack(200, 3), Tuned());
  EXPECT_EQ(clean.events.initiation_restarts, 0);
}

// One corrupted velocity message (vx 1,500 m/s) on a track seen every 5 s, under a noise that
// trusts the velocities more than the motion model: the filter takes it. No aircraft flies
// that fast: the track restarts there from the message's own position, with the velocity
// brought within the envelope, and no estimate of the run is beyond the envelope.
TEST(RunImm, AnEstimateFasterThanAnyAircraftRestartsTheTrackAtItsObservation) {
  const CartesianTrack dense = MakeTrack(400, 4);
  CartesianTrack clean;
  for (size_t k = 0; k < dense.samples.size(); k += 5) clean.samples.push_back(dense.samples[k]);
  CartesianTrack corrupted = clean;
  corrupted.samples[40].obs(3) = 1500.0;
  ImmParameters p = Tuned();
  p.noise.sigma_vw.setConstant(60.0);
  p.noise.sigma_jw.setConstant(20.0);
  p.noise.r_sigma << 10, 10, 10, 50, 50, 50;
  const FilterRun steady = RunConstant(clean, p);
  const FilterRun run = RunConstant(corrupted, p);
  EXPECT_EQ(steady.events.physical_limit_resets, 0);
  EXPECT_EQ(run.events.physical_limit_resets, 1);
  const RunOptions options;
  for (size_t k = 0; k < run.rows.size(); ++k) {
    EXPECT_TRUE(EstimateIsPhysical(run.rows[k], options.max_ground_speed_mps, options)) << k;
    EXPECT_EQ(run.rows[k].reinitialised, k == 0 || k == 40) << k;
  }
  EXPECT_EQ(run.rows[40].state.head<3>(), corrupted.samples[40].obs.head<3>());
  EXPECT_DOUBLE_EQ(std::hypot(run.rows[40].state(3), run.rows[40].state(4)),
                   options.max_ground_speed_mps);
  EXPECT_EQ(run.events.reinitialisations, 0);
  EXPECT_EQ(run.events.divergence_resets, 0);
}

// A slow aircraft (30 m/s, seen every 5 s) whose fixes jump 1 km across its track and go on
// from there, the first without a velocity (two sources on one address): a filter that
// follows the positions takes the jump for a velocity of about 340 m/s, inside the 600 m/s of
// any aircraft but ten times what this one has reported. The track's own bound, 2 x 30 +
// 100 m/s, restarts it there, and no estimate of the run is faster.
TEST(RunImm, AnEstimateFasterThanTheAircraftHasReportedRestartsTheTrack) {
  const CartesianTrack dense = MakeTrack(400, 4);
  CartesianTrack clean;
  for (size_t k = 0; k < dense.samples.size(); k += 5) clean.samples.push_back(dense.samples[k]);
  CartesianTrack jumped = clean;
  for (size_t k = 40; k < jumped.samples.size(); ++k) jumped.samples[k].obs(1) += 1000.0;
  jumped.samples[40].obs.tail<3>().setConstant(kNaN);
  ImmParameters p = Tuned();
  p.noise.sigma_vw.setConstant(60.0);
  p.noise.sigma_jw.setConstant(20.0);
  p.noise.r_sigma << 10, 10, 10, 2, 2, 2;
  double max_reported_mps = 0.0;
  for (const CartesianSample& s : jumped.samples) {
    max_reported_mps = std::max(max_reported_mps, s.obs.segment<2>(3).norm());
  }
  const RunOptions options;
  const double limit_mps = 2.0 * max_reported_mps + 100.0;
  EXPECT_NEAR(limit_mps, 2.0 * 30.0 + 100.0, 5.0);
  EXPECT_DOUBLE_EQ(TrackGroundSpeedLimitMps(max_reported_mps, options), limit_mps);
  EXPECT_EQ(RunConstant(clean, p).events.physical_limit_resets, 0);
  const FilterRun run = RunConstant(jumped, p);
  EXPECT_GE(run.events.physical_limit_resets, 1);
  for (size_t k = 0; k < run.rows.size(); ++k) {
    EXPECT_LE(run.rows[k].state.segment<2>(3).norm(), limit_mps) << k;
  }
  // The restart is at an observation of the jumped track, and the track follows it.
  EXPECT_NEAR(run.rows.back().state(1), jumped.samples.back().obs(1), 100.0);
  EXPECT_EQ(TrackGroundSpeedLimitMps(kNaN, options), options.max_ground_speed_mps);
  EXPECT_EQ(TrackGroundSpeedLimitMps(400.0, options), options.max_ground_speed_mps);
}

TEST(RunImm, ConsistentFilterHasNeesNearThree) {
  const CartesianTrack track = MakeTrack(2000, 4);
  const FilterRun run = RunConstant(track, Tuned());
  const ErrorMetrics m = ComputeErrorMetrics(track, run);
  // Position NEES averages 3 for a consistent filter; the turn makes it somewhat larger.
  EXPECT_GT(m.nees_mean, 1.5);
  EXPECT_LT(m.nees_mean, 6.0);
  EXPECT_GT(m.nis_mean, 3.0);
  EXPECT_LT(m.nis_mean, 12.0);
}

TEST(AdaptiveObservationNoise, LearnsAnObservationNoiseTwiceTheAssumedOne) {
  CartesianTrack track = MakeTrack(600, 5);
  std::mt19937_64 rng(9);
  std::normal_distribution<double> normal;
  for (CartesianSample& s : track.samples) {
    for (int i = 0; i < 3; ++i) s.obs(i) = s.truth(i) + 20.0 * normal(rng);  // 20 m, not 10
  }
  ImmParameters p = Tuned();
  AdaptiveObservationNoise provider(p.noise, p.settings);
  const FilterRun run = RunImm(track, p.settings, RunOptions(), &provider);
  EXPECT_TRUE(run.has_sigmas);
  double mean_r = 0.0;
  for (size_t k = 100; k < 300; ++k) mean_r += run.sigmas[k](6) / 200.0;
  EXPECT_NEAR(mean_r, 20.0, 4.0);
}

// Glitches of 250 m (NIS ~ 500: inside the gate, so the filter takes them) every 37 s and a
// 9 deg/s turn: matching on the adapted filter's own residuals ran R up to its 10x clamp
// (100 m) here; on the reference filter's winsorised residuals it stays below 35 m.
TEST(AdaptiveObservationNoise, GlitchesAndATightTurnDoNotRunTheNoiseAway) {
  CartesianTrack track = MakeTrack(600, 12);
  Eigen::Vector3d v = track.samples[0].truth.tail<3>();
  Eigen::Vector3d p = track.samples[0].truth.head<3>();
  std::mt19937_64 rng(13);
  std::normal_distribution<double> normal;
  for (size_t k = 1; k < track.samples.size(); ++k) {
    const double turn = (k >= 250 && k < 290) ? 9.0 * M_PI / 180.0 : 0.0;
    v = Eigen::Vector3d(std::cos(turn) * v.x() - std::sin(turn) * v.y(),
                        std::sin(turn) * v.x() + std::cos(turn) * v.y(), v.z());
    p += v;
    CartesianSample& s = track.samples[k];
    s.truth << p, v;
    for (int i = 0; i < 3; ++i) {
      s.obs(i) = p(i) + 10.0 * normal(rng);
      s.obs(i + 3) = v(i) + 0.5 * normal(rng);
    }
    if (k % 37 == 0) s.obs(0) += 250.0;
  }
  const ImmParameters params = Tuned();
  AdaptiveObservationNoise provider(params.noise, params.settings);
  const FilterRun adaptive = RunImm(track, params.settings, RunOptions(), &provider);
  const FilterRun constant = RunConstant(track, params);
  double largest_r_x_m = 0.0;
  for (const auto& sigmas : adaptive.sigmas) largest_r_x_m = std::max(largest_r_x_m, sigmas(6));
  EXPECT_LT(largest_r_x_m, 35.0);
  const double adaptive_rmse_m = ComputeErrorMetrics(track, adaptive).rmse_total_m;
  const double constant_rmse_m = ComputeErrorMetrics(track, constant).rmse_total_m;
  EXPECT_LT(adaptive_rmse_m, 1.5 * constant_rmse_m);  // 1.29x here; the old loop 4.5x
}

TEST(TrueObservationNoise, UsesThePerMessageSigmas) {
  CartesianTrack track = MakeTrack(50, 6);
  track.samples[10].noise_sigma_h_m = 33.0;
  TrueObservationNoise provider(Tuned().noise);
  const FilterRun run = RunImm(track, Tuned().settings, RunOptions(), &provider);
  EXPECT_DOUBLE_EQ(run.sigmas[10](6), 33.0);
  EXPECT_DOUBLE_EQ(run.sigmas[10](7), 33.0);
  EXPECT_DOUBLE_EQ(run.sigmas[11](6), 10.0);
}

}  // namespace
}  // namespace adsbtrack
