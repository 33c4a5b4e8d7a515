#include "core/io/modes/modes_decoder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/modes/encoder.h"
#include "core/util/errors.h"

namespace adsbtrack::modes {
namespace {

constexpr double kFt = 0.3048;
constexpr double kKt = 1852.0 / 3600.0;
constexpr double kFpm = 0.3048 / 60.0;

Frame Hex(const char* hex) { return FrameFromHex(hex).value(); }

const char* const kRiddleEven = "8D40621D58C382D690C8AC2863A7";
const char* const kRiddleOdd = "8D40621D58C386435CC412692AD6";

const PositionRecord& PositionOf(const Record& record) {
  return std::get<PositionRecord>(record.body);
}

TEST(Decoder, GlobalDecodeOfTheRiddlePair) {
  Decoder decoder;
  Record record;
  EXPECT_EQ(decoder.Decode(Hex(kRiddleOdd), 100.0, &record), Outcome::kNoCprPair);
  ASSERT_EQ(decoder.Decode(Hex(kRiddleEven), 101.0, &record), Outcome::kPosition);
  const PositionRecord& position = PositionOf(record);
  EXPECT_NEAR(position.lat_deg, 52.2572, 5e-5);
  EXPECT_NEAR(position.lon_deg, 3.91937, 5e-6);
  EXPECT_DOUBLE_EQ(position.alt_baro_m, 38000 * kFt);
  EXPECT_TRUE(std::isnan(position.alt_geo_m));
  EXPECT_EQ(position.method, CprMethod::kGlobal);
  EXPECT_EQ(position.type_code, 11);
  EXPECT_FALSE(position.odd);
  EXPECT_EQ(record.t_s, 101.0);
  EXPECT_EQ(record.icao24, 0x40621Du);
  EXPECT_EQ(record.accuracy.nuc_p, 7);  // TC 11, no TC 31 yet: read as version 0
  EXPECT_FALSE(record.accuracy.nic);
  EXPECT_EQ(decoder.counts()[Outcome::kNoCprPair], 1);
  EXPECT_EQ(decoder.counts()[Outcome::kPosition], 1);
}

// With a cap of 2 aircraft a third evicts the least recently heard, its CPR half with it:
// that aircraft's next half finds no pair; a pair of the aircraft heard since decodes.
TEST(Decoder, AircraftBeyondTheCapEvictTheLeastRecentlyHeard) {
  constexpr std::uint32_t kA = 0x4CA001, kB = 0x4CA002, kC = 0x4CA003;
  const auto position = [](std::uint32_t icao, bool odd) {
    return EncodeAirbornePosition(icao, 52.25, 3.92, 11000.0, odd);
  };
  Decoder decoder;
  decoder.set_max_aircraft(2);
  Record record;
  EXPECT_EQ(decoder.Decode(position(kA, true), 0.0, &record), Outcome::kNoCprPair);
  EXPECT_EQ(decoder.Decode(position(kB, true), 1.0, &record), Outcome::kNoCprPair);
  EXPECT_EQ(decoder.Decode(position(kA, false), 2.0, &record), Outcome::kPosition);
  EXPECT_EQ(decoder.evicted(), 0u);
  // C evicts B (heard at 1 s; A at 2 s).
  EXPECT_EQ(decoder.Decode(position(kC, true), 3.0, &record), Outcome::kNoCprPair);
  EXPECT_EQ(decoder.aircraft(), 2u);
  EXPECT_EQ(decoder.evicted(), 1u);
  // B's odd half went with it: its even half at 4 s pairs with nothing (uncapped it would
  // decode), and B's new entry evicts A.
  EXPECT_EQ(decoder.Decode(position(kB, false), 4.0, &record), Outcome::kNoCprPair);
  EXPECT_EQ(decoder.evicted(), 2u);
  EXPECT_EQ(decoder.aircraft(), 2u);
  EXPECT_EQ(decoder.Decode(position(kC, false), 5.0, &record), Outcome::kPosition);
  // DropSilent keeps the recency list in step: C, heard last, outlives B.
  EXPECT_EQ(decoder.DropSilent(4.5), 1u);
  EXPECT_EQ(decoder.Decode(position(kA, true), 6.0, &record), Outcome::kNoCprPair);
  EXPECT_EQ(decoder.aircraft(), 2u);
  EXPECT_EQ(decoder.evicted(), 2u);
  Decoder uncapped;
  uncapped.Decode(position(kB, true), 1.0, &record);
  for (const std::uint32_t icao : {kA, kC}) uncapped.Decode(position(icao, true), 2.0, &record);
  EXPECT_EQ(uncapped.Decode(position(kB, false), 4.0, &record), Outcome::kPosition);
  EXPECT_EQ(uncapped.evicted(), 0u);
}

TEST(Decoder, CprPairsTooFarApartAreCountedNotDecoded) {
  Decoder decoder;
  Record record;
  decoder.Decode(Hex(kRiddleOdd), 0.0, &record);
  EXPECT_EQ(decoder.Decode(Hex(kRiddleEven), 10.001, &record), Outcome::kCprPairTooFarApart);
  EXPECT_EQ(decoder.counts()[Outcome::kCprPairTooFarApart], 1);
  EXPECT_EQ(decoder.counts().records(), 0);
  // 10 s apart is still a pair (max_pair_age_s inclusive).
  Decoder other;
  other.Decode(Hex(kRiddleOdd), 0.0, &record);
  EXPECT_EQ(other.Decode(Hex(kRiddleEven), 10.0, &record), Outcome::kPosition);
}

TEST(Decoder, LocalDecodeFromTheLastPositionWithinTheReferenceAge) {
  const std::uint32_t icao = 0x4CA123;
  Decoder decoder;
  Record record;
  const auto even = [&](double lat, double lon) {
    return EncodeAirbornePosition(icao, lat, lon, 10000.0, false);
  };
  const auto odd = [&](double lat, double lon) {
    return EncodeAirbornePosition(icao, lat, lon, 10000.0, true);
  };
  ASSERT_EQ(decoder.Decode(odd(48.0, 11.0), 0.0, &record), Outcome::kNoCprPair);
  ASSERT_EQ(decoder.Decode(even(48.001, 11.001), 1.0, &record), Outcome::kPosition);
  EXPECT_EQ(PositionOf(record).method, CprMethod::kGlobal);
  // 29 s later the odd message is too old for a pair; the position of t = 1 is a reference.
  ASSERT_EQ(decoder.Decode(even(48.05, 11.05), 30.0, &record), Outcome::kPosition);
  EXPECT_EQ(PositionOf(record).method, CprMethod::kLocalAircraft);
  EXPECT_NEAR(PositionOf(record).lat_deg, 48.05, 3e-5);
  EXPECT_NEAR(PositionOf(record).lon_deg, 11.05, 3e-5);
  // The reference moves with each decoded position: 30 s after t = 30 it still serves.
  ASSERT_EQ(decoder.Decode(even(48.1, 11.1), 60.0, &record), Outcome::kPosition);
  EXPECT_EQ(PositionOf(record).method, CprMethod::kLocalAircraft);
  // Over 30 s after the last position, and no fresh pair.
  EXPECT_EQ(decoder.Decode(even(48.2, 11.2), 90.5, &record), Outcome::kCprPairTooFarApart);
  EXPECT_EQ(decoder.Decode(odd(48.2, 11.2), 91.0, &record), Outcome::kPosition);
  EXPECT_EQ(PositionOf(record).method, CprMethod::kGlobal);
}

TEST(Decoder, ReceiverReferenceDecodesASingleMessage) {
  DecoderOptions options;
  options.receiver = LatLon{52.0, 4.5};
  Decoder decoder(options);
  Record record;
  ASSERT_EQ(decoder.Decode(Hex(kRiddleEven), 0.0, &record), Outcome::kPosition);
  EXPECT_EQ(PositionOf(record).method, CprMethod::kLocalReceiver);
  EXPECT_NEAR(PositionOf(record).lat_deg, 52.2572, 5e-5);
  EXPECT_NEAR(PositionOf(record).lon_deg, 3.91937, 5e-6);
  // The next message decodes from the aircraft's own position.
  ASSERT_EQ(decoder.Decode(Hex(kRiddleEven), 5.0, &record), Outcome::kPosition);
  EXPECT_EQ(PositionOf(record).method, CprMethod::kLocalAircraft);
}

TEST(Decoder, ZoneMismatchFallsBackToTheLocalReference) {
  const std::uint32_t icao = 0x0D0001;
  Record record;
  // Northbound across 10.47047 deg, where NL drops from 59 to 58.
  const Frame odd_below = EncodeAirbornePosition(icao, 10.4600, -60.0, 3000.0, true);
  const Frame even_below = EncodeAirbornePosition(icao, 10.4605, -60.0, 3000.0, false);
  const Frame odd_above = EncodeAirbornePosition(icao, 10.4710, -60.0, 3000.0, true);
  Decoder fresh;
  fresh.Decode(even_below, 0.0, &record);
  EXPECT_EQ(fresh.Decode(odd_above, 1.0, &record), Outcome::kCprZoneMismatch);
  Decoder decoder;
  decoder.Decode(odd_below, 0.0, &record);
  ASSERT_EQ(decoder.Decode(even_below, 0.5, &record), Outcome::kPosition);
  ASSERT_EQ(decoder.Decode(odd_above, 1.0, &record), Outcome::kPosition);
  EXPECT_EQ(PositionOf(record).method, CprMethod::kLocalAircraft);
  EXPECT_NEAR(PositionOf(record).lat_deg, 10.4710, 3e-5);
}

TEST(Decoder, FlippedBitsFailTheCrcAndAreCounted) {
  Decoder decoder;
  Record record;
  const Frame intact = Hex("8D4840D6202CC371C32CE0576098");
  for (std::size_t bit = 5; bit < 112; ++bit) {  // bits 1-5 would change the DF
    Frame flipped = intact;
    flipped.bytes[bit / 8] ^= static_cast<std::uint8_t>(0x80 >> (bit % 8));
    EXPECT_EQ(decoder.Decode(flipped, 0.0, &record), Outcome::kBadCrc) << "bit " << bit + 1;
  }
  EXPECT_EQ(decoder.counts()[Outcome::kBadCrc], 107);
  EXPECT_EQ(decoder.counts().records(), 0);
  EXPECT_EQ(decoder.aircraft(), 0u);  // a bad message creates no aircraft
}

TEST(Decoder, UnknownAndUnsupportedMessagesAreCounted) {
  Decoder decoder;
  Record record;
  const std::uint32_t icao = 0xABCDEF;
  decoder.Decode(ExtendedSquitter(icao, std::uint64_t{25} << 51), 0.0, &record);   // TC 25
  decoder.Decode(ExtendedSquitter(icao, std::uint64_t{30} << 51), 0.0, &record);   // TC 30
  decoder.Decode(ExtendedSquitter(icao, std::uint64_t{28} << 51), 0.0, &record);   // TC 28
  decoder.Decode(ExtendedSquitter(icao, std::uint64_t{6} << 51), 0.0, &record);    // surface
  decoder.Decode(Hex("5D4840D6AABBCC"), 0.0, &record);                             // DF11
  decoder.Decode(Hex("0D4840D6AABBCC"), 0.0, &record);                             // DF1
  EXPECT_EQ(decoder.counts()[Outcome::kUnknownTypeCode], 2);
  EXPECT_EQ(decoder.counts()[Outcome::kUnsupportedTypeCode], 2);
  EXPECT_EQ(decoder.counts()[Outcome::kUnsupportedDf], 1);
  EXPECT_EQ(decoder.counts()[Outcome::kUnknownDf], 1);
  EXPECT_EQ(decoder.counts().total(), 6);
  EXPECT_EQ(decoder.counts().rejected(), 6);
}

TEST(Decoder, GroundVelocityInSiUnits) {
  Decoder decoder;
  Record record;
  ASSERT_EQ(decoder.Decode(Hex("8D485020994409940838175B284F"), 7.0, &record),
            Outcome::kVelocity);
  const auto& velocity = std::get<VelocityRecord>(record.body);
  EXPECT_EQ(velocity.kind, VelocityKind::kGroundVelocity);
  EXPECT_DOUBLE_EQ(velocity.v_east_mps, -8 * kKt);
  EXPECT_DOUBLE_EQ(velocity.v_north_mps, -159 * kKt);
  EXPECT_NEAR(velocity.ground_speed_mps / kKt, 159.2, 0.05);  // pyModeS: 159 kt
  EXPECT_NEAR(velocity.track_deg, 182.88, 0.005);
  EXPECT_DOUBLE_EQ(velocity.vertical_rate_mps, -832 * kFpm);
  EXPECT_EQ(velocity.vertical_rate_source, VerticalRateSource::kGnss);
  EXPECT_DOUBLE_EQ(velocity.gnss_minus_baro_m, 550 * kFt);
  EXPECT_TRUE(std::isnan(velocity.airspeed_mps));
  EXPECT_EQ(record.accuracy.nac_v, 0);
  EXPECT_FALSE(HorizontalVelocitySigmaMps(record.accuracy));
}

TEST(Decoder, AirspeedAndHeadingAreFlaggedAsSuch) {
  Decoder decoder;
  Record record;
  ASSERT_EQ(decoder.Decode(Hex("8DA05F219B06B6AF189400CBC33F"), 0.0, &record),
            Outcome::kVelocity);
  const auto& velocity = std::get<VelocityRecord>(record.body);
  EXPECT_EQ(velocity.kind, VelocityKind::kAirspeedHeading);
  EXPECT_TRUE(std::isnan(velocity.ground_speed_mps));
  EXPECT_TRUE(std::isnan(velocity.track_deg));
  EXPECT_DOUBLE_EQ(velocity.airspeed_mps, 375 * kKt);
  EXPECT_TRUE(velocity.true_airspeed);
  EXPECT_NEAR(velocity.heading_deg, 243.98, 0.005);
  EXPECT_EQ(velocity.heading_reference, HeadingReference::kUnknown);
  EXPECT_DOUBLE_EQ(velocity.vertical_rate_mps, -2304 * kFpm);
  EXPECT_EQ(velocity.vertical_rate_source, VerticalRateSource::kBarometric);
  // A version 2 operational status with HRD = 1: magnetic heading.
  OperationalStatusFields status;
  status.version = 2;
  status.heading_magnetic = true;
  decoder.Decode(EncodeOperationalStatus(0xA05F21, status), 1.0, &record);
  ASSERT_EQ(decoder.Decode(Hex("8DA05F219B06B6AF189400CBC33F"), 2.0, &record),
            Outcome::kVelocity);
  EXPECT_EQ(std::get<VelocityRecord>(record.body).heading_reference,
            HeadingReference::kMagneticNorth);
}

TEST(Decoder, VelocityWithoutHorizontalComponentsIsUnavailable) {
  Decoder decoder;
  Record record;
  AirborneVelocityFields fields;
  fields.subtype = 1;
  fields.v_east_kt = 100;  // north-south component absent
  fields.vertical_rate_fpm = 640;
  EXPECT_EQ(decoder.Decode(ExtendedSquitter(1, PackAirborneVelocity(fields)), 0.0, &record),
            Outcome::kVelocityUnavailable);
  fields.subtype = 3;
  fields.heading_deg = 90.0;  // airspeed absent
  EXPECT_EQ(decoder.Decode(ExtendedSquitter(1, PackAirborneVelocity(fields)), 0.0, &record),
            Outcome::kVelocityUnavailable);
  EXPECT_EQ(decoder.counts()[Outcome::kVelocityUnavailable], 2);
}

TEST(Decoder, IdentificationRecordTrimsTheCallsign) {
  Decoder decoder;
  Record record;
  ASSERT_EQ(decoder.Decode(Hex("8D4840D6202CC371C32CE0576098"), 0.0, &record),
            Outcome::kIdentification);
  const auto& id = std::get<IdentificationRecord>(record.body);
  EXPECT_EQ(id.callsign, "KLM1023");
  EXPECT_EQ(id.category_set, 'A');
  EXPECT_EQ(id.category, 0);
}

TEST(Decoder, PositionWithoutAltitudeIsEmittedWithNaN) {
  Decoder decoder;
  Record record;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  decoder.Decode(EncodeAirbornePosition(7, 40.0, -3.0, nan, true), 0.0, &record);
  ASSERT_EQ(decoder.Decode(EncodeAirbornePosition(7, 40.0, -3.0, nan, false), 1.0, &record),
            Outcome::kPosition);
  EXPECT_TRUE(std::isnan(PositionOf(record).alt_baro_m));
  EXPECT_TRUE(std::isnan(PositionOf(record).alt_geo_m));
  EXPECT_EQ(decoder.positions_without_altitude(), 1);
}

TEST(Decoder, GnssHeightPositionsGiveTheGeometricAltitude) {
  Decoder decoder;
  Record record;
  PositionEncoding gnss;
  gnss.type_code = 20;
  decoder.Decode(EncodeAirbornePosition(7, -33.9, 151.2, 1000.0, true, gnss), 0.0, &record);
  ASSERT_EQ(decoder.Decode(EncodeAirbornePosition(7, -33.9, 151.2, 1000.0, false, gnss), 1.0,
                           &record),
            Outcome::kPosition);
  EXPECT_TRUE(std::isnan(PositionOf(record).alt_baro_m));
  EXPECT_NEAR(PositionOf(record).alt_geo_m, 1000.0, 12.5 * kFt);
  EXPECT_EQ(record.accuracy.nuc_p, 9);
}

TEST(Decoder, AccuracyCategoriesFollowTheAdsbVersion) {
  const std::uint32_t icao = 0x3C6444;
  Decoder decoder;
  Record record;
  PositionEncoding tc11;
  tc11.type_code = 11;
  decoder.Decode(EncodeAirbornePosition(icao, 50.0, 8.0, 9000.0, false, tc11), 0.0, &record);
  ASSERT_EQ(decoder.Decode(EncodeAirbornePosition(icao, 50.0, 8.0, 9000.0, true, tc11), 0.5,
                           &record),
            Outcome::kPosition);
  EXPECT_EQ(record.accuracy.nuc_p, 7);
  EXPECT_NEAR(*HorizontalPositionSigmaM(record.accuracy), 92.6 / 2.4477, 1e-3);

  OperationalStatusFields status;
  status.version = 2;
  status.nic_supplement_a = true;
  status.nac_p = 9;
  status.gva = 2;
  status.sil = 3;
  status.sil_per_sample = false;
  status.nic_baro = true;
  ASSERT_EQ(decoder.Decode(EncodeOperationalStatus(icao, status), 1.0, &record),
            Outcome::kOperationalStatus);
  EXPECT_EQ(record.accuracy.version, 2);
  EXPECT_EQ(record.accuracy.nac_p, 9);
  EXPECT_EQ(record.accuracy.gva, 2);
  EXPECT_EQ(record.accuracy.sil, 3);
  EXPECT_FALSE(record.accuracy.nuc_p);
  EXPECT_FALSE(record.accuracy.nic);  // TC 11 with A = 1, B = 0: not in the table
  EXPECT_NEAR(*HorizontalPositionSigmaM(record.accuracy), 30.0 / 2.4477, 1e-3);

  tc11.nic_supplement_b = true;
  ASSERT_EQ(decoder.Decode(EncodeAirbornePosition(icao, 50.0, 8.0, 9000.0, false, tc11), 1.5,
                           &record),
            Outcome::kPosition);
  EXPECT_EQ(record.accuracy.nic, 9);

  VelocityEncoding nac_v;
  nac_v.nac_v = 2;
  ASSERT_EQ(decoder.Decode(EncodeGroundVelocity(icao, 100.0, 50.0, 0.0, nac_v), 2.0, &record),
            Outcome::kVelocity);
  EXPECT_EQ(record.accuracy.nac_v, 2);
  EXPECT_NEAR(*HorizontalVelocitySigmaMps(record.accuracy), 3.0 / 2.4477, 1e-4);

  TargetStateFields state;
  state.nac_p = 10;
  state.sil = 2;
  ASSERT_EQ(decoder.Decode(EncodeTargetState(icao, state), 3.0, &record),
            Outcome::kTargetState);
  EXPECT_EQ(record.accuracy.nac_p, 10);
  EXPECT_NEAR(*HorizontalPositionSigmaM(record.accuracy), 10.0 / 2.4477, 1e-3);
  EXPECT_EQ(std::get<TargetStateFields>(record.body).sil, 2);
}

TEST(Decoder, DropSilentForgetsQuietAircraft) {
  Decoder decoder;
  Record record;
  decoder.Decode(Hex(kRiddleOdd), 0.0, &record);
  decoder.Decode(Hex("8D4840D6202CC371C32CE0576098"), 50.0, &record);
  EXPECT_EQ(decoder.aircraft(), 2u);
  EXPECT_EQ(decoder.DropSilent(40.0), 1u);
  EXPECT_EQ(decoder.aircraft(), 1u);
  // The dropped aircraft's odd message is gone: the even one has no pair.
  EXPECT_EQ(decoder.Decode(Hex(kRiddleEven), 51.0, &record), Outcome::kNoCprPair);
}

TEST(Decoder, OutOfOrderTimesPairByTheirDistance) {
  Decoder decoder;
  Record record;
  decoder.Decode(Hex(kRiddleOdd), 10.0, &record);
  EXPECT_EQ(decoder.Decode(Hex(kRiddleEven), 5.0, &record), Outcome::kPosition);
}

TEST(Decoder, BadOptionsAreRejected) {
  DecoderOptions options;
  options.max_pair_age_s = 0.0;
  EXPECT_THROW(Decoder{options}, UsageError);
  options = DecoderOptions{};
  options.max_reference_age_s = std::numeric_limits<double>::infinity();
  EXPECT_THROW(Decoder{options}, UsageError);
  options = DecoderOptions{};
  options.receiver = LatLon{91.0, 0.0};
  EXPECT_THROW(Decoder{options}, UsageError);
}

TEST(Outcome, EveryOutcomeHasItsOwnName) {
  std::set<std::string> names;
  for (std::size_t i = 0; i < kOutcomeCount; ++i) {
    names.insert(OutcomeName(static_cast<Outcome>(i)));
  }
  EXPECT_EQ(names.size(), kOutcomeCount);
  EXPECT_EQ(names.count("unknown"), 0u);
  EXPECT_STREQ(OutcomeName(Outcome::kLocalDecodeRejected), "local decode rejected");
}

// The pyModeS sample (one aircraft, 2000 DF17 messages) decoded with the reference's policy:
// global from an odd/even pair at most 10 s apart, then local from the last position within
// 30 s; against the positions of an independent decoder (README of the samples folder).
TEST(Decoder, RealSampleMatchesTheReferencePositions) {
  const std::string dir = std::string(ADSBTRACK_SHARED_DIR) + "/samples/modes/";
  std::ifstream messages(dir + "pymodes-df17-406b90.csv");
  std::ifstream reference(dir + "pymodes-df17-406b90.positions.csv");
  if (!messages || !reference) GTEST_SKIP() << "samples not present in " << dir;
  const auto next_line = [](std::istream& in, std::string* line) {
    if (!std::getline(in, *line)) return false;
    if (!line->empty() && line->back() == '\r') line->pop_back();
    return true;
  };

  DecoderOptions options;
  options.max_pair_age_s = 10.0;
  options.max_reference_age_s = 30.0;
  Decoder decoder(options);
  std::map<int, PositionRecord> decoded;  // by line number
  std::string line;
  ASSERT_TRUE(next_line(messages, &line));
  EXPECT_EQ(line, "t_s,message");
  int line_number = 1;
  while (next_line(messages, &line)) {
    ++line_number;
    const std::size_t comma = line.find(',');
    ASSERT_NE(comma, std::string::npos) << "line " << line_number;
    const std::optional<Frame> frame = FrameFromHex(line.substr(comma + 1));
    ASSERT_TRUE(frame) << "line " << line_number;
    Record record;
    if (decoder.Decode(*frame, std::stod(line.substr(0, comma)), &record) == Outcome::kPosition) {
      decoded[line_number] = PositionOf(record);
    }
  }
  EXPECT_EQ(line_number, 2001);
  EXPECT_EQ(decoder.counts().total(), 2000);
  EXPECT_EQ(decoder.counts()[Outcome::kBadCrc], 0);
  EXPECT_EQ(decoder.counts()[Outcome::kIdentification], 98);
  EXPECT_EQ(decoder.counts()[Outcome::kVelocity], 965);

  int matched = 0, only_reference = 0;
  double max_deviation_deg = 0.0, max_altitude_deviation_m = 0.0;
  std::set<int> reference_lines;
  ASSERT_TRUE(next_line(reference, &line));
  EXPECT_EQ(line, "line,t_s,message,lat_deg,lon_deg,alt_baro_m");
  while (next_line(reference, &line)) {
    std::istringstream fields(line);
    std::string field[6];
    for (std::string& f : field) std::getline(fields, f, ',');
    const int number = std::stoi(field[0]);
    reference_lines.insert(number);
    const auto it = decoded.find(number);
    if (it == decoded.end()) {
      ++only_reference;
      continue;
    }
    ++matched;
    const double lat_error = std::fabs(it->second.lat_deg - std::stod(field[3]));
    const double lon_error = std::fabs(it->second.lon_deg - std::stod(field[4]));
    EXPECT_LE(lat_error, 1e-6) << "line " << number;
    EXPECT_LE(lon_error, 1e-6) << "line " << number;
    max_deviation_deg = std::fmax(max_deviation_deg, std::fmax(lat_error, lon_error));
    max_altitude_deviation_m = std::fmax(max_altitude_deviation_m,
                                         std::fabs(it->second.alt_baro_m - std::stod(field[5])));
  }
  int only_decoder = 0;
  for (const auto& entry : decoded) only_decoder += reference_lines.count(entry.first) == 0;
  RecordProperty("matched", matched);
  RecordProperty("only_decoder", only_decoder);
  RecordProperty("only_reference", only_reference);
  std::ostringstream deviation;
  deviation << std::scientific << std::setprecision(2) << max_deviation_deg;
  RecordProperty("max_deviation_deg", deviation.str());
  EXPECT_EQ(matched, 933);
  EXPECT_EQ(only_reference, 0);
  EXPECT_EQ(only_decoder, 0);
  EXPECT_EQ(decoder.counts()[Outcome::kNoCprPair], 4);  // the first four, all odd
  EXPECT_LE(max_deviation_deg, 1e-6);
  EXPECT_LE(max_altitude_deviation_m, 0.005);  // reference altitudes to 0.01 m
}

}  // namespace
}  // namespace adsbtrack::modes
