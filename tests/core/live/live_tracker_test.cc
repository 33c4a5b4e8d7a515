// The live tracker line by line: the same estimates as `filter` on the same SBS text, every
// line accounted for by reason, and aircraft dropped after drop_after_s of silence.
#include "core/live/live_tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/util/errors.h"
#include "core/pipeline/filter_job.h"
#include "core/io/load_tracks.h"
#include "core/io/modes/encoder.h"
#include "core/rnn/model_file.h"
#include "core/rnn/network.h"
#include "tests/support/sbs_feed.h"

namespace adsbtrack {
namespace {

using testing::SbsAircraftSecond;
using testing::SbsPosition;
using testing::SbsVelocity;
using testing::kFeedStartS;

void Feed(LiveTracker* tracker, const std::string& text) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) tracker->Line(line);
}

// A small untrained network (hidden 8) over the default parameters: its sigmas move with
// its inputs, which is all the comparison needs.
const rnn::RnnModel& SmallModel() {
  static const rnn::RnnModel model = [] {
    rnn::RnnModel m;
    rnn::NetworkShape shape;
    shape.hidden = 8;
    shape.fc = 4;
    m.weights = rnn::InitialiseWeights(shape, 5);
    m.window = 3;
    m.normalisation.mean = Eigen::VectorXd::Zero(6);
    m.normalisation.std = Eigen::VectorXd::Constant(6, 5.0);
    m.sigma_mapping.base_sigma = NoiseParameters<double>().Flat();
    return m;
  }();
  return model;
}

std::string BatchCsv(const std::string& text, const std::string& method) {
  const LoadedTracks inputs = LoadTracksFromText(text, "feed.sbs", "sbs", LoadOptions());
  FilterRequest request;
  request.method = method;
  request.model = &SmallModel();
  request.params = ImmParameters();  // the parameters LiveCsv gives the live tracker
  request.isa = isa::Isa::kPortable;
  std::ostringstream out;
  FilterTracks(inputs, request, out);
  return out.str();
}

// With the parameters given (the defaults), as `track --params=P.json` runs.
std::string LiveCsv(const std::string& text, const std::string& method) {
  LiveTrackOptions options;
  options.method = method;
  options.params_given = true;
  options.model = &SmallModel();
  std::string out;
  LiveTracker tracker(options, "test", &out);
  out = tracker.Preamble();
  Feed(&tracker, text);
  tracker.Finish();
  EXPECT_TRUE(tracker.counts().Balanced()) << tracker.counts().Summary();
  return out;
}

// One aircraft, 100 s of messages, a 50 s silence (beyond gap_s: `filter` starts a second
// segment, the stepper re-initialises), 100 s more.
std::string OneAircraftWithAGap() {
  std::string text;
  for (int step = 0; step < 100; ++step) text += SbsAircraftSecond(3, step);
  for (int step = 150; step < 250; ++step) text += SbsAircraftSecond(3, step);
  return text;
}

TEST(LiveTracker, WritesTheBytesFilterWritesForOneAircraft) {
  const std::string text = OneAircraftWithAGap();
  for (const std::string method : {"imm", "adaptive", "rnn", "raw"}) {
    const std::string batch = BatchCsv(text, method);
    const std::string live = LiveCsv(text, method);
    ASSERT_EQ(std::count(live.begin(), live.end(), '\n'), 201) << method;
    EXPECT_EQ(live, batch) << method;
  }
}

// An MSG,1 halfway: the rows before it have no callsign, those after carry it, live as in
// `filter`; every row has its UTC time and the aircraft's grid.
TEST(LiveTracker, WritesTheCallsignTimeAndGridFilterWrites) {
  std::string text;
  const std::string hex = testing::SbsHex(3);
  for (int step = 0; step < 40; ++step) {
    if (step == 20) {
      const std::string when = testing::SbsDateTime(kFeedStartS + step);
      text += "MSG,1,1,1," + hex + ",1," + when + "," + when + ",EZY85MH ,,,,,,,,,,,\n";
    }
    text += SbsAircraftSecond(3, step);
  }
  const std::string live = LiveCsv(text, "imm");
  EXPECT_EQ(live, BatchCsv(text, "imm"));
  std::istringstream in(live);
  std::string line;
  std::getline(in, line);
  ASSERT_NE(line.find(",callsign,time_utc,grid_origin_lat_deg,grid_origin_lon_deg,"
                      "grid_central_meridian_deg"),
            std::string::npos);
  int with = 0, without = 0;
  while (std::getline(in, line)) {
    (line.find(",EZY85MH,") != std::string::npos ? with : without) += 1;
    EXPECT_NE(line.find("Z,"), std::string::npos) << line;  // time_utc, then the grid
  }
  EXPECT_EQ(without, 20);
  EXPECT_EQ(with, 20);
}

