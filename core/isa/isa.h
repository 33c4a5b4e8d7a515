// Instruction sets beyond portable x86-64 for the hot loops, and the shared modules that
// carry code compiled for them (core/isa/imm_module.h says why modules; the filter's and
// the oracle's entry points are in core/isa/imm_dispatch.h and tuning/rmse_dispatch.h).
//
// Choice: the environment variable ADSBTRACK_ISA = auto (or unset: the best module the CPU
// runs and that loads, else portable), portable, x86-64-v3 (AVX2 + FMA) or x86-64-v4
// (AVX-512: F, BW, DQ, VL). Modules are looked for in ../lib and in the directory of the
// executable (/proc/self/exe), as the figures plugin.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace adsbtrack::isa {

enum class Isa { kAuto, kPortable, kX86_64_V3, kX86_64_V4 };

// The modules' instruction sets, best first.
inline constexpr Isa kModuleIsas[] = {Isa::kX86_64_V4, Isa::kX86_64_V3};

// "auto", "portable", "x86-64-v3", "x86-64-v4".
const char* IsaName(Isa isa);

// ADSBTRACK_ISA parsed; throws UsageError naming the variable for any other value.
Isa IsaFromEnvironment();

// Whether this CPU (and its OS) runs code built for `isa` (portable and auto: always).
bool CpuSupports(Isa isa);

// The address of `symbol` in lib<stem>_<isa>.so (for example stem "adsbtrack_imm"), loaded
// once per process with RTLD_LOCAL and kept until exit; nullptr when the CPU lacks `isa`
// or no candidate loads, with every place tried and what failed in *why_not. Thread-safe.
void* ModuleSymbol(Isa isa, const std::string& stem, const char* symbol, std::string* why_not);

// A directory searched before the executable's (the Python module, whose process is the
// interpreter, names the installed or built lib/ here); empty: none. Call before the first
// module is loaded.
void SetModuleDirectory(const std::string& directory);

// Where a shared library `file_name` of this project is looked for: the module directory
// when set, then ../lib/<file_name> and <file_name> beside the executable (/proc/self/exe).
std::vector<std::string> LibraryCandidatePaths(const std::string& file_name);

// An entry point chosen by ChooseModule; symbol == nullptr: run the portable code.
struct ModuleChoice {
  Isa isa = Isa::kPortable;
  void* symbol = nullptr;
};

// The module of lib<stem>_<isa>.so to run for `requested`: kPortable gives the portable
// code; kAuto the first of kModuleIsas whose `symbol` loads and that `accepts` (the
// module's layout check: false with the reason in its string), else the portable code; an
// explicit x86-64-v3 / v4 that one, or std::runtime_error naming ADSBTRACK_ISA and every
// reason it cannot run.
ModuleChoice ChooseModule(Isa requested, const std::string& stem, const char* symbol,
                          const std::function<bool(void*, std::string*)>& accepts);

}  // namespace adsbtrack::isa
