// libFuzzer target fuzz_estimate_figures: `plot --estimates` on any estimate CSV
// (plots/estimate_figures.h).
// Seeds: tests/fuzz/corpus/estimate_figures/; crashes found once: tests/fuzz/regressions/estimate_figures/.
// The checks live in the shared entry point (fuzz_targets.h).
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/fuzz_targets.h"

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  adsbtrack::fuzz::QuietLogging();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  adsbtrack::fuzz::FuzzEstimateFigures(data, size);
  return 0;
}
