// The live tracker over a loopback socket: a replay server (tests/support/feed_server.h)
// streams a synthetic SBS-1 feed of 2000 aircraft with known good and bad lines, cuts the
// connection in the middle of a line and serves the rest on the reconnect; every line must
// be accounted for.
// The same for simulated flights as Beast and AVR (cut inside a frame, format detected), and
// the binary on standard input (the real Beast capture). Then a stop request mid-feed, and
// the binary itself under SIGTERM.
#include "core/live/feed_loop.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/feed_server.h"
#include "tests/support/modes_feed.h"
#include "tests/support/sbs_feed.h"
#include "tests/support/text_file.h"

extern char** environ;

namespace adsbtrack {
namespace {

// A receiver that serves `payloads` (hold_last: the last connection open until Release()) and
// then goes: the reconnect after the last one is refused.
testing::FeedServer::Options ThenGone(bool hold_last = false) {
  testing::FeedServer::Options options;
  options.hold_last = hold_last;
  options.refuse_when_served = true;
  return options;
}

int CountLines(const std::string& path) {
  std::ifstream in(path);
  int lines = 0;
  std::string line;
  while (std::getline(in, line)) ++lines;
  return lines;
}

std::string TempPath(const std::string& name) {
  return ::testing::TempDir() + "/" + name + "." + std::to_string(getpid());
}

struct Feed {
  std::vector<std::string> lines;  // each with its '\n'
  int64_t positions = 0, velocities = 0;
  int64_t not_a_number = 0, too_few_fields = 0, out_of_range = 0, long_lines = 0;
};

// 2000 aircraft x 12 s of feed, a bad line after every 50 good ones (four kinds in turn)
// and one line of 5000 bytes.
Feed MakeFeed() {
  Feed feed;
  const int aircraft = 2000, seconds = 12;
  int good = 0, bad = 0;
  for (int step = 0; step < seconds; ++step) {
    for (int a = 0; a < aircraft; ++a) {
      std::istringstream pair(testing::SbsAircraftSecond(a, step));
      std::string line;
      while (std::getline(pair, line)) {
        feed.lines.push_back(line + "\n");
        (line.compare(0, 5, "MSG,3") == 0 ? feed.positions : feed.velocities) += 1;
        if (++good % 50 != 0) continue;
        switch (bad++ % 4) {
          case 0: feed.lines.push_back("garbage !!\n"); ++feed.not_a_number; break;
          case 1: feed.lines.push_back("MSG,3,1,1\n"); ++feed.too_few_fields; break;
          case 2:
            feed.lines.push_back(testing::SbsPosition("4000ab", testing::kFeedStartS + step,
                                                      123.0, 8.0, 30000.0));
            ++feed.out_of_range;
            break;
          default:
            feed.lines.push_back(testing::SbsVelocity("4000ab", testing::kFeedStartS + step, 1,
                                                      2, 3)
                                     .replace(25, 0, "x"));  // "x2023/..." is not a date
            ++feed.not_a_number;
        }
      }
    }
    if (step == 3) {
      feed.lines.push_back(std::string(5000, 'x') + "\n");
      ++feed.long_lines;
    }
  }
  return feed;
}

TEST(FeedLoop, LoopbackReplayOf2000AircraftAccountsForEveryLine) {
  Feed feed = MakeFeed();
  // The cut: the first connection ends half-way through a velocity line, which is lost;
  // the reconnect resumes at the next line (a TCP feed restarts at a line boundary).
  size_t cut = feed.lines.size() / 2;
  while (feed.lines[cut].compare(0, 5, "MSG,4") != 0 ||
         feed.lines[cut].find("4000ab") != std::string::npos) {
    ++cut;  // a good velocity line, not one of the bad ones
  }
  std::string first, second;
  for (size_t i = 0; i < cut; ++i) first += feed.lines[i];
  first += feed.lines[cut].substr(0, 30);
  for (size_t i = cut + 1; i < feed.lines.size(); ++i) second += feed.lines[i];
  testing::FeedServer server({first, second}, ThenGone());

  const std::string output = TempPath("loopback.csv");
  FeedLoopOptions options;
  options.connect = server.address();
  options.max_reconnects = 1;
  options.initial_backoff_s = 0.05;
  options.status_interval_s = 0.0;
  options.output_fd = open(output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ASSERT_GE(options.output_fd, 0);
  LatencyHistogram latency;
  options.latency = &latency;
  LiveTrackOptions track;
  std::string out;
  LiveTracker tracker(track, server.address(), &out);
  const auto start = std::chrono::steady_clock::now();
  const FeedLoopResult result = RunFeedLoop(options, &tracker);
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  close(options.output_fd);

  const LiveCounts& c = result.counts;
  // The cut is one reconnect; the second connection's end another, which is refused: with
  // max_reconnects 1 the loop gives up there (consecutive failures, not reconnects, count).
  EXPECT_EQ(result.connections, 2);
  EXPECT_EQ(result.reconnect_attempts, 2);
  EXPECT_TRUE(result.gave_up);
  EXPECT_FALSE(result.stopped);
  EXPECT_EQ(c.estimates_out, feed.positions);
  EXPECT_EQ(c.velocity_records, feed.velocities - 1);  // the one cut in half
  EXPECT_EQ(c.partial_lines, 1);
  EXPECT_EQ(c.long_lines, feed.long_lines);
  EXPECT_EQ(c.skipped[static_cast<int>(SkipReason::kNotANumber)], feed.not_a_number);
  EXPECT_EQ(c.skipped[static_cast<int>(SkipReason::kTooFewFields)], feed.too_few_fields);
  EXPECT_EQ(c.skipped[static_cast<int>(SkipReason::kOutOfRange)], feed.out_of_range);
  EXPECT_EQ(c.rejected(), feed.not_a_number + feed.too_few_fields + feed.out_of_range +
                              feed.long_lines + 1);
  EXPECT_EQ(c.ignored(), 0);
  EXPECT_EQ(c.pending_positions, 0);
  EXPECT_EQ(c.lines_in, static_cast<int64_t>(feed.lines.size()));  // cut line: partial
  EXPECT_TRUE(c.Balanced()) << c.Summary();
  EXPECT_GE(result.peak_aircraft, 2000u);
  EXPECT_EQ(CountLines(output), feed.positions + 1);  // header + one row per estimate
  EXPECT_EQ(latency.count(), feed.positions);
  // Keeping up: far above a busy receiver's ~2000 lines/s even on a loaded CI core (the
  // throughput target is the benchmark's, bench/micro/track_benchmark.cc). 0.05 s back-off.
  const double lines_per_s = static_cast<double>(c.lines_in) / elapsed_s;
  EXPECT_GT(lines_per_s, 20000.0) << elapsed_s << " s";
  std::remove(output.c_str());
}

// Three simulated flights as Beast, then as AVR, over TCP: the first connection is cut
// inside a velocity frame (line), the reconnect serves the rest from the next frame. The
// format is detected; the cut velocity is the one frame lost, and its position still merges
// with the velocity one second before it.
TEST(FeedLoop, LoopbackModesFeedsAreDetectedAndCountedAcrossACutFrame) {
  const testing::ModesFeed feed = testing::EncodeFlights(
      {testing::UavFlight(3), testing::UavFlight(4), testing::UavFlight(5)}, 8, 1, 400);
  for (const bool beast : {true, false}) {
    SCOPED_TRACE(beast ? "beast" : "avr");
    const auto bytes_of = [&](size_t from, size_t to) {
      const std::vector<modes::Frame> part(feed.frames.begin() + static_cast<long>(from),
                                           feed.frames.begin() + static_cast<long>(to));
      return beast ? testing::BeastBytes(part) : testing::AvrText(part);
    };
    size_t cut = feed.frames.size() / 2;
    // A velocity frame, not any aircraft's first: its position keeps an older velocity.
    while ((feed.frames[cut].bytes[4] >> 3) != 19) ++cut;
    const std::string cut_frame = bytes_of(cut, cut + 1);
    const std::string first = bytes_of(0, cut) + cut_frame.substr(0, cut_frame.size() / 2);
    const std::string second = bytes_of(cut + 1, feed.frames.size());
    testing::FeedServer server({first, second}, ThenGone());
    FeedLoopOptions options;
    options.connect = server.address();
    options.input_format = LiveFormat::kAuto;
    options.max_reconnects = 1;
    options.initial_backoff_s = 0.05;
    options.status_interval_s = 0.0;
    const std::string output = TempPath(beast ? "modes.beast.csv" : "modes.avr.csv");
    options.output_fd = open(output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ASSERT_GE(options.output_fd, 0);
    LiveTrackOptions track;
    std::string out;
    LiveTracker tracker(track, server.address(), &out);
    const FeedLoopResult result = RunFeedLoop(options, &tracker);
    close(options.output_fd);
    const LiveCounts& c = result.counts;
    EXPECT_EQ(result.connections, 2);
    EXPECT_EQ(result.input_format, beast ? LiveFormat::kBeast : LiveFormat::kAvr);
    EXPECT_EQ(c.lines_in, static_cast<int64_t>(feed.frames.size()));
    EXPECT_EQ(c.malformed_frames, 1);
    EXPECT_EQ(c.velocity_records, feed.velocities - 1);
    EXPECT_EQ(c.estimates_out, feed.positions - feed.aircraft);
    EXPECT_EQ(c.ignored(), feed.statuses);
    EXPECT_EQ(c.out_of_order + c.duplicates, 0);  // the clock ran on across the reconnect
    EXPECT_EQ(c.pending_positions, 0);
    EXPECT_TRUE(c.Balanced()) << c.Summary();
    EXPECT_EQ(CountLines(output), feed.positions - feed.aircraft + 1);
    std::remove(output.c_str());
  }
}

// The binary on standard input: the real Beast capture (../shared/samples/modes) is tracked,
// not rejected line by line; and a simulated AVR file the same.
TEST(TrackCommand, BeastAndAvrOnStandardInputAreTracked) {
  const std::string sample =
      std::string(ADSBTRACK_SHARED_DIR) + "/samples/modes/traffic-dump1090-sample.beast";
  const std::string output = TempPath("stdin.csv");
  const std::string log = TempPath("stdin.log");
  const auto run = [&](const std::string& input) {
    const std::string command = std::string(ADSBTRACK_BINARY) + " track --output=" + output +
                                " --status_every_s=0 < " + input + " 2>" + log;
    const int status = std::system(command.c_str());
    return WEXITSTATUS(status);
  };
  if (std::ifstream(sample).good()) {
    ASSERT_EQ(run(sample), 0);
    const std::string text = adsbtrack::testing::ReadText(log);
    // 239 frames; its 4 airborne positions give 3 estimates (the first has no CPR pair).
    EXPECT_NE(text.find("in 239 out 3 velocity 8"), std::string::npos) << text;
    EXPECT_NE(text.find("input beast"), std::string::npos) << text;
    EXPECT_EQ(CountLines(output), 4);
  }
  const testing::ModesFeed feed = testing::EncodeFlights({testing::UavFlight(6)}, 9, 2, 200);
  const std::string avr = TempPath("flight.avr");
  std::ofstream(avr) << testing::AvrText(feed.frames);
  ASSERT_EQ(run(avr), 0);
  EXPECT_EQ(CountLines(output), feed.positions - feed.aircraft + 1);
  // A stream of no known format: exit 2 with the reason, no estimate written, and the
  // output left as the run before wrote it.
  const std::string junk = TempPath("junk.txt");
  std::ofstream(junk) << "hello\n";
  EXPECT_EQ(run(junk), 2);
  EXPECT_EQ(CountLines(output), feed.positions - feed.aircraft + 1);
  for (const std::string& path : {output, log, avr, junk}) std::remove(path.c_str());
}

// One aircraft ABCDEF at 52 N flying east at 200 kt (0.0015 deg of longitude a second), a
// MSG,4 and a MSG,3 each second from 12:00:00; its MSG,4 reports `track_deg`, and its first
// position is at `first_lat_deg`.
std::string EastboundSbs(int seconds, double track_deg, double first_lat_deg) {
  std::ostringstream sbs;
  for (int t = 0; t < seconds; ++t) {
    char when[96];
    std::snprintf(when, sizeof when, ",2026/12/24,12:%02d:%02d.000,2026/12/24,12:%02d:%02d.000,,",
                  t / 60, t % 60, t / 60, t % 60);
    sbs << "MSG,4,1,1,ABCDEF,1" << when << ",200," << track_deg << ",,,0,,,,,0\n";
    sbs << "MSG,3,1,1,ABCDEF,1" << when << "10000,,," << (t == 0 ? first_lat_deg : 52.0) << ","
        << 5.0 + 0.0015 * t << ",,,,,,0\n";
  }
  return sbs.str();
}

// `track` over `sbs` on standard input: its log (exit status 0 asserted).
std::string TrackLog(const std::string& sbs, const std::string& name) {
  const std::string input = TempPath(name + ".sbs");
  const std::string output = TempPath(name + ".csv");
  const std::string log = TempPath(name + ".log");
  std::ofstream(input) << sbs;
  const std::string command = std::string(ADSBTRACK_BINARY) + " track --output=" + output +
                              " --status_every_s=0 < " + input + " 2>" + log;
  EXPECT_EQ(WEXITSTATUS(std::system(command.c_str())), 0);
  const std::string text = adsbtrack::testing::ReadText(log);
  for (const std::string& path : {input, output, log}) std::remove(path.c_str());
  return text;
}

// The filters' restarts reach the status line: an SBS-1 aircraft whose first position is
// 1.1 km off its track (too close to be a second aircraft on the address) restarts at its
// second (an initiation restart), and the final status says so.
TEST(TrackCommand, TheFinalStatusNamesTheFiltersRestarts) {
  const std::string text = TrackLog(EastboundSbs(30, 90.0, 52.01), "restart");
  EXPECT_NE(text.find("in 60 out 30 velocity 30"), std::string::npos) << text;
  EXPECT_NE(text.find("aircraft 1 (dropped 0); filter: initiation restarts 1;"), std::string::npos)
      << text;
}

// An SBS-1 aircraft flying east whose MSG,4 says west. Each unconfirmed start fails at the
// next message, whose fix lies 303 m from where the westbound start predicts it, 103 m more
// than a 1-s stamp error explains (an inconsistent fix does not confirm a tentative track),
// but the trust check (core/noise/online_track_noise.h) runs on messages that the restarts
// do not discard: after 10 messages the velocities are untrusted and left out of the other
// 190, and the track stops restarting.
TEST(TrackCommand, VelocitiesThatContradictThePositionsAreLeftOut) {
  const std::string text = TrackLog(EastboundSbs(200, 270.0, 52.0), "backwards");
  EXPECT_NE(text.find("in 400 out 200 velocity 200"), std::string::npos) << text;
  EXPECT_NE(text.find("; untrusted velocities left out 190"), std::string::npos) << text;
  EXPECT_NE(text.find("filter: initiation restarts 10;"), std::string::npos) << text;
  // Told the truth, the same aircraft trusts every velocity and never restarts.
  const std::string honest = TrackLog(EastboundSbs(200, 90.0, 52.0), "honest");
  EXPECT_EQ(honest.find("untrusted"), std::string::npos) << honest;
  EXPECT_EQ(honest.find("filter:"), std::string::npos) << honest;
}

TEST(FeedLoop, StopFlushesEverythingReceivedAndEnds) {
  const std::string feed = testing::SbsFeed(50, 10);  // 500 positions
  testing::FeedServer server({feed}, ThenGone(/*hold_last=*/true));
  int stop[2];
  ASSERT_EQ(pipe(stop), 0);
  const std::string output = TempPath("stop.csv");
  FeedLoopOptions options;
  options.connect = server.address();
  options.status_interval_s = 0.0;
  options.stop_fd = stop[0];
  options.output_fd = open(output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  LiveTrackOptions track;
  std::string out;
  LiveTracker tracker(track, server.address(), &out);
  FeedLoopResult result;
  std::thread loop([&] { result = RunFeedLoop(options, &tracker); });
  for (int i = 0; i < 1000 && CountLines(output) < 501; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_EQ(write(stop[1], "x", 1), 1);
  loop.join();
  close(options.output_fd);
  EXPECT_TRUE(result.stopped);
  EXPECT_EQ(result.counts.estimates_out, 500);
  EXPECT_TRUE(result.counts.Balanced()) << result.counts.Summary();
  EXPECT_EQ(CountLines(output), 501);
  close(stop[0]);
  close(stop[1]);
  std::remove(output.c_str());
}

TEST(FeedLoop, RefusedConnectionIsRetriedThenGivenUp) {
  int port = 0;
  {
    testing::FeedServer server({});  // bound, then closed: nothing listens there afterwards
    port = std::stoi(server.address().substr(10));
  }
  FeedLoopOptions options;
  options.connect = "127.0.0.1:" + std::to_string(port);
  options.max_reconnects = 2;
  options.initial_backoff_s = 0.01;
  options.status_interval_s = 0.0;
  options.output_fd = open("/dev/null", O_WRONLY);
  LiveTrackOptions track;
  std::string out;
  LiveTracker tracker(track, options.connect, &out);
  const FeedLoopResult result = RunFeedLoop(options, &tracker);
  close(options.output_fd);
  EXPECT_EQ(result.connections, 0);
  EXPECT_EQ(result.reconnect_attempts, 2);
  EXPECT_EQ(result.counts.lines_in, 0);
}

// The reviewer's check through the binary: a feed with garbage, a cut, SIGTERM; exit 0 and
// every estimate written.
TEST(TrackCommand, SigtermFlushesAndExitsZero) {
  std::string feed = testing::SbsFeed(100, 5);  // 500 positions
  feed += "garbage\nMSG,3,1,1,4000aa,1,2023/11";   // a bad line and a cut-off one
  testing::FeedServer server({feed}, ThenGone(/*hold_last=*/true));
  const std::string output = TempPath("sigterm.csv");
  const std::string connect = "--connect=" + server.address();
  const std::string out_flag = "--output=" + output;
  std::vector<std::string> args = {ADSBTRACK_BINARY, "track", connect, out_flag,
                                   "--max_reconnects=0", "--status_every_s=0.2"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, ADSBTRACK_BINARY, nullptr, nullptr, argv.data(), environ), 0);
  for (int i = 0; i < 1000 && CountLines(output) < 501; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  kill(pid, SIGTERM);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(CountLines(output), 501);
  std::remove(output.c_str());
}

}  // namespace
}  // namespace adsbtrack
