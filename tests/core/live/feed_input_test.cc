// The live feed's bytes by format: detection from the first bytes (held bytes counted as if
// the format had been set), simulated flights encoded as AVR and Beast tracked with exact
// counts however the reads cut them, garbage and cut frames counted, and the refusal of a
// stream that is none of the formats.
#include "core/live/feed_input.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/util/errors.h"
#include "tests/support/modes_feed.h"
#include "tests/support/sbs_feed.h"

namespace adsbtrack {
namespace {

using testing::kFeedStartS;

struct TrackRun {
  LiveCounts counts;
  std::string out;
  LiveFormat format = LiveFormat::kAuto;
};

// `bytes` through a LiveFeedInput in chunks of `chunk` bytes (0: one chunk), all arriving at
// kFeedStartS, then cut; `out` is the CSV header and the estimates.
TrackRun Track(LiveFormat format, const std::string& bytes, std::size_t chunk,
          LiveTrackOptions options = LiveTrackOptions()) {
  TrackRun run;
  LiveTracker tracker(options, "test", &run.out);
  run.out = tracker.Preamble();
  LiveFeedInput input(format, &tracker, "test");
  const std::size_t step = chunk == 0 ? bytes.size() : chunk;
  for (std::size_t at = 0; at < bytes.size(); at += step) {
    input.Bytes(bytes.data() + at, std::min(step, bytes.size() - at), kFeedStartS);
  }
  input.Cut(kFeedStartS);
  tracker.Finish();
  run.counts = tracker.counts();
  run.format = input.format();
  return run;
}

const testing::ModesFeed& TwoUavs() {
  static const testing::ModesFeed feed = testing::EncodeFlights(
      {testing::UavFlight(1), testing::UavFlight(2)}, /*nac_p=*/9, /*nac_v=*/2, 300);
  return feed;
}

void ExpectExactModesCounts(const LiveCounts& c, const testing::ModesFeed& feed) {
  EXPECT_EQ(c.lines_in, static_cast<int64_t>(feed.frames.size()));
  EXPECT_EQ(c.estimates_out, feed.positions - feed.aircraft);
  EXPECT_EQ(c.velocity_records, feed.velocities);
  EXPECT_EQ(c.ignored(), feed.statuses);
  EXPECT_EQ(c.modes_outcomes[static_cast<std::size_t>(modes::Outcome::kNoCprPair)],
            feed.aircraft);
  EXPECT_EQ(c.rejected(), feed.aircraft);
  EXPECT_EQ(c.pending_positions, 0);
  EXPECT_TRUE(c.Balanced()) << c.Summary();
}

TEST(LiveFeedInput, SimulatedFlightsAsAvrAndBeastGiveExactCountsForAnyCut) {
  const testing::ModesFeed& feed = TwoUavs();
  const std::string avr = testing::AvrText(feed.frames);
  const std::string beast = testing::BeastBytes(feed.frames);
  for (const auto& [format, bytes] :
       {std::pair{LiveFormat::kAvr, avr}, std::pair{LiveFormat::kBeast, beast}}) {
    SCOPED_TRACE(LiveFormatName(format));
    const TrackRun whole = Track(format, bytes, 0);
    ExpectExactModesCounts(whole.counts, feed);
    for (const std::size_t chunk : {1u, 7u, 4096u}) {
      const TrackRun cut = Track(format, bytes, chunk);
      EXPECT_EQ(cut.out, whole.out) << chunk;
      EXPECT_EQ(cut.counts.Summary(), whole.counts.Summary()) << chunk;
    }
    const TrackRun detected = Track(LiveFormat::kAuto, bytes, 5);
    EXPECT_EQ(detected.format, format);
    EXPECT_EQ(detected.out, whole.out);
  }
}

TEST(LiveFeedInput, EstimatesFollowTheFlownPath) {
  const std::vector<Flight> flights = {testing::UavFlight(1), testing::UavFlight(2)};
  const testing::ModesFeed& feed = TwoUavs();
  const TrackRun run = Track(LiveFormat::kBeast, testing::BeastBytes(feed.frames), 0);
  // The clock is anchored at the first frame, the first flight's status 0.01 s before its
  // first message (at 0 s in both flights): message time = t_s - kFeedStartS - 0.01.
  std::size_t rows = 0;
  std::size_t at = run.out.find('\n') + 1;
  while (at < run.out.size()) {
    const std::size_t end = run.out.find('\n', at);
    const std::string line = run.out.substr(at, end - at);
    std::vector<std::string> fields;
    for (std::size_t p = 0, q; p <= line.size(); p = q + 1) {
      q = line.find(',', p);
      if (q == std::string::npos) q = line.size();
      fields.push_back(line.substr(p, q - p));
    }
    const Flight& flight = flights.at(std::stoul(fields.at(0), nullptr, 16) - 0x4b0000);
    const double t_s = std::stod(fields.at(1)) - kFeedStartS - 0.01;
    const auto flown = std::find_if(
        flight.messages.begin(), flight.messages.end(),
        [&](const AdsbMessage& m) { return std::fabs(m.t_s - t_s) < 1e-3; });
    ASSERT_NE(flown, flight.messages.end()) << line;
    // Within ~300 m of the observation it filtered (CPR rounds to ~5 m).
    EXPECT_NEAR(std::stod(fields.at(8)), flown->lon_deg, 3e-3) << line;
    EXPECT_NEAR(std::stod(fields.at(9)), flown->lat_deg, 3e-3) << line;
    ++rows;
    at = end + 1;
  }
  EXPECT_EQ(static_cast<int64_t>(rows), feed.positions - feed.aircraft);
}

TEST(LiveFeedInput, BeastGarbageAndACutFrameAreCounted) {
  const testing::ModesFeed& feed = TwoUavs();
  const std::string beast = testing::BeastBytes(feed.frames);
  // Garbage first (no 0x1a), so the stream is set to beast rather than detected.
  const std::string garbage = "noise!";
  // The stream cut 5 bytes into its last frame (an airborne position of the second
  // aircraft): that frame is malformed.
  const std::string last = testing::BeastBytes({feed.frames.back()});
  const std::string cut = beast.substr(0, beast.size() - last.size() + 5);
  const TrackRun run = Track(LiveFormat::kBeast, garbage + cut, 3);
  const LiveCounts& c = run.counts;
  EXPECT_EQ(c.garbage_bytes, static_cast<int64_t>(garbage.size()));
  EXPECT_EQ(c.malformed_frames, 1);
  EXPECT_EQ(c.lines_in, static_cast<int64_t>(feed.frames.size()));
  EXPECT_EQ(c.estimates_out, feed.positions - feed.aircraft - 1);
  EXPECT_TRUE(c.Balanced()) << c.Summary();
}

TEST(LiveFeedInput, AvrWithoutCountersTakesTheArrivalTime) {
  const testing::ModesFeed& feed = TwoUavs();
  std::string avr;
  for (modes::Frame frame : feed.frames) {
    frame.ticks_12mhz.reset();
    avr += modes::AvrLineOf(frame) + "\n";
  }
  // One read at one arrival time: every aircraft's positions after its first merged one
  // repeat its time (duplicates); nothing is lost from the accounting.
  const TrackRun run = Track(LiveFormat::kAuto, avr, 0);
  EXPECT_EQ(run.format, LiveFormat::kAvr);
  EXPECT_EQ(run.counts.estimates_out, feed.aircraft);
  EXPECT_EQ(run.counts.duplicates, feed.positions - 2 * feed.aircraft);
  EXPECT_TRUE(run.counts.Balanced()) << run.counts.Summary();
}

TEST(LiveFeedInput, DetectionSkipsBlankAndCommentLinesAndCountsEveryHeldLine) {
  std::string sbs = "\n  \n# a comment\r\n" + testing::SbsFeed(3, 4);
  const TrackRun whole = Track(LiveFormat::kSbs, sbs, 0);
  const TrackRun detected = Track(LiveFormat::kAuto, sbs, 1);
  EXPECT_EQ(detected.format, LiveFormat::kSbs);
  EXPECT_EQ(detected.out, whole.out);
  EXPECT_EQ(detected.counts.Summary(), whole.counts.Summary());
  EXPECT_EQ(detected.counts.estimates_out, 12);
}

TEST(LiveFeedInput, AStreamOfNoFormatIsRefusedNamingItAndItsFirstBytes) {
  std::string out;
  LiveTracker tracker(LiveTrackOptions(), "stdin", &out);
  LiveFeedInput input(LiveFormat::kAuto, &tracker, "stdin");
  const std::string text = "\n{\"json\": true}\n";
  try {
    input.Bytes(text.data(), text.size(), kFeedStartS);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("stdin:2"), std::string::npos) << what;
    EXPECT_NE(what.find("{\\x22json\\x22: true}"), std::string::npos) << what;
    EXPECT_NE(what.find("--input_format"), std::string::npos) << what;
  }
  EXPECT_EQ(tracker.counts().lines_in, 0);
}

TEST(LiveFeedInput, DetectionHoldsABoundedNumberOfBytes) {
  std::string out;
  LiveTracker tracker(LiveTrackOptions(), "stdin", &out);
  LiveFeedInput input(LiveFormat::kAuto, &tracker, "stdin");
  const std::string comments = "# a receiver's banner\n";
  std::size_t held = 0;
  try {
    while (held <= kMaxDetectBytes + comments.size()) {
      input.Bytes(comments.data(), comments.size(), kFeedStartS);
      held += comments.size();
    }
    FAIL() << "still waiting after " << held << " bytes";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no data line"), std::string::npos) << e.what();
  }
  // A first line over kMaxLineBytes is judged on what there is: here, an SBS record.
  LiveTracker sbs_tracker(LiveTrackOptions(), "stdin", &out);
  LiveFeedInput sbs(LiveFormat::kAuto, &sbs_tracker, "stdin");
  const std::string long_line = "MSG," + std::string(kMaxLineBytes, '1');
  sbs.Bytes(long_line.data(), long_line.size(), kFeedStartS);
  EXPECT_EQ(sbs.format(), LiveFormat::kSbs);
  sbs.Cut(kFeedStartS);
  EXPECT_EQ(sbs_tracker.counts().long_lines, 1);
}

TEST(LiveFeedInput, AnUnterminatedFirstLineWaitsThenIsJudgedAtTheCut) {
  std::string out;
  LiveTracker tracker(LiveTrackOptions(), "stdin", &out);
  LiveFeedInput input(LiveFormat::kAuto, &tracker, "stdin");
  const std::string text = "*8D4840D6202CC371C32CE0576098";
  input.Bytes(text.data(), text.size(), kFeedStartS);
  EXPECT_EQ(input.format(), LiveFormat::kAuto);
  input.Bytes(";", 1, kFeedStartS);
  EXPECT_EQ(input.format(), LiveFormat::kAuto);  // no line end yet
  input.Cut(kFeedStartS);
  EXPECT_EQ(input.format(), LiveFormat::kAvr);
  EXPECT_EQ(tracker.counts().lines_in, 1);  // the identification of KLM1023: ignored
  EXPECT_EQ(tracker.counts().ignored(), 1);
}

TEST(LiveFeedInput, HintsNameTheFormatFlagWhenNothingWasUsable) {
  const testing::ModesFeed& feed = TwoUavs();
  const TrackRun sbs_of_beast = Track(LiveFormat::kSbs, testing::BeastBytes(feed.frames), 0);
  EXPECT_NE(LiveFeedHint(LiveFormat::kSbs, sbs_of_beast.counts).find("--input_format=avr"),
            std::string::npos);
  const TrackRun beast_of_sbs = Track(LiveFormat::kBeast, testing::SbsFeed(3, 4), 0);
  EXPECT_NE(LiveFeedHint(LiveFormat::kBeast, beast_of_sbs.counts).find("--input_format=sbs"),
            std::string::npos)
      << beast_of_sbs.counts.Summary();
  const TrackRun good = Track(LiveFormat::kBeast, testing::BeastBytes(feed.frames), 0);
  EXPECT_EQ(LiveFeedHint(LiveFormat::kBeast, good.counts), "");
}

// --noise=broadcast: every estimate of aircraft that sent NACp 9 and NACv 2 is made with the
// broadcast horizontal sigmas (12.3 m, 1.23 m/s) over the online estimate, which moves the
// estimates; an SBS feed has none, and its estimates are the estimate's.
TEST(LiveFeedInput, BroadcastNoiseUsesTheAircraftsCategoriesMessageByMessage) {
  const testing::ModesFeed& feed = TwoUavs();
  const std::string beast = testing::BeastBytes(feed.frames);
  LiveTrackOptions broadcast;
  broadcast.noise_source = NoiseSource::kBroadcast;
  const TrackRun with = Track(LiveFormat::kBeast, beast, 0, broadcast);
  const TrackRun without = Track(LiveFormat::kBeast, beast, 0);
  EXPECT_EQ(with.counts.estimates_out, without.counts.estimates_out);
  EXPECT_EQ(with.counts.broadcast_position_sigmas, with.counts.estimates_out);
  EXPECT_EQ(with.counts.broadcast_velocity_sigmas, with.counts.estimates_out);
  EXPECT_EQ(without.counts.broadcast_position_sigmas, 0);
  EXPECT_NE(with.out, without.out);
  const std::string sbs = testing::SbsFeed(3, 40);
  const TrackRun sbs_with = Track(LiveFormat::kSbs, sbs, 0, broadcast);
  EXPECT_EQ(sbs_with.out, Track(LiveFormat::kSbs, sbs, 0).out);
  EXPECT_EQ(sbs_with.counts.broadcast_position_sigmas, 0);
  // Only over imm's online estimate.
  broadcast.params_given = true;
  EXPECT_THROW(ValidateLiveTrackOptions(broadcast), UsageError);
  broadcast.params_given = false;
  broadcast.method = "adaptive";
  EXPECT_THROW(ValidateLiveTrackOptions(broadcast), UsageError);
}

TEST(LiveFeedInput, FormatSpellings) {
  EXPECT_EQ(ParseLiveFormat("beast"), LiveFormat::kBeast);
  EXPECT_EQ(ParseLiveFormat("avr"), LiveFormat::kAvr);
  EXPECT_EQ(ParseLiveFormat("sbs"), LiveFormat::kSbs);
  EXPECT_EQ(ParseLiveFormat("auto"), LiveFormat::kAuto);
  EXPECT_THROW(ParseLiveFormat("csv"), UsageError);
}

}  // namespace
}  // namespace adsbtrack
