// The recording `filter --connect` makes of a feed: Mode S frames as `t_s,message` rows timed
// by the receiver's counter anchored at the first timed frame's arrival, or by their arrival
// when they carry no counter; a counter that restarts after a reconnect re-anchors; SBS-1 bytes
// as received with a cut line ended; detection as the live tracker's; what is not a message
// counted, not written.
#include "core/live/feed_recorder.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/modes/encoder.h"
#include "core/util/errors.h"
#include "tests/support/modes_feed.h"

namespace adsbtrack {
namespace {

struct Row {
  double t_s;
  std::string message;
};

std::string Text(RecordingFile* file) {
  std::stringstream buffer;
  buffer << file->Read().rdbuf();
  return buffer.str();
}

// The rows of a `t_s,message` recording, after checking its header.
std::vector<Row> Rows(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t_s,message");
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    const std::size_t comma = line.find(',');
    rows.push_back({std::strtod(line.substr(0, comma).c_str(), nullptr), line.substr(comma + 1)});
  }
  return rows;
}

const testing::ModesFeed& Feed() {
  static const testing::ModesFeed feed =
      testing::EncodeFlights({testing::UavFlight(6)}, 9, 2, 20);
  return feed;
}

TEST(FeedRecorder, CountersAreAnchoredAtTheFirstTimedFramesArrival) {
  const testing::ModesFeed& feed = Feed();
  RecordingFile file;
  FeedRecorder recorder(LiveFormat::kAuto, "test", &file);
  const std::string beast = testing::BeastBytes(feed.frames);
  // Cut in 7-byte reads, each arriving 1 ms after the one before: the times are the counter's.
  const double arrival0_s = 1.7e9 + 0.25;
  for (std::size_t at = 0, read = 0; at < beast.size(); at += 7, ++read) {
    recorder.Bytes(beast.data() + at, std::min<std::size_t>(7, beast.size() - at),
                   arrival0_s + 1e-3 * static_cast<double>(read));
  }
  recorder.Finish(arrival0_s + 100.0);
  EXPECT_EQ(recorder.format(), LiveFormat::kBeast);
  EXPECT_EQ(recorder.file_format(), FeedFormat::kModesCsv);
  const std::vector<Row> rows = Rows(Text(&file));
  ASSERT_EQ(rows.size(), feed.frames.size());
  // The first frame completes at the read that holds its last byte.
  const std::size_t first_bytes = modes::BeastBytesOf(feed.frames[0]).size();
  const double anchor_s = arrival0_s + 1e-3 * static_cast<double>((first_bytes - 1) / 7);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double counter_s =
        static_cast<double>(*feed.frames[i].ticks_12mhz - *feed.frames[0].ticks_12mhz) / 12e6;
    EXPECT_NEAR(rows[i].t_s, anchor_s + counter_s, 1e-6) << i;
    EXPECT_EQ(rows[i].message, modes::FrameHex(feed.frames[i])) << i;
  }
  EXPECT_EQ(recorder.counts().messages, static_cast<std::int64_t>(feed.frames.size()));
  EXPECT_EQ(recorder.counts().arrival_stamped, 0);
}

TEST(FeedRecorder, AvrWithoutCountersIsTimedByItsArrival) {
  const testing::ModesFeed& feed = Feed();
  RecordingFile file;
  FeedRecorder recorder(LiveFormat::kAvr, "test", &file);
  for (std::size_t i = 0; i < feed.frames.size(); ++i) {
    modes::Frame frame = feed.frames[i];
    frame.ticks_12mhz.reset();
    const std::string line = modes::AvrLineOf(frame) + "\n";
    recorder.Bytes(line.data(), line.size(), 1.7e9 + 0.5 * static_cast<double>(i));
  }
  recorder.Finish(1.8e9);
  const std::vector<Row> rows = Rows(Text(&file));
  ASSERT_EQ(rows.size(), feed.frames.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_NEAR(rows[i].t_s, 1.7e9 + 0.5 * static_cast<double>(i), 1e-6) << i;
  }
  EXPECT_EQ(recorder.counts().arrival_stamped, static_cast<std::int64_t>(feed.frames.size()));
}

