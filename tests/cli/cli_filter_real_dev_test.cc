// `filter` with no parameters on the real recorded tracks of ../shared/real-dev (real
// trajectories as truth, synthetic noise): better than raw ADS-B and than kf6d (the traffic
// library's KalmanFilter6D) on every flight; the live tracker's causal default
// (core/noise/online_track_noise.h) better than kf6d on the mean. Skipped where that development
// set is absent. The figures are printed (docs/design.md quotes them).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/io/json.h"
#include "core/io/load_tracks.h"
#include "core/track/metrics.h"
#include "core/noise/online_track_noise.h"
#include "core/track/run_imm.h"
#include "tests/support/temp_dir_test.h"

namespace {

namespace fs = std::filesystem;

class RealDevDefault : public adsbtrack::testing::TempDirTest {
 protected:
  // Total RMSE of `filter --method=METHOD` (no parameters) on `flight`.
  double FilterRmse(const fs::path& flight, const std::string& method,
                    const std::string& extra = "") {
    const std::string metrics = (dir_ / (method + ".json")).string();
    const std::string command = std::string(ADSBTRACK_BINARY) + " filter --input=" +
                                flight.string() + " --output=" + (dir_ / "est.csv").string() +
                                " --metrics=" + metrics + " --method=" + method + " " + extra +
                                " 2>/dev/null";
    const int status = std::system(command.c_str());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << command;
    return adsbtrack::Json::ParseFile(metrics).Find("rmse_total_m")->number();
  }
};

// The flights of ../shared/real-dev (or of its subfolder `set`, e.g. "sparse"), sorted.
std::vector<fs::path> DevelopmentFlights(const std::string& set = "") {
  const fs::path dev = fs::path(ADSBTRACK_SHARED_DIR) / "real-dev" / set;
  std::vector<fs::path> flights;
  if (fs::is_directory(dev)) {
    for (const auto& entry : fs::directory_iterator(dev)) {
      if (entry.path().extension() == ".csv") flights.push_back(entry.path());
    }
  }
  std::sort(flights.begin(), flights.end());
  return flights;
}

TEST_F(RealDevDefault, BeatsRawAndKf6dOnEveryFlight) {
  const std::vector<fs::path> flights = DevelopmentFlights();
  if (flights.empty()) GTEST_SKIP() << "no ../shared/real-dev flights here";
  double sum_default_m = 0.0, sum_kf6d_m = 0.0;
  for (const fs::path& flight : flights) {
    const double default_m = FilterRmse(flight, "imm");
    const double kf6d_m = FilterRmse(flight, "kf6d");
    const double raw_m = FilterRmse(flight, "raw");
    std::printf("%s: default %.2f m, kf6d %.2f m, raw %.2f m\n", flight.filename().c_str(),
                default_m, kf6d_m, raw_m);
    EXPECT_LT(default_m, kf6d_m) << flight.filename();
    EXPECT_LT(default_m, raw_m) << flight.filename();
    sum_default_m += default_m;
    sum_kf6d_m += kf6d_m;
  }
  EXPECT_LT(sum_default_m, 0.8 * sum_kf6d_m);  // 15.45 against 25.66 m on the mean
}

// The live tracker's causal default (core/noise/online_track_noise.h) against kf6d.
TEST_F(RealDevDefault, TheLiveDefaultBeatsKf6dOnTheMean) {
  const std::vector<fs::path> flights = DevelopmentFlights();
  if (flights.empty()) GTEST_SKIP() << "no ../shared/real-dev flights here";
  double sum_online_m = 0.0, sum_kf6d_m = 0.0;
  for (const fs::path& flight : flights) {
    const adsbtrack::LoadedTracks loaded =
        adsbtrack::LoadTracks(flight.string(), "auto", adsbtrack::LoadOptions());
    ASSERT_EQ(loaded.tracks.size(), 1u) << flight;
    adsbtrack::OnlineTrackNoise provider;
    const adsbtrack::FilterRun run = adsbtrack::RunImm(
        loaded.tracks[0], adsbtrack::ImmSettings(), adsbtrack::RunOptions(), &provider);
    const double online_m = adsbtrack::ComputeErrorMetrics(loaded.tracks[0], run).rmse_total_m;
    const double kf6d_m = FilterRmse(flight, "kf6d");
    std::printf("%s: live default %.2f m, kf6d %.2f m\n", flight.filename().c_str(), online_m,
                kf6d_m);
    sum_online_m += online_m;
    sum_kf6d_m += kf6d_m;
  }
  EXPECT_LT(sum_online_m, 0.8 * sum_kf6d_m);  // 17.61 against 25.66 m on the mean
}

// Sparser than 1 Hz: each flight keeping one data row in ten (10 s between messages). The
// leave-one-out fit finds the noise at the track's own interval (core/noise/track_noise_estimate.h):
// better than raw on every flight (dev07, the closest: 88.11 against 90.55 m).
TEST_F(RealDevDefault, BeatsRawOnEveryFlightWithOneMessageInTen) {
  const std::vector<fs::path> flights = DevelopmentFlights();
  if (flights.empty()) GTEST_SKIP() << "no ../shared/real-dev flights here";
  double sum_default_m = 0.0, sum_raw_m = 0.0;
  for (const fs::path& flight : flights) {
    std::ifstream in(flight);
    std::ofstream out(dir_ / flight.filename());
    std::string line;
    bool header = false;
    long row = 0;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#' || !header) {
        header = header || (!line.empty() && line[0] != '#');
        out << line << '\n';
      } else if (row++ % 10 == 0) {
        out << line << '\n';
      }
    }
    out.close();
    const fs::path sparse = dir_ / flight.filename();
    const double default_m = FilterRmse(sparse, "imm");
    const double raw_m = FilterRmse(sparse, "raw");
    std::printf("%s at 10 s: default %.2f m, raw %.2f m\n", flight.filename().c_str(),
                default_m, raw_m);
    EXPECT_LT(default_m, raw_m) << flight.filename();
    sum_default_m += default_m;
    sum_raw_m += raw_m;
  }
  EXPECT_LT(sum_default_m, 0.8 * sum_raw_m);  // 61.47 against 80.85 m on the mean
}

