// A vector kit's whole pass code: the laws over lanes, the pass drivers and the kit's entry points
// (dem/simd/batch_kernels.hpp), one overload per law's constants, instantiated (no include
// guard: included once by dem/simd/pass_avx2.cpp and dem/simd/pass_avx512.cpp, inside their
// kit's namespace and target region).
#include "dem/laws/hertz_mindlin_lanes.hpp"
#include "dem/laws/li_fjaer_lanes.hpp"
#include "dem/simd/pair_batch.hpp"
// (after the batch loader they share)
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
