#include "core/isa/imm_dispatch.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/isa/imm_module.h"

namespace adsbtrack::isa {
namespace {

constexpr Isa kModuleIsas[] = {Isa::kX86_64_V4, Isa::kX86_64_V3};  // best first

std::string ModuleFileName(Isa isa) {
  return std::string("libadsbtrack_imm_") + IsaName(isa) + ".so";
}

std::vector<std::string> CandidatePaths(Isa isa) {
  std::vector<std::string> paths;
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    const std::filesystem::path dir = exe.parent_path();
    paths.push_back((dir.parent_path() / "lib" / ModuleFileName(isa)).string());
    paths.push_back((dir / ModuleFileName(isa)).string());
  }
  return paths;
}

struct LoadedModule {
  AdsbtrackRunConstantImmV1 entry = nullptr;
  std::string why_not;  // with entry == nullptr: every place tried and what failed
};

// Loaded once per process and instruction set; the module stays loaded until exit.
LoadedModule Load(Isa isa) {
  LoadedModule module;
  if (!CpuSupports(isa)) {
    module.why_not = std::string("this CPU does not run ") + IsaName(isa) + " code";
    return module;
  }
  for (const std::string& path : CandidatePaths(isa)) {
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      const char* why = dlerror();
      module.why_not += "\n  " + path + ": " + (why != nullptr ? why : "cannot load");
      continue;
    }
    void* symbol = dlsym(handle, kRunConstantImmSymbol);
    if (symbol == nullptr) {
      module.why_not += "\n  " + path + ": no symbol " + kRunConstantImmSymbol;
      dlclose(handle);
      continue;
    }
    module.entry = reinterpret_cast<AdsbtrackRunConstantImmV1>(symbol);
    module.why_not.clear();
    return module;
  }
  if (module.why_not.empty()) module.why_not = "\n  no path to look in (/proc/self/exe)";
  return module;
}

const LoadedModule& Module(Isa isa) {
  static std::once_flag once[2];
  static LoadedModule modules[2];
  const int i = isa == Isa::kX86_64_V4 ? 0 : 1;
  std::call_once(once[i], [&] { modules[i] = Load(isa); });
  return modules[i];
}

}  // namespace

const char* IsaName(Isa isa) {
  switch (isa) {
    case Isa::kAuto: return "auto";
    case Isa::kPortable: return "portable";
    case Isa::kX86_64_V3: return "x86-64-v3";
    case Isa::kX86_64_V4: return "x86-64-v4";
  }
  return "?";
}

Isa IsaFromEnvironment() {
  const char* value = std::getenv("ADSBTRACK_ISA");
  if (value == nullptr || *value == '\0') return Isa::kAuto;
  for (const Isa isa : {Isa::kAuto, Isa::kPortable, Isa::kX86_64_V3, Isa::kX86_64_V4}) {
    if (std::string(value) == IsaName(isa)) return isa;
  }
  throw UsageError(std::string("ADSBTRACK_ISA must be auto, portable, x86-64-v3 or x86-64-v4 (got '") +
                   value + "')");
}

bool CpuSupports(Isa isa) {
  if (isa == Isa::kAuto || isa == Isa::kPortable) return true;
#if defined(__x86_64__)
  // GCC's and clang's cpuid probes include the OS's XSAVE state (XGETBV) for AVX features.
  __builtin_cpu_init();
  const bool v3 = __builtin_cpu_supports("avx") && __builtin_cpu_supports("avx2") &&
                  __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi") &&
                  __builtin_cpu_supports("bmi2");
  if (isa == Isa::kX86_64_V3) return v3;
  return v3 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
         __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl");
#else
  return false;
#endif
}

Isa RunConstantImm(Isa requested, const CartesianTrack& track, const ImmSettings& settings,
                   const RunOptions& options, const NoiseParameters<double>& noise,
                   FilterRun* run, RowProgress* progress) {
  std::string why_not;
  for (const Isa isa : kModuleIsas) {
    if (requested != Isa::kAuto && requested != isa) continue;
    const LoadedModule& module = Module(isa);
    if (module.entry == nullptr) {
      why_not += std::string("\n") + IsaName(isa) + ": " + module.why_not;
      continue;
    }
    char error[1024] = {0};
    const int status = module.entry(LayoutFingerprint(), &track, &settings, &options, &noise,
                                    run, progress, error, sizeof(error));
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
