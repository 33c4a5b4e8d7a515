#include "tuning/rmse_dispatch.h"

#include <stdexcept>
#include <string>

#include "core/isa/imm_module.h"
#include "tuning/isa/rmse_module.h"
#include "tuning/rmse_objective.h"

namespace adsbtrack::isa {
namespace {

// ChooseModule's acceptance: the module's layout check (rmse_module.h, track == nullptr).
bool AcceptsLayout(void* symbol, std::string* why_not) {
  char error[256] = {0};
  if (reinterpret_cast<AdsbtrackRmseEvaluateV1>(symbol)(LayoutFingerprint(), nullptr, nullptr,
                                                        nullptr, 0.0, 0, 0, nullptr, nullptr,
                                                        nullptr, error, sizeof(error)) == 0) {
    return true;
  }
  *why_not = error;
  return false;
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
  return ChooseModule(requested, kRmseModuleStem, kRmseEvaluateSymbol, AcceptsLayout).isa;
}

ceres::CostFunction* NewRmseCostFunctionOn(Isa isa, const CartesianTrack* track,
                                           const ImmSettings& settings,
                                           const RunOptions& options, double residual_scale,
                                           ObservationNoiseSource source) {
  const ModuleChoice module =
      ChooseModule(isa, kRmseModuleStem, kRmseEvaluateSymbol, AcceptsLayout);
  if (module.symbol == nullptr) {
    return NewRmseCostFunction(track, settings, options, residual_scale, source);
  }
  return new ModuleRmseCostFunction(reinterpret_cast<AdsbtrackRmseEvaluateV1>(module.symbol),
                                    track, settings, options, residual_scale, source);
}

}  // namespace adsbtrack::isa
