// `adsbtrack plot` and WriteAllFigures on a hand-made results directory: an ~800 s
// fixed-wing flight with turns and climbs, raw ADS-B noise growing with the distance to
// the ground station (10-40 m horizontally), filters a few metres off with correlated
// errors that grow in the turns, and an RNN estimate carrying its 12 sigmas.
// Set ADSBTRACK_PLOT_FIXTURE_DIR to keep the fixture and its figures for inspection.
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "core/util/errors.h"
#include "core/io/json.h"
#include "plots/results_figures.h"
#include "tests/support/text_file.h"

namespace adsbtrack {
namespace plots {
namespace {

namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;

struct Truth {
  std::vector<double> t_s, x_m, y_m, z_m, turn_rate_rad_s, sigma_h_m, sigma_v_m, sigma_vel_mps;
};

// Heading-rate and climb schedule of a surveillance-like mission at 25 m/s.
Truth MakeTruth() {
  struct Leg {
    double duration_s, turn_deg_s, climb_mps;
  };
  const Leg legs[] = {{110, 0, 0},   {30, 3, 0},    {140, 0, 1.5}, {90, -2, 0},
                      {120, 0, -1},  {45, 4, 0},    {60, 0, 0},    {60, -3, 2},
                      {145, 0, -0.5}};
  Truth truth;
  double x = -3500.0, y = -1800.0, z = 320.0, heading = 70.0 * kPi / 180.0;  // from north
  double t = 0.0;
  const double speed_mps = 25.0;
  for (const Leg& leg : legs) {
    for (int k = 0; k < static_cast<int>(leg.duration_s); ++k) {
      truth.t_s.push_back(t);
      truth.x_m.push_back(x);
      truth.y_m.push_back(y);
      truth.z_m.push_back(z);
      truth.turn_rate_rad_s.push_back(leg.turn_deg_s * kPi / 180.0);
      const double distance_m = std::hypot(x, y, z);
      const double sigma_h = 10.0 + 30.0 * std::min(1.0, distance_m / 6000.0);
      truth.sigma_h_m.push_back(sigma_h);
      truth.sigma_v_m.push_back(0.6 * sigma_h);
      truth.sigma_vel_mps.push_back(0.5 + 0.04 * sigma_h);
      heading += leg.turn_deg_s * kPi / 180.0;
      x += speed_mps * std::sin(heading);
      y += speed_mps * std::cos(heading);
      z += leg.climb_mps;
      t += 1.0;
    }
  }
  return truth;
}

struct Estimate {
  std::vector<double> x_m, y_m, z_m;
};

struct Metrics {
  double rmse_x_m, rmse_y_m, rmse_z_m, rmse_total_m, rmse_3d_m, mae_3d_m;
  size_t n;
};

Metrics ComputeMetrics(const Truth& truth, const Estimate& e) {
  double sx = 0, sy = 0, sz = 0, mae = 0;
  const size_t n = truth.t_s.size();
  for (size_t i = 0; i < n; ++i) {
    const double dx = e.x_m[i] - truth.x_m[i], dy = e.y_m[i] - truth.y_m[i],
                 dz = e.z_m[i] - truth.z_m[i];
    sx += dx * dx;
    sy += dy * dy;
    sz += dz * dz;
    mae += std::sqrt(dx * dx + dy * dy + dz * dz);
  }
  const double nd = static_cast<double>(n);
  return {std::sqrt(sx / nd), std::sqrt(sy / nd), std::sqrt(sz / nd),
          std::sqrt((sx + sy + sz) / (3.0 * nd)), std::sqrt((sx + sy + sz) / nd), mae / nd, n};
}

// Raw: white noise of the true sigma. Filters: AR(1) errors of `scale` times a fraction
// of the true sigma, larger in turns.
Estimate MakeEstimate(const Truth& truth, double scale, uint64_t seed, bool white) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  Estimate e;
  double ex = 0, ey = 0, ez = 0;
  const double a = 0.93;
  const double b = std::sqrt(1.0 - a * a);
  for (size_t i = 0; i < truth.t_s.size(); ++i) {
    const double h = truth.sigma_h_m[i], v = truth.sigma_v_m[i];
    if (white) {
      ex = h * normal(rng);
      ey = h * normal(rng);
      ez = v * normal(rng);
    } else {
      const double turn = 1.0 + 40.0 * std::fabs(truth.turn_rate_rad_s[i]);
      ex = a * ex + b * scale * 0.12 * h * turn * normal(rng);
      ey = a * ey + b * scale * 0.12 * h * turn * normal(rng);
      ez = a * ez + b * scale * 0.12 * v * normal(rng);
    }
    e.x_m.push_back(truth.x_m[i] + ex);
    e.y_m.push_back(truth.y_m[i] + ey);
    e.z_m.push_back(truth.z_m[i] + ez);
  }
  return e;
}

std::string Number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.4f", value);
  return buffer;
}

void WriteEstimateCsv(const fs::path& path, const Truth& truth, const Estimate& e, bool sigmas,
                      bool with_truth) {
  std::ofstream out(path);
  out << "t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,lon_deg,lat_deg,alt_m,mu_cv,mu_cj";
  if (sigmas) {
    out << ",sigma_vw_x,sigma_vw_y,sigma_vw_z,sigma_jw_x,sigma_jw_y,sigma_jw_z,r_sigma_x_m,"
           "r_sigma_y_m,r_sigma_z_m,r_sigma_vx_mps,r_sigma_vy_mps,r_sigma_vz_mps";
  }
  if (with_truth) {
    out << ",true_x_m,true_y_m,true_z_m,noise_sigma_h_m,noise_sigma_v_m,noise_sigma_vel_mps";
  }
  out << "\n";
  std::mt19937_64 rng(99);
  std::normal_distribution<double> normal(0.0, 1.0);
  double lag_h = truth.sigma_h_m.front(), lag_v = truth.sigma_v_m.front();
  double lag_turn = 0.0;
  for (size_t i = 0; i < truth.t_s.size(); ++i) {
    const size_t j = i + 1 < truth.t_s.size() ? i + 1 : i;
    const size_t k = i > 0 ? i - 1 : i;
    const double dt = truth.t_s[j] - truth.t_s[k];
    const double vx = (e.x_m[j] - e.x_m[k]) / dt, vy = (e.y_m[j] - e.y_m[k]) / dt,
                 vz = (e.z_m[j] - e.z_m[k]) / dt;
    const double mu_cj = std::min(0.95, 0.1 + 8.0 * std::fabs(truth.turn_rate_rad_s[i]));
    out << truth.t_s[i] << "," << Number(e.x_m[i]) << "," << Number(e.y_m[i]) << ","
        << Number(e.z_m[i]) << "," << Number(vx) << "," << Number(vy) << "," << Number(vz)
        << ",,," << Number(e.z_m[i]) << "," << Number(1.0 - mu_cj) << "," << Number(mu_cj);
    if (sigmas) {
      // The RNN tracks the true noise with a lag, and raises Q in the turns; the first
      // window (3 steps) is left empty as the empirical parameters are in force.
      lag_h += 0.08 * (truth.sigma_h_m[i] - lag_h) + 0.4 * normal(rng);
      lag_v += 0.08 * (truth.sigma_v_m[i] - lag_v) + 0.3 * normal(rng);
      lag_turn += 0.2 * (std::fabs(truth.turn_rate_rad_s[i]) - lag_turn);
      const double vw = 0.4 * (1.0 + 25.0 * lag_turn);
      const double jw = 2e-3 * (1.0 + 60.0 * lag_turn);
      if (i < 3) {
        out << ",,,,,,,,,,,,";
      } else {
        out << "," << Number(vw) << "," << Number(1.1 * vw) << "," << Number(0.3 * vw) << ","
            << jw << "," << 1.2 * jw << "," << 0.2 * jw << "," << Number(0.95 * lag_h) << ","
            << Number(1.05 * lag_h) << "," << Number(lag_v) << ","
            << Number(0.5 + 0.04 * lag_h) << "," << Number(0.52 + 0.04 * lag_h) << ","
            << Number(0.3 + 0.03 * lag_v);
      }
    }
    if (with_truth) {
      out << "," << Number(truth.x_m[i]) << "," << Number(truth.y_m[i]) << ","
          << Number(truth.z_m[i]) << "," << Number(truth.sigma_h_m[i]) << ","
          << Number(truth.sigma_v_m[i]) << "," << Number(truth.sigma_vel_mps[i]);
    }
    out << "\n";
  }
}

Json MetricsJson(const Metrics& m) {
  Json j = Json::Object();
  j.Set("rmse_x_m", m.rmse_x_m);
  j.Set("rmse_y_m", m.rmse_y_m);
  j.Set("rmse_z_m", m.rmse_z_m);
  j.Set("rmse_total_m", m.rmse_total_m);
  j.Set("rmse_3d_m", m.rmse_3d_m);
  j.Set("mae_3d_m", m.mae_3d_m);
  j.Set("n", static_cast<unsigned long>(m.n));
  return j;
}

// Writes DIR/results.json and DIR/estimates/*.csv; `rnn_sigmas` selects whether the RNN
// estimate carries its sigma columns.
void WriteFixture(const fs::path& dir, bool rnn_sigmas = true) {
  fs::create_directories(dir / "estimates");
  const Truth truth = MakeTruth();
  const std::vector<std::string> methods = {"raw", "empirical", "oracle", "oracle-tv", "adaptive",
                                            "rnn"};
  const double scales[] = {0.0, 1.6, 1.15, 1.0, 1.05, 0.75};
  Json flight = Json::Object();
  flight.Set("name", "flight10");
  flight.Set("file", "flight10.csv");
  flight.Set("split", "test");
  Json flight_methods = Json::Object();
  Json summary = Json::Object();
  double raw_total = 0.0, oracle_total = 0.0;
  std::vector<Metrics> all;
  for (size_t m = 0; m < methods.size(); ++m) {
    const Estimate e = MakeEstimate(truth, scales[m], 1000 + m, methods[m] == "raw");
    const std::string csv = "estimates/flight10_" + methods[m] + ".csv";
    // The oracle's CSV has no truth columns: its error comes from matching times.
    WriteEstimateCsv(dir / csv, truth, e, methods[m] == "rnn" && rnn_sigmas,
                     methods[m] != "oracle");
    const Metrics metrics = ComputeMetrics(truth, e);
    all.push_back(metrics);
    if (methods[m] == "raw") raw_total = metrics.rmse_total_m;
    if (methods[m] == "oracle") oracle_total = metrics.rmse_total_m;
    Json entry = Json::Object();
    entry.Set("metrics", MetricsJson(metrics));
    entry.Set("estimate_csv", csv);
    entry.Set("run_time_s", 0.01 * static_cast<double>(m + 1));
    flight_methods.Set(methods[m], entry);
  }
  for (size_t m = 0; m < methods.size(); ++m) {
    Json s = MetricsJson(all[m]);
    s.Set("reduction_vs_raw_pct", 100.0 * (1.0 - all[m].rmse_total_m / raw_total));
    s.Set("reduction_vs_oracle_pct", 100.0 * (1.0 - all[m].rmse_total_m / oracle_total));
    summary.Set(methods[m], s);
  }
  flight.Set("methods", flight_methods);
  // A training flight whose estimates do not exist: must not be read.
  Json train = Json::Object();
  train.Set("name", "flight01");
  train.Set("file", "flight01.csv");
  train.Set("split", "train");
  Json train_methods = Json::Object();
  for (const std::string& method : methods) {
    Json entry = Json::Object();
    entry.Set("estimate_csv", "estimates/does_not_exist_" + method + ".csv");
    train_methods.Set(method, entry);
  }
  train.Set("methods", train_methods);
  Json results = Json::Object();
  results.Set("protocol", "paper");
  results.Set("seed", 1);
  results.Set("git_revision", "fixture");
  results.Set("dataset", "uav10/dataset.json");
  results.Set("methods", Json::ArrayOf(methods));
  Json flights = Json::Array();
  flights.Append(train);
  flights.Append(flight);
  results.Set("flights", flights);
  results.Set("summary", summary);
  std::ofstream(dir / "results.json") << results.Dump();
}

class PlotFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* keep = std::getenv("ADSBTRACK_PLOT_FIXTURE_DIR");
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    if (keep != nullptr && *keep != '\0') {
      dir_ = fs::path(keep) / info->name();
      keep_ = true;
      fs::remove_all(dir_);
    } else {
      dir_ = fs::temp_directory_path() /
             ("adsbtrack_plot_" + std::to_string(::getpid()) + "_" + info->name());
    }
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!keep_) fs::remove_all(dir_);
  }

  static std::vector<std::string> Pngs(const fs::path& dir) {
    std::vector<std::string> names;
    if (!fs::exists(dir)) return names;
    for (const auto& entry : fs::directory_iterator(dir)) {
      names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
  }

  // Runs the adsbtrack binary; returns its exit status, stderr in *err.
  int RunPlot(const std::string& results, const fs::path& out, std::string* err,
              const std::string& environment = "") {
    const fs::path err_path = dir_ / "stderr.txt";
    const std::string command = environment + " " + std::string(ADSBTRACK_BINARY) +
                                " plot --results=" + results +
                                " --out=" + out.string() + " 2> " + err_path.string();
    const int status = std::system(command.c_str());
    *err = adsbtrack::testing::ReadText(err_path);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  fs::path dir_;
  bool keep_ = false;
};

const std::vector<std::string> kAllFigures = {"error_3d.png", "rmse_bars.png", "rnn_sigmas.png",
                                              "trajectory_3d.png", "trajectory_top.png"};

TEST_F(PlotFixture, WriteAllFiguresDrawsEveryFigureAtFullSize) {
  WriteFixture(dir_);
  const Json results = Json::ParseFile((dir_ / "results.json").string());
  const std::vector<std::string> written =
      WriteAllFigures(results, dir_.string(), (dir_ / "figures").string());
  EXPECT_EQ(written.size(), kAllFigures.size());
  EXPECT_EQ(Pngs(dir_ / "figures"), kAllFigures);
  for (const std::string& name : kAllFigures) {
    const cv::Mat image = cv::imread((dir_ / "figures" / name).string());
    ASSERT_FALSE(image.empty()) << name;
    EXPECT_EQ(image.cols, 1800) << name;
    EXPECT_EQ(image.rows, 1100) << name;
  }
}

TEST_F(PlotFixture, RnnSigmasFigureNeedsSigmaColumns) {
  WriteFixture(dir_, /*rnn_sigmas=*/false);
  const Json results = Json::ParseFile((dir_ / "results.json").string());
  WriteAllFigures(results, dir_.string(), (dir_ / "figures").string());
  EXPECT_EQ(Pngs(dir_ / "figures"),
            (std::vector<std::string>{"error_3d.png", "rmse_bars.png", "trajectory_3d.png",
                                      "trajectory_top.png"}));
}

TEST_F(PlotFixture, MissingFieldIsAnInputErrorNamingIt) {
  WriteFixture(dir_);
  std::string text;
  text = adsbtrack::testing::ReadText(dir_ / "results.json");
  const size_t at = text.find("\"rmse_z_m\"", text.find("\"summary\""));
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 10, "\"rmse_q_m\"");
  const Json results = Json::Parse(text, "results.json");
  try {
    WriteAllFigures(results, dir_.string(), (dir_ / "figures").string());
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("summary.raw.rmse_z_m"), std::string::npos)
        << error.what();
  }
  EXPECT_TRUE(Pngs(dir_ / "figures").empty());
}

