// The C entry point of the IMM modules libadsbtrack_imm_x86-64-v3.so / -v4.so: the
// constant-noise RunImm (core/track/run_imm.h) compiled for a newer instruction set.
//
// Why modules. The project is built for portable x86-64 (SSE2), so the committed dataset,
// tables and tuned parameters are the same bits on every x86-64 machine. The IMM step is
// 6 x 6 and 12 x 6 block algebra that 4- and 8-wide vectors with FMA do faster (`BM_ImmStep`;
// docs/performance.md), which `adsbtrack filter` wants. Compiling that one translation unit with
// -march into the executable would break the one-definition rule: Eigen's and our inline templates
// would exist twice, compiled for two instruction sets, and the linker keeps either copy (an
// AVX-512 copy executed on
// an SSE2-only CPU faults). A module loaded with RTLD_LOCAL and linked -Bsymbolic with
// hidden visibility keeps its copies to itself; core/isa/imm_dispatch.h picks the module
// the CPU runs, or the portable code (core/isa/isa.h).
//
// ABI. C++ objects cross the boundary by pointer: both sides are compiled from the same
// headers by the same compiler, with Eigen's alignment pinned to 16 bytes in the modules
// (EIGEN_MAX_ALIGN_BYTES, EIGEN_MAX_STATIC_ALIGN_BYTES: the portable build's value, so
// Eigen members have the same offsets and heap blocks the same allocator). The caller
// passes LayoutFingerprint(); a module built with any other layout refuses (status 3)
// instead of reading the objects wrongly. Results differ from the portable code only by
// rounding (FMA contraction, another summation order): ~1e-15 relative, 1e-9 m at 10^6 m.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "core/track/flight.h"
#include "core/estimation/noise_parameters.h"
#include "core/util/row_progress.h"
#include "core/track/run_imm.h"

extern "C" {

// With track == nullptr: only the layout check (0, or 3 when layout_fingerprint is not the
// module's own). Otherwise RunImm(*track, *settings, *options, ConstantNoise(*noise), run,
// progress) on adsbtrack::CartesianTrack, ImmSettings, RunOptions, NoiseParameters<double>, FilterRun
// and RowProgress (progress may be null). Returns 0 on success; 3 when layout_fingerprint
// is not the module's own (nothing touched); 1 when RunImm threw (the message, NUL-
// terminated and truncated to error_size, in `error`; the caller aborts the progress). The
// symbol name carries the version: a change of the signature is a new symbol.
typedef int (*AdsbtrackRunConstantImmV1)(std::uint64_t layout_fingerprint, const void* track,
                                         const void* settings, const void* options,
                                         const void* noise, void* run, void* progress,
                                         char* error, std::size_t error_size);

// The constant-noise ImmTrackStepper (core/track/imm_track_stepper.h) as an object of the module,
// for a track filtered in consecutive blocks (core/pipeline/block_filter.h): New makes one from
// ImmSettings, RunOptions and NoiseParameters<double> (null when layout_fingerprint is not
// the module's own); Run steps it over samples[0, n) (CartesianSample), writing rows[0, n)
// (EstimateRow, each EstimateRow() on entry) and counting into *events (RunEvents); it
// returns 0, or 1 with the message in `error` when a step threw; Delete frees it.
typedef void* (*AdsbtrackImmStepperNewV1)(std::uint64_t layout_fingerprint,
                                          const void* settings, const void* options,
                                          const void* noise);
typedef int (*AdsbtrackImmStepperRunV1)(void* stepper, const void* samples, std::size_t n,
                                        void* rows, void* events, char* error,
                                        std::size_t error_size);
typedef void (*AdsbtrackImmStepperDeleteV1)(void* stepper);

int adsbtrack_run_constant_imm_v1(std::uint64_t layout_fingerprint, const void* track,
                                  const void* settings, const void* options, const void* noise,
                                  void* run, void* progress, char* error,
                                  std::size_t error_size);
}

namespace adsbtrack::isa {

inline constexpr const char* kImmModuleStem = "adsbtrack_imm";  // lib<stem>_<isa>.so
inline constexpr const char* kRunConstantImmSymbol = "adsbtrack_run_constant_imm_v1";
inline constexpr const char* kImmStepperNewSymbol = "adsbtrack_imm_stepper_new_v1";
inline constexpr const char* kImmStepperRunSymbol = "adsbtrack_imm_stepper_run_v1";
inline constexpr const char* kImmStepperDeleteSymbol = "adsbtrack_imm_stepper_delete_v1";
inline constexpr int kModuleLayoutMismatch = 3;

// A module's message into the caller's buffer: NUL-terminated, truncated to error_size.
inline void CopyErrorMessage(const char* message, char* error, std::size_t error_size) {
  if (error == nullptr || error_size == 0) return;
  std::strncpy(error, message, error_size - 1);
  error[error_size - 1] = '\0';
}

// FNV-1a over the sizes and alignments of every type that crosses the boundary (directly
// or as a member) and Eigen's alignment bounds: what -march can change in these layouts.
inline constexpr std::uint64_t LayoutFingerprint() {
  const std::size_t facts[] = {
      sizeof(CartesianSample),     alignof(CartesianSample),
      sizeof(CartesianTrack),      alignof(CartesianTrack),
      sizeof(ImmSettings),         alignof(ImmSettings),
      sizeof(RunOptions),          alignof(RunOptions),
      sizeof(NoiseParameters<double>), alignof(NoiseParameters<double>),
      sizeof(EstimateRow),         alignof(EstimateRow),
      sizeof(RunEvents),           alignof(RunEvents),
      sizeof(FilterRun),           alignof(FilterRun),
      sizeof(RowProgress),         alignof(RowProgress),
      sizeof(Vector6d),            alignof(Vector6d),
      sizeof(Eigen::Vector2d),     alignof(Eigen::Vector2d),
      sizeof(Eigen::Vector3d),     alignof(Eigen::Vector3d),
      sizeof(Eigen::Matrix2d),     alignof(Eigen::Matrix2d),
      sizeof(Eigen::Matrix<double, kThetaSize, 1>),
      alignof(Eigen::Matrix<double, kThetaSize, 1>),
      EIGEN_MAX_ALIGN_BYTES,       EIGEN_MAX_STATIC_ALIGN_BYTES,
  };
  std::uint64_t hash = 14695981039346656037ull;
  for (const std::size_t fact : facts) {
    hash ^= static_cast<std::uint64_t>(fact);
    hash *= 1099511628211ull;
  }
  return hash;
}

}  // namespace adsbtrack::isa
