// Baseline code of the batch kernels (dem/simd/batch_kernels.hpp): whether the CPU may run them.
#include "dem/simd/batch_kernels.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace grainwave::dem {

bool batch_kernels_supported() {
  static const bool supported = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
           __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw");
  }();
  return supported;
}

bool vector_kernels_from_environment() {
  const char* value = std::getenv("GRAINWAVE_PAIR_KERNELS");
  if (value == nullptr || std::string(value) == "vector") return true;
  if (std::string(value) == "scalar") return false;
  throw std::invalid_argument(std::string("environment variable GRAINWAVE_PAIR_KERNELS='") + value +
                              "': allowed values are vector, scalar");
}

const char* pair_kernels_in_use() {
  return vector_kernels_from_environment() && batch_kernels_supported() ? "avx512" : "scalar";
}

bool li_fjaer_batch_applies(const LiFjaerLaw::Prepared& law) {
  // The kernel implements the recommended readings (loaded_only, magnitude_increasing,
  // consistent); moment_at_failure only matters at a failure, which the scalar pass computes.
  return !law.literal_gap_plasticity && !law.literal_bonded_condition && !law.literal_bending;
}

}  // namespace grainwave::dem