TEST_F(PlotFixture, CommandWritesThePngs) {
  WriteFixture(dir_);
  std::string err;
  EXPECT_EQ(RunPlot((dir_ / "results.json").string(), dir_ / "out", &err), 0) << err;
  EXPECT_EQ(Pngs(dir_ / "out"), kAllFigures);
  const cv::Mat image = cv::imread((dir_ / "out" / "rmse_bars.png").string());
  EXPECT_EQ(image.size(), cv::Size(1800, 1100));
}

TEST_F(PlotFixture, CommandExitsTwoOnMalformedResultsAndWritesNothing) {
  WriteFixture(dir_);
  {
    std::ofstream(dir_ / "broken.json") << "{\"methods\": [\"raw\"], \"flights\": [\n  {\"name\": }";
  }
  std::string err;
  EXPECT_EQ(RunPlot((dir_ / "broken.json").string(), dir_ / "out", &err), 2);
  EXPECT_NE(err.find("broken.json"), std::string::npos) << err;
  EXPECT_TRUE(Pngs(dir_ / "out").empty());
}

TEST_F(PlotFixture, CommandExitsTwoOnBadEstimateCsvAndWritesNothing) {
  WriteFixture(dir_);
  const fs::path csv = dir_ / "estimates" / "flight10_rnn.csv";
  {
    std::string text = adsbtrack::testing::ReadText(csv);
    const size_t line3 = text.find('\n', text.find('\n', text.find('\n') + 1) + 1) + 1;
    text.replace(text.find(',', line3) + 1, 0, "abc");  // x_m of the third data row
    std::ofstream(csv) << text;
  }
  std::string err;
  EXPECT_EQ(RunPlot((dir_ / "results.json").string(), dir_ / "out", &err), 2);
  EXPECT_NE(err.find("flight10_rnn.csv:4: x_m"), std::string::npos) << err;
  EXPECT_TRUE(Pngs(dir_ / "out").empty());
}