// Several aircraft: `filter --origin=track` gives each aircraft the grid the live tracker
// gives it (its first fix), so the rows are the same bytes; `filter` groups them per track
// where the live tracker interleaves them in time.
TEST(LiveTracker, WritesTheRowsFilterOriginTrackWritesForSeveralAircraft) {
  std::string text;
  for (int step = 0; step < 60; ++step) {
    for (int aircraft = 0; aircraft < 3; ++aircraft) text += SbsAircraftSecond(aircraft, step);
  }
  LoadOptions load;
  load.grid_per_track = true;
  const LoadedTracks inputs = LoadTracksFromText(text, "feed.sbs", "sbs", load);
  ASSERT_EQ(inputs.tracks.size(), 3u);
  FilterRequest request;
  request.params = ImmParameters();
  request.isa = isa::Isa::kPortable;
  std::ostringstream batch;
  FilterTracks(inputs, request, batch);
  const auto sorted_lines = [](const std::string& csv) {
    std::vector<std::string> lines;
    std::istringstream in(csv);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    std::sort(lines.begin() + 1, lines.end());
    return lines;
  };
  EXPECT_EQ(sorted_lines(LiveCsv(text, "imm")), sorted_lines(batch.str()));
}

TEST(LiveTracker, JsonLinesCarryTheCsvValues) {
  LiveTrackOptions options;
  options.format = EstimateFormat::kJsonLines;
  std::string out;
  LiveTracker tracker(options, "test", &out);
  EXPECT_EQ(tracker.Preamble(), "");
  Feed(&tracker, SbsAircraftSecond(0, 0));
  ASSERT_EQ(std::count(out.begin(), out.end(), '\n'), 1);
  EXPECT_EQ(out.rfind("{\"icao24\":\"400000\",\"t_s\":", 0), 0u) << out;
  EXPECT_NE(out.find(",\"x_m\":"), std::string::npos);
  EXPECT_NE(out.find("\"mu_cv\":"), std::string::npos);
  EXPECT_EQ(out.substr(out.size() - 2), "}\n");
}

TEST(LiveTracker, CountsEveryRejectedLineByReason) {
  LiveTrackOptions options;
  std::string out;
  LiveTracker tracker(options, "test", &out);
  const double t = kFeedStartS;
  std::string text = SbsAircraftSecond(1, 0);                       // 1 estimate
  text += "hello world\n";                                           // not a number (type)
  text += "MSG\n";                                                   // too few fields
  text += "MSG,3,1,1,zzzzzz,1,2023/11/14,22:13:21.000,2023/11/14,22:13:21.000,,30000,,,47,8,,,,,,0\n";
  text += SbsPosition("400002", t + 1, 95.0, 8.0, 30000.0);          // out of range
  text += "MSG,3,1,1,400002,1,2023/11/14,22:13:21.000,,,,nan,,,47,8,,,,,,0\n";  // not finite
  text += "MSG,4,1,1,400002\n";                                      // too few fields
  text += "MSG,8,1,1,400002,1,2023/11/14,22:13:21.000,,,,,,,,,,,,,,0\n";  // ignored
  text += "\n# a comment\n";                                         // not data
  // Where aircraft 1 is (a position 2 km off, twice, would be a second aircraft).
  text += SbsPosition(testing::SbsHex(1), t, 47.02, 8.0, 30000.0);   // duplicate time
  text += SbsAircraftSecond(1, 2);                                   // 1 estimate
  text += SbsVelocity(testing::SbsHex(1), t + 1.5, 194, 90, 0) +
          SbsPosition(testing::SbsHex(1), t + 1.5, 47.02, 8.002, 30000.0);  // out of order
  text += SbsPosition("400009", t + 3, 47.0, 8.0, 30000.0);          // waits for a velocity
  Feed(&tracker, text);
  tracker.RejectPartialLine();
  tracker.RejectLongLine();
  LiveCounts c = tracker.counts();
  EXPECT_EQ(c.estimates_out, 2);
  EXPECT_EQ(c.skipped[static_cast<int>(SkipReason::kNotANumber)], 2);
  EXPECT_EQ(c.skipped[static_cast<int>(SkipReason::kTooFewFields)], 2);
  EXPECT_EQ(c.skipped[static_cast<int>(SkipReason::kOutOfRange)], 1);
  EXPECT_EQ(c.skipped[static_cast<int>(SkipReason::kNotFinite)], 1);
  EXPECT_EQ(c.ignored_records, 1);
  EXPECT_EQ(c.duplicates, 1);
  EXPECT_EQ(c.out_of_order, 1);
  EXPECT_EQ(c.partial_lines, 1);
  EXPECT_EQ(c.long_lines, 1);
  EXPECT_EQ(c.pending_positions, 1);
  EXPECT_EQ(c.blank_lines, 2);
  EXPECT_EQ(c.lines_in, 17);
  EXPECT_EQ(c.velocity_records, 3);
  EXPECT_TRUE(c.Balanced()) << c.Summary();
  tracker.Finish();
  c = tracker.counts();
  EXPECT_EQ(c.pending_positions, 0);
  // The waiting position is tracked at the end, without a velocity.
  EXPECT_EQ(c.positions_without_velocity, 0);
  EXPECT_EQ(c.velocity_unavailable, 1);
  EXPECT_EQ(c.estimates_out, 3);
  EXPECT_TRUE(c.Balanced()) << c.Summary();
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 3);
  EXPECT_NE(out.find("400009,"), std::string::npos) << out;
}