TEST(FeedRecorder, ACounterThatRestartsAfterAReconnectReanchors) {
  const testing::ModesFeed& feed = Feed();
  RecordingFile file;
  FeedRecorder recorder(LiveFormat::kAvr, "test", &file);
  const std::string first = modes::AvrLineOf(feed.frames[0]) + "\n";
  recorder.Bytes(first.data(), first.size(), 1.7e9);
  recorder.Cut(1.7e9 + 1.0);
  // The receiver restarted: its counter is near 0, 60 s of arrival later.
  modes::Frame restarted = feed.frames[1];
  restarted.ticks_12mhz = 12'000'000;
  const std::string second = modes::AvrLineOf(restarted) + "\n";
  recorder.Bytes(second.data(), second.size(), 1.7e9 + 60.0);
  recorder.Finish(1.7e9 + 61.0);
  const std::vector<Row> rows = Rows(Text(&file));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_NEAR(rows[0].t_s, 1.7e9, 1e-6);
  EXPECT_NEAR(rows[1].t_s, 1.7e9 + 60.0, 1e-6);
  EXPECT_EQ(recorder.counts().clock_reanchors, 1);
}

TEST(FeedRecorder, SbsBytesAreKeptAndALineCutByALostConnectionIsEnded) {
  RecordingFile file;
  FeedRecorder recorder(LiveFormat::kAuto, "test", &file);
  const std::string a = "MSG,3,1,1,4b1a2c,1,2023/11/14,22:13:20.000,2023/11/14,22:13:20.000,,3";
  recorder.Bytes(a.data(), 20, 1.0);
  EXPECT_EQ(recorder.format(), LiveFormat::kAuto);  // no line end yet
  recorder.Bytes(a.data() + 20, a.size() - 20, 1.1);
  recorder.Cut(2.0);  // cut mid-line
  const std::string b = "\n" + a + "\n";
  recorder.Bytes(b.data(), b.size(), 3.0);
  recorder.Finish(4.0);
  EXPECT_EQ(recorder.format(), LiveFormat::kSbs);
  EXPECT_EQ(recorder.file_format(), FeedFormat::kSbs);
  EXPECT_EQ(Text(&file), a + "\n\n" + a + "\n");
}

TEST(FeedRecorder, WhatIsNoMessageIsCountedNotWritten) {
  RecordingFile file;
  FeedRecorder recorder(LiveFormat::kAuto, "test", &file);
  const std::string avr = "*8D4840D6202CC371C32CE0576098;\n*1234;\nnot avr\n*8D4840D6;\n";
  recorder.Bytes(avr.data(), avr.size(), 1.7e9);
  recorder.Finish(1.7e9);
  EXPECT_EQ(recorder.format(), LiveFormat::kAvr);
  EXPECT_EQ(Rows(Text(&file)).size(), 1u);
  EXPECT_EQ(recorder.counts().mode_ac, 1);
  EXPECT_EQ(recorder.counts().malformed, 2);
}

TEST(FeedRecorder, AFeedOfNoFormatIsRefusedNamingTheFormatFlag) {
  RecordingFile file;
  FeedRecorder recorder(LiveFormat::kAuto, "host:30002", &file);
  const std::string junk = "hello\n";
  try {
    recorder.Bytes(junk.data(), junk.size(), 1.0);
    FAIL() << "no error";
  } catch (const InputError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("host:30002"), std::string::npos) << what;
    EXPECT_NE(what.find("--format=sbs|avr|beast"), std::string::npos) << what;
  }
}

TEST(FeedRecorder, BlankAndCommentLinesOnlyLeaveTheFormatUndecided) {
  RecordingFile file;
  FeedRecorder recorder(LiveFormat::kAuto, "test", &file);
  const std::string text = "\n# nothing\n";
  recorder.Bytes(text.data(), text.size(), 1.0);
  recorder.Finish(2.0);
  EXPECT_EQ(recorder.format(), LiveFormat::kAuto);
  EXPECT_EQ(recorder.file_format(), FeedFormat::kAuto);
  EXPECT_EQ(Text(&file), "");
}

}  // namespace
}  // namespace adsbtrack
