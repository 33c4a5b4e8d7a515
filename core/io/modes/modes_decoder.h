// The per-aircraft Mode S decoder: a stream of timed DF17/18 messages in, timed records out
// (positions, velocities, identifications, and the TC 29 / TC 31 status that sets the
// aircraft's accuracy categories), each with the aircraft's latest categories (accuracy.h).
//
// Positions (TC 9-18, 20-22), CPR (cpr.h), for the message at t_s of CPR format i:
//   1. global: the aircraft's latest message of the other format, at t_o, with
//      |t_s - t_o| <= max_pair_age_s, decodes this message's position;
//   2. else (no such message, pair too far apart, zone mismatch, latitude out of range)
//      local: from the aircraft's last decoded position if no older than
//      max_reference_age_s, else from `receiver` when given;
//   3. else the message is counted under the reason of step 1 (kNoCprPair,
//      kCprPairTooFarApart, kCprZoneMismatch, kCprLatitudeOutOfRange), or
//      kLocalDecodeRejected when a local decode was tried and refused.
//   Each decoded position becomes the aircraft's reference. Altitude: alt_baro_m for TC
//   9-18, alt_geo_m (GNSS height above the WGS84 ellipsoid) for TC 20-22, NaN when the code
//   says none (the position is still emitted; counted in positions_without_altitude).
// Velocities (TC 19): subtypes 1, 2 give the ground velocity (east, north, ground speed,
//   track from true north in [0, 360)); subtypes 3, 4 the airspeed and heading, flagged
//   kAirspeedHeading (no ground velocity: wind unknown). A message without east and north
//   (1, 2) or without airspeed (3, 4) is kVelocityUnavailable. The vertical rate is
//   NaN when absent, with its source (barometric or GNSS).
// Accuracy: every record carries its aircraft's categories after the message (NUCp or NIC,
//   NACp, NACv, SIL, version); the filter's per-axis horizontal sigmas are
//   HorizontalPositionSigmaM(record.accuracy) and HorizontalVelocitySigmaMps (accuracy.h).
// Units: 1 ft = 0.3048 m, 1 kt = 1852/3600 m/s, 1 ft/min = 0.3048/60 m/s.
// Time: t_s is whatever the caller gives (UNIX seconds: the arrival time, or TickClock's
// counter time). The decoder never reorders; every age is |t_s - t|, so a message slightly
// out of order still pairs.
//
// Memory: one small entry per aircraft heard; DropSilent forgets aircraft gone quiet. With
// set_max_aircraft(N), at most N entries: a new aircraft beyond N evicts the least recently
// heard one (its CPR pair and reference; a later message of it starts afresh, as after
// DropSilent), counted in evicted(). `track` sets its --max_aircraft.
//
// WARNING 1: the local decode trusts its reference (cpr.h WARNING 1). A receiver reference
//   decodes wrongly beyond half a zone (about 180 NM) from the receiver: give one only
//   for a receiver whose range is shorter.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <list>
#include <optional>
#include <string>
#include <unordered_map>
#include <variant>

#include "core/io/modes/accuracy.h"
#include "core/io/modes/cpr.h"
#include "core/io/modes/frame.h"
#include "core/io/modes/message.h"
#include "core/io/modes/outcome.h"

