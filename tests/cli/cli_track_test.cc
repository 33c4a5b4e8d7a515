// `adsbtrack track --altitude`: raw Mode S gives the geometric altitude (TC 20-22, or the
// barometric altitude plus the velocity messages' GNSS-baro difference), so geo is accepted
// for it and differs from baro by that difference; SBS-1 carries the barometric altitude only,
// so geo is refused, up front with --input_format=sbs and at detection with auto, with
// nothing written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/io/modes/encoder.h"
#include "tests/support/sbs_feed.h"
#include "tests/support/temp_dir_test.h"
#include "tests/support/text_file.h"

namespace {

namespace modes = adsbtrack::modes;

using adsbtrack::testing::ReadText;

// The alt_m column of a live estimate CSV.
std::vector<double> Altitudes(const std::string& csv) {
  return adsbtrack::testing::NumericColumn(csv, "alt_m");
}

// A level flight due east at 200 m/s, 10,000 m barometric (TC 11), each second a ground
// velocity that says the GNSS height is `difference_m` above it, then a position.
std::string BeastFlight(int seconds, double difference_m) {
  const std::uint32_t icao24 = 0x4b1a2c;
  modes::VelocityEncoding velocity;
  velocity.gnss_minus_baro_m = difference_m;
  std::string bytes;
  for (int k = 0; k < seconds; ++k) {
    const double lon_deg =
        8.0 + 200.0 * k / (6378137.0 * std::cos(47.0 * M_PI / 180.0)) * 180.0 / M_PI;
    modes::Frame v = modes::EncodeGroundVelocity(icao24, 200.0, 0.0, 0.0, velocity);
    modes::Frame p = modes::EncodeAirbornePosition(icao24, 47.0, lon_deg, 10000.0, k % 2 == 1);
    v.ticks_12mhz = 1'000'000'000ULL + static_cast<std::uint64_t>(k * 12e6);
    p.ticks_12mhz = *v.ticks_12mhz + 1200;
    for (const modes::Frame& frame : {v, p}) {
      const std::vector<std::uint8_t> b = modes::BeastBytesOf(frame);
      bytes.append(b.begin(), b.end());
    }
  }
  return bytes;
}

class TrackCli : public adsbtrack::testing::TempDirTest {
 protected:
  int Run(const std::string& args, const std::string& input, std::string* err) {
    const std::string err_path = Path("stderr.txt");
    const int status = std::system((std::string(ADSBTRACK_BINARY) + " track " + args +
                                    " --status_every_s=0 < " + input + " 2>" + err_path)
                                       .c_str());
    *err = ReadText(err_path);
    return WEXITSTATUS(status);
  }
};

TEST_F(TrackCli, AltitudeGeoOnModeSIsTheBarometricAltitudePlusTheGnssBaroDifference) {
  const double difference_m = 500 * 0.3048;  // 500 ft, a multiple of the 25 ft step
  const std::string feed = Write("flight.beast", BeastFlight(60, difference_m));
  std::string err;
  std::vector<double> by_source[3];
  const char* sources[] = {"baro", "geo", "auto"};
  for (int i = 0; i < 3; ++i) {
    const std::string out = Path(std::string(sources[i]) + ".csv");
    ASSERT_EQ(Run(std::string("--altitude=") + sources[i] + " --output=" + out, feed, &err), 0)
        << sources[i] << ": " << err;
    by_source[i] = Altitudes(ReadText(out));
    // The first position has no CPR pair; every other one is estimated.
    EXPECT_EQ(by_source[i].size(), 59u) << sources[i];
  }
  for (size_t k = 0; k < by_source[0].size() && k < by_source[1].size(); ++k) {
    EXPECT_NEAR(by_source[0][k], 10000.0, 5.0) << k;
    EXPECT_NEAR(by_source[1][k] - by_source[0][k], difference_m, 1.0) << k;
    EXPECT_EQ(by_source[2][k], by_source[0][k]) << k;  // auto: the messages' own, barometric
  }
}

TEST_F(TrackCli, AltitudeGeoOnSbsIsRefusedSayingWhyWithNothingWritten) {
  const std::string feed = Write("feed.sbs", adsbtrack::testing::SbsFeed(2, 20));
  std::string err;
  // Told up front.
  EXPECT_EQ(Run("--altitude=geo --input_format=sbs --output=" + Path("a.csv"), feed, &err), 2);
  EXPECT_NE(err.find("barometric altitude only"), std::string::npos) << err;
  // Detected.
  EXPECT_EQ(Run("--altitude=geo --output=" + Path("b.csv"), feed, &err), 2);
  EXPECT_NE(err.find("the feed is SBS-1"), std::string::npos) << err;
  EXPECT_EQ(ReadText(Path("b.csv")), "");
  // A file the user had is left as it was by a refused feed, and replaced by a run that
  // is not refused, even one without an estimate (its header alone).
  Write("kept.csv", "what the user had, longer than the header of an estimate CSV is; " +
                        std::string(400, 'x') + "\n");
  const std::string had = ReadText(Path("kept.csv"));
  EXPECT_EQ(Run("--altitude=geo --output=" + Path("kept.csv"), feed, &err), 2);
  EXPECT_EQ(ReadText(Path("kept.csv")), had);
  const std::string nothing = Write("nothing.sbs", "");
  ASSERT_EQ(Run("--output=" + Path("kept.csv"), nothing, &err), 0) << err;
  const std::string header = ReadText(Path("kept.csv"));
  EXPECT_EQ(header.rfind("icao24,t_s,", 0), 0u) << header;
  EXPECT_EQ(std::count(header.begin(), header.end(), '\n'), 1) << header;
  // baro and auto are the same barometric altitudes.
  ASSERT_EQ(Run("--altitude=baro --output=" + Path("c.csv"), feed, &err), 0) << err;
  ASSERT_EQ(Run("--altitude=auto --output=" + Path("d.csv"), feed, &err), 0) << err;
  EXPECT_EQ(ReadText(Path("c.csv")), ReadText(Path("d.csv")));
  EXPECT_EQ(Altitudes(ReadText(Path("c.csv"))).size(), 40u);
}

}  // namespace

// --max_aircraft is a flag of track: beyond the cap the least recently heard aircraft is
// evicted and the final status line counts it; the range is checked.
TEST_F(TrackCli, MaxAircraftCapsTheAircraftInViewAndCountsTheEvicted) {
  const std::string feed = Write("feed.sbs", adsbtrack::testing::SbsFeed(5, 40));
  std::string err;
  ASSERT_EQ(Run("--output=" + Path("capped.csv") + " --max_aircraft=2", feed, &err), 0) << err;
  EXPECT_NE(err.find(", evicted "), std::string::npos) << err;
  ASSERT_EQ(Run("--output=" + Path("all.csv") + " --max_aircraft=5", feed, &err), 0) << err;
  EXPECT_EQ(err.find(", evicted "), std::string::npos) << err;
  EXPECT_EQ(Run("--output=" + Path("none.csv") + " --max_aircraft=0", feed, &err), 2) << err;
  EXPECT_NE(err.find("max_aircraft"), std::string::npos) << err;
}
