// The lane passes (dem/simd/lane_passes.hpp) compiled for
// AVX-512, eight contacts at a time, in the kit's namespace (dem/simd/kit_avx512.hpp).
#include <immintrin.h>

#include "dem/engine/simulation.hpp"
#include "dem/simd/batch_kernels.hpp"

// Everything below is AVX-512 code whatever the build's -march; only functions of the kit's
// namespace are defined below, so no baseline code is compiled for it.
#pragma GCC push_options
#pragma GCC target("avx512f,avx512dq,avx512vl,avx512bw")
// The kit passes registers by value between inline functions of this file only.
#pragma GCC diagnostic ignored "-Wpsabi"
// GCC 12 warns that the `_mm512_undefined_pd()` inside its own AVX-512 intrinsics "may be used
// uninitialized", and in the masked gathers "is used uninitialized" (false positives of the
// headers, not of this code).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"

#include "dem/simd/kit_avx512.hpp"

namespace grainwave::dem::lanes::avx512 {

#include "dem/simd/lane_passes.hpp"

}  // namespace grainwave::dem::lanes::avx512

#pragma GCC pop_options
