// `adsbtrack filter --connect=HOST:PORT` against a receiver's feed served by the test on the
// loopback (tests/support/feed_server.h): a Beast feed recorded until the peer closes gives
// the estimates the same bytes give from a file, at UNIX times anchored at the first frame's
// arrival; an SBS-1 feed gives the file's estimates byte for byte; AVR without timestamps is
// stamped with its arrival; SIGINT and SIGTERM end the recording and the recording is filtered;
// an empty connection is retried; bad flags, a feed that cannot be had and a feed that sends
// nothing are refused with no output.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "core/io/modes/encoder.h"
#include "tests/support/feed_server.h"
#include "tests/support/modes_feed.h"
#include "tests/support/sbs_feed.h"
#include "tests/support/temp_dir_test.h"
#include "tests/support/text_file.h"

namespace {

namespace fs = std::filesystem;
namespace testing = adsbtrack::testing;
namespace modes = adsbtrack::modes;

using adsbtrack::testing::EstimatePoint;
using adsbtrack::testing::EstimatePoints;
using adsbtrack::testing::ReadText;

double WallClockS() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

const testing::ModesFeed& Feed() {
  static const testing::ModesFeed feed =
      testing::EncodeFlights({testing::UavFlight(6), testing::UavFlight(7)}, 9, 2, 120);
  return feed;
}

// Starts `adsbtrack ARGS...` with stderr to `err_path` and no core dumps.
pid_t Spawn(const std::vector<std::string>& args, const std::string& err_path) {
  const pid_t child = fork();
  if (child != 0) return child;
  const rlimit no_core{0, 0};
  setrlimit(RLIMIT_CORE, &no_core);
  const int err_fd = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (err_fd >= 0) dup2(err_fd, STDERR_FILENO);
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(ADSBTRACK_BINARY));
  for (const std::string& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
  argv.push_back(nullptr);
  execv(ADSBTRACK_BINARY, argv.data());
  _exit(127);
}

// Waits for `child` at most `seconds`; kills it and fails when it does not end.
int WaitAtMost(pid_t child, double seconds) {
  const auto until = std::chrono::steady_clock::now() +
                     std::chrono::milliseconds(static_cast<int>(seconds * 1000.0));
  int status = 0;
  while (waitpid(child, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > until) {
      kill(child, SIGKILL);
      waitpid(child, &status, 0);
      ADD_FAILURE() << "the process did not end within " << seconds << " s";
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

class FilterConnect : public testing::TempDirTest {
 protected:
  int Run(const std::string& args, std::string* err = nullptr) {
    const std::string err_path = Path("stderr.txt");
    const int status = std::system(
        (std::string(ADSBTRACK_BINARY) + " " + args + " 2>" + err_path).c_str());
    if (err != nullptr) *err = ReadText(err_path);
    return WEXITSTATUS(status);
  }
  bool NoTemporaries() const {
    for (const auto& entry : fs::directory_iterator(dir_)) {
      if (entry.path().filename().string().find(".tmp.") != std::string::npos) return false;
    }
    return true;
  }
};

TEST_F(FilterConnect, BeastRecordedUntilThePeerClosesGivesTheFilesEstimatesAtArrivalTime) {
  const std::string beast = testing::BeastBytes(Feed().frames);
  Write("feed.beast", beast);
  std::string err;
  ASSERT_EQ(Run("filter --input=" + Path("feed.beast") + " --output=" + Path("file.csv"), &err),
            0)
      << err;
  testing::FeedServer server({beast}, {false, 1000, 1});
  const double before_s = WallClockS();
  ASSERT_EQ(Run("filter --connect=" + server.address() + " --output=" + Path("tcp.csv") +
                    " --status_every_s=0",
                &err),
            0)
      << err;
  const double after_s = WallClockS();
  EXPECT_NE(err.find("the peer closed the connection"), std::string::npos) << err;
  const std::vector<EstimatePoint> file = EstimatePoints(ReadText(Path("file.csv")));
  const std::vector<EstimatePoint> tcp = EstimatePoints(ReadText(Path("tcp.csv")));
  ASSERT_EQ(tcp.size(), static_cast<size_t>(Feed().positions - Feed().aircraft));
  ASSERT_EQ(tcp.size(), file.size());
  // The file's times count from its first frame; the feed's from that frame's arrival.
  const double anchor_s = tcp[0].t_s - file[0].t_s;
  EXPECT_GE(anchor_s, before_s);
  EXPECT_LE(anchor_s, after_s);
  for (size_t i = 0; i < tcp.size(); ++i) {
    EXPECT_NEAR(tcp[i].t_s - anchor_s, file[i].t_s, 1e-5) << i;
    EXPECT_NEAR(tcp[i].lon_deg, file[i].lon_deg, 1e-7) << i;
    EXPECT_NEAR(tcp[i].lat_deg, file[i].lat_deg, 1e-7) << i;
  }
}

TEST_F(FilterConnect, SbsFeedGivesTheSameFilesEstimatesByteForByte) {
  const std::string sbs = testing::SbsFeed(4, 90);
  Write("feed.sbs", sbs);
  std::string err;
  ASSERT_EQ(Run("filter --input=" + Path("feed.sbs") + " --output=" + Path("file.csv"), &err), 0)
      << err;
  testing::FeedServer server({sbs}, {false, 4096, 0});
  ASSERT_EQ(Run("filter --connect=" + server.address() + " --format=sbs --output=" +
                    Path("tcp.csv"),
                &err),
            0)
      << err;
  EXPECT_EQ(ReadText(Path("tcp.csv")), ReadText(Path("file.csv")));
  EXPECT_GT(EstimatePoints(ReadText(Path("tcp.csv"))).size(), 300u);
}

TEST_F(FilterConnect, AvrWithoutTimestampsIsStampedWithItsArrival) {
  std::string avr;
  for (modes::Frame frame : Feed().frames) {
    frame.ticks_12mhz.reset();
    avr += modes::AvrLineOf(frame) + "\n";
  }
  // A file holds no arrival time: refused.
  Write("feed.avr", avr);
  std::string err;
  EXPECT_EQ(Run("filter --input=" + Path("feed.avr") + " --output=" + Path("file.csv"), &err), 2);
  EXPECT_FALSE(fs::exists(Path("file.csv")));
  // Over a socket each line has one: ~30 bytes per frame, so ~1 ms between messages.
  testing::FeedServer server({avr}, {false, 120, 2});
  const double before_s = WallClockS();
  ASSERT_EQ(Run("filter --connect=" + server.address() + " --output=" + Path("tcp.csv"), &err), 0)
      << err;
  const double after_s = WallClockS();
  EXPECT_NE(err.find("timed by their arrival"), std::string::npos) << err;
  const std::vector<EstimatePoint> rows = EstimatePoints(ReadText(Path("tcp.csv")));
  ASSERT_GT(rows.size(), 100u);
  for (const EstimatePoint& row : rows) {
    EXPECT_GE(row.t_s, before_s);
    EXPECT_LE(row.t_s, after_s);
  }
}

TEST_F(FilterConnect, SigintAndSigtermEndTheRecordingWhichIsThenFiltered) {
  const std::string beast = testing::BeastBytes(Feed().frames);
  for (const int signal_number : {SIGINT, SIGTERM}) {
    SCOPED_TRACE(signal_number);
    fs::remove(Path("tcp.csv"));
    testing::FeedServer server({beast}, {true, 65536, 0});
    const pid_t child = Spawn({"filter", "--connect=" + server.address(),
                               "--output=" + Path("tcp.csv"), "--status_every_s=0"},
                              Path("err.txt"));
    ASSERT_GT(child, 0);
    for (int wait_ms = 0; wait_ms < 10000 && !server.sent_all(); wait_ms += 10) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the bytes are read
    kill(child, signal_number);
    EXPECT_EQ(WaitAtMost(child, 30.0), 0) << ReadText(Path("err.txt"));
    EXPECT_NE(ReadText(Path("err.txt")).find(signal_number == SIGINT ? "stopped by SIGINT"
                                                                     : "stopped by SIGTERM"),
              std::string::npos)
        << ReadText(Path("err.txt"));
    EXPECT_EQ(EstimatePoints(ReadText(Path("tcp.csv"))).size(),
              static_cast<size_t>(Feed().positions - Feed().aircraft));
  }
}

TEST_F(FilterConnect, AConnectionClosedBeforeSendingIsRetried) {
  const std::string beast = testing::BeastBytes(Feed().frames);
  testing::FeedServer server({"", beast});
  std::string err;
  ASSERT_EQ(Run("filter --connect=" + server.address() + " --max_reconnects=1 --output=" +
                    Path("tcp.csv"),
                &err),
            0)
      << err;
  EXPECT_NE(err.find("closed before sending anything; retry 1"), std::string::npos) << err;
  EXPECT_EQ(EstimatePoints(ReadText(Path("tcp.csv"))).size(),
            static_cast<size_t>(Feed().positions - Feed().aircraft));
}

TEST_F(FilterConnect, FlagsAreCheckedAndAFeedThatCannotBeHadLeavesNoOutput) {
  std::string err;
  const std::string out = " --output=" + Path("e.csv");
  for (const char* connect : {"127.0.0.1:99999", "127.0.0.1:0", "127.0.0.1:http", "nocolon"}) {
    EXPECT_EQ(Run(std::string("filter --connect=") + connect + out, &err), 2) << connect;
    EXPECT_NE(err.find("--connect"), std::string::npos) << err;
  }
  EXPECT_EQ(Run("filter --connect=127.0.0.1:1 --input=x.csv" + out, &err), 2);
  EXPECT_NE(err.find("give one"), std::string::npos) << err;
  EXPECT_EQ(Run("filter --connect=127.0.0.1:1 --format=flight" + out, &err), 2);
  EXPECT_NE(err.find("auto, sbs, avr or beast"), std::string::npos) << err;
  EXPECT_EQ(Run("filter --connect=127.0.0.1:1 --max_reconnects=-2" + out, &err), 2);
  EXPECT_EQ(Run("filter --connect=127.0.0.1:1 --format=sbs --altitude=geo" + out, &err), 2);
  EXPECT_NE(err.find("barometric altitude only"), std::string::npos) << err;
  // Port 1 on the loopback: nothing listens there, every attempt is refused.
  EXPECT_EQ(Run("filter --connect=127.0.0.1:1 --max_reconnects=1" + out, &err), 1);
  EXPECT_NE(err.find("consecutive reconnect"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(Path("e.csv")));
  EXPECT_TRUE(NoTemporaries());
}

TEST_F(FilterConnect, AFeedThatSendsNothingBeforeTheStopLeavesNoOutput) {
  testing::FeedServer server({""}, {true, 65536, 0});
  const pid_t child =
      Spawn({"filter", "--connect=" + server.address(), "--output=" + Path("e.csv")},
            Path("err.txt"));
  ASSERT_GT(child, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  kill(child, SIGTERM);
  EXPECT_EQ(WaitAtMost(child, 30.0), 1);
  EXPECT_NE(ReadText(Path("err.txt")).find("no feed data received"), std::string::npos)
      << ReadText(Path("err.txt"));
  EXPECT_FALSE(fs::exists(Path("e.csv")));
  EXPECT_TRUE(NoTemporaries());
}

}  // namespace
