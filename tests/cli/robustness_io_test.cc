// The contract under hostile input, for the classes that concern a process's inputs, outputs,
// signals, resource limits and the live tracker's connection (docs/interfaces.md): an input is
// never destroyed, whatever names it (standard input, --params, --model, `track`'s output); a
// terminating signal or a resource limit leaves no partial output and says so; `track` stops
// on every stop signal with its estimates written, never hangs on a stalled reader, and exits
// non-zero when its feed cannot be had. Each test drives the binary as a user would.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/sbs_feed.h"
#include "tests/support/temp_dir_test.h"
#include "tests/support/text_file.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

using adsbtrack::testing::ReadText;

int CountLines(const std::string& text) {
  int lines = 0;
  for (const char c : text) lines += c == '\n';
  return lines;
}

class RobustnessIo : public adsbtrack::testing::TempDirTest {
 protected:
  // Runs `PREFIX adsbtrack ARGS SUFFIX` through the shell; returns the exit status as a shell
  // reports it (128 + the signal for a killed process); stderr into *err.
  int Run(const std::string& args, std::string* err = nullptr, const std::string& prefix = "",
          const std::string& suffix = "") {
    const std::string err_path = Path("stderr.txt");
    const std::string command = prefix + std::string(ADSBTRACK_BINARY) + " " + args + " " +
                                suffix + " 2>" + err_path;
    const int status = std::system(("/bin/bash -c '" + command + "'").c_str());
    if (err != nullptr) *err = ReadText(err_path);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  bool NoTemporariesIn(const fs::path& dir) const {
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
      if (entry.path().filename().string().find(".tmp.") != std::string::npos) return false;
    }
    return true;
  }
  // A Cartesian track of `rows` rows: long enough to be stopped while it is written.
  std::string BigTrack(int rows) {
    std::ofstream big(Path("big.csv"));
    big << "t,x,y,z,vx,vy,vz\n";
    for (int k = 0; k < rows; ++k) big << k << "," << 10.0 * k << ",0,100,10,0,0\n";
    return Path("big.csv");
  }
};

// Starts `adsbtrack ARGS...` with stdin and stdout on the given descriptors (-1: inherited)
// and no core dumps.
pid_t Spawn(const std::vector<std::string>& args, int stdin_fd, int stdout_fd, int stderr_fd) {
  const pid_t child = fork();
  if (child != 0) return child;
  const rlimit no_core{0, 0};
  setrlimit(RLIMIT_CORE, &no_core);
  if (stdin_fd >= 0) dup2(stdin_fd, STDIN_FILENO);
  if (stdout_fd >= 0) dup2(stdout_fd, STDOUT_FILENO);
  if (stderr_fd >= 0) dup2(stderr_fd, STDERR_FILENO);
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(ADSBTRACK_BINARY));
  for (const std::string& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
  argv.push_back(nullptr);
  execv(ADSBTRACK_BINARY, argv.data());
  _exit(127);
}

