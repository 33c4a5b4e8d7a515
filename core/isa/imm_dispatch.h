// The constant-noise IMM run on the fastest instruction set this CPU has: the modules of
// core/isa/imm_module.h (x86-64-v4: AVX-512; x86-64-v3: AVX2 + FMA) or the portable code.
//
// Only `adsbtrack filter` uses it. The benchmark harness, the tuners and the trainer run
// the portable code, so the committed tables and parameters are the same bits on every
// x86-64 machine; a module's estimate differs from the portable one by rounding only
// (tests/core/imm_dispatch_test.cc bounds it).
//
// Choice: the environment variable ADSBTRACK_ISA = auto (or unset: the best module the CPU
// runs and that loads, else portable), portable, x86-64-v3 or x86-64-v4 (that one, or an
// error when the CPU lacks it or its module does not load). Modules are looked for in
// ../lib and in the directory of the executable (/proc/self/exe), as the figures plugin.
#pragma once

#include <string>

#include "core/flight.h"
#include "core/noise_parameters.h"
#include "core/row_progress.h"
#include "core/track_filter.h"

namespace adsbtrack::isa {

enum class Isa { kAuto, kPortable, kX86_64_V3, kX86_64_V4 };

// "auto", "portable", "x86-64-v3", "x86-64-v4".
const char* IsaName(Isa isa);

// ADSBTRACK_ISA parsed; throws UsageError naming the variable for any other value.
Isa IsaFromEnvironment();

// Whether this CPU (and its OS) runs code built for `isa` (portable and auto: always).
bool CpuSupports(Isa isa);

// RunImm(track, settings, options, ConstantNoise(noise), run, progress) with `requested`
// (kAuto: the best available). Returns the instruction set that ran (never kAuto). Throws
// std::runtime_error when an explicitly requested module is unavailable, and whatever the
// run throws (as std::runtime_error with its message, when it ran in a module).
Isa RunConstantImm(Isa requested, const CartesianTrack& track, const ImmSettings& settings,
                   const RunOptions& options, const NoiseParameters<double>& noise,
                   FilterRun* run, RowProgress* progress = nullptr);

}  // namespace adsbtrack::isa
