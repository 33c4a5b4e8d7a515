#include "core/isa/imm_dispatch.h"

#include <stdexcept>
#include <string>

#include "core/isa/imm_module.h"

namespace adsbtrack::isa {

Isa RunConstantImm(Isa requested, const CartesianTrack& track, const ImmSettings& settings,
                   const RunOptions& options, const NoiseParameters<double>& noise,
                   FilterRun* run, RowProgress* progress) {
  std::string why_not;
  for (const Isa isa : kModuleIsas) {
    if (requested != Isa::kAuto && requested != isa) continue;
    std::string module_why_not;
    const auto entry = reinterpret_cast<AdsbtrackRunConstantImmV1>(
        ModuleSymbol(isa, kImmModuleStem, kRunConstantImmSymbol, &module_why_not));
    if (entry == nullptr) {
      why_not += std::string("\n") + IsaName(isa) + ": " + module_why_not;
      continue;
    }
    char error[1024] = {0};
    const int status = entry(LayoutFingerprint(), &track, &settings, &options, &noise, run,
                             progress, error, sizeof(error));
    if (status == 0) return isa;
    if (status != kModuleLayoutMismatch) throw std::runtime_error(error);
    why_not += std::string("\n") + IsaName(isa) + ": " + error;  // nothing was touched
  }
  if (requested != Isa::kAuto && requested != Isa::kPortable) {
    throw std::runtime_error(std::string("ADSBTRACK_ISA=") + IsaName(requested) +
                             ": the module cannot run:" + why_not);
  }
  ConstantNoise provider(noise);
  RunImm(track, settings, options, &provider, run, progress);
  return Isa::kPortable;
}

}  // namespace adsbtrack::isa
