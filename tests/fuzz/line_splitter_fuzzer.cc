// libFuzzer target fuzz_line_splitter: LineSplitter (core/live/line_splitter.h).
// Seeds: tests/fuzz/corpus/line_splitter/; crashes found once: tests/fuzz/regressions/line_splitter/.
// The checks live in the shared entry point (fuzz_targets.h).
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/fuzz_targets.h"

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  adsbtrack::fuzz::QuietLogging();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  adsbtrack::fuzz::FuzzLineSplitter(data, size);
  return 0;
}
