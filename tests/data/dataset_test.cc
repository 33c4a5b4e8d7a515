#include "data/dataset.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "core/util/errors.h"
#include "core/io/csv_table.h"
#include "core/io/json.h"
#include "data/adsb_observation.h"
#include "data/flight_csv_writer.h"
#include "data/mission.h"
#include "tests/support/text_file.h"

namespace adsbtrack {
namespace {

namespace fs = std::filesystem;

using adsbtrack::testing::ReadText;

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("adsbtrack_data_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  return dir;
}

std::string FlightText(std::uint64_t seed, int index, const AdsbNoiseModel& noise) {
  const FlightScenario scenario = FlightScenario::FromMission(GenerateMission(seed, index));
  return FormatFlightCsv(ObserveFlight(scenario, DatasetGrid(), noise, seed, index), {});
}

TEST(Simulate, SameSeedGivesByteIdenticalCsvAndOtherSeedDiffers) {
  for (const AdsbNoiseModel& noise : {AdsbNoiseModel::Paper(), AdsbNoiseModel::Harsh()}) {
    const std::string a = FlightText(77, 2, noise);
    EXPECT_EQ(a, FlightText(77, 2, noise));
    EXPECT_NE(a, FlightText(78, 2, noise));
  }
  const fs::path one = TempDir("one");
  const fs::path two = TempDir("two");
  SimulationOptions options;
  options.seed = 9;
  options.count = 2;
  options.out_dir = one.string();
  SimulateDataset(options);
  options.out_dir = two.string();
  SimulateDataset(options);
  for (const char* file : {"flight01.csv", "flight02.csv"}) {
    EXPECT_EQ(ReadText(one / file), ReadText(two / file)) << file;
  }
  // dataset.json names the directory, so it differs only in "name".
  EXPECT_EQ(Json::ParseFile((one / "dataset.json").string()).Find("flights")->Dump(),
            Json::ParseFile((two / "dataset.json").string()).Find("flights")->Dump());
  fs::remove_all(one);
  fs::remove_all(two);
}

// --noise_scale: the same draws, every sigma and every deviation times the factor.
TEST(Simulate, NoiseScaleMultipliesEverySigmaWithTheSameDraws) {
  const FlightScenario scenario = FlightScenario::FromMission(GenerateMission(5, 1));
  const AdsbNoiseModel paper = AdsbNoiseModel::Paper();
  const std::vector<SimulatedRow> base = ObserveFlight(scenario, DatasetGrid(), paper, 5, 1);
  const std::vector<SimulatedRow> scaled =
      ObserveFlight(scenario, DatasetGrid(), paper.Scaled(2.5), 5, 1);
  ASSERT_EQ(base.size(), scaled.size());
  for (size_t k = 0; k < base.size(); ++k) {
    const AdsbMessage& a = base[k].message;
    const AdsbMessage& b = scaled[k].message;
    ASSERT_DOUBLE_EQ(b.noise_sigma_h_m, 2.5 * a.noise_sigma_h_m) << k;
    ASSERT_DOUBLE_EQ(b.noise_sigma_v_m, 2.5 * a.noise_sigma_v_m) << k;
    ASSERT_DOUBLE_EQ(b.noise_sigma_vel_mps, 2.5 * a.noise_sigma_vel_mps) << k;
    ASSERT_NEAR(b.alt_m - b.true_alt_m, 2.5 * (a.alt_m - a.true_alt_m), 1e-9) << k;
  }
  const fs::path dir = TempDir("scaled");
  SimulationOptions options;
  options.seed = 5;
  options.count = 1;
  options.noise_scale = 2.5;
  options.out_dir = dir.string();
  SimulateDataset(options);
  const Json manifest = Json::ParseFile((dir / "dataset.json").string());
  EXPECT_EQ(manifest.Find("generator")->Find("noise_scale")->number(), 2.5);
  options.noise_scale = 0.0;
  EXPECT_THROW(SimulateDataset(options), UsageError);
  fs::remove_all(dir);
}

TEST(Simulate, SplitRuleIsTrainThenValThenTest) {
  auto splits = [](int count) {
    std::map<std::string, int> n;
    std::string order;
    for (int i = 0; i < count; ++i) {
      const std::string split = SplitForFlight(i, count);
      ++n[split];
      if (order.empty() || order.back() != split[0]) order += split[0];
    }
    return std::make_tuple(n["train"], n["val"], n["test"], order);
  };
  EXPECT_EQ(splits(10), std::make_tuple(7, 2, 1, std::string("tvt")));
  EXPECT_EQ(SplitForFlight(6, 10), "train");
  EXPECT_EQ(SplitForFlight(7, 10), "val");
  EXPECT_EQ(SplitForFlight(9, 10), "test");
  EXPECT_EQ(splits(1), std::make_tuple(1, 0, 0, std::string("t")));
  EXPECT_EQ(std::get<1>(splits(2)), 1);
  EXPECT_EQ(splits(3), std::make_tuple(1, 1, 1, std::string("tvt")));
  EXPECT_EQ(splits(20), std::make_tuple(14, 4, 2, std::string("tvt")));
  EXPECT_EQ(FlightFileName(0, 10), "flight01.csv");
  EXPECT_EQ(FlightFileName(9, 10), "flight10.csv");
  EXPECT_EQ(FlightFileName(4, 150), "flight005.csv");
}


std::map<std::string, std::vector<double>> ReadColumns(const fs::path& path) {
  std::unique_ptr<CsvTable> table = CsvTable::Open(path.string());
  std::map<std::string, std::vector<double>> columns;
  CsvRecord record;
  while (table->Next(&record)) {
    for (size_t c = 0; c < table->header().size(); ++c) {
      std::string why;
      const std::optional<double> value = ParseFiniteDouble(record.fields[c], &why);
      EXPECT_TRUE(value.has_value()) << path << ":" << record.line << ": " << why;
      columns[table->header()[c]].push_back(value.value_or(NAN));
    }
  }
  return columns;
}

// The committed dataset has the paper's shape and the manoeuvre and noise
// requirements, and regenerates byte for byte.
TEST(Simulate, CommittedDatasetHasThePaperShapeAndRegeneratesExactly) {
  const fs::path committed = fs::path(ADSBTRACK_SOURCE_DIR) / "data" / "uav10";
  ASSERT_TRUE(fs::exists(committed / "dataset.json"));
  const Json manifest = Json::ParseFile((committed / "dataset.json").string());
  EXPECT_EQ(manifest.Find("name")->string(), "uav10");
  EXPECT_DOUBLE_EQ(manifest.Find("projection")->Find("central_meridian_deg")->number(),
                   kCentralMeridianDeg);
  EXPECT_DOUBLE_EQ(manifest.Find("ground_station")->Find("lat_deg")->number(),
                   kGroundStationLatDeg);
  const Json& flights = *manifest.Find("flights");
  ASSERT_EQ(flights.size(), 10u);
  std::map<std::string, int> split_count;
  double max_turn_dps = 0.0;
  double max_climb_mps = 0.0;
  double min_descent_mps = 0.0;
  double near_e2 = 0.0, far_e2 = 0.0;
  int near_n = 0, far_n = 0;
  const GaussKrugerGrid grid = DatasetGrid();
  for (const Json& flight : flights.items()) {
    ++split_count[flight.Find("split")->string()];
    const auto columns = ReadColumns(committed / flight.Find("file")->string());
    const std::vector<double>& t = columns.at("t_s");
    ASSERT_GT(t.size(), 600u);
    EXPECT_EQ(t.front(), 0.0);
    for (size_t i = 1; i < t.size(); ++i) ASSERT_EQ(t[i] - t[i - 1], 1.0);  // 1 Hz
    EXPECT_GE(t.back(), 600.0);
    EXPECT_LE(t.back(), 1500.0);
    for (size_t i = 0; i < t.size(); ++i) {
      max_turn_dps = std::max(max_turn_dps, std::abs(columns.at("true_turn_rate_dps")[i]));
      const double pitch_rad = columns.at("true_pitch_deg")[i] * M_PI / 180.0;
      const double vz_mps = columns.at("true_speed_mps")[i] * std::sin(pitch_rad);
      max_climb_mps = std::max(max_climb_mps, vz_mps);
      min_descent_mps = std::min(min_descent_mps, vz_mps);
      const Eigen::Vector3d p_obs =
          grid.ToGrid({columns.at("lat_deg")[i], columns.at("lon_deg")[i], 0.0});
      const Eigen::Vector3d p_true =
          grid.ToGrid({columns.at("true_lat_deg")[i], columns.at("true_lon_deg")[i], 0.0});
      const double r_km = p_true.head<2>().norm() / 1000.0;
      const double e2 = (p_obs - p_true).head<2>().squaredNorm();
      if (r_km < 8.0) {
        near_e2 += e2;
        ++near_n;
      } else if (r_km > 25.0) {
        far_e2 += e2;
        ++far_n;
      }
    }
  }
  EXPECT_EQ(split_count["train"], 7);
  EXPECT_EQ(split_count["val"], 2);
  EXPECT_EQ(split_count["test"], 1);
  EXPECT_EQ(flights.items().back().Find("split")->string(), "test");
  EXPECT_GT(max_turn_dps, 10.0);
  EXPECT_GT(max_climb_mps, 3.0);
  EXPECT_LT(min_descent_mps, -3.0);
  ASSERT_GT(near_n, 300);
  ASSERT_GT(far_n, 300);
  EXPECT_GE(std::sqrt(far_e2 / far_n), 2.5 * std::sqrt(near_e2 / near_n));

  // Regenerate with the documented command's options and compare byte for byte.
  const Json* generator = manifest.Find("generator");
  ASSERT_NE(generator, nullptr);
  const fs::path regenerated = TempDir("uav10") / "uav10";
  SimulationOptions options;
  options.out_dir = regenerated.string();
  options.seed = static_cast<std::uint64_t>(generator->Find("seed")->number());
  options.count = 10;
  options.preset = generator->Find("preset")->string();
  SimulateDataset(options);
  for (const fs::directory_entry& entry : fs::directory_iterator(committed)) {
    EXPECT_EQ(ReadText(entry.path()), ReadText(regenerated / entry.path().filename()))
        << entry.path();
  }
  fs::remove_all(regenerated.parent_path());
}

int RunBinary(const std::string& arguments) {
  const std::string command = std::string(ADSBTRACK_BINARY) + " simulate " + arguments +
                              " >/dev/null 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(SimulateCommand, WritesTheDatasetThroughTheBinary) {
  const fs::path dir = TempDir("binary") / "set";
  ASSERT_EQ(RunBinary("--out=" + dir.string() + " --seed=5 --count=3 --preset=harsh"), 0);
  const Json manifest = Json::ParseFile((dir / "dataset.json").string());
  EXPECT_EQ(manifest.Find("name")->string(), "set");
  ASSERT_EQ(manifest.Find("flights")->size(), 3u);
  std::vector<std::string> splits;
  for (const Json& flight : manifest.Find("flights")->items()) {
    EXPECT_TRUE(fs::exists(dir / flight.Find("file")->string()));
    splits.push_back(flight.Find("split")->string());
  }
  EXPECT_EQ(splits, (std::vector<std::string>{"train", "val", "test"}));
  // No temporaries left behind.
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().string().find(".tmp."), std::string::npos) << entry.path();
  }
  // The library and the binary agree byte for byte.
  const FlightScenario scenario = FlightScenario::FromMission(GenerateMission(5, 1));
  const std::string text =
      FormatFlightCsv(ObserveFlight(scenario, DatasetGrid(), AdsbNoiseModel::Harsh(), 5, 1), {});
  const std::string file = ReadText(dir / "flight02.csv");
  EXPECT_EQ(file.substr(file.find("t_s,")), text);
  fs::remove_all(dir.parent_path());
}

TEST(SimulateCommand, BadFlagsExitWithStatusTwo) {
  const fs::path dir = TempDir("bad");
  fs::create_directories(dir);
  std::ofstream(dir / "a_file") << "x";
  EXPECT_EQ(RunBinary("--out=" + (dir / "c0").string() + " --count=0"), 2);
  EXPECT_EQ(RunBinary("--out=" + (dir / "p").string() + " --preset=noisy"), 2);
  EXPECT_EQ(RunBinary("--count=2"), 2);                                    // no --out
  EXPECT_EQ(RunBinary("--out=" + (dir / "a_file" / "sub").string()), 2);  // not creatable
  EXPECT_EQ(RunBinary("--out=" + (dir / "u").string() + " --bogus=1"), 2);
  EXPECT_FALSE(fs::exists(dir / "c0" / "dataset.json"));
  EXPECT_FALSE(fs::exists(dir / "p" / "dataset.json"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace adsbtrack
