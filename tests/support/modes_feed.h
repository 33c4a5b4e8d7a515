// Simulated flights (data/uav10, written by `adsbtrack simulate`) as the raw Mode S a
// receiver serves, through the project's encoder (core/io/modes/encoder.h): per flight a
// version 2 operational status (TC 31) with its NACp first, then per message a ground
// velocity (with its NACv) and an airborne position, even and odd in turn, at the message's
// observed values, each stamped with the 12 MHz counter of its time. The flights interleave
// in time order, aircraft i at address 0x4b0000 + i.
// With every interval under the CPR pair age (10 s), each aircraft's first position has no
// pair and every other one decodes and merges with the velocity of its own time:
//   estimates = positions - aircraft, velocity records = positions, ignored = statuses.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "core/io/flight_csv.h"
#include "core/io/modes/encoder.h"

namespace adsbtrack::testing {

struct ModesFeed {
  std::vector<modes::Frame> frames;  // in time order
  std::int64_t positions = 0, velocities = 0, statuses = 0;
  int aircraft = 0;
};

inline Flight UavFlight(int number) {
  char name[32];
  std::snprintf(name, sizeof(name), "/data/uav10/flight%02d.csv", number);
  ReadReport report;
  return ReadFlightCsv(std::string(ADSBTRACK_SOURCE_DIR) + name, CsvReadOptions(), &report);
}

// The operational status every test feed sends: version 2 with NACp `nac_p`, NIC
// supplement A clear, GVA 2, SIL 3 per hour, NICbaro set, headings to true north.
inline modes::OperationalStatusFields Version2Status(int nac_p) {
  modes::OperationalStatusFields status;
  status.version = 2;
  status.nac_p = nac_p;
  status.nic_supplement_a = false;
  status.gva = 2;
  status.sil = 3;
  status.nic_baro = true;
  status.heading_magnetic = false;
  status.sil_per_sample = false;
  return status;
}

// nac_p 0: no operational status is sent. `max_messages` per flight (0: all).
inline ModesFeed EncodeFlights(const std::vector<Flight>& flights, int nac_p, int nac_v,
                               std::size_t max_messages = 0) {
  struct Timed {
    double t_s;
    modes::Frame frame;
  };
  std::vector<Timed> timed;
  ModesFeed feed;
  constexpr double kDeg = M_PI / 180.0;
  for (std::size_t i = 0; i < flights.size(); ++i) {
    const std::uint32_t icao24 = 0x4b0000 + static_cast<std::uint32_t>(i);
    const auto& messages = flights[i].messages;
    const std::size_t n =
        max_messages > 0 ? std::min(max_messages, messages.size()) : messages.size();
    if (nac_p > 0 && n > 0) {
      timed.push_back(
          {messages[0].t_s - 0.01, modes::EncodeOperationalStatus(icao24, Version2Status(nac_p))});
      ++feed.statuses;
    }
    modes::VelocityEncoding velocity;
    velocity.nac_v = nac_v;
    for (std::size_t k = 0; k < n; ++k) {
      const AdsbMessage& m = messages[k];
      const double v_h = m.speed_mps * std::cos(m.pitch_deg * kDeg);
      const double v_z = m.speed_mps * std::sin(m.pitch_deg * kDeg);
      timed.push_back({m.t_s, modes::EncodeGroundVelocity(icao24, v_h * std::sin(m.heading_deg * kDeg),
                                                          v_h * std::cos(m.heading_deg * kDeg),
                                                          v_z, velocity)});
      timed.push_back({m.t_s, modes::EncodeAirbornePosition(icao24, m.lat_deg, m.lon_deg, m.alt_m,
                                                            k % 2 == 1)});
      ++feed.velocities;
      ++feed.positions;
    }
    ++feed.aircraft;
  }
  std::stable_sort(timed.begin(), timed.end(),
                   [](const Timed& a, const Timed& b) { return a.t_s < b.t_s; });
  const double t0_s = timed.empty() ? 0.0 : timed.front().t_s;
  for (Timed& entry : timed) {
    entry.frame.ticks_12mhz =
        1'000'000'000ULL + static_cast<std::uint64_t>(std::llround((entry.t_s - t0_s) * 12e6));
    feed.frames.push_back(entry.frame);
  }
  return feed;
}

inline std::string AvrText(const std::vector<modes::Frame>& frames) {
  std::string text;
  for (const modes::Frame& frame : frames) text += modes::AvrLineOf(frame) + "\n";
  return text;
}

inline std::string BeastBytes(const std::vector<modes::Frame>& frames) {
  std::string bytes;
  for (const modes::Frame& frame : frames) {
    const std::vector<std::uint8_t> b = modes::BeastBytesOf(frame);
    bytes.append(b.begin(), b.end());
  }
  return bytes;
}

}  // namespace adsbtrack::testing