// Waits for `child` at most `seconds`; kills it and fails when it does not end.
int WaitAtMost(pid_t child, double seconds) {
  const Clock::time_point until = Clock::now() + std::chrono::milliseconds(
                                                     static_cast<int>(seconds * 1000.0));
  int status = 0;
  while (waitpid(child, &status, WNOHANG) == 0) {
    if (Clock::now() > until) {
      kill(child, SIGKILL);
      waitpid(child, &status, 0);
      ADD_FAILURE() << "the process did not end within " << seconds << " s";
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// --- inputs destroyed: standard input, --params and --model are inputs whatever the command,
// and `track`'s output is checked against them before it is truncated.
TEST_F(RobustnessIo, InputDestroyedStandardInputParamsAndTrackOutputAreInputs) {
  const std::string feed = Write("feed.sbs", adsbtrack::testing::SbsFeed(3, 20));
  const std::string params = Write("p.json", R"({"sigma_vw": [1, 1, 1]})");
  const std::string flight = Write("f.csv", "t,x,y,z,vx,vy,vz\n0,0,0,0,1,0,0\n1,1,0,0,1,0,0\n");
  std::string err;
  struct Case {
    std::string args, suffix, victim;
  };
  for (const Case& c : std::vector<Case>{
           {"filter --input=- --output=" + flight, "< " + flight, flight},
           {"track --output=" + feed, "< " + feed, feed},
           {"track --params=" + params + " --output=" + params, "< " + feed, params},
       }) {
    const std::string before = ReadText(c.victim);
    EXPECT_EQ(Run(c.args, &err, "", c.suffix), 2) << c.args;
    EXPECT_NE(err.find("is an input of this command"), std::string::npos) << c.args << "\n" << err;
    EXPECT_EQ(ReadText(c.victim), before) << c.args;
  }
}

// Standard input is read from descriptor 0 as the caller left it: a file whose first line the
// caller has already consumed is read from there on, not again from byte 0.
TEST_F(RobustnessIo, InputDestroyedStandardInputIsReadFromTheCallersOffset) {
  std::ostringstream csv;
  csv << "not,a,header\n" << "t,x,y,z,vx,vy,vz\n";
  for (int k = 0; k < 20; ++k) csv << k << "," << 10 * k << ",0,100,10,0,0\n";
  const std::string input = Write("offset.csv", csv.str());
  std::string err;
  ASSERT_EQ(Run("filter --input=- --output=" + Path("o.csv"), &err, "{ read -r skipped; ",
                "; } < " + input),
            0)
      << err;
  EXPECT_EQ(CountLines(ReadText(Path("o.csv"))), 21);
}

// --- partial output on signals and limits: every terminating signal and `ulimit -f` end the
// same way: the temporaries removed, a message naming the signal, the signal's exit status.
TEST_F(RobustnessIo, PartialOutputEveryTerminatingSignalLeavesNothingAndSaysSo) {
  const std::string input = BigTrack(400000);
  for (const int signal_number : {SIGHUP, SIGQUIT, SIGALRM, SIGUSR1, SIGUSR2, SIGXCPU, SIGTERM}) {
    SCOPED_TRACE(signal_number);
    fs::create_directories(dir_ / "out");
    const int err_fd = open(Path("err.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const pid_t child =
        Spawn({"filter", "--input=" + input, "--output=" + (dir_ / "out" / "e.csv").string(),
               "--metrics=" + (dir_ / "out" / "m.json").string()},
              -1, -1, err_fd);
    close(err_fd);
    ASSERT_GE(child, 0);
    for (int wait_ms = 0; wait_ms < 20000; wait_ms += 5) {
      bool started = false;
      for (const auto& entry : fs::directory_iterator(dir_ / "out")) {
        started = started || entry.path().filename().string().find(".tmp.") != std::string::npos;
      }
      if (started) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    kill(child, signal_number);
    const int status = WaitAtMost(child, 20.0);
    if (status != 0) {  // a run that finished before the signal has nothing to check
      EXPECT_EQ(status, 128 + signal_number);
      EXPECT_FALSE(fs::exists(dir_ / "out" / "e.csv"));
      EXPECT_NE(ReadText(Path("err.txt")).find("terminated by SIG"), std::string::npos)
          << ReadText(Path("err.txt"));
    }
    EXPECT_TRUE(NoTemporariesIn(dir_ / "out"));
    fs::remove_all(dir_ / "out");
  }
  // ulimit -f in 512-byte blocks: the estimates of 400000 rows pass 1 MB.
  fs::create_directories(dir_ / "out");
  std::string err;
  EXPECT_EQ(Run("filter --input=" + input + " --output=" + (dir_ / "out" / "e.csv").string(), &err,
                "ulimit -f 2048; "),
            128 + SIGXFSZ);
  EXPECT_NE(err.find("terminated by SIGXFSZ"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "e.csv"));
  EXPECT_TRUE(NoTemporariesIn(dir_ / "out"));
}

// `track` on any stop signal writes everything it received; INT, TERM and HUP are requests to
// stop (exit status 0), the others give 128 + the signal.
TEST_F(RobustnessIo, PartialOutputTrackFlushesOnEveryStopSignal) {
  const int aircraft = 5, seconds = 40;
  const std::string feed = adsbtrack::testing::SbsFeed(aircraft, seconds);
  for (const int signal_number : {SIGHUP, SIGTERM, SIGUSR1}) {
    SCOPED_TRACE(signal_number);
    fs::remove(Path("live.csv"));
    int in[2];
    ASSERT_EQ(pipe(in), 0);
    const pid_t child = Spawn({"track", "--output=" + Path("live.csv")}, in[0], -1, -1);
    close(in[0]);
    ASSERT_EQ(write(in[1], feed.data(), feed.size()), static_cast<ssize_t>(feed.size()));
    // Until every position's estimate is out (the pipe stays open: the tracker waits for more).
    for (int wait_ms = 0; wait_ms < 20000; wait_ms += 10) {
      if (CountLines(ReadText(Path("live.csv"))) >= 1 + aircraft * seconds) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    kill(child, signal_number);
    const int status = WaitAtMost(child, 20.0);
    close(in[1]);
    EXPECT_EQ(status, signal_number == SIGUSR1 ? 128 + SIGUSR1 : 0);
    EXPECT_EQ(CountLines(ReadText(Path("live.csv"))), 1 + aircraft * seconds);
  }
}

// A reader that takes nothing cannot hold `track` after a stop signal: it gives up after
// kStalledOutputS (5 s) with exit status 1 and says how much was not written.
TEST_F(RobustnessIo, PartialOutputTrackNeverBlocksPastADeadlineOnAStalledReader) {
  signal(SIGPIPE, SIG_IGN);  // the feed's writer sees EPIPE once the tracker has gone
  const std::string feed = adsbtrack::testing::SbsFeed(50, 200);  // 10000 estimates > a pipe
  int in[2], out[2];
  ASSERT_EQ(pipe(in), 0);
  ASSERT_EQ(pipe(out), 0);
  const int err_fd = open(Path("err.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const pid_t child = Spawn({"track", "--output=-"}, in[0], out[1], err_fd);
  close(err_fd);
  close(in[0]);
  close(out[1]);
  std::thread writer([&] {
    size_t done = 0;
    while (done < feed.size()) {
      const ssize_t n = write(in[1], feed.data() + done, feed.size() - done);
      if (n <= 0) break;
      done += static_cast<size_t>(n);
    }
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  const Clock::time_point stop_at = Clock::now();
  kill(child, SIGTERM);
  const int status = WaitAtMost(child, 30.0);
  const double took_s = std::chrono::duration<double>(Clock::now() - stop_at).count();
  close(in[1]);
  writer.join();
  close(out[0]);
  EXPECT_EQ(status, 1);
  EXPECT_LT(took_s, 15.0);
  EXPECT_NE(ReadText(Path("err.txt")).find("took nothing"), std::string::npos)
      << ReadText(Path("err.txt"));
}

// --- exit codes and flags: a port outside [1, 65535] and a negative reconnect count are
// refused; a feed that cannot be had after the retries is exit status 1, not success.
TEST_F(RobustnessIo, ExitCodesTrackChecksItsFlagsAndFailsWhenTheFeedCannotBeHad) {
  std::string err;
  for (const char* connect : {"127.0.0.1:99999", "127.0.0.1:0", "127.0.0.1:http",
                                     "127.0.0.1:-5"}) {
    EXPECT_EQ(Run(std::string("track --connect=") + connect + " --output=" + Path("o.csv"), &err), 2)
        << connect;
    EXPECT_NE(err.find("port"), std::string::npos) << err;
  }
  EXPECT_EQ(Run("track --max_reconnects=-2 --output=" + Path("o.csv"), &err, "", "< /dev/null"),
            2);
  EXPECT_FALSE(fs::exists(Path("o.csv")));
  // Port 1 on the loopback: nothing listens there, every attempt is refused.
  EXPECT_EQ(Run("track --connect=127.0.0.1:1 --max_reconnects=1 --output=" + Path("o.csv"), &err),
            1);
  EXPECT_NE(err.find("consecutive reconnect"), std::string::npos) << err;
}

// --- non-finite output: an aircraft ~89 or 90 degrees of longitude from the first one of a
// feed gets a grid of its own; every field of every row is written and finite.
TEST_F(RobustnessIo, NonFiniteOutputAFarAircraftGetsAGridOfItsOwn) {
  std::string feed;
  for (int step = 0; step < 30; ++step) {
    const double t_s = adsbtrack::testing::kFeedStartS + step;
    int index = 0;
    for (const double lon0_deg : {8.0, 97.0, 98.0}) {
      const std::string hex = adsbtrack::testing::SbsHex(index++);
      feed += adsbtrack::testing::SbsVelocity(hex, t_s, 194.0, 90.0, 0.0);
      feed += adsbtrack::testing::SbsPosition(hex, t_s, 47.0, lon0_deg + step * 0.0013, 30000.0);
    }
  }
  const std::string input = Write("far.sbs", feed);
  std::string err;
  ASSERT_EQ(Run("filter --input=" + input + " --output=" + Path("e.csv"), &err), 0) << err;
  EXPECT_NE(err.find("grids of their own"), std::string::npos) << err;
  std::istringstream csv(ReadText(Path("e.csv")));
  std::string line;
  std::getline(csv, line);
  int rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    std::vector<std::string> fields;
    std::stringstream in(line);
    for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
    // icao24,t_s,x_m,y_m,z_m,vx,vy,vz,lon_deg,lat_deg,alt_m,...
    for (size_t i = 1; i <= 10; ++i) {
      ASSERT_FALSE(fields.at(i).empty()) << line;
      EXPECT_TRUE(std::isfinite(std::stod(fields.at(i)))) << line;
      if (i >= 2) {
        EXPECT_LT(std::fabs(std::stod(fields.at(i))), 1e8) << line;
      }
    }
    EXPECT_NEAR(std::stod(fields.at(9)), 47.0, 0.01) << line;
  }
  EXPECT_EQ(rows, 90);
}

}  // namespace
