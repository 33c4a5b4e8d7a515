#include "core/io/opensky_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/util/errors.h"
#include "tests/support/reader_inputs.h"
#include "tests/support/text_file.h"

namespace adsbtrack {
namespace {

using testing::kOpenSkyHeader;
using testing::OpenSkyBulkText;
using testing::OpenSkyRow;

const std::string kSample =
    std::string(ADSBTRACK_SOURCE_DIR) + "/data/samples/opensky-belevingsvlucht-head.csv";
const std::string kMalformed =
    std::string(ADSBTRACK_SOURCE_DIR) + "/tests/core/io/data/opensky_malformed.csv";

std::vector<Flight> Read(const std::string& text, FeedReport* report,
                         const OpenSkyReadOptions& options = {}) {
  std::istringstream in(text);
  return ReadOpenSky(in, "test.csv", options, report);
}

void ExpectStrictlyIncreasing(const Flight& flight) {
  for (size_t i = 1; i < flight.messages.size(); ++i) {
    ASSERT_LT(flight.messages[i - 1].t_s, flight.messages[i].t_s) << "message " << i;
  }
}

// Expected figures from an independent pass over the sample in Python (csv module):
// 1500 rows of one aircraft, 2 flagged onground, 50 rows repeating the previous
// lastposupdate, no gap over 30 s, so 1448 messages in one segment.
TEST(OpenSkyReader, RealSampleGivesOneSegmentWithoutRepeats) {
  FeedReport report;
  const std::vector<Flight> flights = ReadOpenSkyFile(kSample, {}, &report);
  ASSERT_EQ(flights.size(), 1u);
  const Flight& flight = flights[0];
  EXPECT_EQ(flight.icao24, "484506");
  EXPECT_EQ(flight.source, kSample);
  EXPECT_EQ(flight.velocity_form, VelocityForm::kGroundSpeedTrackVrate);
  EXPECT_EQ(report.rows_read, 1500);
  EXPECT_EQ(report.on_ground, 2);
  EXPECT_EQ(report.duplicates, 50);
  EXPECT_EQ(report.out_of_order, 0);
  EXPECT_EQ(report.skipped_total(), 0);
  EXPECT_EQ(report.segments, 1);
  EXPECT_EQ(report.aircraft, 1);
  EXPECT_EQ(report.messages_used, 1448);
  ASSERT_EQ(flight.messages.size(), 1448u);
  ExpectStrictlyIncreasing(flight);

  const AdsbMessage& first = flight.messages.front();
  EXPECT_DOUBLE_EQ(first.t_s, 1527699598.707);  // lastposupdate, not time (1527699601)
  EXPECT_EQ(first.source_line, 2);
  EXPECT_DOUBLE_EQ(first.lat_deg, 52.41746520996094);
  EXPECT_DOUBLE_EQ(first.lon_deg, 6.055450439453125);
  EXPECT_DOUBLE_EQ(first.alt_m, 1889.76);  // geoaltitude; baroaltitude is 1828.8
  EXPECT_NEAR(first.speed_mps, 136.42, 0.01);
  EXPECT_NEAR(first.heading_deg, 174.59, 0.01);
  EXPECT_NEAR(first.vrate_mps, 0.32512, 1e-9);
  EXPECT_DOUBLE_EQ(flight.messages.back().t_s, 1527701099.179);
  EXPECT_EQ(flight.messages.back().source_line, 1501);
}

TEST(OpenSkyReader, ReportCountsAddUpToRowsRead) {
  FeedReport report;
  ReadOpenSkyFile(kSample, {}, &report);
  EXPECT_EQ(report.rows_read, report.skipped_total() + report.on_ground + report.duplicates +
                                  report.out_of_order + report.messages_in_short_segments +
                                  report.messages_used);
}

TEST(OpenSkyReader, BarometricOptionReadsBaroaltitude) {
  OpenSkyReadOptions options;
  options.altitude = AltitudeSource::kBarometric;
  const std::vector<Flight> flights = ReadOpenSkyFile(kSample, options);
  ASSERT_EQ(flights.size(), 1u);
  EXPECT_DOUBLE_EQ(flights[0].messages.front().alt_m, 1828.8);
}

TEST(OpenSkyReader, SplitsInterleavedAircraftAndGaps) {
  std::string text = kOpenSkyHeader;
  // aaaaaa: 0..4 s, then a 40 s gap, then 44..46 s. bbbbbb: interleaved 0.5..3.5 s.
  for (int i = 0; i < 5; ++i) {
    text += OpenSkyRow("aaaaaa", 100.0 + i, 52.0, 5.0 + 0.001 * i);
    if (i < 4) text += OpenSkyRow("BBBBBB", 100.5 + i, 51.0, 4.0 + 0.001 * i);
  }
  for (int i = 0; i < 3; ++i) text += OpenSkyRow("aaaaaa", 144.0 + i, 52.0, 5.1 + 0.001 * i);
  FeedReport report;
  const std::vector<Flight> flights = Read(text, &report);
  ASSERT_EQ(flights.size(), 3u);
  EXPECT_EQ(flights[0].icao24, "aaaaaa");
  EXPECT_EQ(flights[1].icao24, "aaaaaa");
  EXPECT_EQ(flights[2].icao24, "bbbbbb");  // hex folded to lower case
  EXPECT_EQ(flights[0].messages.size(), 5u);
  EXPECT_EQ(flights[1].messages.size(), 3u);
  EXPECT_EQ(flights[2].messages.size(), 4u);
  EXPECT_DOUBLE_EQ(flights[1].messages.front().t_s, 144.0);
  EXPECT_DOUBLE_EQ(flights[2].messages.front().lat_deg, 51.0);
  EXPECT_EQ(report.aircraft, 2);
  EXPECT_EQ(report.segments, 3);
  for (const Flight& flight : flights) ExpectStrictlyIncreasing(flight);
}

// State vectors exported per aircraft are not in arrival order: the second aircraft, an
// hour earlier, listed after the first, is no step back of a feed clock (there is none for
// OpenSky files), and both keep every row.
TEST(OpenSkyReader, AFileListedPerAircraftHasNoClockSteps) {
  std::string text = kOpenSkyHeader;
  for (int i = 0; i < 100; ++i) text += OpenSkyRow("aaaaaa", 7300.0 + i, 52.0, 5.0 + 0.001 * i);
  for (int i = 0; i < 100; ++i) text += OpenSkyRow("bbbbbb", 3700.0 + i, 51.0, 4.0 + 0.001 * i);
  FeedReport report;
  const std::vector<Flight> flights = Read(text, &report);
  ASSERT_EQ(flights.size(), 2u);
  EXPECT_EQ(flights[0].messages.size() + flights[1].messages.size(), 200u);
  EXPECT_EQ(report.clock_steps, 0);
  EXPECT_EQ(report.clock_restarts, 0);
}

TEST(OpenSkyReader, GapThresholdIsAnOption) {
  std::string text = kOpenSkyHeader;
  for (int i = 0; i < 3; ++i) text += OpenSkyRow("aaaaaa", 100.0 + 20.0 * i, 52.0, 5.0);
  FeedReport report;
  EXPECT_EQ(Read(text, &report).size(), 1u);  // 20 s gaps under the default 30 s
  OpenSkyReadOptions options;
  options.feed.max_gap_s = 10.0;
  options.feed.min_segment_messages = 1;
  EXPECT_EQ(Read(text, &report, options).size(), 3u);
}

TEST(OpenSkyReader, DropsOnGroundRowsInEverySpelling) {
  std::string text = kOpenSkyHeader;
  text += OpenSkyRow("aaaaaa", 100.0, 52.0, 5.0);
  text += OpenSkyRow("aaaaaa", 101.0, 52.0, 5.0, "true");
  text += OpenSkyRow("aaaaaa", 102.0, 52.0, 5.0, "True");
  text += OpenSkyRow("aaaaaa", 103.0, 52.0, 5.0, "TRUE");
  text += OpenSkyRow("aaaaaa", 104.0, 52.0, 5.0, "1");
  text += OpenSkyRow("aaaaaa", 105.0, 52.0, 5.0, "False");
  text += OpenSkyRow("aaaaaa", 106.0, 52.0, 5.0, "0");
  FeedReport report;
  const std::vector<Flight> flights = Read(text, &report);
  ASSERT_EQ(flights.size(), 1u);
  EXPECT_EQ(report.on_ground, 4);
  ASSERT_EQ(flights[0].messages.size(), 3u);
  EXPECT_DOUBLE_EQ(flights[0].messages[1].t_s, 105.0);
}

TEST(OpenSkyReader, DropsRepeatedPositionUpdatesAsDuplicates) {
  std::string text = kOpenSkyHeader;
  // The state vector's 1 s grid repeats lastposupdate while no new position arrives.
  text += "1,aaaaaa,52.0,5.0,100,90,0,C,false,false,false,1,1000,1050,0.4,0.9\n";
  text += "2,aaaaaa,52.0,5.0,100,90,0,C,false,false,false,1,1000,1050,0.4,1.9\n";
  text += "3,aaaaaa,52.1,5.0,100,90,0,C,false,false,false,1,1000,1050,2.6,2.9\n";
  text += "4,aaaaaa,52.0,5.0,100,90,0,C,false,false,false,1,1000,1050,1.5,3.0\n";
  FeedReport report;
  const std::vector<Flight> flights = Read(text, &report);
  ASSERT_EQ(flights.size(), 1u);
  ASSERT_EQ(flights[0].messages.size(), 2u);
  EXPECT_DOUBLE_EQ(flights[0].messages[0].t_s, 0.4);
  EXPECT_DOUBLE_EQ(flights[0].messages[1].t_s, 2.6);
  EXPECT_EQ(report.duplicates, 1);
  EXPECT_EQ(report.out_of_order, 1);
}

TEST(OpenSkyReader, FindsColumnsByNameInAnyOrderWithExtraColumns) {
  const std::string text =
      "extra,geoaltitude,lastposupdate,vertrate,heading,velocity,lon,lat,icao24,onground\n"
      "x,1200,10.5,2.0,45,150,5.0,52.0,abcdef,false\n"
      "y,1210,11.5,2.0,45,150,5.001,52.001,abcdef,false\n";
  const std::vector<Flight> flights = Read(text, nullptr);
  ASSERT_EQ(flights.size(), 1u);
  const AdsbMessage& m = flights[0].messages[1];
  EXPECT_DOUBLE_EQ(m.t_s, 11.5);
  EXPECT_DOUBLE_EQ(m.lat_deg, 52.001);
  EXPECT_DOUBLE_EQ(m.lon_deg, 5.001);
  EXPECT_DOUBLE_EQ(m.alt_m, 1210.0);
  EXPECT_DOUBLE_EQ(m.speed_mps, 150.0);
  EXPECT_DOUBLE_EQ(m.heading_deg, 45.0);
  EXPECT_DOUBLE_EQ(m.vrate_mps, 2.0);
}

TEST(OpenSkyReader, UsesTimeColumnWithoutLastposupdate) {
  const std::string text =
      "time,icao24,lat,lon,velocity,heading,vertrate,baroaltitude\n"
      "100,abcdef,52.0,5.0,150,45,0,900\n"
      "101,abcdef,52.0,5.0,150,45,0,900\n";
  FeedReport report;
  const std::vector<Flight> flights = Read(text, &report);
  ASSERT_EQ(flights.size(), 1u);
  EXPECT_DOUBLE_EQ(flights[0].messages[0].t_s, 100.0);
  EXPECT_DOUBLE_EQ(flights[0].messages[0].alt_m, 900.0);
  EXPECT_EQ(report.altitude_fallbacks, 2);  // no geoaltitude column at all
}

TEST(OpenSkyReader, FallsBackToBaroaltitudePerRowUnlessGeometricOnly) {
  std::string text = kOpenSkyHeader;
  text += OpenSkyRow("aaaaaa", 100.0, 52.0, 5.0);
  text += OpenSkyRow("aaaaaa", 101.0, 52.0, 5.0, "false", "NA");
  text += OpenSkyRow("aaaaaa", 102.0, 52.0, 5.0, "false", "");
  text += OpenSkyRow("aaaaaa", 103.0, 52.0, 5.0);
  FeedReport report;
  std::vector<Flight> flights = Read(text, &report);
  ASSERT_EQ(flights[0].messages.size(), 4u);
  EXPECT_DOUBLE_EQ(flights[0].messages[0].alt_m, 1050.0);
  EXPECT_DOUBLE_EQ(flights[0].messages[1].alt_m, 1000.0);
  EXPECT_EQ(report.altitude_fallbacks, 2);

  OpenSkyReadOptions geometric;
  geometric.altitude = AltitudeSource::kGeometric;
  flights = Read(text, &report, geometric);
  ASSERT_EQ(flights[0].messages.size(), 2u);
  EXPECT_EQ(report.Skipped(SkipReason::kMissingValue).count, 2);
  EXPECT_EQ(report.Skipped(SkipReason::kMissingValue).lines, (std::vector<int>{3, 4}));
  EXPECT_EQ(report.altitude_fallbacks, 0);
}

TEST(OpenSkyReader, SkipsAndCountsMalformedLinesByReason) {
  FeedReport report;
  const std::vector<Flight> flights = ReadOpenSkyFile(kMalformed, {}, &report);
  ASSERT_EQ(flights.size(), 1u);
  std::vector<int> used;
  for (const AdsbMessage& m : flights[0].messages) used.push_back(m.source_line);
  // Line 9's 700 m/s is no aircraft's speed: its position is kept without a velocity.
  EXPECT_EQ(used, (std::vector<int>{3, 4, 9, 12, 14, 17}));
  EXPECT_TRUE(std::isnan(flights[0].messages[2].speed_mps));
  EXPECT_EQ(report.velocity_unavailable, 1);
  EXPECT_EQ(report.rows_read, 15);
  EXPECT_EQ(report.Skipped(SkipReason::kTooFewFields).lines, std::vector<int>{5});
  EXPECT_EQ(report.Skipped(SkipReason::kNotFinite).lines, (std::vector<int>{6, 13}));
  EXPECT_EQ(report.Skipped(SkipReason::kNotANumber).lines, (std::vector<int>{7, 15, 16}));
  EXPECT_EQ(report.Skipped(SkipReason::kOutOfRange).lines, (std::vector<int>{8, 10}));
  EXPECT_EQ(report.Skipped(SkipReason::kMissingValue).lines, std::vector<int>{11});
  EXPECT_EQ(report.skipped_total(), 9);
}

// A fix is a fix without its velocity: a row whose ground speed or track is missing or out of
// range (a heading column wrapped to a signed byte, as in data/samples' Vienna calibration
// flight) keeps its position with no horizontal velocity, one without a vertical rate keeps
// its horizontal velocity; text in a velocity field is still a corrupt row.
TEST(OpenSkyReader, KeepsARowsPositionWhenItsVelocityIsMissingOrOutOfRange) {
  std::string text = kOpenSkyHeader;
  const std::string tail = ",CALL,false,false,false,1000,1000.0,1050.0,";
  text += "101,aaaaaa,52.0,5.000,100.0,90.0,-1.5" + tail + "100.0,100.3\n";
  text += "102,aaaaaa,52.0,5.001,100.0,-111,-1.5" + tail + "101.0,101.3\n";
  text += "103,aaaaaa,52.0,5.002,,90.0,-1.5" + tail + "102.0,102.3\n";
  text += "104,aaaaaa,52.0,5.003,100.0,90.0," + tail + "103.0,103.3\n";
  text += "105,aaaaaa,52.0,5.004,100.0,north,-1.5" + tail + "104.0,104.3\n";
  text += "106,aaaaaa,52.0,5.005,100.0,90.0,-1.5" + tail + "105.0,105.3\n";
  FeedReport report;
  const std::vector<Flight> flights = Read(text, &report);
  ASSERT_EQ(flights.size(), 1u);
  const auto& m = flights[0].messages;
  ASSERT_EQ(m.size(), 5u);
  EXPECT_TRUE(std::isfinite(m[0].speed_mps) && std::isfinite(m[0].vrate_mps));
  EXPECT_TRUE(std::isnan(m[1].speed_mps) && std::isnan(m[1].heading_deg));
  EXPECT_DOUBLE_EQ(m[1].vrate_mps, -1.5);
  EXPECT_TRUE(std::isnan(m[2].speed_mps) && std::isnan(m[2].heading_deg));
  EXPECT_DOUBLE_EQ(m[3].heading_deg, 90.0);
  EXPECT_TRUE(std::isnan(m[3].vrate_mps));
  EXPECT_EQ(report.velocity_unavailable, 3);
  EXPECT_EQ(report.Skipped(SkipReason::kNotANumber).lines, std::vector<int>{6});
  EXPECT_EQ(report.skipped_total(), 1);
}

TEST(OpenSkyReader, KeepsOnlyTheFirstLineNumbersPerReason) {
  std::string text = kOpenSkyHeader;
  text += OpenSkyRow("aaaaaa", 100.0, 52.0, 5.0);
  for (int i = 0; i < 10; ++i) text += OpenSkyRow("aaaaaa", 101.0 + i, 95.0, 5.0);
  text += OpenSkyRow("aaaaaa", 120.0, 52.0, 5.0);
  OpenSkyReadOptions options;
  options.feed.max_lines_kept = 3;
  options.feed.max_line_warnings = 2;
  FeedReport report;
  Read(text, &report, options);
  EXPECT_EQ(report.Skipped(SkipReason::kOutOfRange).count, 10);
  EXPECT_EQ(report.Skipped(SkipReason::kOutOfRange).lines, (std::vector<int>{3, 4, 5}));
}

TEST(OpenSkyReader, FileWithoutUsableRowsIsAnInputError) {
  std::string text = kOpenSkyHeader;
  text += OpenSkyRow("aaaaaa", 100.0, 95.0, 5.0);
  text += OpenSkyRow("aaaaaa", 101.0, 52.0, 5.0, "true");
  try {
    Read(text, nullptr);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("test.csv: no usable rows"), std::string::npos)
        << e.what();
    // The latitude 95 of line 2 is the first bad row (line 3 is on the ground, not bad).
    EXPECT_NE(std::string(e.what()).find("; the first bad row: test.csv:2: lat: "),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(Read(kOpenSkyHeader, nullptr), InputError);
}

// By default a one-message segment is kept (the filter passes it through); with a minimum
// of two it is dropped and counted.
TEST(OpenSkyReader, SingleMessageSegmentsAreKeptOrDroppedAndCounted) {
  std::string text = kOpenSkyHeader;
  text += OpenSkyRow("aaaaaa", 100.0, 52.0, 5.0);
  text += OpenSkyRow("bbbbbb", 100.0, 52.0, 5.0);
  text += OpenSkyRow("bbbbbb", 101.0, 52.0, 5.0);
  FeedReport kept_report;
  const std::vector<Flight> kept = Read(text, &kept_report);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept[0].icao24, "aaaaaa");
  EXPECT_EQ(kept[0].messages.size(), 1u);
  EXPECT_EQ(kept_report.short_segments, 0);
  OpenSkyReadOptions options;
  options.feed.min_segment_messages = 2;
  FeedReport report;
  const std::vector<Flight> flights = Read(text, &report, options);
  ASSERT_EQ(flights.size(), 1u);
  EXPECT_EQ(flights[0].icao24, "bbbbbb");
  EXPECT_EQ(report.short_segments, 1);
  EXPECT_EQ(report.messages_in_short_segments, 1);
}

TEST(OpenSkyReader, MissingColumnIsAnInputErrorNamingIt) {
  const std::string text =
      "time,icao24,lat,lon,heading,vertrate,geoaltitude,lastposupdate\n"
      "100,abcdef,52.0,5.0,45,0,900,99.5\n";
  try {
    Read(text, nullptr);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "test.csv:1: velocity: missing column");
  }
  OpenSkyReadOptions baro;
  baro.altitude = AltitudeSource::kBarometric;
  std::istringstream in(
      "time,icao24,lat,lon,velocity,heading,vertrate,geoaltitude\n100,abcdef,52,5,1,2,0,900\n");
  EXPECT_THROW(ReadOpenSky(in, "b.csv", baro), InputError);
}

TEST(OpenSkyReader, AcceptsCrlfAndComments) {
  std::string lf = kOpenSkyHeader;
  for (int i = 0; i < 4; ++i) lf += OpenSkyRow("aaaaaa", 100.0 + i, 52.0, 5.0 + 0.001 * i);
  std::string crlf = "# exported by hand\r\n";
  for (char ch : lf) {
    if (ch == '\n') crlf += '\r';
    crlf += ch;
  }
  const std::vector<Flight> a = Read(lf, nullptr);
  const std::vector<Flight> b = Read(crlf, nullptr);
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(b.size(), 1u);
  ASSERT_EQ(a[0].messages.size(), b[0].messages.size());
  for (size_t i = 0; i < a[0].messages.size(); ++i) {
    EXPECT_EQ(a[0].messages[i].t_s, b[0].messages[i].t_s);
    EXPECT_EQ(a[0].messages[i].lon_deg, b[0].messages[i].lon_deg);
    EXPECT_EQ(a[0].messages[i].source_line + 1, b[0].messages[i].source_line);
  }
}

TEST(OpenSkyReader, UnopenableFileIsAnInputError) {
  EXPECT_THROW(ReadOpenSkyFile("/nonexistent/dir/states.csv", {}), InputError);
}

TEST(OpenSkyReader, AltitudeSourceSpellings) {
  EXPECT_EQ(ParseAltitudeSource("geo-else-baro"), AltitudeSource::kGeometricElseBarometric);
  EXPECT_EQ(ParseAltitudeSource("geo"), AltitudeSource::kGeometric);
  EXPECT_EQ(ParseAltitudeSource("baro"), AltitudeSource::kBarometric);
  EXPECT_THROW(ParseAltitudeSource("gnss"), UsageError);
  for (AltitudeSource s : {AltitudeSource::kGeometricElseBarometric, AltitudeSource::kGeometric,
                           AltitudeSource::kBarometric}) {
    EXPECT_EQ(ParseAltitudeSource(AltitudeSourceName(s)), s);
  }
}

// Random byte edits of the real sample (seeded) must give flights or an InputError, never
// another exception or a crash; every kept flight stays strictly increasing in time.
TEST(OpenSkyReader, CorruptedInputGivesFlightsOrInputError) {
  const std::string sample = adsbtrack::testing::ReadText(kSample);
  ASSERT_FALSE(sample.empty());
  std::mt19937_64 corruption_rng(11);
  OpenSkyReadOptions quiet;
  quiet.feed.max_line_warnings = 0;
  const std::string alphabet = "0123456789,.-e\"\n\r NAnaTRUEinf#";
  std::uniform_int_distribution<size_t> position(0, sample.size() - 1);
  std::uniform_int_distribution<size_t> symbol(0, alphabet.size() - 1);
  for (int trial = 0; trial < 20; ++trial) {
    std::string text = sample;
    for (int edit = 0; edit < 300; ++edit) {
      text[position(corruption_rng)] = alphabet[symbol(corruption_rng)];
    }
    try {
      for (const Flight& flight : Read(text, nullptr, quiet)) ExpectStrictlyIncreasing(flight);
    } catch (const InputError&) {
    }
  }
}

// 10^5 rows of four aircraft: every row a message, one flight each, rows in order. The read
// time is bench/micro/reader_benchmark.cc's (BM_ReadOpenSky100k).
TEST(OpenSkyReader, ReadsOneHundredThousandRowsIntoFourFlights) {
  FeedReport report;
  const std::vector<Flight> flights = Read(OpenSkyBulkText(100000), &report);
  EXPECT_EQ(report.rows_read, 100000);
  EXPECT_EQ(report.messages_used, 100000);
  EXPECT_EQ(report.skipped_total(), 0);
  ASSERT_EQ(flights.size(), 4u);
  for (const Flight& flight : flights) {
    EXPECT_EQ(flight.messages.size(), 25000u);
    ExpectStrictlyIncreasing(flight);
  }
}

}  // namespace
}  // namespace adsbtrack
