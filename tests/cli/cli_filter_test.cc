// `adsbtrack filter` through the binary: exit codes, messages, no partial output.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/io/json.h"
#include "tests/support/temp_dir_test.h"
#include "tests/support/text_file.h"

namespace {

namespace fs = std::filesystem;
using adsbtrack::testing::ReadText;

class FilterCli : public adsbtrack::testing::TempDirTest {
 protected:
  // Runs the binary; returns the exit status and captures stderr.
  // `environment`: NAME=VALUE assignments put before the command.
  int Run(const std::string& args, std::string* err = nullptr,
          const std::string& environment = "") {
    const std::string err_path = (dir_ / "stderr.txt").string();
    const std::string command = (environment.empty() ? "" : environment + " ") +
                                std::string(ADSBTRACK_BINARY) + " " + args + " 2>" + err_path;
    const int status = std::system(command.c_str());
    if (err != nullptr) {
      *err = ReadText(err_path);
    }
    return WEXITSTATUS(status);
  }

  // The metrics JSON of `filter EXTRA --input=INPUT` (expected to succeed), as text.
  std::string FilterMetrics(const std::string& extra, const std::string& input) {
    const std::string metrics = (dir_ / "m.json").string();
    EXPECT_EQ(Run("filter " + extra + " --input=" + input + " --output=" +
                  (dir_ / "o.csv").string() + " --metrics=" + metrics),
              0);
    return ReadText(metrics);
  }
};

const char kFlightHeader[] = "t_s,lon_deg,lat_deg,alt_m,speed_mps,heading_deg,pitch_deg\n";

TEST_F(FilterCli, MissingRequiredColumnIsExitTwoWithFileLineAndField) {
  const std::string input = Write("bad.csv", "t_s,lon_deg,lat_deg,alt_m,speed_mps,pitch_deg\n0,1,2,3,4,5\n");
  const std::string output = (dir_ / "out.csv").string();
  std::string err;
  EXPECT_EQ(Run("filter --input=" + input + " --output=" + output, &err), 2);
  EXPECT_NE(err.find("bad.csv:1: heading_deg: missing required column"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(output));
}

TEST_F(FilterCli, BadRowIsSkippedWithItsLineAndFieldNamed) {
  const std::string input = Write("rows.csv", std::string(kFlightHeader) +
                                                  "0,118.8,32.0,500,25,90,0\n"
                                                  "1,118.8003,32.0,500,25,abc,0\n"
                                                  "2,118.8005,32.0,500,25,90,0\n");
  const std::string output = (dir_ / "out.csv").string();
  std::string err;
  EXPECT_EQ(Run("filter --input=" + input + " --output=" + output, &err), 0) << err;
  EXPECT_NE(err.find("rows.csv:3: heading_deg: not a number"), std::string::npos) << err;
  EXPECT_TRUE(fs::exists(output));
}

TEST_F(FilterCli, StrictModeRefusesABadRowAndLeavesNoOutput) {
  const std::string input = Write("rows.csv", std::string(kFlightHeader) +
                                                  "0,118.8,32.0,500,25,90,0\n"
                                                  "1,118.8003,32.0,500,25,abc,0\n");
  const std::string output = (dir_ / "out.csv").string();
  std::string err;
  EXPECT_EQ(Run("filter --strict --input=" + input + " --output=" + output, &err), 2);
  EXPECT_NE(err.find("rows.csv:3: heading_deg: not a number"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(output));
}

TEST_F(FilterCli, FileWithoutUsableRowsIsRefused) {
  const std::string input = Write("empty.csv", std::string(kFlightHeader) + "0,118.8,95,500,25,90,0\n");
  const std::string output = (dir_ / "out.csv").string();
  const std::string metrics = (dir_ / "m.json").string();
  std::string err;
  EXPECT_EQ(Run("filter --input=" + input + " --output=" + output + " --metrics=" + metrics, &err), 2);
  EXPECT_NE(err.find("no usable row"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(output));
  EXPECT_FALSE(fs::exists(metrics));
}

TEST_F(FilterCli, UnknownParameterKeyIsRefused) {
  const std::string input = Write("ok.csv", std::string(kFlightHeader) + "0,118.8,32.0,500,25,90,0\n");
  const std::string params = Write("p.json", "{\n  \"sigma_vw\": [1, 1, 1],\n  \"r_sgima\": [1, 1, 1, 1, 1, 1]\n}\n");
  std::string err;
  EXPECT_EQ(Run("filter --input=" + input + " --output=" + (dir_ / "o.csv").string() +
                    " --params=" + params, &err), 2);
  EXPECT_NE(err.find("p.json:3: r_sgima: unknown key"), std::string::npos) << err;
}

TEST_F(FilterCli, NonStochasticTransitionIsRefused) {
  const std::string input = Write("ok.csv", std::string(kFlightHeader) + "0,118.8,32.0,500,25,90,0\n");
  const std::string params = Write("p.json", "{\"trans\": [0.9, 0.2, 0.1, 0.9]}");
  std::string err;
  EXPECT_EQ(Run("filter --input=" + input + " --output=" + (dir_ / "o.csv").string() +
                    " --params=" + params, &err), 2);
  EXPECT_NE(err.find("trans"), std::string::npos) << err;
}

TEST_F(FilterCli, SmoothWritesTheSmoothedEstimatesAndSaysSo) {
  // flight10 of uav10: the smoother below the filter, and the same estimate columns.
  const std::string input = std::string(ADSBTRACK_SOURCE_DIR) + "/data/uav10/flight10.csv";
  auto run = [&](const std::string& extra, const std::string& name) {
    std::string err;
    EXPECT_EQ(Run("filter --input=" + input + " --output=" + (dir_ / (name + ".csv")).string() +
                  " --metrics=" + (dir_ / (name + ".json")).string() + extra, &err), 0)
        << err;
    return adsbtrack::Json::ParseFile((dir_ / (name + ".json")).string());
  };
  const adsbtrack::Json filtered = run("", "filtered");
  const adsbtrack::Json smoothed = run(" --smooth", "smoothed");
  const adsbtrack::Json kf6d_smoothed = run(" --method=kf6d-smoother", "kf6d_smoother");
  EXPECT_EQ(filtered.Find("smoothed"), nullptr);
  ASSERT_NE(smoothed.Find("smoothed"), nullptr);
  EXPECT_LT(smoothed.Find("rmse_total_m")->number(),
            0.8 * filtered.Find("rmse_total_m")->number());  // 2.77 against 4.03 m
  EXPECT_LT(smoothed.Find("rmse_total_m")->number(),
            kf6d_smoothed.Find("rmse_total_m")->number());  // against 4.42 m
  std::ifstream a(dir_ / "filtered.csv"), b(dir_ / "smoothed.csv");
  std::string header_a, header_b;
  std::getline(a, header_a);
  std::getline(b, header_b);
  EXPECT_EQ(header_a, header_b);
  std::string err;
  EXPECT_EQ(Run("filter --input=" + input + " --output=" + (dir_ / "x.csv").string() +
                " --method=kf6d --smooth", &err), 2);
  EXPECT_NE(err.find("--smooth"), std::string::npos) << err;
}

TEST_F(FilterCli, UsageErrorsAreExitTwo) {
  EXPECT_EQ(Run("filter"), 2);
  EXPECT_EQ(Run("filter --input=x.csv --output=y.csv --no_such_flag=1"), 2);
  EXPECT_EQ(Run("filter --input=x.csv --output=y.csv --method=kalman"), 2);
  EXPECT_EQ(Run("no_such_command"), 2);
  EXPECT_EQ(Run("filter --input=" + (dir_ / "missing.csv").string() + " --output=y.csv"), 2);
  EXPECT_EQ(Run("help"), 0);
  EXPECT_EQ(Run("filter --help"), 0);
}

TEST_F(FilterCli, MetricsReportTheErrorFiguresAgainstTruth) {
  std::string text = "t,x,y,z,vx,vy,vz,tx,ty,tz,tvx,tvy,tvz\n";
  for (int k = 0; k < 50; ++k) {
    const double noise = (k % 2 == 0) ? 3.0 : -3.0;
    text += std::to_string(k * 1.0) + "," + std::to_string(10.0 * k + noise) + ",0,100,10,0,0," +
            std::to_string(10.0 * k) + ",0,100,10,0,0\n";
  }
  const std::string input = Write("c.csv", text);
  const std::string metrics = (dir_ / "m.json").string();
  ASSERT_EQ(Run("filter --method=raw --input=" + input + " --output=" + (dir_ / "o.csv").string() +
                " --metrics=" + metrics), 0);
  const std::string json = ReadText(metrics);
  // Raw error is +-3 m in x only: rmse_x = 3, rmse_total = 3 / sqrt(3).
  EXPECT_NE(json.find("\"rmse_x_m\": 3,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"n\": 50"), std::string::npos) << json;
  // The track flies along x: all of it is along the track, none across.
  EXPECT_NE(json.find("\"rmse_along_track_m\": 3,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"rmse_cross_track_m\": 0,"), std::string::npos) << json;
}

// Without --params, `filter` runs the gross-field gate (core/estimation/imm_filter.h, step
// 2c): a message whose altitude is 20 km off keeps its horizontal fix and velocity, and the
// metrics count its left-out altitude. A parameters JSON without the key is the paper's
// filter, which gates the whole message.
TEST_F(FilterCli, AnAltitudeTwentyKilometresOffIsLeftOutAloneByDefault) {
  std::string text = "t,x,y,z,vx,vy,vz,tx,ty,tz,tvx,tvy,tvz\n";
  for (int k = 0; k < 80; ++k) {
    const double x = 60.0 * k + 4.0 * std::sin(1.3 * k), y = 3.0 * std::cos(0.7 * k);
    const double z = 3000.0 + 2.0 * std::sin(2.1 * k) + (k == 50 ? 20000.0 : 0.0);
    const double vx = 60.0 + 0.4 * std::sin(0.9 * k), vy = 0.4 * std::cos(1.1 * k);
    text += std::to_string(k) + "," + std::to_string(x) + "," + std::to_string(y) + "," +
            std::to_string(z) + "," + std::to_string(vx) + "," + std::to_string(vy) + ",0," +
            std::to_string(60.0 * k) + ",0,3000,60,0,0\n";
  }
  const std::string input = Write("alt.csv", text);
  const std::string by_default = FilterMetrics("", input);
  EXPECT_NE(by_default.find("\"rejected_position_components\": 1,"), std::string::npos)
      << by_default;
  EXPECT_NE(by_default.find("\"gated_messages\": 0,"), std::string::npos) << by_default;
  const std::string params = Write("p.json", R"({"gate_nis": 1000})");
  const std::string paper = FilterMetrics("--params=" + params, input);
  EXPECT_NE(paper.find("\"rejected_position_components\": 0,"), std::string::npos) << paper;
  EXPECT_NE(paper.find("\"gated_messages\": 1,"), std::string::npos) << paper;
}

// Without --params, `filter` estimates each track's noise (core/noise/track_noise_estimate.h) and
// says so; on the committed test flight that beats both the fixed defaults and raw.
TEST_F(FilterCli, DefaultParametersAreEstimatedFromTheTrackAndReported) {
  const std::string input = std::string(ADSBTRACK_SOURCE_DIR) + "/data/uav10/flight10.csv";
  auto total = [&](const std::string& extra, std::string* json_text) {
    *json_text = FilterMetrics(extra, input);
    const size_t at = json_text->find("\"rmse_total_m\": ");
    return at == std::string::npos ? 1e9 : std::stod(json_text->substr(at + 16));
  };
  std::string estimated, defaults, raw;
  const double estimated_m = total("", &estimated);
  const double defaults_m = total("--noise_estimate=false", &defaults);
  const double raw_m = total("--method=raw", &raw);
  EXPECT_NE(estimated.find("\"parameters\": \"estimated from each track"), std::string::npos)
      << estimated;
  EXPECT_NE(estimated.find("\"estimated_noise\": ["), std::string::npos) << estimated;
  EXPECT_NE(defaults.find("\"parameters\": \"defaults\""), std::string::npos) << defaults;
  EXPECT_LT(estimated_m, defaults_m);
  EXPECT_LT(estimated_m, 0.5 * raw_m);
}

// ADSBTRACK_ISA (core/isa/imm_dispatch.h): the module's estimate is the portable one to
// rounding, the metrics say which ran, and an unknown value is a usage error.
TEST_F(FilterCli, InstructionSetModulesGiveThePortableEstimate) {
  std::string text = "t,x,y,z,vx,vy,vz,tx,ty,tz,tvx,tvy,tvz\n";
  for (int k = 0; k < 400; ++k) {
    const double t = 0.7 * k + 0.3 * (k % 3);
    const double noise = (k % 2 == 0) ? 3.0 : -3.0;
    text += std::to_string(t) + "," + std::to_string(20.0 * t + noise) + "," +
            std::to_string(0.01 * t * t - noise) + ",100,20," + std::to_string(0.02 * t) + ",0," +
            std::to_string(20.0 * t) + "," + std::to_string(0.01 * t * t) + ",100,20," +
            std::to_string(0.02 * t) + ",0\n";
  }
  const std::string input = Write("c.csv", text);
  auto run = [&](const std::string& isa, std::string* estimate, std::string* metrics_text) {
    const std::string output = (dir_ / ("o-" + isa + ".csv")).string();
    const std::string metrics = (dir_ / ("m-" + isa + ".json")).string();
    std::string err;
    const int status = Run("filter --input=" + input + " --output=" + output + " --metrics=" +
                               metrics,
                           &err, "ADSBTRACK_ISA=" + isa);
    *estimate = ReadText(output);
    *metrics_text = ReadText(metrics);
    return status;
  };
  std::string portable, portable_metrics, best, best_metrics;
  ASSERT_EQ(run("portable", &portable, &portable_metrics), 0);
  ASSERT_EQ(run("auto", &best, &best_metrics), 0);
  EXPECT_NE(portable_metrics.find("\"isa\": \"portable\""), std::string::npos);
  EXPECT_NE(best_metrics.find("\"isa\": \""), std::string::npos) << best_metrics;
  // Same rows, every number within 1e-6 before rounding: written to 3 decimals
  // (core/io/estimate_csv.h), a difference of rounding can move the last decimal by one.
  std::istringstream a(portable), b(best);
  std::string line_a, line_b;
  int rows = 0;
  while (std::getline(a, line_a)) {
    ASSERT_TRUE(std::getline(b, line_b));
    std::istringstream fa(line_a), fb(line_b);
    std::string cell_a, cell_b;
    while (std::getline(fa, cell_a, ',')) {
      ASSERT_TRUE(std::getline(fb, cell_b, ','));
      char* end_a = nullptr;
      const double va = std::strtod(cell_a.c_str(), &end_a);
      if (end_a == cell_a.c_str() || *end_a != '\0') {
        EXPECT_EQ(cell_a, cell_b);  // header, flags
      } else {
        EXPECT_NEAR(va, std::strtod(cell_b.c_str(), nullptr), 1e-3 + 1e-6) << line_a;
      }
    }
    ++rows;
  }
  EXPECT_FALSE(std::getline(b, line_b));
  EXPECT_EQ(rows, 401);

  const std::string output = (dir_ / "bad-isa.csv").string();
  std::string err;
  EXPECT_EQ(Run("filter --input=" + input + " --output=" + output, &err, "ADSBTRACK_ISA=sse9"), 2);
  EXPECT_NE(err.find("ADSBTRACK_ISA must be"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(output));
}

// The streaming reader reads a pipe in one pass: the same bytes through standard input, a
// pipe named /dev/stdin and the file itself, for every single-track format and both feeds
// (format detection peeks at a pipe and replays it, core/io/input_file.h).
TEST_F(FilterCli, APipeGivesTheBytesOfTheFile) {
  const std::string source = ADSBTRACK_SOURCE_DIR;
  const std::string inputs[] = {source + "/data/uav10-harsh/flight02.csv",
                                source + "/tests/golden/filterpy-imm-cv-cj/input.csv",
                                source + "/data/samples/opensky-belevingsvlucht-head.csv",
                                source + "/tests/core/io/data/sbs_sample.txt"};
  for (const std::string& input : inputs) {
    for (const std::string method : {"imm", "adaptive"}) {
      SCOPED_TRACE(input + " " + method);
      const std::string flags = " --method=" + method;
      const std::string file_out = Path("file.csv"), file_metrics = Path("file.json");
      ASSERT_EQ(Run("filter --input=" + input + " --output=" + file_out +
                    " --metrics=" + file_metrics + flags),
                0);
      const std::string pipe_out = Path("pipe.csv"), pipe_metrics = Path("pipe.json");
      ASSERT_EQ(Run("filter --input=- --output=" + pipe_out + " --metrics=" + pipe_metrics + flags,
                    nullptr, "cat " + input + " |"),
                0);
      const std::string stdin_out = Path("stdin.csv"), stdin_metrics = Path("stdin.json");
      ASSERT_EQ(Run("filter --input=/dev/stdin --output=" + stdin_out + " --metrics=" +
                        stdin_metrics + flags,
                    nullptr, "cat " + input + " |"),
                0);
      const std::string expected = ReadText(file_out);
      EXPECT_GT(expected.size(), 1000u);
      EXPECT_EQ(ReadText(pipe_out), expected);
      EXPECT_EQ(ReadText(stdin_out), expected);
      EXPECT_EQ(ReadText(pipe_metrics), ReadText(file_metrics));
      EXPECT_EQ(ReadText(stdin_metrics), ReadText(file_metrics));
    }
  }
}

// Every feed format through `filter --format=auto`: finite estimates per aircraft.
TEST_F(FilterCli, RealFeedsAreTrackedPerAircraftWithFiniteOutput) {
  for (const std::string& input :
       {std::string(ADSBTRACK_SOURCE_DIR) + "/data/samples/opensky-belevingsvlucht-head.csv",
        std::string(ADSBTRACK_SOURCE_DIR) + "/tests/core/io/data/sbs_sample.txt"}) {
    const std::string output = (dir_ / "feed.csv").string();
    std::string err;
    ASSERT_EQ(Run("filter --input=" + input + " --output=" + output, &err), 0) << err;
    std::ifstream in(output);
    std::string header;
    std::getline(in, header);
    EXPECT_EQ(header.rfind("icao24,t_s,x_m,y_m,z_m", 0), 0u) << header;
    std::string line;
    int rows = 0;
    while (std::getline(in, line)) {
      ++rows;
      EXPECT_EQ(line.find("nan"), std::string::npos) << line;
      EXPECT_EQ(line.find("inf"), std::string::npos) << line;
    }
    EXPECT_GT(rows, 100) << input;
  }
}


// The first 1,000 rows of a navaid-calibration flight (data/samples) whose heading column is
// wrapped to a signed byte: every row is a fix and gives an estimate; the rows whose heading
// is out of range keep their positions without a velocity, and the in-range headings, which
// contradict the positions too often to be trusted, are left out as well.
TEST_F(FilterCli, AWrappedHeadingColumnKeepsEveryFixAndLeavesItsVelocitiesOut) {
  const std::string input =
      std::string(ADSBTRACK_SOURCE_DIR) + "/data/samples/traffic-calibration-vienna-head.csv";
  std::ifstream in(input);
  std::string line;
  std::getline(in, line);  // header: time,icao24,lat,lon,velocity,heading,...
  int rows = 0, negative_headings = 0;
  while (std::getline(in, line)) {
    ++rows;
    std::stringstream fields(line);
    std::string field;
    for (int i = 0; i < 6; ++i) std::getline(fields, field, ',');
    negative_headings += !field.empty() && field[0] == '-';
  }
  ASSERT_GT(negative_headings, 100);
  const std::string output = (dir_ / "out.csv").string();
  const std::string metrics = (dir_ / "m.json").string();
  std::string err;
  ASSERT_EQ(Run("filter --smooth --input=" + input + " --output=" + output +
                    " --metrics=" + metrics, &err), 0) << err;
  const adsbtrack::Json m = adsbtrack::Json::ParseFile(metrics);
  EXPECT_EQ(m.Find("messages")->number(), rows);
  EXPECT_EQ(m.Find("rows_skipped")->number(), 0);
  EXPECT_EQ(m.Find("velocity_unavailable")->number(), negative_headings);
  EXPECT_EQ(m.Find("contradicted_horizontal_velocities")->number(), rows - negative_headings);
  std::ifstream estimates(output);
  int estimate_rows = -1;  // the header
  while (std::getline(estimates, line)) {
    if (line.empty() || line[0] == '#') continue;
    ++estimate_rows;
    EXPECT_EQ(line.find("nan"), std::string::npos) << line;
  }
  EXPECT_EQ(estimate_rows, rows);
}

}  // namespace
