// The live tracker (adsbtrack track, core/live/) under load:
//   BM_TrackLoopback        a replay server thread streams a synthetic 2000-aircraft SBS-1
//                           feed over a 127.0.0.1 socket as fast as it can; the tracker
//                           reads, filters and writes to /dev/null. Lines/s. Target >= 200,000.
//   BM_TrackLinesInMemory   the same lines handed to LiveTracker::Line from memory: what is
//                           left when the socket is taken away (parse + merge + filter + format).
//   BM_TrackLatencyAt10k    the server paces 10,000 lines/s (10 every millisecond); the
//                           read -> written latency of every estimate, p50 / p99 / max.
//                           Target p99 <= 1 ms.
//   BM_TrackHourReplay      one hour of feed time at full speed, aircraft coming and going
//                           (each in view 10 min, a new one every 2 s, drop_after_s = 300):
//                           aircraft in view and resident memory after 10 and after 60 min.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <string>
#include <thread>

#include "core/live/feed_loop.h"
#include "core/live/live_tracker.h"
#include "tests/support/sbs_feed.h"

namespace adsbtrack {
namespace {

constexpr int kAircraft = 2000;

const std::string& Feed() {
  static const std::string feed = testing::SbsFeed(kAircraft, 60);  // 240,000 lines
  return feed;
}

// One connection on 127.0.0.1: `send_all` writes the whole feed at once; otherwise
// `per_ms` lines every millisecond.
class Server {
 public:
  Server(const std::string* feed, int per_ms) : feed_(feed), per_ms_(per_ms) {
    fd_ = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    bind(fd_, reinterpret_cast<sockaddr*>(&address), sizeof(address));
    listen(fd_, 1);
    socklen_t length = sizeof(address);
    getsockname(fd_, reinterpret_cast<sockaddr*>(&address), &length);
    port_ = ntohs(address.sin_port);
    thread_ = std::thread([this] { Serve(); });
  }
  ~Server() {
    thread_.join();
    close(fd_);
  }
  std::string address() const { return "127.0.0.1:" + std::to_string(port_); }

 private:
  void SendAll(int fd, const char* data, size_t size) {
    while (size > 0) {
      const ssize_t n = send(fd, data, size, MSG_NOSIGNAL);
      if (n <= 0) return;
      data += n;
      size -= static_cast<size_t>(n);
    }
  }
  void Serve() {
    const int fd = accept(fd_, nullptr, nullptr);
    const std::string& feed = *feed_;
    if (per_ms_ <= 0) {
      SendAll(fd, feed.data(), feed.size());
    } else {
      auto next = std::chrono::steady_clock::now();
      size_t at = 0;
      while (at < feed.size()) {
        size_t end = at;
        for (int i = 0; i < per_ms_ && end < feed.size(); ++i) end = feed.find('\n', end) + 1;
        SendAll(fd, feed.data() + at, end - at);
        at = end;
        next += std::chrono::milliseconds(1);
        std::this_thread::sleep_until(next);
      }
    }
    close(fd);
  }