// The executable does not link OpenCV; without its figures plugin `plot` says where it
// looked and writes nothing.
TEST_F(PlotFixture, CommandWithoutTheFiguresPluginExitsOneNamingIt) {
  WriteFixture(dir_);
  const std::string missing = (dir_ / "no" / "libadsbtrack_figures.so").string();
  std::string err;
  EXPECT_EQ(RunPlot((dir_ / "results.json").string(), dir_ / "out", &err,
                    "ADSBTRACK_FIGURES_PLUGIN=" + missing),
            1);
  EXPECT_NE(err.find(missing), std::string::npos) << err;
  EXPECT_NE(err.find("ADSBTRACK_FIGURES_PLUGIN"), std::string::npos) << err;
  EXPECT_TRUE(Pngs(dir_ / "out").empty());
}

TEST_F(PlotFixture, CommandExitsTwoWithoutATestFlight) {
  fs::create_directories(dir_);
  std::ofstream(dir_ / "results.json")
      << "{\"methods\": [\"raw\"], \"flights\": [{\"name\": \"a\", \"split\": \"train\", "
         "\"methods\": {}}], \"summary\": {}}";
  std::string err;
  EXPECT_EQ(RunPlot((dir_ / "results.json").string(), dir_ / "out", &err), 2);
  EXPECT_NE(err.find("test"), std::string::npos) << err;
  EXPECT_TRUE(Pngs(dir_ / "out").empty());
}

}  // namespace
}  // namespace plots
}  // namespace adsbtrack
