#include "core/io/modes_record_router.h"

#include <cmath>
#include <cstdio>
#include <iterator>
#include <variant>

#include "core/io/modes/accuracy.h"
#include "core/track/callsign.h"

namespace adsbtrack {

std::string Icao24Hex(std::uint32_t address) {
  char buffer[8];
  std::snprintf(buffer, sizeof(buffer), "%06x", address & 0xffffffu);
  return buffer;
}

ModesRecordRouter::ModesRecordRouter(double max_velocity_age_s, FeedReport* report,
                                     SbsMessageSink* sink, BroadcastLog* log,
                                     AltitudeSource altitude)
    : report_(report), log_(log), altitude_(altitude), max_difference_age_s_(max_velocity_age_s),
      merger_(max_velocity_age_s, report, sink) {}

size_t ModesRecordRouter::DropSilent(double before_s, double before_t_s) {
  for (auto it = differences_.begin(); it != differences_.end();) {
    it = it->second.t_s < before_t_s ? differences_.erase(it) : std::next(it);
  }
  return merger_.DropSilent(before_s);
}

void ModesRecordRouter::Route(const modes::Record& record, int line) {
  const auto* p = std::get_if<modes::PositionRecord>(&record.body);
  const auto* v = std::get_if<modes::VelocityRecord>(&record.body);
  if (p == nullptr && v == nullptr) {
    if (const auto* id = std::get_if<modes::IdentificationRecord>(&record.body)) {
      // Its callsign is the aircraft's from now on (A-Z, 0-9: always one).
      Callsign callsign;
      if (ParseCallsign(id->callsign, &callsign)) {
        merger_.Identification(Icao24Hex(record.icao24), record.t_s, callsign);
      }
    }
    ++report_->ignored_records;  // identification, status
    return;
  }
  const std::string icao24 = Icao24Hex(record.icao24);
  if (log_ != nullptr) log_->Add(icao24, record.t_s, modes::BroadcastSigmasOf(record.accuracy));
  if (p != nullptr) {
    AdsbMessage m;
    m.source_line = line;
    m.t_s = record.t_s;
    m.lat_deg = p->lat_deg;
    m.lon_deg = p->lon_deg;
    const bool has_geo = std::isfinite(p->alt_geo_m);
    switch (altitude_) {
      case AltitudeSource::kGeometricElseBarometric:
        m.alt_m = has_geo ? p->alt_geo_m : p->alt_baro_m;
        if (!has_geo && std::isfinite(p->alt_baro_m)) ++report_->altitude_fallbacks;
        break;
      case AltitudeSource::kGeometric:
        m.alt_m = p->alt_geo_m;
        if (!has_geo && std::isfinite(p->alt_baro_m)) {
          const auto it = differences_.find(record.icao24);
          if (it != differences_.end() &&
              std::fabs(record.t_s - it->second.t_s) <= max_difference_age_s_) {
            m.alt_m = p->alt_baro_m + it->second.gnss_minus_baro_m;
          }
        }
        break;
      case AltitudeSource::kBarometric: m.alt_m = p->alt_baro_m; break;
    }
    if (altitude_ != AltitudeSource::kGeometricElseBarometric && !std::isfinite(m.alt_m)) {
      ++report_->altitude_unavailable;
    }
    if (!(m.alt_m >= kMinAltitudeM && m.alt_m <= kMaxAltitudeM)) {
      ++report_->ignored_records;
      return;
    }
    merger_.Position(icao24, m);
    return;
  }
  if (altitude_ == AltitudeSource::kGeometric && std::isfinite(v->gnss_minus_baro_m)) {
    differences_[record.icao24] = {record.t_s, v->gnss_minus_baro_m};
  }
  if (v->kind == modes::VelocityKind::kGroundVelocity && std::isfinite(v->ground_speed_mps) &&
      std::isfinite(v->track_deg) && std::isfinite(v->vertical_rate_mps)) {
    ++report_->velocity_records;
    merger_.Velocity(icao24, {record.t_s, v->ground_speed_mps, v->track_deg,
                              v->vertical_rate_mps});
    return;
  }
  ++report_->ignored_records;  // airspeed and heading, or no vertical rate
}

}  // namespace adsbtrack
