// Baseline code of the vector kernels (dem/simd/batch_kernels.hpp): which the CPU may run.
#include "dem/simd/batch_kernels.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace grainwave::dem {

const char* kernel_isa_name(KernelIsa isa) {
  switch (isa) {
    case KernelIsa::avx512:
      return "avx512";
    case KernelIsa::avx2:
      return "avx2";
    case KernelIsa::scalar:
      break;
  }
  return "scalar";
}

bool kernel_isa_supported(KernelIsa isa) {
  static const bool avx512 = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
           __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw");
  }();
  static const bool avx2 = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") != 0;
  }();
  switch (isa) {
    case KernelIsa::avx512:
      return avx512;
    case KernelIsa::avx2:
      return avx2;
    case KernelIsa::scalar:
      break;
  }
  return true;
}

KernelIsa best_kernel_isa() {
  for (KernelIsa isa : {KernelIsa::avx512, KernelIsa::avx2})
    if (kernel_isa_supported(isa)) return isa;
  return KernelIsa::scalar;
}

bool batch_kernels_supported() {
  return kernel_isa_supported(KernelIsa::avx512);
}

KernelIsa kernel_isa_from_environment() {
  const char* value = std::getenv("GRAINWAVE_PAIR_KERNELS");
  const std::string text = value == nullptr ? "vector" : value;
  if (text == "vector") return best_kernel_isa();
  for (KernelIsa isa : {KernelIsa::scalar, KernelIsa::avx2, KernelIsa::avx512}) {
    if (text != kernel_isa_name(isa)) continue;
    if (!kernel_isa_supported(isa))
      throw std::invalid_argument("environment variable GRAINWAVE_PAIR_KERNELS='" + text +
                                  "': this CPU does not run " + text +
                                  "; allowed values are vector, scalar, avx2, avx512");
    return isa;
  }
  throw std::invalid_argument("environment variable GRAINWAVE_PAIR_KERNELS='" + text +
                              "': allowed values are vector, scalar, avx2, avx512");
}

const char* pair_kernels_in_use() {
  return kernel_isa_name(kernel_isa_from_environment());
}

}  // namespace grainwave::dem