namespace adsbtrack::modes {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct DecoderOptions {
  double max_pair_age_s = 10.0;       // even/odd messages at most this far apart, s
  double max_reference_age_s = 30.0;  // a decoded position serves local decoding this long, s
  std::optional<LatLon> receiver;     // local reference for aircraft without one
};

// Throws UsageError (core/util/errors.h) naming the bad option: ages must be finite and
// > 0, the receiver inside [-90, 90] x [-180, 180].
void ValidateDecoderOptions(const DecoderOptions& options);

enum class CprMethod { kGlobal, kLocalAircraft, kLocalReceiver };

struct PositionRecord {
  double lat_deg = kNaN;     // WGS84
  double lon_deg = kNaN;     // WGS84, [-180, 180)
  double alt_baro_m = kNaN;  // pressure altitude (1013.25 hPa), TC 9-18
  double alt_geo_m = kNaN;   // GNSS height above the ellipsoid, TC 20-22
  int type_code = 0;
  bool odd = false;          // CPR format of the message
  CprMethod method = CprMethod::kGlobal;
  int surveillance_status = 0;
};

enum class VelocityKind { kGroundVelocity, kAirspeedHeading };
enum class HeadingReference { kUnknown, kTrueNorth, kMagneticNorth };

struct VelocityRecord {
  VelocityKind kind = VelocityKind::kGroundVelocity;
  bool supersonic = false;
  // kGroundVelocity.
  double v_east_mps = kNaN, v_north_mps = kNaN;
  double ground_speed_mps = kNaN;
  double track_deg = kNaN;       // clockwise from true north, [0, 360)
  // kAirspeedHeading.
  double airspeed_mps = kNaN;
  bool true_airspeed = false;    // false: indicated airspeed
  double heading_deg = kNaN;     // NaN when the message says none
  HeadingReference heading_reference = HeadingReference::kUnknown;  // TC 31 HRD
  // Both.
  double vertical_rate_mps = kNaN;  // positive up
  VerticalRateSource vertical_rate_source = VerticalRateSource::kGnss;
  double gnss_minus_baro_m = kNaN;  // GNSS height minus barometric altitude
};

struct IdentificationRecord {
  std::string callsign;  // trailing spaces removed
  char category_set = 'A';
  int category = 0;
};

struct Record {
  double t_s = kNaN;
  std::uint32_t icao24 = 0;
  bool non_icao_address = false;  // DF18 CF 1
  Accuracy accuracy;              // the aircraft's categories after this message
  std::variant<PositionRecord, VelocityRecord, IdentificationRecord, TargetStateFields,
               OperationalStatusFields>
      body;
};

class Decoder {
 public:
  // Throws UsageError for bad options (ValidateDecoderOptions).
  explicit Decoder(DecoderOptions options = {});

  // Decodes the frame received at t_s. Returns its outcome (outcome.h); *record is set
  // when IsRecordOutcome(outcome), untouched otherwise.
  Outcome Decode(const Frame& frame, double t_s, Record* record);

  // Forgets every aircraft last heard before `before_t_s`; returns how many.
  std::size_t DropSilent(double before_t_s);
  // 0: no cap (the default). Set before the first Decode.
  void set_max_aircraft(std::size_t max_aircraft) { max_aircraft_ = max_aircraft; }
  std::size_t evicted() const { return evicted_; }

  const OutcomeCounts& counts() const { return counts_; }
  std::int64_t positions_without_altitude() const { return positions_without_altitude_; }
  std::size_t aircraft() const { return aircraft_.size(); }

 private:
  struct CprHeard {
    bool heard = false;
    double t_s = kNaN;
    CprFrame frame;
  };
  struct Aircraft {
    double latest_t_s = kNaN;
    CprHeard even, odd;
    bool has_position = false;
    double position_t_s = kNaN;
    LatLon position;
    Accuracy accuracy;
    std::optional<bool> heading_magnetic;  // HRD of the latest TC 31
    std::optional<int> position_type_code;
    bool nic_supplement_b = false;
    std::list<std::uint32_t>::iterator recency;  // with a cap: its place in recency_
  };
  // The entry of `icao24`, created (evicting beyond the cap) when new; most recent now.
  Aircraft& Heard(std::uint32_t icao24);

  Outcome Position(const Message& message, const AirbornePositionFields& fields, double t_s,
                   Aircraft* aircraft, Record* record);
  Outcome Velocity(const Message& message, const AirborneVelocityFields& fields, double t_s,
                   Aircraft* aircraft, Record* record);
  // Sets every field of *record: the message's, the aircraft's categories, `body`.
  template <typename Body>
  static void Fill(const Message& message, double t_s, const Aircraft& aircraft, Body&& body,
                   Record* record);
  // The categories a TC 29 / TC 31 message sets.
  static void ApplyTargetState(const TargetStateFields& state, Aircraft* aircraft);
  static void ApplyOperationalStatus(const OperationalStatusFields& status, Aircraft* aircraft);
  // NUCp (version 0 or not heard) or NIC (versions 1, 2) of the latest position's TC.
  static void UpdatePositionCategories(Aircraft* aircraft);

  DecoderOptions options_;
  OutcomeCounts counts_;
  std::int64_t positions_without_altitude_ = 0;
  std::unordered_map<std::uint32_t, Aircraft> aircraft_;
  std::size_t max_aircraft_ = 0;
  std::size_t evicted_ = 0;
  std::list<std::uint32_t> recency_;  // with a cap: addresses, least recently heard first
};

}  // namespace adsbtrack::modes
