// Which kernel path runs (hdrl/hdc/kernels.hpp): the widest that both this build and this CPU
// have, unless HDRL_KERNELS asks for another one. Asking for one the CPU cannot run is an error
// rather than a quiet fallback, so that a measurement or a test labelled "avx2" ran AVX2.

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cstdlib>
#include <vector>

#include "hdrl/error.hpp"
#include "hdrl/hdc/kernels.hpp"
#include "kernel_paths.hpp"

namespace hdrl {
namespace {

struct BuiltPath {
  const KernelPath* path;
  bool (*cpu_runs)();
};

bool every_cpu_runs() { return true; }

#ifdef HDRL_HAVE_KERNELS_AVX2
// The CPU's features as libgcc reads them, which include the OS's saving of the wide registers.
bool cpu_runs_avx2() { return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"); }
#endif
#ifdef HDRL_HAVE_KERNELS_AVX512
bool cpu_runs_avx512() {
  return cpu_runs_avx2() && __builtin_cpu_supports("avx512f") &&
         __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw") &&
         __builtin_cpu_supports("avx512vl");
}
#endif

// Narrowest first.
const std::vector<BuiltPath>& built_paths() {
  static const std::vector<BuiltPath> paths = {
      {&HDRL_KERNEL_PATH_SYMBOL(HDRL_BASELINE_KERNEL_PATH), every_cpu_runs},
#ifdef HDRL_HAVE_KERNELS_AVX2
      {&hdrl_kernels_avx2, cpu_runs_avx2},
#endif
#ifdef HDRL_HAVE_KERNELS_AVX512
      {&hdrl_kernels_avx512, cpu_runs_avx512},
#endif
  };
  return paths;
}

std::vector<std::string_view> names_of(std::span<const KernelPath* const> paths) {
  std::vector<std::string_view> names;
  for (const KernelPath* path : paths) names.push_back(path->name);
  return names;
}

}  // namespace

std::span<const KernelPath* const> supported_kernels() {
  static const std::vector<const KernelPath*> supported = [] {
    std::vector<const KernelPath*> paths;
    for (const BuiltPath& built : built_paths()) {
      if (built.cpu_runs()) paths.push_back(built.path);
    }
    return paths;
  }();
  return supported;
}

const KernelPath& choose_kernels(std::string_view requested) {
  const auto supported = supported_kernels();
  if (requested.empty()) return *supported.back();
  for (const BuiltPath& built : built_paths()) {
    if (built.path->name != requested) continue;
    if (!built.cpu_runs()) {
      throw Error(fmt::format("HDRL_KERNELS={}: this CPU cannot run the {} kernels (it runs: {})",
                              requested, requested, fmt::join(names_of(supported), ", ")));
    }
    return *built.path;
  }
  std::vector<const KernelPath*> all;
  for (const BuiltPath& built : built_paths()) all.push_back(built.path);
  throw Error(fmt::format("HDRL_KERNELS={} names no kernel path of this build (paths: {})",
                          requested, fmt::join(names_of(all), ", ")));
}

ProductKernel bf16_product_transposed(const KernelPath& path) {
#if defined(__x86_64__)
  const bool cpu_has_bf16 = __builtin_cpu_supports("avx512bf16") != 0;
#else
  const bool cpu_has_bf16 = false;
#endif
  if (!cpu_has_bf16) {
    throw Error("bf16_products = true needs a CPU with AVX512_BF16, and this one has none");
  }
  if (path.assign_product_transposed_bf16 == nullptr) {
    throw Error(fmt::format(
        "bf16_products = true needs the avx512 kernels, and this run has the {} kernels",
        path.name));
  }
  return path.assign_product_transposed_bf16;
}

const KernelPath& kernels() {
  static const KernelPath& chosen = [&]() -> const KernelPath& {
    const char* requested = std::getenv("HDRL_KERNELS");
    return choose_kernels(requested == nullptr ? "" : requested);
  }();
  return chosen;
}

}  // namespace hdrl
