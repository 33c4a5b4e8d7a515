// The loading file readers on 10^5 lines from memory (tests/support/reader_inputs.h, the
// inputs whose counts core_io_test checks): OpenSky state vectors (core/io/opensky_reader.h)
// and dump1090 SBS-1 lines (core/io/sbs_reader.h), parse, merge and segment included.
// items_per_second counts input lines.
#include <benchmark/benchmark.h>
#include <glog/logging.h>

#include <sstream>
#include <string>
#include <vector>

#include "core/io/opensky_reader.h"
#include "core/io/sbs_reader.h"
#include "tests/support/reader_inputs.h"

namespace adsbtrack {
namespace {

constexpr int kLines = 100000;

void BM_ReadOpenSky100k(benchmark::State& state) {
  const std::string text = testing::OpenSkyBulkText(kLines);
  for (auto _ : state) {
    std::istringstream in(text);
    FeedReport report;
    const std::vector<Flight> flights = ReadOpenSky(in, "bench.csv", {}, &report);
    benchmark::DoNotOptimize(flights.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * kLines);
}
BENCHMARK(BM_ReadOpenSky100k)->Unit(benchmark::kMillisecond);

void BM_ReadSbs100k(benchmark::State& state) {
  const std::string text = testing::SbsBulkText(kLines);
  for (auto _ : state) {
    std::istringstream in(text);
    FeedReport report;
    const std::vector<Flight> flights = ReadSbs(in, "bench.sbs", {}, &report);
    benchmark::DoNotOptimize(flights.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * kLines);
}
BENCHMARK(BM_ReadSbs100k)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace adsbtrack

int main(int argc, char** argv) {
  google::InitGoogleLogging(argv[0]);
  FLAGS_minloglevel = google::GLOG_WARNING;  // not each read's INFO summary
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
