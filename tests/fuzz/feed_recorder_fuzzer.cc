// libFuzzer target fuzz_feed_recorder: FeedRecorder (core/live/feed_recorder.h), the
// recording of `filter --connect`, of a detected feed.
// Seeds: tests/fuzz/corpus/feed_recorder/; crashes found once:
// tests/fuzz/regressions/feed_recorder/.
// The checks live in the shared entry point (fuzz_targets.h).
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/fuzz_targets.h"

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  adsbtrack::fuzz::QuietLogging();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  adsbtrack::fuzz::FuzzFeedRecorder(data, size);
  return 0;
}