  const std::string* feed_;
  int per_ms_;
  int fd_ = -1;
  int port_ = 0;
  std::thread thread_;
};

FeedLoopResult RunOverLoopback(const std::string& feed, int per_ms, const std::string& method,
                               LatencyHistogram* latency) {
  Server server(&feed, per_ms);
  FeedLoopOptions options;
  options.connect = server.address();
  options.max_reconnects = 0;
  options.status_interval_s = 0.0;
  options.output_fd = open("/dev/null", O_WRONLY | O_CLOEXEC);
  options.latency = latency;
  LiveTrackOptions track;
  track.method = method;
  std::string out;
  LiveTracker tracker(track, options.connect, &out);
  FeedLoopResult result = RunFeedLoop(options, &tracker);
  close(options.output_fd);
  return result;
}

void BM_TrackLoopback(benchmark::State& state, const std::string& method) {
  const std::string& feed = Feed();
  int64_t lines = 0, estimates = 0;
  for (auto _ : state) {
    const FeedLoopResult result = RunOverLoopback(feed, 0, method, nullptr);
    lines += result.counts.lines_in;
    estimates += result.counts.estimates_out;
  }
  state.SetItemsProcessed(lines);
  state.counters["lines_per_s"] = benchmark::Counter(static_cast<double>(lines),
                                                     benchmark::Counter::kIsRate);
  state.counters["estimates_per_s"] = benchmark::Counter(static_cast<double>(estimates),
                                                         benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_TrackLoopback, imm, std::string("imm"))
    ->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);
BENCHMARK_CAPTURE(BM_TrackLoopback, raw, std::string("raw"))
    ->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);

void BM_TrackLinesInMemory(benchmark::State& state, const std::string& method) {
  const std::string& feed = Feed();
  int64_t lines = 0;
  for (auto _ : state) {
    LiveTrackOptions track;
    track.method = method;
    std::string out;
    LiveTracker tracker(track, "memory", &out);
    size_t at = 0;
    while (at < feed.size()) {
      const size_t end = feed.find('\n', at);
      tracker.Line(std::string_view(feed).substr(at, end - at));
      at = end + 1;
      if (out.size() > (1u << 20)) out.clear();
    }
    lines += tracker.counts().lines_in;
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(lines);
}
BENCHMARK_CAPTURE(BM_TrackLinesInMemory, imm, std::string("imm"))
    ->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK_CAPTURE(BM_TrackLinesInMemory, raw, std::string("raw"))
    ->Unit(benchmark::kMillisecond)->MinTime(3.0);

void BM_TrackLatencyAt10k(benchmark::State& state) {
  static const std::string feed = testing::SbsFeed(kAircraft, 15);  // 60,000 lines, 6 s
  LatencyHistogram latency;
  for (auto _ : state) RunOverLoopback(feed, 10, "imm", &latency);
  state.counters["p50_ms"] = latency.Quantile(0.50) * 1e3;
  state.counters["p99_ms"] = latency.Quantile(0.99) * 1e3;
  state.counters["p999_ms"] = latency.Quantile(0.999) * 1e3;
  state.counters["max_ms"] = latency.max_s() * 1e3;
  state.counters["estimates"] = static_cast<double>(latency.count());
}
BENCHMARK(BM_TrackLatencyAt10k)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

double ResidentMegabytes() {
  std::ifstream statm("/proc/self/statm");
  long pages_total = 0, pages_resident = 0;
  statm >> pages_total >> pages_resident;
  return static_cast<double>(pages_resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) /
         1048576.0;
}

void BM_TrackHourReplay(benchmark::State& state) {
  constexpr int kInViewS = 600, kNewEveryS = 2, kHourS = 3600;
  for (auto _ : state) {
    LiveTrackOptions track;
    std::string out;
    LiveTracker tracker(track, "replay", &out);
    size_t peak = 0;
    double rss_10min = 0.0, aircraft_10min = 0.0;
    std::string second;
    for (int t = 0; t < kHourS; ++t) {
      second.clear();
      for (int a = std::max(0, (t - kInViewS) / kNewEveryS + 1); a <= t / kNewEveryS; ++a) {
        second += testing::SbsAircraftSecond(a, t);
      }
      size_t at = 0;
      while (at < second.size()) {
        const size_t end = second.find('\n', at);
        tracker.Line(std::string_view(second).substr(at, end - at));
        at = end + 1;
      }
      out.clear();
      peak = std::max(peak, tracker.aircraft_in_view());
      if (t == kInViewS) {
        rss_10min = ResidentMegabytes();
        aircraft_10min = static_cast<double>(tracker.aircraft_in_view());
      }
    }
    state.counters["aircraft_seen"] = static_cast<double>(tracker.counts().aircraft_started);
    state.counters["in_view_10min"] = aircraft_10min;
    state.counters["in_view_60min"] = static_cast<double>(tracker.aircraft_in_view());
    state.counters["in_view_peak"] = static_cast<double>(peak);
    state.counters["rss_mb_10min"] = rss_10min;
    state.counters["rss_mb_60min"] = ResidentMegabytes();
    state.counters["lines"] = static_cast<double>(tracker.counts().lines_in);
  }
}
BENCHMARK(BM_TrackHourReplay)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace adsbtrack

BENCHMARK_MAIN();
