#include "core/io/modes/modes_decoder.h"

#include <cmath>
#include <string>
#include <utility>

#include "core/util/errors.h"

namespace adsbtrack::modes {
namespace {

constexpr double kMetresPerFoot = 0.3048;
constexpr double kMpsPerKnot = 1852.0 / 3600.0;
constexpr double kMpsPerFootPerMinute = 0.3048 / 60.0;
constexpr double kDegPerRad = 57.295779513082320876798;

double FeetToMetres(std::optional<int> feet) {
  return feet ? *feet * kMetresPerFoot : kNaN;
}

bool PositiveFinite(double value) { return std::isfinite(value) && value > 0.0; }

}  // namespace

void ValidateDecoderOptions(const DecoderOptions& options) {
  if (!PositiveFinite(options.max_pair_age_s)) {
    throw UsageError("max_pair_age_s: must be finite and > 0, got " +
                     std::to_string(options.max_pair_age_s));
  }
  if (!PositiveFinite(options.max_reference_age_s)) {
    throw UsageError("max_reference_age_s: must be finite and > 0, got " +
                     std::to_string(options.max_reference_age_s));
  }
  if (options.receiver && !(std::fabs(options.receiver->lat_deg) <= 90.0 &&
                            std::fabs(options.receiver->lon_deg) <= 180.0)) {
    throw UsageError("receiver: latitude must be in [-90, 90] and longitude in [-180, 180] deg");
  }
}

Decoder::Decoder(DecoderOptions options) : options_(std::move(options)) {
  ValidateDecoderOptions(options_);
}

template <typename Body>
void Decoder::Fill(const Message& message, double t_s, const Aircraft& aircraft, Body&& body,
                   Record* record) {
  record->t_s = t_s;
  record->icao24 = message.icao24;
  record->non_icao_address = message.non_icao_address;
  record->accuracy = aircraft.accuracy;
  record->body = std::forward<Body>(body);
}

Outcome Decoder::Decode(const Frame& frame, double t_s, Record* record) {
  Message message;
  Outcome outcome = DecodeMessage(frame, &message);
  if (IsRecordOutcome(outcome)) {
    Aircraft& aircraft = Heard(message.icao24);
    aircraft.latest_t_s = std::fmax(aircraft.latest_t_s, t_s);
    if (const auto* id = std::get_if<IdentificationFields>(&message.fields)) {
      IdentificationRecord body;
      body.callsign = id->callsign.substr(0, id->callsign.find_last_not_of(' ') + 1);
      body.category_set = id->category_set;
      body.category = id->category;
      Fill(message, t_s, aircraft, std::move(body), record);
    } else if (const auto* position = std::get_if<AirbornePositionFields>(&message.fields)) {
      outcome = Position(message, *position, t_s, &aircraft, record);
    } else if (const auto* velocity = std::get_if<AirborneVelocityFields>(&message.fields)) {
      outcome = Velocity(message, *velocity, t_s, &aircraft, record);
    } else if (const auto* state = std::get_if<TargetStateFields>(&message.fields)) {
      ApplyTargetState(*state, &aircraft);
      Fill(message, t_s, aircraft, *state, record);
    } else if (const auto* status = std::get_if<OperationalStatusFields>(&message.fields)) {
      ApplyOperationalStatus(*status, &aircraft);
      Fill(message, t_s, aircraft, *status, record);
    }
  }
  counts_.Add(outcome);
  return outcome;
}

void Decoder::ApplyTargetState(const TargetStateFields& state, Aircraft* aircraft) {
  Accuracy& accuracy = aircraft->accuracy;
  accuracy.nac_p = state.nac_p;
  accuracy.sil = state.sil;
  accuracy.sil_per_sample = state.sil_per_sample;
  accuracy.nic_baro = state.nic_baro;
}

void Decoder::ApplyOperationalStatus(const OperationalStatusFields& status,
                                     Aircraft* aircraft) {
  Accuracy& accuracy = aircraft->accuracy;
  accuracy.version = status.version;
  if (status.version >= 1) {
    accuracy.nic_supplement_a = status.nic_supplement_a;
    accuracy.nac_p = status.nac_p;
    accuracy.sil = status.sil;
    accuracy.nic_baro = status.nic_baro;
    accuracy.baq = status.baq;
    accuracy.gva = status.gva;
    accuracy.sil_per_sample = status.sil_per_sample;
    aircraft->heading_magnetic = status.heading_magnetic;
  }
  UpdatePositionCategories(aircraft);
}

void Decoder::UpdatePositionCategories(Aircraft* aircraft) {
  Accuracy& accuracy = aircraft->accuracy;
  if (!aircraft->position_type_code) return;
  const int type_code = *aircraft->position_type_code;
  if (accuracy.version == 1 || accuracy.version == 2) {
    accuracy.nuc_p.reset();
    accuracy.nic = NicFromTypeCode(type_code, *accuracy.version,
                                   accuracy.nic_supplement_a.value_or(false),
                                   aircraft->nic_supplement_b);
  } else {
    accuracy.nic.reset();
    accuracy.nuc_p = NucpFromTypeCode(type_code);
  }
}

Outcome Decoder::Position(const Message& message, const AirbornePositionFields& fields,
                          double t_s, Aircraft* aircraft, Record* record) {
  const CprFrame cpr{fields.odd, fields.lat_cpr, fields.lon_cpr};
  CprHeard& mine = fields.odd ? aircraft->odd : aircraft->even;
  const CprHeard& other = fields.odd ? aircraft->even : aircraft->odd;
  mine.heard = true;
  mine.t_s = t_s;
  mine.frame = cpr;
  aircraft->position_type_code = message.type_code;
  aircraft->nic_supplement_b = fields.nic_supplement_b;
  UpdatePositionCategories(aircraft);

  LatLon position;
  CprMethod method = CprMethod::kGlobal;
  bool decoded = false;
  Outcome failure = Outcome::kNoCprPair;
  if (other.heard) {
    if (std::fabs(t_s - other.t_s) <= options_.max_pair_age_s) {
      const CprStatus status = fields.odd ? CprDecodeGlobal(other.frame, cpr, true, &position)
                                          : CprDecodeGlobal(cpr, other.frame, false, &position);
      decoded = status == CprStatus::kOk;
      if (status == CprStatus::kZoneMismatch) failure = Outcome::kCprZoneMismatch;
      if (status == CprStatus::kLatitudeOutOfRange) failure = Outcome::kCprLatitudeOutOfRange;
    } else {
      failure = Outcome::kCprPairTooFarApart;
    }
  }
  if (!decoded) {
    std::optional<LatLon> reference;
    if (aircraft->has_position &&
        std::fabs(t_s - aircraft->position_t_s) <= options_.max_reference_age_s) {
      reference = aircraft->position;
      method = CprMethod::kLocalAircraft;
    } else if (options_.receiver) {
      reference = options_.receiver;
      method = CprMethod::kLocalReceiver;
    }
    if (reference) {
      decoded = CprDecodeLocal(cpr, *reference, &position) == CprStatus::kOk;
      if (!decoded) failure = Outcome::kLocalDecodeRejected;
    }
  }
  if (!decoded) return failure;

  aircraft->has_position = true;
  aircraft->position_t_s = t_s;
  aircraft->position = position;
  PositionRecord body;
  body.lat_deg = position.lat_deg;
  body.lon_deg = position.lon_deg;
  const bool gnss_height = message.type_code >= 20;
  (gnss_height ? body.alt_geo_m : body.alt_baro_m) = FeetToMetres(fields.altitude_ft);
  if (!fields.altitude_ft) ++positions_without_altitude_;
  body.type_code = message.type_code;
  body.odd = fields.odd;
  body.method = method;
  body.surveillance_status = fields.surveillance_status;
  Fill(message, t_s, *aircraft, body, record);
  return Outcome::kPosition;
}

Outcome Decoder::Velocity(const Message& message, const AirborneVelocityFields& fields,
                          double t_s, Aircraft* aircraft, Record* record) {
  aircraft->accuracy.nac_v = fields.nac_v;
  VelocityRecord body;
  body.supersonic = fields.supersonic();
  if (fields.ground_referenced()) {
    if (!fields.v_east_kt || !fields.v_north_kt) return Outcome::kVelocityUnavailable;
    body.kind = VelocityKind::kGroundVelocity;
    body.v_east_mps = *fields.v_east_kt * kMpsPerKnot;
    body.v_north_mps = *fields.v_north_kt * kMpsPerKnot;
    body.ground_speed_mps = std::hypot(body.v_east_mps, body.v_north_mps);
    double track_deg = std::atan2(body.v_east_mps, body.v_north_mps) * kDegPerRad;
    if (track_deg < 0.0) track_deg += 360.0;
    body.track_deg = track_deg >= 360.0 ? 0.0 : track_deg;
  } else {
    if (!fields.airspeed_kt) return Outcome::kVelocityUnavailable;
    body.kind = VelocityKind::kAirspeedHeading;
    body.airspeed_mps = *fields.airspeed_kt * kMpsPerKnot;
    body.true_airspeed = fields.true_airspeed;
    if (fields.heading_deg) body.heading_deg = *fields.heading_deg;
    if (aircraft->heading_magnetic) {
      body.heading_reference = *aircraft->heading_magnetic ? HeadingReference::kMagneticNorth
                                                           : HeadingReference::kTrueNorth;
    }
  }
  if (fields.vertical_rate_fpm) {
    body.vertical_rate_mps = *fields.vertical_rate_fpm * kMpsPerFootPerMinute;
  }
  body.vertical_rate_source = fields.vertical_rate_source;
  if (fields.gnss_minus_baro_ft) body.gnss_minus_baro_m = *fields.gnss_minus_baro_ft * kMetresPerFoot;
  Fill(message, t_s, *aircraft, body, record);
  return Outcome::kVelocity;
}

Decoder::Aircraft& Decoder::Heard(std::uint32_t icao24) {
  auto [it, inserted] = aircraft_.try_emplace(icao24);
  if (max_aircraft_ == 0) return it->second;
  if (!inserted) {
    recency_.splice(recency_.end(), recency_, it->second.recency);
    return it->second;
  }
  it->second.recency = recency_.insert(recency_.end(), icao24);
  while (aircraft_.size() > max_aircraft_) {  // the front is never the new entry (N >= 1)
    const auto oldest = aircraft_.find(recency_.front());
    recency_.pop_front();
    if (oldest == aircraft_.end()) continue;  // never: every address is listed once
    aircraft_.erase(oldest);
    ++evicted_;
  }
  return it->second;  // unordered_map nodes: erasing others leaves the reference valid
}

std::size_t Decoder::DropSilent(double before_t_s) {
  std::size_t dropped = 0;
  for (auto it = aircraft_.begin(); it != aircraft_.end();) {
    if (it->second.latest_t_s < before_t_s) {
      if (max_aircraft_ > 0) recency_.erase(it->second.recency);
      it = aircraft_.erase(it);
      ++dropped;
    } else {
      ++it;
    }
  }
  return dropped;
}

}  // namespace adsbtrack::modes
