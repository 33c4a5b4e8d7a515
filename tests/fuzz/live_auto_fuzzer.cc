// libFuzzer target fuzz_live_auto: LiveFeedInput (core/live/feed_input.h) with
// a detected feed, through the live tracker.
// Seeds: tests/fuzz/corpus/live_auto/; crashes found once: tests/fuzz/regressions/live_auto/.
// The checks live in the shared entry point (fuzz_targets.h).
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/fuzz_targets.h"

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  adsbtrack::fuzz::QuietLogging();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  adsbtrack::fuzz::FuzzLiveAuto(data, size);
  return 0;
}
