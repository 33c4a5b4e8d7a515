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

TEST(ModesRecordRouter, AddressesAreSixLowerCaseHexDigits) {
  EXPECT_EQ(Icao24Hex(0x4B1A2C), "4b1a2c");
  EXPECT_EQ(Icao24Hex(0xAB), "0000ab");
}

}  // namespace
}  // namespace adsbtrack
