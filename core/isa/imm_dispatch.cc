#include "core/isa/imm_dispatch.h"

#include <stdexcept>
#include <string>

#include "core/isa/imm_module.h"

namespace adsbtrack::isa {

ModuleChoice ChooseImmModule(Isa requested) {
  return ChooseModule(
      requested, kImmModuleStem, kRunConstantImmSymbol, [](void* symbol, std::string* why_not) {
        char error[256] = {0};
        if (reinterpret_cast<AdsbtrackRunConstantImmV1>(symbol)(
                LayoutFingerprint(), nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, error,
                sizeof(error)) == 0) {
          return true;
        }
        *why_not = error;
        return false;
      });
}

Isa RunConstantImm(Isa requested, const CartesianTrack& track, const ImmSettings& settings,
                   const RunOptions& options, const NoiseParameters<double>& noise, FilterRun* run,
                   RowProgress* progress) {
  const ModuleChoice module = ChooseImmModule(requested);
  if (module.symbol == nullptr) {
    ConstantNoise provider(noise);
    RunImm(track, settings, options, &provider, run, progress);
    return Isa::kPortable;
  }
  char error[1024] = {0};
  if (reinterpret_cast<AdsbtrackRunConstantImmV1>(module.symbol)(
          LayoutFingerprint(), &track, &settings, &options, &noise, run, progress, error,
          sizeof(error)) != 0) {
    throw std::runtime_error(error);
  }
  return module.isa;
}

}  // namespace adsbtrack::isa
