// libFuzzer target fuzz_results_json: the regression gate's checks on any results.json.
// Seeds: tests/fuzz/corpus/results_json/; crashes found once: tests/fuzz/regressions/results_json/.
// The checks live in the shared entry point (fuzz_targets.h).
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/fuzz_targets.h"

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  adsbtrack::fuzz::QuietLogging();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  adsbtrack::fuzz::FuzzResultsJson(data, size);
  return 0;
}