// `filter --smooth` below the filter on every flight (5.72-20.22 against 8.06-26.58 m).
TEST_F(RealDevDefault, TheSmootherIsBelowTheFilterOnEveryFlight) {
  const std::vector<fs::path> flights = DevelopmentFlights();
  if (flights.empty()) GTEST_SKIP() << "no ../shared/real-dev flights here";
  for (const fs::path& flight : flights) {
    const double filter_m = FilterRmse(flight, "imm");
    const double smooth_m = FilterRmse(flight, "imm", "--smooth");
    std::printf("%s: filter %.2f m, smoother %.2f m\n", flight.filename().c_str(), filter_m,
                smooth_m);
    EXPECT_LT(smooth_m, filter_m) << flight.filename();
  }
}

// The nine real flights at 5-19 s of ../shared/real-dev/sparse: the default below raw on the
// mean (32.43 against 47.63 m) and on seven of the nine (two calibration flights at 5 s are
// not).
TEST_F(RealDevDefault, BeatsRawOnTheMeanOfTheSparseFlights) {
  const std::vector<fs::path> flights = DevelopmentFlights("sparse");
  if (flights.empty()) GTEST_SKIP() << "no ../shared/real-dev/sparse flights here";
  double sum_default_m = 0.0, sum_raw_m = 0.0;
  int better = 0;
  for (const fs::path& flight : flights) {
    const double default_m = FilterRmse(flight, "imm");
    const double raw_m = FilterRmse(flight, "raw");
    std::printf("%s: default %.2f m, raw %.2f m\n", flight.filename().c_str(), default_m, raw_m);
    sum_default_m += default_m;
    sum_raw_m += raw_m;
    better += default_m < raw_m;
  }
  EXPECT_LT(sum_default_m, 0.8 * sum_raw_m);
  EXPECT_GE(better, 7);
}

// The smoother at most the filter on every sparse flight (28.68 against 32.43 m on the mean),
// with its process noise for sparse tracks (SmootherNoise, core/noise/track_noise_estimate.h).
TEST_F(RealDevDefault, TheSmootherIsAtMostTheFilterOnEverySparseFlight) {
  const std::vector<fs::path> flights = DevelopmentFlights("sparse");
  if (flights.empty()) GTEST_SKIP() << "no ../shared/real-dev/sparse flights here";
  for (const fs::path& flight : flights) {
    const double filter_m = FilterRmse(flight, "imm");
    const double smoother_m = FilterRmse(flight, "imm", "--smooth");
    std::printf("%s: filter %.2f m, smoother %.2f m\n", flight.filename().c_str(), filter_m,
                smoother_m);
    EXPECT_LE(smoother_m, filter_m) << flight.filename();
  }
}

}  // namespace
