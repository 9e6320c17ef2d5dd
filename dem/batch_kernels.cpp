// Baseline code of the batch kernels (dem/batch_kernels.hpp): whether the CPU may run them.
#include "dem/batch_kernels.hpp"

namespace grainwave::dem {

bool batch_kernels_supported() {
  static const bool supported = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
           __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw");
  }();
  return supported;
}

bool li_fjaer_batch_applies(const LiFjaerLaw::Prepared& law) {
  // The kernel implements the recommended readings (loaded_only, magnitude_increasing,
  // consistent); moment_at_failure only matters at a failure, which the scalar pass computes.
  return !law.literal_gap_plasticity && !law.literal_bonded_condition && !law.literal_bending;
}

}  // namespace grainwave::dem
