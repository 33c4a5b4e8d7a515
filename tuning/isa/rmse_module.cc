// libadsbtrack_rmse_<isa>.so: RmseResiduals and its AutoDiff Jacobian behind the C entry
// point of rmse_module.h, compiled with -march=<isa> (core/isa/isa.cmake).
#include "tuning/isa/rmse_module.h"

#include <ceres/ceres.h>

#include <exception>
#include <string>

#include "core/isa/imm_module.h"
#include "tuning/rmse_objective.h"

extern "C" __attribute__((visibility("default"))) int adsbtrack_rmse_evaluate_v1(
    std::uint64_t layout_fingerprint, const void* track, const void* settings, const void* options,
    double residual_scale, int source, int num_residuals, const double* log_sigma,
    double* residuals, double* jacobian, char* error, std::size_t error_size) {
  using adsbtrack::RmseResiduals;
  using adsbtrack::isa::CopyErrorMessage;
  if (layout_fingerprint != adsbtrack::isa::LayoutFingerprint()) {
    CopyErrorMessage("the RMSE module was built with another object layout", error, error_size);
    return adsbtrack::isa::kModuleLayoutMismatch;
  }
  if (track == nullptr) return 0;
  try {
    RmseResiduals functor(static_cast<const adsbtrack::CartesianTrack*>(track),
                          *static_cast<const adsbtrack::ImmSettings*>(settings),
                          *static_cast<const adsbtrack::RunOptions*>(options), residual_scale,
                          static_cast<adsbtrack::ObservationNoiseSource>(source));
    if (functor.num_residuals() != num_residuals) {
      CopyErrorMessage(("the track has " + std::to_string(functor.num_residuals()) +
                        " residuals, the caller expects " + std::to_string(num_residuals))
                           .c_str(),
                       error, error_size);
      return 1;
    }
    if (jacobian == nullptr) {
      return functor(log_sigma, residuals) ? 0 : adsbtrack::isa::kRmseDiverged;
    }
    const ceres::AutoDiffCostFunction<RmseResiduals, ceres::DYNAMIC, adsbtrack::kThetaSize> cost(
        &functor, num_residuals, ceres::DO_NOT_TAKE_OWNERSHIP);
    const double* parameters[] = {log_sigma};
    double* jacobians[] = {jacobian};
    return cost.Evaluate(parameters, residuals, jacobians) ? 0 : adsbtrack::isa::kRmseDiverged;
  } catch (const std::exception& e) {
    CopyErrorMessage(e.what(), error, error_size);
    return 1;
  }
}