TEST(LiveTracker, DropsAircraftSilentForLongerThanDropAfter) {
  // 600 aircraft, each in view for 5 s, a new one every 2 s: about 3 at a time, plus those
  // within drop_after_s = 10 s of their last message.
  LiveTrackOptions options;
  options.drop_after_s = 10.0;
  std::string out;
  LiveTracker tracker(options, "test", &out);
  size_t peak = 0;
  for (int second = 0; second < 1205; ++second) {
    std::string text;
    for (int a = std::max(0, (second - 4) / 2); a <= std::min(599, second / 2); ++a) {
      if (second >= 2 * a && second < 2 * a + 5) text += SbsAircraftSecond(a, second);
    }
    Feed(&tracker, text);
    peak = std::max(peak, tracker.aircraft_in_view());
    out.clear();
  }
  const LiveCounts c = tracker.counts();
  EXPECT_EQ(c.aircraft_started, 600);
  EXPECT_LE(peak, 10u);
  EXPECT_GE(c.aircraft_dropped, 590);
  EXPECT_EQ(c.estimates_out, 3000);
  EXPECT_TRUE(c.Balanced()) << c.Summary();
}

TEST(LiveTracker, RefusesKf6dAndRnnWithoutAModel) {
  LiveTrackOptions options;
  options.method = "kf6d";
  EXPECT_THROW(ValidateLiveTrackOptions(options), UsageError);
  options.method = "rnn";
  EXPECT_THROW(ValidateLiveTrackOptions(options), UsageError);
  options.method = "imm";
  options.drop_after_s = 0.0;
  EXPECT_THROW(ValidateLiveTrackOptions(options), UsageError);
}

// Issue 34, class 6: the live clock.

// 20 aircraft for 400 s; at second 200, 11 of them send a velocity and a position dated a
// day ahead. The feed clock stays on the feed, nobody is dropped, and each bad pair costs
// its own position only.
TEST(RobustnessClock, FutureDatedLinesDropNoAircraftInView) {
  LiveTrackOptions options;
  std::string out;
  LiveTracker tracker(options, "test", &out);
  for (int step = 0; step < 400; ++step) {
    std::string text;
    for (int a = 0; a < 20; ++a) text += SbsAircraftSecond(a, step);
    if (step == 200) {
      for (int a = 0; a < 11; ++a) text += SbsAircraftSecond(a, step, kFeedStartS + 86400.0);
    }
    Feed(&tracker, text);
    out.clear();
  }
  EXPECT_LT(tracker.feed_clock_s(), kFeedStartS + 400.0);
  tracker.Finish();
  const LiveCounts c = tracker.counts();
  EXPECT_EQ(c.aircraft_dropped, 0);
  EXPECT_EQ(c.aircraft_started, 20);
  EXPECT_EQ(c.estimates_out, 20 * 400);
  EXPECT_EQ(c.clock_outliers, 11);
  EXPECT_EQ(c.out_of_order, 0);
  EXPECT_TRUE(c.Balanced()) << c.Summary();
}

// The feed's clock steps back an hour after 600 s (a local clock at a DST change), the
// aircraft flying on: every position is estimated, each aircraft restarts once on the new
// clock, and the step is counted once.
std::string HourStepBackFeed(int aircraft, int seconds) {
  std::string text;
  for (int step = 0; step < seconds; ++step) {
    const double start_s = step < seconds / 2 ? kFeedStartS : kFeedStartS - 3600.0;
    for (int a = 0; a < aircraft; ++a) text += SbsAircraftSecond(a, step, start_s);
  }
  return text;
}

