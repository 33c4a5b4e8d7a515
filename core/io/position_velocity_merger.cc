#include "core/io/position_velocity_merger.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace adsbtrack {

PositionVelocityMerger::PositionVelocityMerger(double max_velocity_age_s, FeedReport* report,
                                               SbsMessageSink* sink)
    : max_velocity_age_s_(max_velocity_age_s), report_(report), sink_(sink) {}

PositionVelocityMerger::AircraftMerge& PositionVelocityMerger::State(const std::string& icao24,
                                                                     double t_s) {
  auto [it, inserted] = merge_.try_emplace(icao24);
  AircraftMerge& aircraft = it->second;
  if (clock_ != nullptr) {
    clock_->Offer(t_s);
    aircraft.heard_s = clock_->elapsed_s();
  } else if (!(aircraft.heard_s >= t_s)) {
    aircraft.heard_s = t_s;
  }
  if (max_aircraft_ > 0) {
    if (inserted) {
      aircraft.recency = recency_.insert(recency_.end(), &it->first);
      while (merge_.size() > max_aircraft_) {
        const auto oldest = merge_.find(*recency_.front());
        if (oldest == merge_.end()) break;  // never: every key is listed once
        ++evicted_;
        Forget(oldest);
      }
    } else {
      recency_.splice(recency_.end(), recency_, aircraft.recency);
    }
  }
  return aircraft;
}

void PositionVelocityMerger::Forget(std::unordered_map<std::string, AircraftMerge>::iterator it) {
  if (it->second.has_pending) {
    ++report_->positions_without_velocity;
    --pending_;
  }
  if (max_aircraft_ > 0) recency_.erase(it->second.recency);
  merge_.erase(it);
}

void PositionVelocityMerger::Identification(const std::string& icao24, double t_s,
                                            const Callsign& callsign) {
  AircraftMerge& aircraft = State(icao24, t_s);
  if (!callsign.empty()) aircraft.callsign = callsign;
}

void PositionVelocityMerger::Position(const std::string& icao24, const AdsbMessage& position) {
  AircraftMerge& aircraft = State(icao24, position.t_s);
  AdsbMessage m = position;
  if (m.callsign.empty()) m.callsign = aircraft.callsign;
  if (aircraft.has_velocity && std::fabs(m.t_s - aircraft.velocity.t_s) <= max_velocity_age_s_) {
    Emit(icao24, m, aircraft.velocity);
    return;
  }
  if (aircraft.has_pending) {
    EmitAlone(icao24, aircraft.pending);  // superseded: no velocity can come before m
  } else {
    ++pending_;
  }
  aircraft.pending = m;
  aircraft.has_pending = true;
}

void PositionVelocityMerger::Velocity(const std::string& icao24, const VelocityMessage& v) {
  AircraftMerge& aircraft = State(icao24, v.t_s);
  if (aircraft.has_pending) {
    aircraft.has_pending = false;
    --pending_;
    if (std::fabs(v.t_s - aircraft.pending.t_s) <= max_velocity_age_s_) {
      Emit(icao24, aircraft.pending, v);
    } else {
      EmitAlone(icao24, aircraft.pending);
    }
  }
  aircraft.velocity = v;
  aircraft.has_velocity = true;
}

void PositionVelocityMerger::Emit(const std::string& icao24, AdsbMessage message,
                                  const VelocityMessage& velocity) {
  message.speed_mps = velocity.speed_mps;
  message.heading_deg = velocity.track_deg;
  message.vrate_mps = velocity.vrate_mps;
  sink_->Message(icao24, message);
}

size_t PositionVelocityMerger::DropSilent(double before_s) {
  size_t dropped = 0;
  for (auto it = merge_.begin(); it != merge_.end();) {
    if (it->second.heard_s < before_s) {
      Forget(it++);
      ++dropped;
    } else {
      ++it;
    }
  }
  return dropped;
}

void PositionVelocityMerger::EmitAlone(const std::string& icao24, const AdsbMessage& position) {
  ++report_->velocity_unavailable;
  Emit(icao24, position, VelocityMessage{});
}

void PositionVelocityMerger::Finish() {
  // In time order, then by address: the output does not depend on the map's order.
  std::vector<const std::pair<const std::string, AircraftMerge>*> waiting;
  for (const auto& entry : merge_) {
    if (entry.second.has_pending) waiting.push_back(&entry);
  }
  std::sort(waiting.begin(), waiting.end(), [](const auto* a, const auto* b) {
    if (a->second.pending.t_s != b->second.pending.t_s) {
      return a->second.pending.t_s < b->second.pending.t_s;
    }
    return a->first < b->first;
  });
  for (const auto* entry : waiting) EmitAlone(entry->first, entry->second.pending);
  merge_.clear();
  recency_.clear();
  pending_ = 0;
}

}  // namespace adsbtrack
