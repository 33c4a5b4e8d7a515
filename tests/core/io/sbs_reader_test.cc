#include "core/io/sbs_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <ctime>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/util/errors.h"
#include "tests/support/reader_inputs.h"
#include "tests/support/text_file.h"

namespace adsbtrack {
namespace {

const std::string kDataDir = std::string(ADSBTRACK_SOURCE_DIR) + "/tests/core/io/data/";

// 2016-01-27 00:00:00 UTC in UNIX seconds (Python: calendar.timegm((2016, 1, 27, 0, 0, 0))).
constexpr double kDay = 1453852800.0;

std::vector<Flight> Read(const std::string& text, FeedReport* report,
                         const SbsReadOptions& options = {}) {
  std::istringstream in(text);
  return ReadSbs(in, "test.sbs", options, report);
}

// "17:20:ss.fff" for `t` seconds after 17:20:00.
std::string Clock(double t) {
  char buffer[32];
  const int whole = static_cast<int>(std::floor(t));
  const int ms = static_cast<int>(std::lround((t - whole) * 1000.0));
  std::snprintf(buffer, sizeof(buffer), "17:%02d:%02d.%03d", 20 + whole / 60, whole % 60, ms);
  return buffer;
}

// dump1090-style records, `t` seconds after 2016/01/27 17:20:00.
std::string Msg3(const std::string& hex, double t, const std::string& alt_ft,
                 const std::string& lat, const std::string& lon,
                 const std::string& ground = "0") {
  return "MSG,3,1,1," + hex + ",1,2016/01/27," + Clock(t) + ",2016/01/27," + Clock(t) + ",," +
         alt_ft + ",,," + lat + "," + lon + ",,,,,," + ground + "\n";
}
std::string Msg4(const std::string& hex, double t, const std::string& gs_kt,
                 const std::string& track_deg, const std::string& vrate_fpm) {
  return "MSG,4,1,1," + hex + ",1,2016/01/27," + Clock(t) + ",2016/01/27," + Clock(t) + ",,," +
         gs_kt + "," + track_deg + ",,," + vrate_fpm + ",,,,,0\n";
}

double T(double t) { return kDay + 17 * 3600 + 20 * 60 + t; }

TEST(SbsDateTime, ParsesGeneratedDateAndTimeAsUtc) {
  double t_s = 0.0;
  ASSERT_TRUE(ParseSbsDateTime("2016/01/27", "17:20:33.123", &t_s));
  EXPECT_NEAR(t_s, 1453915233.123, 1e-6);  // calendar.timegm((2016,1,27,17,20,33)) + .123
  ASSERT_TRUE(ParseSbsDateTime("2016-01-27", "17:20:33", &t_s));
  EXPECT_DOUBLE_EQ(t_s, 1453915233.0);
  ASSERT_TRUE(ParseSbsDateTime("2016/02/29", "00:00:00.000", &t_s));  // leap day
  EXPECT_DOUBLE_EQ(t_s, 1456704000.0);
  EXPECT_FALSE(ParseSbsDateTime("2016/02/30", "00:00:00.000", &t_s));
  EXPECT_FALSE(ParseSbsDateTime("2016/13/01", "00:00:00.000", &t_s));
  EXPECT_FALSE(ParseSbsDateTime("2016/01/27", "24:00:00.000", &t_s));
  EXPECT_FALSE(ParseSbsDateTime("2016/01/27", "17:60:00.000", &t_s));
  EXPECT_FALSE(ParseSbsDateTime("2016/01/27", "17:20:xx", &t_s));
  EXPECT_FALSE(ParseSbsDateTime("27.01.2016", "17:20:33.123", &t_s));
  EXPECT_FALSE(ParseSbsDateTime("", "17:20:33.123", &t_s));
}

TEST(SbsReader, MergesPositionWithVelocityAndConvertsUnits) {
  const std::string text = Msg4("4CA2D6", 0.0, "464", "275", "-64") +
                           Msg3("4CA2D6", 0.5, "37000", "51.45735", "-1.02826") +
                           Msg3("4CA2D6", 1.5, "36975", "51.45750", "-1.03100");
  FeedReport report;
  const std::vector<Flight> flights = Read(text, &report);
  ASSERT_EQ(flights.size(), 1u);
  const Flight& flight = flights[0];
  EXPECT_EQ(flight.icao24, "4ca2d6");
  EXPECT_EQ(flight.source, "test.sbs");
  EXPECT_EQ(flight.velocity_form, VelocityForm::kGroundSpeedTrackVrate);
  ASSERT_EQ(flight.messages.size(), 2u);
  const AdsbMessage& m = flight.messages[0];
  EXPECT_NEAR(m.t_s, T(0.5), 1e-6);
  EXPECT_EQ(m.source_line, 2);  // the MSG,3 line
  EXPECT_DOUBLE_EQ(m.lat_deg, 51.45735);
  EXPECT_DOUBLE_EQ(m.lon_deg, -1.02826);
  EXPECT_NEAR(m.alt_m, 11277.6, 1e-9);           // 37000 ft * 0.3048
  EXPECT_NEAR(m.speed_mps, 238.702222, 1e-6);   // 464 kt * 1852 / 3600
  EXPECT_DOUBLE_EQ(m.heading_deg, 275.0);
  EXPECT_NEAR(m.vrate_mps, -0.32512, 1e-12);     // -64 ft/min * 0.3048 / 60
  EXPECT_NEAR(flight.messages[1].alt_m, 36975 * 0.3048, 1e-9);
  EXPECT_EQ(report.velocity_records, 1);
  EXPECT_EQ(report.messages_used, 2);
}

TEST(SbsReader, PositionWaitsForAFreshVelocity) {
  SbsReadOptions options;
  options.max_velocity_age_s = 10.0;
  const std::string text =
      Msg3("ABCDEF", 0.0, "10000", "52.00000", "5.00000") +  // no velocity yet: waits
      Msg4("ABCDEF", 2.0, "200", "90", "0") +                 // emits line 1 at t=0
      Msg3("ABCDEF", 11.0, "10000", "52.00000", "5.01000") +  // 9 s old velocity: used
      Msg3("ABCDEF", 12.5, "10000", "52.00000", "5.01100") +  // 10.5 s old: waits
      Msg4("ABCDEF", 13.0, "300", "95", "640") +              // emits line 4 at 12.5
      Msg3("ABCDEF", 30.0, "10000", "52.00000", "5.02000") +  // 17 s old: waits
      Msg3("ABCDEF", 31.0, "10000", "52.00000", "5.02100") +  // line 6 alone; waits
      Msg4("ABCDEF", 42.0, "300", "95", "640") +              // 11 s after line 7: alone
      Msg3("ABCDEF", 43.0, "10000", "52.00000", "5.03000") +  // fresh: used
      Msg3("ABCDEF", 60.0, "10000", "52.00000", "5.04000");   // waits: alone at the end
  FeedReport report;
  const std::vector<Flight> flights = Read(text, &report, options);
  ASSERT_EQ(flights.size(), 1u);
  const auto& a = flights[0].messages;
  ASSERT_EQ(a.size(), 7u);
  const double times[] = {0.0, 11.0, 12.5, 30.0, 31.0, 43.0, 60.0};
  for (size_t k = 0; k < a.size(); ++k) EXPECT_NEAR(a[k].t_s, T(times[k]), 1e-6) << k;
  EXPECT_NEAR(a[0].speed_mps, 200 * 1852.0 / 3600.0, 1e-9);
  EXPECT_NEAR(a[1].speed_mps, 200 * 1852.0 / 3600.0, 1e-9);
  EXPECT_NEAR(a[2].speed_mps, 300 * 1852.0 / 3600.0, 1e-9);  // the later MSG,4
  EXPECT_DOUBLE_EQ(a[2].heading_deg, 95.0);
  EXPECT_NEAR(a[2].vrate_mps, 3.2512, 1e-12);
  EXPECT_NEAR(a[5].speed_mps, 300 * 1852.0 / 3600.0, 1e-9);
  // Lines 6 (superseded), 7 (too old for line 8) and 10 (end of file): kept, without velocity.
  for (const size_t k : {3u, 4u, 6u}) {
    EXPECT_TRUE(std::isnan(a[k].speed_mps) && std::isnan(a[k].heading_deg) &&
                std::isnan(a[k].vrate_mps))
        << k;
    EXPECT_DOUBLE_EQ(a[k].lat_deg, 52.0) << k;
  }
  EXPECT_EQ(a[3].source_line, 6);
  EXPECT_EQ(report.velocity_unavailable, 3);
  EXPECT_EQ(report.positions_without_velocity, 0);
  EXPECT_EQ(report.velocity_records, 3);
  EXPECT_EQ(report.rows_read, 10);
}

TEST(SbsReader, VelocityAgeLimitIsAnOption) {
  const std::string text = Msg4("ABCDEF", 0.0, "200", "90", "0") +
                           Msg3("ABCDEF", 3.0, "10000", "52.00000", "5.00000") +
                           Msg3("ABCDEF", 4.0, "10000", "52.00000", "5.00100");
  SbsReadOptions strict;
  strict.max_velocity_age_s = 2.0;
  FeedReport report;
  const std::vector<Flight> alone = Read(text, &report, strict);  // no velocity within 2 s
  ASSERT_EQ(alone.size(), 1u);
  ASSERT_EQ(alone[0].messages.size(), 2u);
  for (const AdsbMessage& m : alone[0].messages) EXPECT_TRUE(std::isnan(m.speed_mps));
  EXPECT_EQ(report.velocity_unavailable, 2);
  const std::vector<Flight> merged = Read(text, nullptr);
  ASSERT_EQ(merged[0].messages.size(), 2u);
  for (const AdsbMessage& m : merged[0].messages) {
    EXPECT_NEAR(m.speed_mps, 200 * 1852.0 / 3600.0, 1e-9);
  }
}

TEST(SbsReader, SplitsInterleavedAircraftAndGaps) {
  std::string text;
  for (int i = 0; i < 6; ++i) {
    text += Msg4("AAAAAA", i, "400", "90", "0");
    text += Msg3("AAAAAA", i + 0.2, "30000", "52.00000", "5.0000" + std::to_string(i));
    text += Msg4("BBBBBB", i + 0.4, "300", "180", "0");
    text += Msg3("BBBBBB", i + 0.6, "20000", "51.0000" + std::to_string(i), "4.00000");
  }
  // AAAAAA comes back after 40 s; BBBBBB's last position was at 5.6 s.
  text += Msg4("AAAAAA", 45.0, "400", "90", "0");
  text += Msg3("AAAAAA", 45.2, "30000", "52.00000", "5.01000");
  text += Msg3("AAAAAA", 46.2, "30000", "52.00000", "5.01100");
  FeedReport report;
  const std::vector<Flight> flights = Read(text, &report);
  ASSERT_EQ(flights.size(), 3u);
  EXPECT_EQ(flights[0].icao24, "aaaaaa");
  EXPECT_EQ(flights[0].messages.size(), 6u);
  EXPECT_EQ(flights[1].icao24, "aaaaaa");
  EXPECT_EQ(flights[1].messages.size(), 2u);
  EXPECT_EQ(flights[2].icao24, "bbbbbb");
  EXPECT_EQ(flights[2].messages.size(), 6u);
  EXPECT_NEAR(flights[2].messages[3].lat_deg, 51.00003, 1e-12);
  EXPECT_NEAR(flights[2].messages[3].speed_mps, 300 * 1852.0 / 3600.0, 1e-9);
  EXPECT_EQ(report.aircraft, 2);
  EXPECT_EQ(report.segments, 3);
}

TEST(SbsReader, DropsOnGroundPositionsAndIgnoresOtherRecords) {
  const std::string text =
      "SEL,,496,2286,4CA4E5,27215,2010/02/19,18:06:07.710,2010/02/19,18:06:07.710,RYR1427\n"
      "ID,,496,7162,405637,27928,2010/02/19,18:06:07.115,2010/02/19,18:06:07.115,EZY691A\n"
      "AIR,,496,5906,400F01,27931,2010/02/19,18:06:07.128,2010/02/19,18:06:07.128\n"
      "STA,,5,179,400AE7,10103,2008/11/28,14:58:51.153,2008/11/28,14:58:51.153,RM\n"
      "CLK,,496,-1,,-1,2010/02/19,18:18:19.036,2010/02/19,18:18:19.036\n"
      "MSG,1,1,1,ABCDEF,1,2016/01/27,17:20:00.000,2016/01/27,17:20:00.000,RYR4TG  ,,,,,,,,,,,\n"
      "MSG,5,1,1,ABCDEF,1,2016/01/27,17:20:00.100,2016/01/27,17:20:00.100,,10000,,,,,,,0,,0,0\n"
      "MSG,8,1,1,ABCDEF,1,2016/01/27,17:20:00.200,2016/01/27,17:20:00.200,,,,,,,,,,,,0\n" +
      Msg4("ABCDEF", 0.3, "200", "90", "0") +
      Msg3("ABCDEF", 0.5, "10000", "52.00000", "5.00000", "-1") +
      Msg3("ABCDEF", 1.0, "10000", "52.00000", "5.00100", "1") +
      Msg3("ABCDEF", 1.5, "10000", "52.00000", "5.00200", "0") +
      Msg3("ABCDEF", 2.0, "10000", "52.00000", "5.00300", "");
  FeedReport report;
  const std::vector<Flight> flights = Read(text, &report);
  ASSERT_EQ(flights.size(), 1u);
  EXPECT_EQ(flights[0].messages.size(), 2u);
  EXPECT_EQ(report.on_ground, 2);
  EXPECT_EQ(report.ignored_records, 8);
  EXPECT_EQ(report.skipped_total(), 0);
}

TEST(SbsReader, AcceptsTrailingFieldsMissing) {
  // Records cut after the last field the reader needs (lon for MSG,3, vrate for MSG,4).
  const std::string text =
      "MSG,4,1,1,ABCDEF,1,2016/01/27,17:20:00.000,2016/01/27,17:20:00.000,,,200,90,,,0\n"
      "MSG,3,1,1,ABCDEF,1,2016/01/27,17:20:00.500,2016/01/27,17:20:00.500,,10000,,,52.0,5.0\n"
      "MSG,3,1,1,ABCDEF,1,2016/01/27,17:20:01.500,2016/01/27,17:20:01.500,,10000,,,52.0,5.1\n";
  EXPECT_EQ(Read(text, nullptr)[0].messages.size(), 2u);
}

TEST(SbsReader, FallsBackToLoggedTimeWhenGeneratedIsEmpty) {
  const std::string text =
      "MSG,4,1,1,ABCDEF,1,,,2016/01/27,17:20:00.000,,,200,90,,,0,,,,,0\n"
      "MSG,3,1,1,ABCDEF,1,,,2016/01/27,17:20:00.500,,10000,,,52.0,5.0,,,,,,0\n"
      "MSG,3,1,1,ABCDEF,1,2016/01/27,17:20:01.500,2016/01/27,17:20:09.000,,10000,,,52.0,5.1,"
      ",,,,,0\n";
  const std::vector<Flight> flights = Read(text, nullptr);
  ASSERT_EQ(flights[0].messages.size(), 2u);
  EXPECT_NEAR(flights[0].messages[0].t_s, T(0.5), 1e-6);
  EXPECT_NEAR(flights[0].messages[1].t_s, T(1.5), 1e-6);  // generated, not logged
}

TEST(SbsReader, DropsDuplicateAndOutOfOrderPositions) {
  const std::string text = Msg4("ABCDEF", 0.0, "200", "90", "0") +
                           Msg3("ABCDEF", 1.0, "10000", "52.00000", "5.00000") +
                           Msg3("ABCDEF", 1.0, "10000", "52.00000", "5.00000") +
                           Msg3("ABCDEF", 0.5, "10000", "52.00000", "4.99900") +
                           Msg3("ABCDEF", 2.0, "10000", "52.00000", "5.00100");
  FeedReport report;
  const std::vector<Flight> flights = Read(text, &report);
  ASSERT_EQ(flights[0].messages.size(), 2u);
  EXPECT_EQ(report.duplicates, 1);
  EXPECT_EQ(report.out_of_order, 1);
}

TEST(SbsReader, SkipsAndCountsMalformedLinesByReason) {
  FeedReport report;
  const std::vector<Flight> flights = ReadSbsFile(kDataDir + "sbs_malformed.txt", {}, &report);
  ASSERT_EQ(flights.size(), 1u);
  std::vector<int> used;
  for (const AdsbMessage& m : flights[0].messages) used.push_back(m.source_line);
  EXPECT_EQ(used, (std::vector<int>{3, 12, 15}));
  EXPECT_EQ(report.rows_read, 14);
  EXPECT_EQ(report.Skipped(SkipReason::kTooFewFields).lines, std::vector<int>{4});
  EXPECT_EQ(report.Skipped(SkipReason::kNotFinite).lines, std::vector<int>{5});
  EXPECT_EQ(report.Skipped(SkipReason::kNotANumber).lines, (std::vector<int>{6, 11, 13, 14}));
  EXPECT_EQ(report.Skipped(SkipReason::kOutOfRange).lines, (std::vector<int>{7, 8, 9}));
  EXPECT_EQ(report.Skipped(SkipReason::kMissingValue).lines, std::vector<int>{10});
  EXPECT_EQ(report.velocity_records, 1);
  EXPECT_EQ(report.rows_read, report.skipped_total() + report.on_ground +
                                  report.ignored_records + report.positions_without_velocity +
                                  report.velocity_records + report.duplicates +
                                  report.out_of_order + report.messages_in_short_segments +
                                  report.messages_used);
}

TEST(SbsReader, FileWithoutUsableRecordsIsAnInputError) {
  const std::string text =
      "MSG,1,1,1,ABCDEF,1,2016/01/27,17:20:00.000,2016/01/27,17:20:00.000,RYR4TG  ,,,,,,,,,,,\n" +
      Msg4("ABCDEF", 0.2, "200", "90", "0") +
      Msg3("ABCDEF", 0.5, "10000", "52.00000", "5.00000", "-1");  // on the ground
  try {
    Read(text, nullptr);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("test.sbs: no usable"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Read("", nullptr), InputError);
  EXPECT_THROW(ReadSbsFile("/nonexistent/dir/feed.sbs", {}), InputError);
}

TEST(SbsReader, QuotesBinaryBytesOfABadLineAsHex) {
  SbsReadOptions strict;
  strict.feed.strict = true;
  try {
    Read(std::string("\x01\xff junk,1\n", 10) + Msg3("ABCDEF", 0.5, "10000", "52.0", "5.0"),
         nullptr, strict);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("test.sbs:1: record type: '\\x01\\xff junk'"), std::string::npos)
        << message;
    EXPECT_EQ(message.find('\x01'), std::string::npos);
  }
}

TEST(SbsReader, AcceptsCrlfLikeDump1090Writes) {
  std::string lf = Msg4("ABCDEF", 0.0, "200", "90", "0");
  for (int i = 1; i < 5; ++i) {
    lf += Msg3("ABCDEF", i, "10000", "52.00000", "5.0000" + std::to_string(i));
  }
  std::string crlf;
  for (char ch : lf) {
    if (ch == '\n') crlf += '\r';
    crlf += ch;
  }
  const std::vector<Flight> a = Read(lf, nullptr);
  const std::vector<Flight> b = Read(crlf, nullptr);
  ASSERT_EQ(b.size(), 1u);
  ASSERT_EQ(a[0].messages.size(), 4u);
  ASSERT_EQ(b[0].messages.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(a[0].messages[i].t_s, b[0].messages[i].t_s);
    EXPECT_EQ(a[0].messages[i].lon_deg, b[0].messages[i].lon_deg);
  }
}

// The synthetic dump1090-style sample (make_sbs_sample.py): three aircraft, 3C6DD4 out of
// coverage from 40 s to 80 s. Expectations counted from the file's own lines here.
std::string Msg1(const std::string& hex, double t, const std::string& callsign) {
  return "MSG,1,1,1," + hex + ",1,2016/01/27," + Clock(t) + ",2016/01/27," + Clock(t) + "," +
         callsign + ",,,,,,,,,,,\n";
}

TEST(SbsReader, Msg1GivesItsCallsignToTheAircraftsLaterPositions) {
  FeedReport report;
  const std::vector<Flight> flights =
      Read(Msg4("4CA2D6", 0.0, "400", "90", "0") + Msg3("4CA2D6", 0.5, "35000", "51.5", "-0.1") +
               Msg1("4CA2D6", 1.0, "RYR4TG  ") + Msg4("4CA2D6", 1.5, "400", "90", "0") +
               Msg3("4CA2D6", 2.0, "35000", "51.5", "-0.09") + Msg1("4CA2D6", 2.5, "") +
               Msg3("4CA2D6", 3.0, "35000", "51.5", "-0.08"),
           &report);
  ASSERT_EQ(flights.size(), 1u);
  ASSERT_EQ(flights[0].messages.size(), 3u);
  EXPECT_TRUE(flights[0].unix_time);
  EXPECT_EQ(flights[0].messages[0].callsign.view(), "");  // before the MSG,1
  EXPECT_EQ(flights[0].messages[1].callsign.view(), "RYR4TG");
  EXPECT_EQ(flights[0].messages[2].callsign.view(), "RYR4TG");  // an empty MSG,1 keeps it
  EXPECT_EQ(report.ignored_records, 2);  // MSG,1 gives no message
}

TEST(SbsReader, AMsg1WithABadCallsignIsSkippedAsABadValue) {
  FeedReport bad;
  Read(Msg1("4CA2D6", 0.0, "RYR\"4") + Msg4("4CA2D6", 0.0, "400", "90", "0") +
           Msg3("4CA2D6", 0.5, "35000", "51.5", "-0.1"),
       &bad);
  EXPECT_EQ(bad.Skipped(SkipReason::kNotANumber).count, 1);
  SbsReadOptions strict;
  strict.feed.strict = true;
  EXPECT_THROW(Read(Msg1("4CA2D6", 0.0, "TOOLONG123"), &bad, strict), InputError);
}

TEST(SbsReader, SyntheticDump1090SampleGivesFourSegmentsOfThreeAircraft) {
  const std::string path = kDataDir + "sbs_sample.txt";
  std::ifstream in(path);
  std::string line;
  int records = 0, other = 0, positions_without_lat = 0;
  std::map<std::string, int> positions_per_hex;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    ++records;
    const bool position = line.rfind("MSG,3,", 0) == 0;
    if (!position && line.rfind("MSG,4,", 0) != 0) ++other;
    if (position) {
      ++positions_per_hex[line.substr(10, 6)];
      if (line.find(",,,,,,,,,,0") != std::string::npos) ++positions_without_lat;
    }
  }
  ASSERT_EQ(positions_per_hex.size(), 3u);

