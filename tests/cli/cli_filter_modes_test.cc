// `adsbtrack filter` on raw Mode S (core/io/modes_reader.h): a simulated flight encoded by the
// project's own encoder as AVR and Beast comes back as one track along the flown path; the
// real DF17 sample (../shared/samples/modes) in its t_s,message CSV is detected and filtered;
// AVR without timestamps is refused with a reason; --noise=broadcast takes R's horizontal
// components from the broadcast NACp and NACv and says so in the metrics.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/json.h"
#include "core/io/modes/encoder.h"
#include "tests/support/modes_feed.h"
#include "tests/support/sbs_feed.h"
#include "tests/support/temp_dir_test.h"
#include "tests/support/text_file.h"

namespace {

namespace fs = std::filesystem;
using adsbtrack::Json;
namespace modes = adsbtrack::modes;

using adsbtrack::testing::EstimatePoint;
using adsbtrack::testing::EstimatePoints;
using adsbtrack::testing::ReadText;

class FilterModes : public adsbtrack::testing::TempDirTest {
 protected:
  int Run(const std::string& args, std::string* err = nullptr) {
    const std::string err_path = Path("stderr.txt");
    const int status = std::system(
        (std::string(ADSBTRACK_BINARY) + " " + args + " 2>" + err_path).c_str());
    if (err != nullptr) *err = ReadText(err_path);
    return WEXITSTATUS(status);
  }
  // A flight due east at 200 m/s from 47 N 8 E, at 10,000 m: every 0.5 s a position (even
  // and odd in turn) or a ground velocity, each stamped with the receiver's 12 MHz counter.
  static std::vector<modes::Frame> Flight(int seconds, int nac_p = 0, int nac_v = 0) {
    std::vector<modes::Frame> frames;
    const std::uint32_t icao24 = 0x4b1a2c;
    if (nac_p > 0) {  // a version 2 operational status first
      frames.push_back(
          modes::EncodeOperationalStatus(icao24, adsbtrack::testing::Version2Status(nac_p)));
      frames.back().ticks_12mhz = 1'000'000'000ULL - 12'000ULL;
    }
    modes::VelocityEncoding velocity;
    velocity.nac_v = nac_v;
    for (int half = 0; half < 2 * seconds; ++half) {
      const double t_s = 0.5 * half;
      modes::Frame frame;
      if (half % 2 == 0) {
        const double lon_deg = 8.0 + 200.0 * t_s / (6378137.0 * std::cos(47.0 * M_PI / 180.0)) *
                                         180.0 / M_PI;
        frame = modes::EncodeAirbornePosition(icao24, 47.0, lon_deg, 10000.0, (half / 2) % 2 == 1);
      } else {
        frame = modes::EncodeGroundVelocity(icao24, 200.0, 0.0, 0.0, velocity);
      }
      frame.ticks_12mhz = 1'000'000'000ULL + static_cast<std::uint64_t>(t_s * 12e6);
      frames.push_back(frame);
    }
    return frames;
  }
};

TEST_F(FilterModes, AnEncodedFlightComesBackAsOneTrackInAvrAndBeast) {
  const std::vector<modes::Frame> frames = Flight(120);
  Write("flight.avr", adsbtrack::testing::AvrText(frames));
  Write("flight.beast", adsbtrack::testing::BeastBytes(frames));
  std::string err;
  for (const char* name : {"flight.avr", "flight.beast"}) {
    SCOPED_TRACE(name);
    ASSERT_EQ(Run("filter --input=" + Path(name) + " --output=" + Path("e.csv") + " --metrics=" +
                      Path("m.json"),
                  &err),
              0)
        << err;
    const std::vector<EstimatePoint> rows = EstimatePoints(ReadText(Path("e.csv")));
    // The first position has no CPR pair yet; every other position is merged and filtered.
    EXPECT_GE(rows.size(), 115u);
    EXPECT_LE(rows.size(), 120u);
    for (const EstimatePoint& row : rows) {
      EXPECT_NEAR(row.lat_deg, 47.0, 1e-3);
      const double flown_lon_deg =
          8.0 + 200.0 * row.t_s / (6378137.0 * std::cos(47.0 * M_PI / 180.0)) * 180.0 / M_PI;
      EXPECT_NEAR(row.lon_deg, flown_lon_deg, 2e-3) << row.t_s;  // ~150 m: CPR, the filter
    }
    const Json metrics = Json::ParseFile(Path("m.json"));
    EXPECT_EQ(metrics.Find("tracks")->number(), 1.0);
  }
}

TEST_F(FilterModes, TheRealDf17SampleIsDetectedAndFiltered) {
  const std::string sample =
      std::string(ADSBTRACK_SHARED_DIR) + "/samples/modes/pymodes-df17-406b90.csv";
  if (!fs::exists(sample)) GTEST_SKIP() << "no ../shared/samples/modes here";
  std::string err;
  ASSERT_EQ(Run("filter --input=" + sample + " --output=" + Path("e.csv"), &err), 0) << err;
  const std::vector<EstimatePoint> rows = EstimatePoints(ReadText(Path("e.csv")));
  // 933 positions decode; at one-second times many share a second with another (duplicates).
  EXPECT_GT(rows.size(), 500u);
  for (const EstimatePoint& row : rows) {
    EXPECT_NEAR(row.lat_deg, 51.0, 1.5);
    EXPECT_NEAR(row.lon_deg, 6.5, 2.5);
  }
  EXPECT_NE(err.find("Mode S messages by outcome"), std::string::npos) << err;
  // No NACp reaches the decoder (no TC 31 / TC 29 with one), so by the rule of
  // core/io/modes/accuracy.h its positions' type code gives NUCp 7 (RCu 0.05 NM); its
  // velocities' category is 0 (unknown): the velocity sigmas stay the estimate's.
  ASSERT_EQ(Run("filter --input=" + sample + " --output=" + Path("e.csv") + " --metrics=" +
                    Path("m.json") + " --noise=broadcast",
                &err),
            0)
      << err;
  const Json metrics = Json::ParseFile(Path("m.json"));
  const Json& entry = metrics.Find("estimated_noise")->items().at(0);
  EXPECT_EQ(entry.Find("r_sigma_source")->items().at(0).string(), "NUCp 7");
  EXPECT_EQ(entry.Find("r_sigma_source")->items().at(3).string(), "estimate");
  EXPECT_NEAR(entry.Find("r_sigma")->items().at(0).number(), 92.6 / 2.4477468306808164, 1e-9);
}

TEST_F(FilterModes, BroadcastNoiseTakesTheHorizontalSigmasFromNacpAndNacv) {
  Write("flight.beast", adsbtrack::testing::BeastBytes(Flight(120, /*nac_p=*/9, /*nac_v=*/2)));
  std::string err;
  ASSERT_EQ(Run("filter --input=" + Path("flight.beast") + " --output=" + Path("e.csv") +
                    " --metrics=" + Path("m.json") + " --noise=broadcast",
                &err),
            0)
      << err;
  const Json metrics = Json::ParseFile(Path("m.json"));
  EXPECT_EQ(metrics.Find("noise_source")->string(), "broadcast");
  EXPECT_EQ(metrics.Find("noise_source_note"), nullptr);
  const Json& entry = metrics.Find("estimated_noise")->items().at(0);
  const auto& r_sigma = entry.Find("r_sigma")->items();
  EXPECT_NEAR(r_sigma.at(0).number(), 30.0 / 2.4477468306808164, 1e-9);  // NACp 9: EPU 30 m
  EXPECT_NEAR(r_sigma.at(1).number(), 30.0 / 2.4477468306808164, 1e-9);
  EXPECT_NEAR(r_sigma.at(3).number(), 3.0 / 2.4477468306808164, 1e-9);   // NACv 2: 3 m/s
  const auto& source = entry.Find("r_sigma_source")->items();
  const std::vector<std::string> expected = {"NACp 9", "NACp 9", "estimate",
                                             "NACv 2", "NACv 2", "estimate"};
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(source.at(i).string(), expected[i]);
  // The estimate's metrics have neither key; their R is the track's own.
  ASSERT_EQ(Run("filter --input=" + Path("flight.beast") + " --output=" + Path("e.csv") +
                    " --metrics=" + Path("m.json"),
                &err),
            0)
      << err;
  const Json estimate = Json::ParseFile(Path("m.json"));
  EXPECT_EQ(estimate.Find("noise_source"), nullptr);
  EXPECT_EQ(estimate.Find("estimated_noise")->items().at(0).Find("r_sigma_source"), nullptr);
}

TEST_F(FilterModes, BroadcastNoiseWithoutCategoriesSaysItIsTheEstimate) {
  const std::string sbs = adsbtrack::testing::SbsFeed(1, 30);
  Write("feed.sbs", sbs);
  std::string err;
  ASSERT_EQ(Run("filter --input=" + Path("feed.sbs") + " --output=" + Path("e.csv") +
                    " --metrics=" + Path("m.json") + " --noise=broadcast",
                &err),
            0)
      << err;
  const Json metrics = Json::ParseFile(Path("m.json"));
  EXPECT_NE(metrics.Find("noise_source_note")->string().find("as with --noise=estimate"),
            std::string::npos);
  EXPECT_EQ(metrics.Find("estimated_noise")->items().at(0).Find("r_sigma_source")->items().at(0)
                .string(),
            "estimate");
}

TEST_F(FilterModes, BroadcastNoiseNeedsTheEstimateUnderIt) {
  Write("p.json", "{}");
  std::string err;
  for (const std::string& flags :
       {std::string("--noise=broadcast --params=") + Path("p.json"),
        std::string("--noise=broadcast --method=raw"),
        std::string("--noise=broadcast --noise_estimate=false"), std::string("--noise=nacp")}) {
    SCOPED_TRACE(flags);
    EXPECT_EQ(Run("filter --input=" + Path("p.json") + " --output=" + Path("e.csv") + " " + flags,
                  &err),
              2);
    EXPECT_NE(err.find("--noise"), std::string::npos) << err;
  }
  EXPECT_EQ(Run("track --output=- --method=raw --noise=broadcast < /dev/null", &err), 2);
  EXPECT_NE(err.find("--noise=broadcast"), std::string::npos) << err;
}

// The estimate CSV's value of `column` on every data row.
std::vector<std::string> ColumnValues(const std::string& csv, const std::string& column) {
  const auto split = [](const std::string& line) {
    std::vector<std::string> fields;
    size_t start = 0;
    for (size_t comma; (comma = line.find(',', start)) != std::string::npos; start = comma + 1) {
      fields.push_back(line.substr(start, comma - start));
    }
    fields.push_back(line.substr(start));
    return fields;
  };
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  size_t index = 0;
  while (index < header.size() && header[index] != column) ++index;
  std::vector<std::string> values;
  while (std::getline(in, line)) {
    const std::vector<std::string> fields = split(line);
    values.push_back(index < fields.size() ? fields[index] : "?");
  }
  return values;
}

TEST_F(FilterModes, TheRealDf17SampleGivesItsIdentificationsCallsignAndUtcTimes) {
  // 98 identifications of EZY85MH, the first before the first position; integer UNIX seconds
  // from 2016-03-14T23:00:00Z (1457996400).
  const std::string sample =
      std::string(ADSBTRACK_SHARED_DIR) + "/samples/modes/pymodes-df17-406b90.csv";
  if (!fs::exists(sample)) GTEST_SKIP() << "no ../shared/samples/modes here";
  std::string err;
  ASSERT_EQ(Run("filter --input=" + sample + " --output=" + Path("e.csv"), &err), 0) << err;
  const std::string csv = ReadText(Path("e.csv"));
  const std::vector<std::string> callsigns = ColumnValues(csv, "callsign");
  const std::vector<std::string> times = ColumnValues(csv, "time_utc");
  ASSERT_GT(callsigns.size(), 500u);
  for (const std::string& callsign : callsigns) EXPECT_EQ(callsign, "EZY85MH");
  EXPECT_EQ(times.front(), "2016-03-14T23:00:03.000Z");
  for (const std::string& time : times) EXPECT_EQ(time.rfind("2016-03-14T23:", 0), 0u) << time;
}

TEST_F(FilterModes, AvrWithoutTimestampsIsRefusedWithTheReason) {
  std::string avr;
  for (const modes::Frame& frame : Flight(20)) {
    modes::Frame untimed = frame;
    untimed.ticks_12mhz.reset();
    avr += modes::AvrLineOf(untimed) + "\n";
  }
  Write("untimed.avr", avr);
  std::string err;
  EXPECT_EQ(Run("filter --input=" + Path("untimed.avr") + " --output=" + Path("e.csv"), &err), 2);
  EXPECT_NE(err.find("without @ timestamps"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(Path("e.csv")));
}

}  // namespace

// crossval --noise=broadcast scores `filter --noise=broadcast`: the filter and its smoother
// take the aircraft's NACp 9 / NACv 2, which the document records and the scores show.
TEST_F(FilterModes, CrossvalScoresTheBroadcastNoiseAsFilterTakesIt) {
  Write("flight.beast", adsbtrack::testing::BeastBytes(Flight(200, /*nac_p=*/9, /*nac_v=*/2)));
  std::string err;
  std::vector<Json> documents;
  for (const std::string noise : {"estimate", "broadcast"}) {
    const std::string out = Path("out-" + noise);
    ASSERT_EQ(Run("crossval --inputs=" + Path("flight.beast") + " --out=" + out +
                      " --bootstrap_resamples=100 --noise=" + noise,
                  &err),
              0)
        << err;
    documents.push_back(Json::ParseFile(out + "/crossval.json"));
    EXPECT_EQ(documents.back().Find("noise")->string(), noise);
  }
  const auto rms = [](const Json& document, const char* method) {
    return document.Find("files")->items().at(0).Find("methods")->Find(method)->Find("rms_m")
        ->number();
  };
  EXPECT_NE(rms(documents[0], "filter"), rms(documents[1], "filter"));
  EXPECT_NE(rms(documents[0], "filter-smooth"), rms(documents[1], "filter-smooth"));
  EXPECT_EQ(rms(documents[0], "kf6d"), rms(documents[1], "kf6d"));
  EXPECT_EQ(rms(documents[0], "raw-interp"), rms(documents[1], "raw-interp"));
}
