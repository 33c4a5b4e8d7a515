#include "core/io/position_velocity_merger.h"

#include <cmath>

namespace adsbtrack {

PositionVelocityMerger::PositionVelocityMerger(double max_velocity_age_s, FeedReport* report,
                                               SbsMessageSink* sink)
    : max_velocity_age_s_(max_velocity_age_s), report_(report), sink_(sink) {}

PositionVelocityMerger::AircraftMerge& PositionVelocityMerger::State(const std::string& icao24,
                                                                     double t_s) {
  AircraftMerge& aircraft = merge_[icao24];
  if (!(aircraft.latest_t_s >= t_s)) aircraft.latest_t_s = t_s;
  return aircraft;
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
    ++report_->positions_without_velocity;  // superseded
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
      ++report_->positions_without_velocity;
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

size_t PositionVelocityMerger::DropSilent(double before_t_s) {
  size_t dropped = 0;
  for (auto it = merge_.begin(); it != merge_.end();) {
    if (it->second.latest_t_s < before_t_s) {
      if (it->second.has_pending) {
        ++report_->positions_without_velocity;
        --pending_;
      }
      it = merge_.erase(it);
      ++dropped;
    } else {
      ++it;
    }
  }
  return dropped;
}

void PositionVelocityMerger::Finish() {
  for (const auto& entry : merge_) {
    if (entry.second.has_pending) ++report_->positions_without_velocity;
  }
  merge_.clear();
  pending_ = 0;
}

}  // namespace adsbtrack
