// Simulation presets: which aircraft classes fly (data/aircraft_class.h) and which ADS-B
// noise model observes them (data/adsb_observation.h).
//
//   paper     UAV missions, the paper's noise;
//   harsh     UAV missions, the harsh noise (drops, jitter, outliers, quantisation);
//   light     light-aircraft missions, the paper's noise;
//   airliner  airliner missions, the paper's noise;
//   broad     per flight a class drawn uniformly from {uav, light, airliner}
//             (RandomSource::kAircraftClass: class = floor(3 U)) and the paper's noise
//             with every sigma times a factor f = exp(U(ln(1/3), ln 3)), log-uniform in
//             [1/3, 3] (RandomSource::kNoiseFactor).
// The mission type stays kMissionTypes[flight_index % 4] in every preset. The two new
// streams are drawn only by presets that use them, so paper and harsh are unchanged.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "data/adsb_observation.h"
#include "data/aircraft_class.h"

namespace adsbtrack {

inline constexpr double kMinNoiseFactor = 1.0 / 3.0;
inline constexpr double kMaxNoiseFactor = 3.0;

struct TrafficPreset {
  std::string name;
  AdsbNoiseModel noise;
  std::vector<AircraftClass> classes;  // drawn uniformly per flight (one entry: every flight)
  bool random_noise_factor = false;    // per-flight factor in [1/3, 3]
  // paper and harsh write no per-flight class or factor (their files stay as committed).
  bool records_flight_draws = true;
};

// What one flight of a preset flies and how noisy its observations are.
struct FlightDraw {
  AircraftClass aircraft_class = AircraftClass::kUav;
  double noise_factor = 1.0;  // times every sigma of the preset's noise model
};

// "paper", "harsh", "light", "airliner", "broad".
const std::vector<std::string>& TrafficPresetNames();
// "paper | harsh | light | airliner | broad", for messages and --help.
std::string TrafficPresetList();
std::optional<TrafficPreset> TrafficPresetFromName(const std::string& name);

FlightDraw DrawFlight(const TrafficPreset& preset, std::uint64_t seed, int flight_index);

}  // namespace adsbtrack
