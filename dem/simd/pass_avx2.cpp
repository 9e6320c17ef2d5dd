// The lane passes (dem/simd/lane_passes.hpp) compiled for AVX2,
// four contacts at a time, in the kit's namespace (dem/simd/kit_avx2.hpp).
#include <immintrin.h>

#include "dem/engine/simulation.hpp"
#include "dem/simd/batch_kernels.hpp"

// Everything below is AVX2 code whatever the build's -march; only functions of the kit's
// namespace are defined below, so no baseline code is compiled for it.
#pragma GCC push_options
#pragma GCC target("avx2")
// The kit passes registers by value between inline functions of this file only.
#pragma GCC diagnostic ignored "-Wpsabi"

#include "dem/simd/kit_avx2.hpp"

namespace grainwave::dem::lanes::avx2 {

#include "dem/simd/lane_passes.hpp"

}  // namespace grainwave::dem::lanes::avx2

#pragma GCC pop_options
