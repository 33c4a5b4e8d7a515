// The C entry point of the oracle's modules libadsbtrack_rmse_x86-64-v3.so / -v4.so: the
// residuals and Jacobian of one track's RmseResiduals (tuning/rmse_objective.h), the
// Jet<double, 12> pass through the filter, compiled for a newer instruction set.
//
// The Jet pass is where an oracle solve spends its time (~90 %), and 12 derivatives are
// 6 SSE2 vectors but 3 AVX2 or 1.5 AVX-512 ones: `BM_RmseJacobian` 22.4 -> 8-11 ms on this
// project's VM with -march=native. Why a module, and the ABI rules (pointers to the same
// C++ types, Eigen's alignment pinned to 16 bytes, a layout fingerprint): core/isa/imm_module.h.
#pragma once

#include <cstddef>
#include <cstdint>

extern "C" {

// With track == nullptr: only the layout check (0, or 3 when layout_fingerprint is not the
// module's own). Otherwise RmseResiduals(track, settings, options, residual_scale, source)
// at log_sigma (12): residuals (num_residuals, which must be 3 x the track's truth rows)
// and, when jacobian is not null, d residuals / d log_sigma row-major (num_residuals x 12,
// Ceres' layout) by ceres::AutoDiffCostFunction. `source` is an ObservationNoiseSource.
// Returns 0 on success; 4 when the filter diverged (a non-finite residual: what a cost
// function's false means to Ceres); 3 on a layout mismatch; 1 on any other failure (the
// message in `error`, NUL-terminated and truncated to error_size; error may be null).
typedef int (*AdsbtrackRmseEvaluateV1)(std::uint64_t layout_fingerprint, const void* track,
                                       const void* settings, const void* options,
                                       double residual_scale, int source, int num_residuals,
                                       const double* log_sigma, double* residuals,
                                       double* jacobian, char* error, std::size_t error_size);

int adsbtrack_rmse_evaluate_v1(std::uint64_t layout_fingerprint, const void* track,
                               const void* settings, const void* options,
                               double residual_scale, int source, int num_residuals,
                               const double* log_sigma, double* residuals, double* jacobian,
                               char* error, std::size_t error_size);
}

namespace adsbtrack::isa {

inline constexpr const char* kRmseModuleStem = "adsbtrack_rmse";  // lib<stem>_<isa>.so
inline constexpr const char* kRmseEvaluateSymbol = "adsbtrack_rmse_evaluate_v1";
inline constexpr int kRmseDiverged = 4;

}  // namespace adsbtrack::isa
