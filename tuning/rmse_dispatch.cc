#include "tuning/rmse_dispatch.h"

#include <stdexcept>
#include <string>

#include "core/isa/imm_module.h"
#include "tuning/isa/rmse_module.h"
#include "tuning/rmse_objective.h"

namespace adsbtrack::isa {
namespace {

// The module's entry when it loads and accepts LayoutFingerprint(); else nullptr and why.
AdsbtrackRmseEvaluateV1 Entry(Isa isa, std::string* why_not) {
  const auto entry = reinterpret_cast<AdsbtrackRmseEvaluateV1>(
      ModuleSymbol(isa, kRmseModuleStem, kRmseEvaluateSymbol, why_not));
  if (entry == nullptr) return nullptr;
  char error[256] = {0};
  if (entry(LayoutFingerprint(), nullptr, nullptr, nullptr, 0.0, 0, 0, nullptr, nullptr,
            nullptr, error, sizeof(error)) != 0) {
    *why_not = error;
    return nullptr;
  }
  return entry;
}

// One track's residual block, evaluated in the module (rmse_module.h's contract).
class ModuleRmseCostFunction final : public ceres::CostFunction {
 public:
  ModuleRmseCostFunction(AdsbtrackRmseEvaluateV1 entry, const CartesianTrack* track,
                         const ImmSettings& settings, const RunOptions& options,
                         double residual_scale, ObservationNoiseSource source)
      : entry_(entry),
        track_(track),
        settings_(settings),
        options_(options),
        residual_scale_(residual_scale),
        source_(source) {
    set_num_residuals(3 * CountTruthRows(*track));
    mutable_parameter_block_sizes()->push_back(kThetaSize);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    double* jacobian = jacobians != nullptr ? jacobians[0] : nullptr;
    return entry_(LayoutFingerprint(), track_, &settings_, &options_, residual_scale_,
                  static_cast<int>(source_), num_residuals(), parameters[0], residuals,
                  jacobian, nullptr, 0) == 0;
  }

 private:
  AdsbtrackRmseEvaluateV1 entry_;
  const CartesianTrack* track_;
  ImmSettings settings_;
  RunOptions options_;
  double residual_scale_;
  ObservationNoiseSource source_;
};

}  // namespace

Isa ResolveRmseIsa(Isa requested) {
  if (requested == Isa::kPortable) return Isa::kPortable;
  std::string why_not;
  for (const Isa isa : kModuleIsas) {
    if (requested != Isa::kAuto && requested != isa) continue;
    std::string module_why_not;
    if (Entry(isa, &module_why_not) != nullptr) return isa;
    why_not += std::string("\n") + IsaName(isa) + ": " + module_why_not;
  }
  if (requested == Isa::kAuto) return Isa::kPortable;
  throw std::runtime_error(std::string("ADSBTRACK_ISA=") + IsaName(requested) +
                           ": the RMSE module cannot run:" + why_not);
}

ceres::CostFunction* NewRmseCostFunctionOn(Isa isa, const CartesianTrack* track,
                                           const ImmSettings& settings,
                                           const RunOptions& options, double residual_scale,
                                           ObservationNoiseSource source) {
  const Isa resolved = ResolveRmseIsa(isa);
  if (resolved == Isa::kPortable) {
    return NewRmseCostFunction(track, settings, options, residual_scale, source);
  }
  std::string why_not;
  return new ModuleRmseCostFunction(Entry(resolved, &why_not), track, settings, options,
                                    residual_scale, source);
}

}  // namespace adsbtrack::isa