TEST(RobustnessClock, AnHourStepBackKeepsEveryPositionInTrack) {
  LiveTrackOptions options;
  std::string out;
  LiveTracker tracker(options, "test", &out);
  Feed(&tracker, HourStepBackFeed(20, 1200));
  tracker.Finish();
  const LiveCounts c = tracker.counts();
  EXPECT_EQ(c.estimates_out, 20 * 1200);
  EXPECT_EQ(c.out_of_order, 0);
  EXPECT_EQ(c.clock_restarts, 20);
  EXPECT_EQ(c.clock_steps, 1);
  EXPECT_EQ(c.aircraft_dropped, 0);
  EXPECT_TRUE(c.Balanced()) << c.Summary();
}

TEST(RobustnessClock, AnHourStepBackKeepsEveryPositionInFilter) {
  FeedReport report;
  const LoadedTracks loaded =
      LoadTracksFromText(HourStepBackFeed(20, 1200), "feed.sbs", "sbs", LoadOptions());
  size_t messages = 0;
  for (const auto& track : loaded.tracks) messages += track.samples.size();
  EXPECT_EQ(messages, 20u * 1200u);
  EXPECT_EQ(loaded.tracks.size(), 40u);  // each aircraft: one track per clock
  EXPECT_EQ(loaded.report.out_of_order, 0);
  EXPECT_EQ(loaded.report.clock_restarts, 20);
}

// Two aircraft 22 km apart on one address, heard alternately: two tracks, no estimate
// between them but the first position of the second (which the first track takes before
// the second is confirmed).
std::string TwinFeed() {
  std::string text;
  const std::string hex = testing::SbsHex(7);
  for (int step = 0; step < 200; ++step) {
    const double t_s = kFeedStartS + step;
    const double lon_deg = 8.0 + step * 100.0 / 75800.0;
    text += testing::SbsVelocity(hex, t_s, 194.0, 90.0, 0.0);
    text += testing::SbsPosition(hex, t_s, 47.0, lon_deg, 30000.0);
    text += testing::SbsVelocity(hex, t_s + 0.5, 194.0, 90.0, 0.0);
    text += testing::SbsPosition(hex, t_s + 0.5, 47.2, lon_deg + 0.0007, 31000.0);
  }
  return text;
}

// Latitudes of the rows of `csv` (icao24 in column 0) by aircraft.
std::map<std::string, std::vector<double>> LatitudesByAircraft(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::istringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) header.push_back(field);
  }
  const size_t lat = static_cast<size_t>(
      std::find(header.begin(), header.end(), "lat_deg") - header.begin());
  std::map<std::string, std::vector<double>> by_aircraft;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::istringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) f.push_back(field);
    by_aircraft[f[0]].push_back(std::stod(f[lat]));
  }
  return by_aircraft;
}

void ExpectTwoTracksWithoutAPhantom(const std::string& csv) {
  const auto by_aircraft = LatitudesByAircraft(csv);
  ASSERT_EQ(by_aircraft.size(), 2u);
  const std::string hex = testing::SbsHex(7);
  ASSERT_EQ(by_aircraft.count(hex), 1u);
  ASSERT_EQ(by_aircraft.count(hex + "#2"), 1u);
  int between = 0;
  for (const auto& [name, latitudes] : by_aircraft) {
    for (const double lat_deg : latitudes) between += lat_deg > 47.02 && lat_deg < 47.18;
  }
  EXPECT_LE(between, 1);
  for (const double lat_deg : by_aircraft.at(hex + "#2")) EXPECT_NEAR(lat_deg, 47.2, 0.02);
  EXPECT_EQ(by_aircraft.at(hex).size() + by_aircraft.at(hex + "#2").size(), 400u);
}

TEST(RobustnessClock, TwoAircraftOnOneAddressAreSplitInTrack) {
  const std::string live = LiveCsv(TwinFeed(), "imm");
  ExpectTwoTracksWithoutAPhantom(live);
}

TEST(RobustnessClock, TwoAircraftOnOneAddressAreSplitInFilter) {
  ExpectTwoTracksWithoutAPhantom(BatchCsv(TwinFeed(), "imm"));
  const LoadedTracks loaded = LoadTracksFromText(TwinFeed(), "feed.sbs", "sbs", LoadOptions());
  EXPECT_EQ(loaded.report.address_twins, 1);
}

// Issue 34, class 7: track's memory.

