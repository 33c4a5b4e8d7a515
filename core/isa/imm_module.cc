// libadsbtrack_imm_<isa>.so: the constant-noise RunImm behind the C entry point of
// imm_module.h, compiled with -march=<isa> (core/isa/isa.cmake). Only that symbol is
// exported; everything else, Eigen's and libstdc++'s inline code included, stays inside.
#include "core/isa/imm_module.h"

#include <exception>

#include "core/track_filter.h"

extern "C" __attribute__((visibility("default"))) int adsbtrack_run_constant_imm_v1(
    std::uint64_t layout_fingerprint, const void* track, const void* settings, const void* options,
    const void* noise, void* run, void* progress, char* error, std::size_t error_size) {
  using adsbtrack::isa::CopyErrorMessage;
  if (layout_fingerprint != adsbtrack::isa::LayoutFingerprint()) {
    CopyErrorMessage("the IMM module was built with another object layout", error, error_size);
    return adsbtrack::isa::kModuleLayoutMismatch;
  }
  if (track == nullptr) return 0;
  try {
    adsbtrack::ConstantNoise provider(
        *static_cast<const adsbtrack::NoiseParameters<double>*>(noise));
    adsbtrack::RunImm(*static_cast<const adsbtrack::CartesianTrack*>(track),
                      *static_cast<const adsbtrack::ImmSettings*>(settings),
                      *static_cast<const adsbtrack::RunOptions*>(options), &provider,
                      static_cast<adsbtrack::FilterRun*>(run),
                      static_cast<adsbtrack::RowProgress*>(progress));
    return 0;
  } catch (const std::exception& e) {
    CopyErrorMessage(e.what(), error, error_size);
    return 1;
  }
}
