#include "data/dataset.h"

#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <system_error>

#include "core/util/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/json.h"
#include "data/adsb_observation.h"
#include "data/flight_csv_writer.h"
#include "data/mission.h"
#include "data/scenario.h"
#include "data/traffic_preset.h"

namespace adsbtrack {

GeodeticPoint GroundStation() {
  GeodeticPoint station;
  station.lat_deg = kGroundStationLatDeg;
  station.lon_deg = kGroundStationLonDeg;
  station.alt_m = kGroundStationAltM;
  return station;
}

GaussKrugerGrid DatasetGrid() { return GaussKrugerGrid(kCentralMeridianDeg, GroundStation()); }

namespace {

std::string StationComment() {
  char text[160];
  std::snprintf(text, sizeof(text),
                "ground station lat_deg %.4f lon_deg %.4f alt_m %.1f, Gauss-Krueger "
                "central_meridian_deg %.1f",
                kGroundStationLatDeg, kGroundStationLonDeg, kGroundStationAltM,
                kCentralMeridianDeg);
  return text;
}

}  // namespace

std::string SplitForFlight(int index, int count) {
  int n_val = 0;
  int n_test = 0;
  if (count >= 3) {
    n_test = std::max(1, static_cast<int>(std::lround(0.1 * count)));
    n_val = std::max(1, static_cast<int>(std::lround(0.2 * count)));
  } else if (count == 2) {
    n_val = 1;
  }
  const int n_train = count - n_val - n_test;
  if (index < n_train) return "train";
  if (index < n_train + n_val) return "val";
  return "test";
}

std::string FlightFileName(int index, int count) {
  char name[32];
  std::snprintf(name, sizeof(name), count < 100 ? "flight%02d.csv" : "flight%03d.csv",
                index + 1);
  return name;
}

namespace {

namespace fs = std::filesystem;

// The options' checks (count, preset, noise_scale, out_dir: UsageError naming the flag),
// in the order the flags are reported; returns the preset.
TrafficPreset CheckedPreset(const SimulationOptions& options) {
  if (options.count < 1) throw UsageError("--count must be at least 1");
  if (options.count > 999) throw UsageError("--count must be at most 999");
  const std::optional<TrafficPreset> preset = TrafficPresetFromName(options.preset);
  if (!preset) {
    throw UsageError("--preset must be " + TrafficPresetList() + ", not '" + options.preset +
                     "'");
  }
  if (!(options.noise_scale > 0.0 && options.noise_scale <= 1000.0)) {
    throw UsageError("--noise_scale must be in (0, 1000]");
  }
  if (options.out_dir.empty()) throw UsageError("--out is required");
  return *preset;
}

void CreateOutDir(const std::string& out_dir) {
  std::error_code error;
  fs::create_directories(fs::path(out_dir), error);
  if (error || !fs::is_directory(fs::path(out_dir))) {
    throw UsageError("--out: cannot create directory '" + out_dir + "'" +
                     (error ? ": " + error.message() : std::string()));
  }
}

// The dataset's name: the output directory's own name (a trailing slash ignored).
std::string DatasetName(const fs::path& out_dir) {
  fs::path normal = fs::absolute(out_dir).lexically_normal();
  if (normal.filename().empty()) normal = normal.parent_path();
  return normal.filename().string();
}

// A flight's summary: its files and draws, and the ranges (m), altitudes (m) and largest
// turn rate (deg/s) of its truth over every row.
FlightSummary SummariseFlight(const SimulationOptions& options, int index,
                              const Mission& mission, const FlightDraw& draw,
                              const std::vector<SimulatedRow>& rows) {
  FlightSummary summary;
  summary.file = FlightFileName(index, options.count);
  summary.split = SplitForFlight(index, options.count);
  summary.mission_type = mission.type;
  summary.aircraft_class = mission.aircraft_class;
  summary.noise_factor = draw.noise_factor;
  summary.rows = static_cast<int>(rows.size());
  summary.duration_s = rows.back().message.t_s - rows.front().message.t_s;
  summary.min_range_m = summary.max_range_m = rows.front().true_range_m;
  summary.min_true_alt_m = summary.max_true_alt_m = rows.front().message.true_alt_m;
  for (const SimulatedRow& row : rows) {
    summary.min_range_m = std::min(summary.min_range_m, row.true_range_m);
    summary.max_range_m = std::max(summary.max_range_m, row.true_range_m);
    summary.max_abs_turn_rate_dps =
        std::max(summary.max_abs_turn_rate_dps, std::abs(row.true_turn_rate_dps));
    summary.min_true_alt_m = std::min(summary.min_true_alt_m, row.message.true_alt_m);
    summary.max_true_alt_m = std::max(summary.max_true_alt_m, row.message.true_alt_m);
  }
  return summary;
}

// The flight CSV's comment lines: how it was generated, and the ground station.
std::vector<std::string> FlightComments(const SimulationOptions& options,
                                        const TrafficPreset& preset, int index,
                                        const Mission& mission, const FlightDraw& draw) {
  return {"adsbtrack simulate: flight " + std::to_string(index + 1) + " of " +
              std::to_string(options.count) + ", mission " + mission.type + ", preset " +
              options.preset +
              (options.noise_scale != 1.0 ? " x " + JsonNumber(options.noise_scale) : "") +
              (preset.records_flight_draws ? ", aircraft " + mission.aircraft_class +
                                                 ", noise_factor " +
                                                 JsonNumber(draw.noise_factor)
                                           : "") +
              ", seed " + std::to_string(options.seed),
          StationComment()};
}

// dataset.json's entry for a flight (class and noise factor only for presets that draw them).
Json ManifestFlightJson(const FlightSummary& summary, const TrafficPreset& preset) {
  Json flight = Json::Object();
  flight.Set("file", summary.file);
  flight.Set("split", summary.split);
  flight.Set("mission", summary.mission_type);
  if (preset.records_flight_draws) {
    flight.Set("aircraft_class", summary.aircraft_class);
    flight.Set("noise_factor", summary.noise_factor);
  }
  return flight;
}

// dataset.json: the name, the station and projection, the generator (to reproduce it) and
// the flights.
Json ManifestJson(const std::string& name, const SimulationOptions& options, Json flights) {
  Json manifest = Json::Object();
  manifest.Set("name", name);
  Json station = Json::Object();
  station.Set("lat_deg", kGroundStationLatDeg);
  station.Set("lon_deg", kGroundStationLonDeg);
  station.Set("alt_m", kGroundStationAltM);
  manifest.Set("ground_station", station);
  Json projection = Json::Object();
  projection.Set("central_meridian_deg", kCentralMeridianDeg);
  manifest.Set("projection", projection);
  Json generator = Json::Object();
  generator.Set("command", "adsbtrack simulate");
  // Seeds above 2^53 do not survive a JSON number: they are written as strings.
  if (options.seed <= (1ULL << 53)) {
    generator.Set("seed", static_cast<double>(options.seed));
  } else {
    generator.Set("seed", std::to_string(options.seed));
  }
  generator.Set("count", options.count);
  generator.Set("preset", options.preset);
  if (options.noise_scale != 1.0) generator.Set("noise_scale", options.noise_scale);
  manifest.Set("generator", generator);
  manifest.Set("flights", std::move(flights));
  return manifest;
}

}  // namespace

std::vector<FlightSummary> SimulateDataset(const SimulationOptions& options) {
  const TrafficPreset preset = CheckedPreset(options);
  const AdsbNoiseModel noise = preset.noise.Scaled(options.noise_scale);
  CreateOutDir(options.out_dir);
  const fs::path out_dir(options.out_dir);
  const GaussKrugerGrid grid = DatasetGrid();
  const std::string name = DatasetName(out_dir);

  std::vector<FlightSummary> summaries;
  std::vector<std::unique_ptr<AtomicFile>> outputs;
  Json flights = Json::Array();
  for (int index = 0; index < options.count; ++index) {
    const FlightDraw draw = DrawFlight(preset, options.seed, index);
    const Mission mission =
        GenerateMission(options.seed, index, ProfileOf(draw.aircraft_class));
    const FlightScenario scenario = FlightScenario::FromMission(mission);
    // paper and harsh: the model itself (factor 1 exactly), so their files stay as committed.
    const AdsbNoiseModel flight_noise =
        draw.noise_factor == 1.0 ? noise : noise.Scaled(draw.noise_factor);
    const std::vector<SimulatedRow> rows =
        ObserveFlight(scenario, grid, flight_noise, options.seed, index);
    const FlightSummary summary = SummariseFlight(options, index, mission, draw, rows);

    // Every flight and dataset.json are committed together at the end (CommitAll): a
    // failure (a full disk) leaves none of them, not flights without their manifest.
    outputs.push_back(std::make_unique<AtomicFile>((out_dir / summary.file).string()));
    outputs.back()->stream()
        << FormatFlightCsv(rows, FlightComments(options, preset, index, mission, draw));
    outputs.back()->Finish();
    LOG(INFO) << "simulate: " << summary.file << " (" << summary.split << ", "
              << summary.mission_type << "): " << summary.rows << " rows, "
              << summary.duration_s << " s, range " << std::lround(summary.min_range_m) << "-"
              << std::lround(summary.max_range_m) << " m, max turn rate "
              << summary.max_abs_turn_rate_dps << " deg/s";
    flights.Append(ManifestFlightJson(summary, preset));
    summaries.push_back(summary);
  }

  outputs.push_back(std::make_unique<AtomicFile>((out_dir / "dataset.json").string()));
  outputs.back()->stream() << ManifestJson(name, options, std::move(flights)).Dump();
  std::vector<AtomicFile*> files;
  for (const std::unique_ptr<AtomicFile>& output : outputs) files.push_back(output.get());
  CommitAll(files);
  return summaries;
}

}  // namespace adsbtrack
