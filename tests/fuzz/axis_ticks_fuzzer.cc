// libFuzzer target fuzz_axis_ticks: SafeRange, LinearTicks and LogTicks on any data range.
// Seeds: tests/fuzz/corpus/axis_ticks/; crashes found once: tests/fuzz/regressions/axis_ticks/.
// The checks live in the shared entry point (fuzz_targets.h).
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/fuzz_targets.h"

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  adsbtrack::fuzz::QuietLogging();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  adsbtrack::fuzz::FuzzAxisTicks(data, size);
  return 0;
}
