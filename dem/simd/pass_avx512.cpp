// The lane passes (dem/simd/hertz_mindlin_pass.hpp, dem/simd/li_fjaer_pass.hpp) compiled for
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

#include "dem/laws/hertz_mindlin_lanes.hpp"
#include "dem/laws/li_fjaer_lanes.hpp"
#include "dem/simd/hertz_mindlin_pass.hpp"
#include "dem/simd/li_fjaer_pass.hpp"

// The kit's entry points (dem/simd/batch_kernels.hpp), one overload per law's constants.
template <bool kEnergy, bool kStiffness>
void pairs(const PairSlotArrays& a, const HertzMindlinLaw::Prepared& law, ScalarPairSlot, int first,
           int last, ChunkSums& sums) {
  hertz_mindlin_pairs<kEnergy, kStiffness>(a, law, first, last, sums);
}
template <bool kEnergy, bool kStiffness>
void pairs(const PairSlotArrays& a, const LiFjaerLaw::Prepared& law, ScalarPairSlot scalar,
           int first, int last, ChunkSums& sums) {
  li_fjaer_pairs<kEnergy, kStiffness>(a, law, scalar, first, last, sums);
}
template <bool kEnergy, bool kStiffness>
void walls(const WallSlotArrays& a, const HertzMindlinLaw::Prepared& law, int first, int last,
           ChunkSums& sums) {
  hertz_mindlin_walls<kEnergy, kStiffness>(a, law, first, last, sums);
}

#define GW_INSTANTIATE(kEnergy, kStiffness)                                                       \
  template void pairs<kEnergy, kStiffness>(const PairSlotArrays&,                                 \
                                           const HertzMindlinLaw::Prepared&, ScalarPairSlot, int, \
                                           int, ChunkSums&);                                      \
  template void pairs<kEnergy, kStiffness>(const PairSlotArrays&, const LiFjaerLaw::Prepared&,    \
                                           ScalarPairSlot, int, int, ChunkSums&);                 \
  template void walls<kEnergy, kStiffness>(                                                       \
      const WallSlotArrays&, const HertzMindlinLaw::Prepared&, int, int, ChunkSums&);
GW_INSTANTIATE(true, true)
GW_INSTANTIATE(true, false)
GW_INSTANTIATE(false, true)
GW_INSTANTIATE(false, false)
#undef GW_INSTANTIATE

}  // namespace grainwave::dem::lanes::avx512

#pragma GCC pop_options
