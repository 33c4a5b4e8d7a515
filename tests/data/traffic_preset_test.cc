// The broad, light and airliner presets: per-flight class and noise factor from the seed,
// each class inside its envelope (data/aircraft_class.h), flights within the range cap;
// paper and harsh as committed.
#include "data/traffic_preset.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>

#include "core/util/errors.h"
#include "core/io/csv_table.h"
#include "core/io/dataset_manifest.h"
#include "core/io/json.h"
#include "data/dataset.h"
#include "data/mission.h"
#include "data/scenario.h"
#include "tests/support/temp_dir_test.h"
#include "tests/support/text_file.h"

namespace adsbtrack {
namespace {

namespace fs = std::filesystem;

constexpr double kRangeCapM = 120000.0;

using adsbtrack::testing::ReadText;

class TrafficPresetFiles : public testing::TempDirTest {};

// The class envelopes of data/aircraft_class.h's table.
struct Envelope {
  AircraftClass id;
  double min_airspeed_mps, max_airspeed_mps;
  double min_height_m, max_height_m;
  double max_bank_deg;
  double max_climb_mps;  // |dh/dt|
};

const Envelope kEnvelopes[] = {
    {AircraftClass::kUav, 15.0, 35.0, 100.0, 1500.0, 45.0, 35.0 * std::sin(15.0 * M_PI / 180.0)},
    {AircraftClass::kLight, 45.0, 75.0, 300.0, 3000.0, 30.0, 5.0},
    {AircraftClass::kAirliner, 120.0, 240.0, 3000.0, 11000.0, 25.0, 15.0},
};

TEST_F(TrafficPresetFiles, NamesAndUnknownPresets) {
  for (const std::string& name : TrafficPresetNames()) {
    EXPECT_TRUE(TrafficPresetFromName(name).has_value()) << name;
  }
  EXPECT_EQ(TrafficPresetList(), "paper | harsh | light | airliner | broad");
  EXPECT_FALSE(TrafficPresetFromName("noisy").has_value());
  SimulationOptions options;
  options.out_dir = Path("unknown");
  options.preset = "noisy";
  try {
    SimulateDataset(options);
    FAIL() << "no UsageError";
  } catch (const UsageError& error) {
    EXPECT_NE(std::string(error.what()).find("broad"), std::string::npos) << error.what();
  }
  EXPECT_EQ(*AircraftClassFromName("airliner"), AircraftClass::kAirliner);
  EXPECT_FALSE(AircraftClassFromName("glider").has_value());
}

TEST(TrafficPreset, BroadDrawsAreDeterministicCoverEveryClassAndStayInTheFactorRange) {
  const TrafficPreset broad = *TrafficPresetFromName("broad");
  std::set<AircraftClass> first_six;
  int below_one = 0;
  for (int i = 0; i < 300; ++i) {
    const FlightDraw draw = DrawFlight(broad, 2024, i);
    const FlightDraw again = DrawFlight(broad, 2024, i);
    EXPECT_EQ(draw.aircraft_class, again.aircraft_class);
    EXPECT_EQ(draw.noise_factor, again.noise_factor);
    EXPECT_GE(draw.noise_factor, kMinNoiseFactor) << i;
    EXPECT_LE(draw.noise_factor, kMaxNoiseFactor) << i;
    below_one += draw.noise_factor < 1.0;
    if (i < 6) first_six.insert(draw.aircraft_class);
  }
  EXPECT_EQ(first_six.size(), 3u);
  // Log-uniform: median 1 (300 draws, binomial sd 8.7).
  EXPECT_NEAR(below_one, 150, 40);
  EXPECT_NE(DrawFlight(broad, 2024, 0).noise_factor, DrawFlight(broad, 2025, 0).noise_factor);
  // Single-class presets: that class, the paper's noise.
  for (const char* name : {"light", "airliner", "paper", "harsh"}) {
    const TrafficPreset preset = *TrafficPresetFromName(name);
    const FlightDraw draw = DrawFlight(preset, 7, 3);
    EXPECT_EQ(draw.noise_factor, 1.0) << name;
    EXPECT_EQ(draw.aircraft_class, preset.classes.front()) << name;
  }
}

// Every mission type flown by every class, at 1 Hz of truth: airspeed, height, bank, turn
// rate and climb inside the class's envelope, and the horizontal range under the cap.
TEST(TrafficPreset, EveryClassFliesInsideItsEnvelopeAndTheRangeCap) {
  for (const Envelope& envelope : kEnvelopes) {
    const AircraftClassProfile& profile = ProfileOf(envelope.id);
    // Ground course rate g tan(phi) / Va, with the wind (<= 5 m/s) in the ground speed.
    const double max_turn_dps = 180.0 / M_PI * kStandardGravityMps2 *
                                std::tan(envelope.max_bank_deg * M_PI / 180.0) /
                                (envelope.min_airspeed_mps - 5.0);
    double widest_turn_dps = 0.0, highest_climb_mps = 0.0;
    for (std::uint64_t seed : {11u, 12u}) {
      for (int index = 0; index < 4; ++index) {
        SCOPED_TRACE(profile.name + " seed " + std::to_string(seed) + " flight " +
                     std::to_string(index));
        const Mission mission = GenerateMission(seed, index, profile);
        EXPECT_EQ(mission.aircraft_class, profile.name);
        const FlightScenario scenario = FlightScenario::FromMission(mission);
        for (double t_s = 0.0; t_s <= scenario.duration_s(); t_s += 1.0) {
          const TruthSample truth = scenario.TruthAt(t_s);
          ASSERT_GE(truth.airspeed_mps, envelope.min_airspeed_mps - 1e-6) << t_s;
          ASSERT_LE(truth.airspeed_mps, envelope.max_airspeed_mps + 1e-6) << t_s;
          ASSERT_GE(truth.p_grid_m.z(), envelope.min_height_m - 1.0) << t_s;
          ASSERT_LE(truth.p_grid_m.z(), envelope.max_height_m + 1.0) << t_s;
          ASSERT_LE(std::abs(truth.roll_rad) * 180.0 / M_PI, envelope.max_bank_deg + 1e-6);
          const double turn_dps = std::abs(truth.turn_rate_radps) * 180.0 / M_PI;
          ASSERT_LE(turn_dps, max_turn_dps) << t_s;
          ASSERT_LE(std::abs(truth.v_grid_mps.z()), envelope.max_climb_mps + 1e-6) << t_s;
          ASSERT_LE(truth.p_grid_m.head<2>().norm(), kRangeCapM) << t_s;
          widest_turn_dps = std::max(widest_turn_dps, turn_dps);
          highest_climb_mps = std::max(highest_climb_mps, std::abs(truth.v_grid_mps.z()));
        }
      }
    }
    // The envelope is used, not just respected: turns near the bank limit, real climbs.
    EXPECT_GT(widest_turn_dps, 0.5 * max_turn_dps) << profile.name;
    EXPECT_GT(highest_climb_mps, 0.6 * envelope.max_climb_mps) << profile.name;
  }
}

TEST_F(TrafficPresetFiles, BroadDatasetRecordsClassAndFactorAndItsSigmasAgree) {
  const fs::path one = dir_ / "one";
  const fs::path two = dir_ / "two";
  SimulationOptions options;
  options.seed = 2024;
  options.count = 6;
  options.preset = "broad";
  options.noise_scale = 1.5;
  options.out_dir = one.string();
  const std::vector<FlightSummary> summaries = SimulateDataset(options);
  options.out_dir = two.string();
  SimulateDataset(options);

  const DatasetManifest manifest = ReadDatasetManifest((one / "dataset.json").string());
  ASSERT_EQ(manifest.flights.size(), 6u);
  const TrafficPreset broad = *TrafficPresetFromName("broad");
  const AdsbNoiseModel paper = AdsbNoiseModel::Paper();
  std::set<std::string> classes;
  for (size_t i = 0; i < manifest.flights.size(); ++i) {
    const DatasetFlight& flight = manifest.flights[i];
    EXPECT_EQ(ReadText(one / flight.file), ReadText(two / flight.file)) << flight.file;
    const FlightDraw draw = DrawFlight(broad, 2024, static_cast<int>(i));
    EXPECT_EQ(flight.aircraft_class, ProfileOf(draw.aircraft_class).name);
    ASSERT_TRUE(flight.noise_factor.has_value());
    EXPECT_EQ(*flight.noise_factor, draw.noise_factor);
    EXPECT_EQ(summaries[i].aircraft_class, flight.aircraft_class);
    classes.insert(flight.aircraft_class);
    EXPECT_LE(summaries[i].max_range_m, kRangeCapM);

    std::unique_ptr<CsvTable> table = CsvTable::Open(flight.path);
    const std::string text = ReadText(flight.path);
    EXPECT_NE(text.find("preset broad x 1.5, aircraft " + flight.aircraft_class +
                        ", noise_factor " + JsonNumber(*flight.noise_factor)),
              std::string::npos)
        << text.substr(0, 200);
    const double factor = 1.5 * *flight.noise_factor;
    const int range = table->Column("true_range_m");
    const int sigma_h = table->Column("noise_sigma_h_m");
    const int sigma_v = table->Column("noise_sigma_v_m");
    const int sigma_vel = table->Column("noise_sigma_vel_mps");
    CsvRecord record;
    int rows = 0;
    while (table->Next(&record)) {
      auto field = [&](int column) {
        return std::stod(std::string(record.fields[static_cast<size_t>(column)]));
      };
      const double range_m = field(range);
      // The CSV holds 4 decimals.
      EXPECT_NEAR(field(sigma_h), factor * paper.SigmaHorizontalM(range_m), 2e-4);
      EXPECT_NEAR(field(sigma_v), factor * paper.SigmaVerticalM(range_m), 2e-4);
      EXPECT_NEAR(field(sigma_vel), factor * paper.SigmaVelocityMps(range_m), 2e-4);
      ++rows;
    }
    EXPECT_EQ(rows, summaries[i].rows);
  }
  EXPECT_EQ(classes.size(), 3u);
}

// The manifest reader takes the new per-flight fields and rejects a bad factor.
TEST_F(TrafficPresetFiles, ManifestReaderValidatesClassAndFactor) {
  Write("a.csv", "t_s\n");
  auto write = [&](const std::string& extra) {
    return Write("dataset.json", R"({"name": "x", "flights": [{"file": "a.csv", "split": "test")" +
                                     extra + "}]}");
  };
  const DatasetManifest plain = ReadDatasetManifest(write(""));
  EXPECT_TRUE(plain.flights[0].aircraft_class.empty());
  EXPECT_FALSE(plain.flights[0].noise_factor.has_value());
  const DatasetManifest full =
      ReadDatasetManifest(write(R"(, "aircraft_class": "light", "noise_factor": 0.5)"));
  EXPECT_EQ(full.flights[0].aircraft_class, "light");
  EXPECT_EQ(*full.flights[0].noise_factor, 0.5);
  EXPECT_THROW(ReadDatasetManifest(write(R"(, "noise_factor": -1)")), InputError);
  EXPECT_THROW(ReadDatasetManifest(write(R"(, "noise_factor": "big")")), InputError);
  EXPECT_THROW(ReadDatasetManifest(write(R"(, "aircraft_class": 3)")), InputError);
}

// dataset_test regenerates data/uav10 (paper); harsh regenerates data/uav10-harsh the same way.
TEST_F(TrafficPresetFiles, CommittedHarshDatasetRegeneratesExactly) {
  const fs::path committed = fs::path(ADSBTRACK_SOURCE_DIR) / "data" / "uav10-harsh";
  const Json manifest = Json::ParseFile((committed / "dataset.json").string());
  const Json* generator = manifest.Find("generator");
  ASSERT_NE(generator, nullptr);
  ASSERT_EQ(generator->Find("preset")->string(), "harsh");
  const fs::path regenerated = dir_ / "uav10-harsh";
  SimulationOptions options;
  options.out_dir = regenerated.string();
  options.seed = static_cast<std::uint64_t>(generator->Find("seed")->number());
  options.count = static_cast<int>(generator->Find("count")->number());
  options.preset = "harsh";
  SimulateDataset(options);
  for (const fs::directory_entry& entry : fs::directory_iterator(committed)) {
    EXPECT_EQ(ReadText(entry.path()), ReadText(regenerated / entry.path().filename()))
        << entry.path();
  }
}

}  // namespace
}  // namespace adsbtrack