  FeedReport report;
  const std::vector<Flight> flights = ReadSbsFile(path, {}, &report);
  EXPECT_EQ(report.rows_read, records);
  EXPECT_EQ(report.ignored_records, other);
  EXPECT_EQ(report.Skipped(SkipReason::kMissingValue).count, positions_without_lat);
  EXPECT_EQ(report.skipped_total(), positions_without_lat);  // first position of each: no CPR
  EXPECT_EQ(report.aircraft, 3);
  ASSERT_EQ(report.segments, 4);
  ASSERT_EQ(flights.size(), 4u);
  EXPECT_EQ(flights[0].icao24, "3c6dd4");
  EXPECT_EQ(flights[1].icao24, "3c6dd4");
  EXPECT_EQ(flights[2].icao24, "400f1b");
  EXPECT_EQ(flights[3].icao24, "4ca2d6");
  EXPECT_GT(flights[1].messages.front().t_s - flights[0].messages.back().t_s, 30.0);
  for (const Flight& flight : flights) {
    ASSERT_GE(flight.messages.size(), 2u);
    for (size_t i = 1; i < flight.messages.size(); ++i) {
      ASSERT_LT(flight.messages[i - 1].t_s, flight.messages[i].t_s);
    }
    for (const AdsbMessage& m : flight.messages) {
      ASSERT_TRUE(std::isfinite(m.speed_mps) && std::isfinite(m.vrate_mps));
      ASSERT_GT(m.t_s, T(0.0));
      ASSERT_LT(m.t_s, T(100.0));
    }
  }
  // 4CA2D6 cruises at FL370, 464 kt: 11277.6 m, 238.7 m/s, level.
  const AdsbMessage& cruise = flights[3].messages.front();
  EXPECT_NEAR(cruise.alt_m, 11277.6, 1e-6);
  EXPECT_NEAR(cruise.speed_mps, 238.70, 0.01);
  EXPECT_DOUBLE_EQ(cruise.vrate_mps, 0.0);
  EXPECT_NEAR(cruise.lat_deg, 51.47, 0.01);
  // 400F1B climbs at 1984 ft/min = 10.0787 m/s.
  EXPECT_NEAR(flights[2].messages.back().vrate_mps, 1984 * 0.3048 / 60.0, 1e-9);
  EXPECT_GT(flights[2].messages.back().alt_m, flights[2].messages.front().alt_m + 400.0);
  // Every position is used except those without lat/lon and those left waiting.
  EXPECT_EQ(report.messages_used + report.positions_without_velocity + positions_without_lat,
            positions_per_hex["4CA2D6"] + positions_per_hex["400F1B"] +
                positions_per_hex["3C6DD4"]);
}

// Random byte edits of the sample (seeded) must give flights or an InputError, never
// another exception or a crash; every kept flight stays strictly increasing in time.
TEST(SbsReader, CorruptedInputGivesFlightsOrInputError) {
  const std::string sample = adsbtrack::testing::ReadText(kDataDir + "sbs_sample.txt");
  ASSERT_FALSE(sample.empty());
  std::mt19937_64 corruption_rng(7);
  SbsReadOptions quiet;
  quiet.feed.max_line_warnings = 0;
  const std::string alphabet = "0123456789,.-:/ \n\rMSGNaninf#xE";
  std::uniform_int_distribution<size_t> position(0, sample.size() - 1);
  std::uniform_int_distribution<size_t> symbol(0, alphabet.size() - 1);
  for (int trial = 0; trial < 50; ++trial) {
    std::string text = sample;
    for (int edit = 0; edit < 200; ++edit) {
      text[position(corruption_rng)] = alphabet[symbol(corruption_rng)];
    }
    try {
      for (const Flight& flight : Read(text, nullptr, quiet)) {
        for (size_t i = 1; i < flight.messages.size(); ++i) {
          ASSERT_LT(flight.messages[i - 1].t_s, flight.messages[i].t_s);
        }
      }
    } catch (const InputError&) {
    }
  }
}

// 10^5 lines of five aircraft, MSG,4 then MSG,3 of one aircraft each 100 ms: every pair one
// message, one flight each, across the hour. The read time is bench/micro/reader_benchmark.cc's
// (BM_ReadSbs100k).
TEST(SbsReader, ReadsOneHundredThousandLinesIntoFiveFlights) {
  FeedReport report;
  const std::vector<Flight> flights = Read(testing::SbsBulkText(100000), &report);
  EXPECT_EQ(report.messages_used, 50000);
  EXPECT_EQ(report.skipped_total(), 0);
  ASSERT_EQ(flights.size(), 5u);
  for (const Flight& flight : flights) {
    ASSERT_EQ(flight.messages.size(), 10000u);
    for (size_t i = 1; i < flight.messages.size(); ++i) {
      ASSERT_LT(flight.messages[i - 1].t_s, flight.messages[i].t_s);
    }
  }
}

}  // namespace
}  // namespace adsbtrack