// 2,000 addresses that send velocities only (they never merge), a new one every second
// for 2,000 s: their merge entries expire on the feed clock like aircraft.
TEST(RobustnessMemory, MergeEntriesOfAircraftThatNeverMergeExpire) {
  LiveTrackOptions options;
  options.drop_after_s = 60.0;
  std::string out;
  LiveTracker tracker(options, "test", &out);
  size_t peak = 0;
  for (int step = 0; step < 2000; ++step) {
    for (int a = std::max(0, step - 4); a <= step; ++a) {
      std::string line = testing::SbsVelocity(testing::SbsHex(a), kFeedStartS + step, 194, 90, 0);
      line.pop_back();  // its '\n'
      tracker.Line(line);
    }
    peak = std::max(peak, tracker.merge_entries());
  }
  EXPECT_LE(peak, 100u);
  EXPECT_EQ(tracker.aircraft_in_view(), 0u);
  EXPECT_TRUE(tracker.counts().Balanced()) << tracker.counts().Summary();
}

// 300 aircraft in view with a cap of 100: the table and the merge hold 100, the least
// recently heard are evicted and counted, every line is accounted for.
TEST(RobustnessMemory, AircraftBeyondTheCapEvictTheLeastRecentlyHeard) {
  LiveTrackOptions options;
  options.max_aircraft = 100;
  std::string out;
  LiveTracker tracker(options, "test", &out);
  for (int step = 0; step < 10; ++step) {
    std::string text;
    for (int a = 0; a < 300; ++a) text += SbsAircraftSecond(a, step);
    Feed(&tracker, text);
  }
  tracker.Finish();
  const LiveCounts c = tracker.counts();
  EXPECT_EQ(tracker.aircraft_in_view(), 100u);
  EXPECT_LE(tracker.merge_entries(), 100u);
  EXPECT_EQ(c.aircraft_started, 3000);  // each aircraft comes back after its eviction
  EXPECT_EQ(c.aircraft_evicted, 2900);
  EXPECT_EQ(c.estimates_out, 3000);
  EXPECT_TRUE(c.Balanced()) << c.Summary();
  options.max_aircraft = 0;
  EXPECT_THROW(ValidateLiveTrackOptions(options), UsageError);
}

// Raw Mode S from 300 aircraft, one CPR half each per second, with a cap of 100: the
// decoder holds at most 100 CPR entries too, the least recently heard evicted and counted
// with the merge entries'. Each aircraft is evicted before it is heard again (300 in
// turn), so no pair ever forms: 1500 entries made, 1400 evicted. Uncapped: 300 held.
TEST(RobustnessMemory, ModesDecoderEntriesBeyondTheCapEvictTheLeastRecentlyHeard) {
  std::string avr;
  for (int step = 0; step < 5; ++step) {
    for (int a = 0; a < 300; ++a) {
      avr += modes::AvrLineOf(modes::EncodeAirbornePosition(
                 0x4CA000 + static_cast<std::uint32_t>(a), 47.0 + 0.01 * a, 8.0, 10000.0,
                 step % 2 == 1)) +
             "\n";
    }
  }
  const auto bytes = reinterpret_cast<const std::uint8_t*>(avr.data());
  for (const size_t cap : {size_t{100}, size_t{1000}}) {
    SCOPED_TRACE(cap);
    LiveTrackOptions options;
    options.max_aircraft = cap;
    std::string out;
    LiveTracker tracker(options, "test", &out);
    size_t peak = 0;
    for (size_t at = 0; at < avr.size(); at += 4096) {
      tracker.ModesBytes(modes::Framing::kAvr, bytes + at, std::min<size_t>(4096, avr.size() - at),
                         kFeedStartS);
      peak = std::max(peak, tracker.modes_decoder_entries());
    }
    tracker.ModesCut(kFeedStartS);
    const LiveCounts c = tracker.counts();
    if (cap == 100) {
      EXPECT_EQ(peak, 100u);
      EXPECT_EQ(c.merge_entries_evicted, 1400);
      EXPECT_EQ(c.estimates_out, 0);  // no pair, no position
    } else {
      EXPECT_EQ(peak, 300u);
      EXPECT_EQ(c.merge_entries_evicted, 0);
      // No velocity was sent. Of each aircraft's 4 decoded positions, the first 3 are
      // superseded and emitted without one, the 4th waits; all are at one feed time, so the
      // first is tracked and the next two are duplicates.
      EXPECT_EQ(c.velocity_unavailable, 900);
      EXPECT_EQ(c.estimates_out, 300);
      EXPECT_EQ(c.duplicates, 600);
      EXPECT_EQ(c.pending_positions, 300);
    }
    EXPECT_TRUE(c.Balanced()) << c.Summary();
  }
}

}  // namespace
}  // namespace adsbtrack
