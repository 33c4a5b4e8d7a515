#include "core/io/modes_record_router.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace adsbtrack {
namespace {

struct Collect : SbsMessageSink {
  std::vector<std::pair<std::string, AdsbMessage>> messages;
  void Message(std::string_view icao24, const AdsbMessage& m) override {
    messages.emplace_back(std::string(icao24), m);
  }
};

modes::Record PositionAt(double t_s, double alt_baro_m) {
  modes::Record record;
  record.t_s = t_s;
  record.icao24 = 0x4b1a2c;
  modes::PositionRecord p;
  p.lat_deg = 47.0;
  p.lon_deg = 8.0;
  p.alt_baro_m = alt_baro_m;
  record.body = p;
  record.accuracy.version = 2;
  record.accuracy.nac_p = 9;
  return record;
}

modes::Record VelocityAt(double t_s, double vertical_rate_mps) {
  modes::Record record;
  record.t_s = t_s;
  record.icao24 = 0x4b1a2c;
  modes::VelocityRecord v;
  v.v_east_mps = 200.0;
  v.v_north_mps = 0.0;
  v.ground_speed_mps = 200.0;
  v.track_deg = 90.0;
  v.vertical_rate_mps = vertical_rate_mps;
  record.body = v;
  record.accuracy.nac_v = 2;
  return record;
}

TEST(ModesRecordRouter, EveryRecordEndsInExactlyOneCount) {
  FeedReport report;
  Collect sink;
  BroadcastLog log;
  ModesRecordRouter router(10.0, &report, &sink, &log);
  router.Route(VelocityAt(0.0, 1.0), 1);
  router.Route(PositionAt(0.5, 10000.0), 2);          // merged with the velocity
  router.Route(PositionAt(1.0, modes::kNaN), 3);      // no altitude: ignored
  router.Route(PositionAt(1.5, 30000.0), 4);          // beyond kMaxAltitudeM: ignored
  router.Route(VelocityAt(2.0, modes::kNaN), 5);      // no vertical rate: ignored
  modes::Record identification;
  identification.body = modes::IdentificationRecord{"EZY85MH", 'A', 3};
  router.Route(identification, 6);                    // ignored
  EXPECT_EQ(report.velocity_records, 1);
  EXPECT_EQ(report.ignored_records, 4);
  ASSERT_EQ(sink.messages.size(), 1u);
  EXPECT_EQ(sink.messages[0].first, "4b1a2c");
  EXPECT_EQ(sink.messages[0].second.source_line, 2);
  EXPECT_DOUBLE_EQ(sink.messages[0].second.speed_mps, 200.0);
  // The log has the categories of the positions and velocities (not the identification's).
  const BroadcastSigmas sigmas = log.ForTrack("4b1a2c", {0.5});
  EXPECT_EQ(BroadcastSigmaLabel(sigmas.position), "NACp 9");
  EXPECT_FALSE(log.ForTrack("4b1a2c", {0.0}).position.known());
}

// --altitude=geo: a TC 9-18 position gets its barometric altitude plus the aircraft's latest
// GNSS-minus-barometric difference when that is at most max_velocity_age_s away; TC 20-22 its
// own GNSS height; anything else has none. auto keeps each message's own altitude.
TEST(ModesRecordRouter, GeoAddsTheVelocityMessagesGnssBaroDifferenceToTheBarometricAltitude) {
  const auto velocity_with_difference = [](double t_s, double difference_m) {
    modes::Record record = VelocityAt(t_s, 1.0);
    std::get<modes::VelocityRecord>(record.body).gnss_minus_baro_m = difference_m;
    return record;
  };
  for (const AltitudeSource source :
       {AltitudeSource::kGeometric, AltitudeSource::kGeometricElseBarometric}) {
    SCOPED_TRACE(AltitudeSourceName(source));
    FeedReport report;
    Collect sink;
    ModesRecordRouter router(10.0, &report, &sink, nullptr, source);
    router.Route(PositionAt(0.0, 10000.0), 1);                    // no difference yet
    router.Route(velocity_with_difference(0.2, 152.4), 2);
    router.Route(PositionAt(0.5, 10000.0), 3);                    // 0.3 s after it
    router.Route(PositionAt(10.2, 10010.0), 4);                   // 10.0 s: still valid
    router.Route(VelocityAt(10.4, 1.0), 5);                       // no difference: keeps 2's
    router.Route(PositionAt(10.5, 10020.0), 6);                   // 10.3 s: too old
    modes::Record gnss = PositionAt(11.0, modes::kNaN);
    std::get<modes::PositionRecord>(gnss.body).alt_geo_m = 10200.0;  // TC 20-22
    router.Route(gnss, 7);
    router.merger().Finish();
    std::vector<std::pair<int, double>> altitudes;
    for (const auto& [icao24, m] : sink.messages) altitudes.emplace_back(m.source_line, m.alt_m);
    if (source == AltitudeSource::kGeometric) {
      // The positions without a geometric altitude (1, 6) are dropped and counted.
      const std::vector<std::pair<int, double>> expected = {
          {3, 10152.4}, {4, 10162.4}, {7, 10200.0}};
      ASSERT_EQ(altitudes.size(), expected.size());
      for (size_t i = 0; i < expected.size(); ++i) {
        EXPECT_EQ(altitudes[i].first, expected[i].first);
        EXPECT_NEAR(altitudes[i].second, expected[i].second, 1e-9);
      }
      EXPECT_EQ(report.altitude_unavailable, 2);
    } else {
      ASSERT_EQ(altitudes.size(), 5u);
      for (size_t i = 0; i + 1 < altitudes.size(); ++i) {
        EXPECT_LT(altitudes[i].second, 10021.0) << altitudes[i].first;  // barometric
      }
      EXPECT_NEAR(altitudes.back().second, 10200.0, 1e-9);
      EXPECT_EQ(report.altitude_unavailable, 0);
    }
  }
}

TEST(ModesRecordRouter, AddressesAreSixLowerCaseHexDigits) {
  EXPECT_EQ(Icao24Hex(0x4B1A2C), "4b1a2c");
  EXPECT_EQ(Icao24Hex(0xAB), "0000ab");
}

}  // namespace
}  // namespace adsbtrack
