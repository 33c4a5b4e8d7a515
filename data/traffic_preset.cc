#include "data/traffic_preset.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "data/random.h"

namespace adsbtrack {

const std::vector<std::string>& TrafficPresetNames() {
  static const std::vector<std::string> kNames = {"paper", "harsh", "light", "airliner",
                                                  "broad"};
  return kNames;
}

std::string TrafficPresetList() {
  std::string list;
  for (const std::string& name : TrafficPresetNames()) {
    list += (list.empty() ? "" : " | ") + name;
  }
  return list;
}

std::optional<TrafficPreset> TrafficPresetFromName(const std::string& name) {
  TrafficPreset preset;
  preset.name = name;
  preset.noise = AdsbNoiseModel::Paper();
  if (name == "paper" || name == "harsh") {
    preset.noise = *AdsbNoiseModel::FromPreset(name);
    preset.classes = {AircraftClass::kUav};
    preset.records_flight_draws = false;
  } else if (name == "light") {
    preset.classes = {AircraftClass::kLight};
  } else if (name == "airliner") {
    preset.classes = {AircraftClass::kAirliner};
  } else if (name == "broad") {
    preset.classes = {AircraftClass::kUav, AircraftClass::kLight, AircraftClass::kAirliner};
    preset.random_noise_factor = true;
  } else {
    return std::nullopt;
  }
  return preset;
}

FlightDraw DrawFlight(const TrafficPreset& preset, std::uint64_t seed, int flight_index) {
  FlightDraw draw;
  draw.aircraft_class = preset.classes.front();
  if (preset.classes.size() > 1) {
    std::mt19937_64 engine = MakeEngine(seed, flight_index, RandomSource::kAircraftClass);
    const int count = static_cast<int>(preset.classes.size());
    const int index = static_cast<int>(std::floor(count * UniformOpen01(engine)));
    draw.aircraft_class = preset.classes[static_cast<size_t>(std::min(index, count - 1))];
  }
  if (preset.random_noise_factor) {
    std::mt19937_64 engine = MakeEngine(seed, flight_index, RandomSource::kNoiseFactor);
    draw.noise_factor =
        std::exp(Uniform(engine, std::log(kMinNoiseFactor), std::log(kMaxNoiseFactor)));
  }
  return draw;
}

}  // namespace adsbtrack
