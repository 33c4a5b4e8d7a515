// libFuzzer target fuzz_live_avr: LiveFeedInput (core/live/feed_input.h) with
// AVR text, through the live tracker.
// Seeds: tests/fuzz/corpus/live_avr/; crashes found once: tests/fuzz/regressions/live_avr/.
// The checks live in the shared entry point (fuzz_targets.h).
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/fuzz_targets.h"

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  adsbtrack::fuzz::QuietLogging();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  adsbtrack::fuzz::FuzzLiveAvr(data, size);
  return 0;
}
