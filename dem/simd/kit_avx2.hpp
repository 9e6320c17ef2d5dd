#pragma once
// The AVX2 lane kit (dem/contact/lanes.hpp): four doubles per lane register, a mask a register of
// all-ones or all-zero lanes. Include only inside the `#pragma GCC target("avx2")` region of a
// kernels' file (dem/simd/pass_avx2.cpp): every function here is compiled for that target and
// belongs to this kit's namespace.
#include <immintrin.h>

#include <cstddef>
#include <cstdint>

#include "dem/simd/batch_kernels.hpp"

#define GW_LANE_INLINE __attribute__((always_inline)) inline

namespace grainwave::dem::lanes::avx2 {

inline constexpr int kWidth = 4;

struct Lane {
  __m256d v;
};
struct Mask {
  __m256d m;
};
using Index = __m128i;  // four int32

GW_LANE_INLINE Lane splat(double a) {
  return {_mm256_set1_pd(a)};
}
GW_LANE_INLINE Lane operator+(Lane a, Lane b) {
  return {_mm256_add_pd(a.v, b.v)};
}
GW_LANE_INLINE Lane operator-(Lane a, Lane b) {
  return {_mm256_sub_pd(a.v, b.v)};
}
GW_LANE_INLINE Lane operator*(Lane a, Lane b) {
  return {_mm256_mul_pd(a.v, b.v)};
}
GW_LANE_INLINE Lane operator/(Lane a, Lane b) {
  return {_mm256_div_pd(a.v, b.v)};
}
GW_LANE_INLINE Lane operator-(Lane a) {
  return {_mm256_xor_pd(a.v, _mm256_set1_pd(-0.0))};
}
GW_LANE_INLINE Lane sqrt(Lane a) {
  return {_mm256_sqrt_pd(a.v)};
}
GW_LANE_INLINE Lane abs(Lane a) {
  return {_mm256_andnot_pd(_mm256_set1_pd(-0.0), a.v)};
}
GW_LANE_INLINE Mask operator<(Lane a, Lane b) {
  return {_mm256_cmp_pd(a.v, b.v, _CMP_LT_OQ)};
}
GW_LANE_INLINE Mask operator<=(Lane a, Lane b) {
  return {_mm256_cmp_pd(a.v, b.v, _CMP_LE_OQ)};
}
GW_LANE_INLINE Mask operator>(Lane a, Lane b) {
  return {_mm256_cmp_pd(a.v, b.v, _CMP_GT_OQ)};
}
GW_LANE_INLINE Mask operator>=(Lane a, Lane b) {
  return {_mm256_cmp_pd(a.v, b.v, _CMP_GE_OQ)};
}
GW_LANE_INLINE Mask operator==(Lane a, Lane b) {
  return {_mm256_cmp_pd(a.v, b.v, _CMP_EQ_OQ)};
}
GW_LANE_INLINE Mask operator!=(Lane a, Lane b) {
  return {_mm256_cmp_pd(a.v, b.v, _CMP_NEQ_UQ)};
}
GW_LANE_INLINE Mask operator&(Mask a, Mask b) {
  return {_mm256_and_pd(a.m, b.m)};
}
GW_LANE_INLINE Mask operator|(Mask a, Mask b) {
  return {_mm256_or_pd(a.m, b.m)};
}
GW_LANE_INLINE Mask operator!(Mask a) {
  return {_mm256_xor_pd(a.m, _mm256_castsi256_pd(_mm256_set1_epi64x(-1)))};
}
GW_LANE_INLINE bool any(Mask m) {
  return _mm256_movemask_pd(m.m) != 0;
}
GW_LANE_INLINE int bits_of(Mask m) {  // bit l: lane l
  return _mm256_movemask_pd(m.m);
}
GW_LANE_INLINE Lane select(Mask m, Lane yes, Lane no) {
  return {_mm256_blendv_pd(no.v, yes.v, m.m)};
}

#include "dem/contact/lane_vec3.hpp"
// (after the 3-vectors it is written in)
#include "dem/contact/contact_frame_lanes.hpp"

// --- memory, for the pass drivers (dem/simd/hertz_mindlin_pass.hpp) ---

// A mask from four int32 truth values (−1 or 0).
GW_LANE_INLINE Mask mask_of(__m128i truth) {
  return {_mm256_castsi256_pd(_mm256_cvtepi32_epi64(truth))};
}
GW_LANE_INLINE __m128i int_mask(Mask m) {
  // the low int32 of each 64-bit lane
  const __m256i wide = _mm256_castpd_si256(m.m);
  return _mm_castps_si128(_mm_shuffle_ps(_mm_castsi128_ps(_mm256_castsi256_si128(wide)),
                                         _mm_castsi128_ps(_mm256_extracti128_si256(wide, 1)),
                                         _MM_SHUFFLE(2, 0, 2, 0)));
}
GW_LANE_INLINE Mask first_lanes(int count) {
  return mask_of(_mm_cmplt_epi32(_mm_setr_epi32(0, 1, 2, 3), _mm_set1_epi32(count)));
}
GW_LANE_INLINE Index load_index(Mask m, const std::int32_t* p) {
  return _mm_maskload_epi32(p, int_mask(m));
}
GW_LANE_INLINE Index load_index(Mask m, const std::uint8_t* p) {
  const int bits = _mm256_movemask_pd(m.m);
  alignas(16) std::int32_t v[4] = {};
  for (int l = 0; l < 4; ++l)
    if (bits >> l & 1) v[l] = p[l];
  return _mm_load_si128(reinterpret_cast<const __m128i*>(v));
}
GW_LANE_INLINE Index times3(Index i) {
  return _mm_mullo_epi32(i, _mm_set1_epi32(3));
}
GW_LANE_INLINE Index add(Index a, Index b) {
  return _mm_add_epi32(a, b);
}
GW_LANE_INLINE Index half_of(Index a) {
  return _mm_srli_epi32(a, 1);
}
GW_LANE_INLINE Mask odd(Index a) {
  const __m128i one = _mm_set1_epi32(1);
  return mask_of(_mm_cmpeq_epi32(_mm_and_si128(a, one), one));
}
GW_LANE_INLINE Mask equal(Index a, int b) {
  return mask_of(_mm_cmpeq_epi32(a, _mm_set1_epi32(b)));
}
// Element idx of an array of doubles, per lane; lanes outside m read nothing (0).
GW_LANE_INLINE Lane gather(Mask m, Index idx, const double* base) {
  return {_mm256_mask_i32gather_pd(_mm256_setzero_pd(), base, idx, m.m, 8)};
}
GW_LANE_INLINE Lane load(Mask m, const double* p) {
  return {_mm256_maskload_pd(p, _mm256_castpd_si256(m.m))};
}
GW_LANE_INLINE void store(Mask m, double* p, Lane a) {
  _mm256_maskstore_pd(p, _mm256_castpd_si256(m.m), a.v);
}
GW_LANE_INLINE Mask load_flags(Mask m, const std::uint8_t* p) {
  const int bits = _mm256_movemask_pd(m.m);
  alignas(16) std::int32_t v[4] = {};
  for (int l = 0; l < 4; ++l)
    if (bits >> l & 1) v[l] = p[l] != 0 ? -1 : 0;
  return mask_of(_mm_load_si128(reinterpret_cast<const __m128i*>(v)));
}
// 1 where `value`, 0 elsewhere, in the lanes of m.
GW_LANE_INLINE void store_flags(Mask m, std::uint8_t* p, Mask value) {
  const int bits = _mm256_movemask_pd(m.m), set = _mm256_movemask_pd(value.m);
  for (int l = 0; l < 4; ++l)
    if (bits >> l & 1) p[l] = static_cast<std::uint8_t>(set >> l & 1);
}
GW_LANE_INLINE void spill(Lane a, double* out) {
  _mm256_store_pd(out, a.v);
}

// What every vector kit says in the same words (min, max, gather3, spill of a V3, prefetch).
#include "dem/simd/kit_common.hpp"

// 4 × 4 transpose in registers (its own inverse): rows of lanes ↔ one register per field.
GW_LANE_INLINE void transpose4(__m256d (&r)[4]) {
  const __m256d t0 = _mm256_unpacklo_pd(r[0], r[1]), t1 = _mm256_unpackhi_pd(r[0], r[1]);
  const __m256d t2 = _mm256_unpacklo_pd(r[2], r[3]), t3 = _mm256_unpackhi_pd(r[2], r[3]);
  r[0] = _mm256_permute2f128_pd(t0, t2, 0x20);
  r[1] = _mm256_permute2f128_pd(t1, t3, 0x20);
  r[2] = _mm256_permute2f128_pd(t0, t2, 0x31);
  r[3] = _mm256_permute2f128_pd(t1, t3, 0x31);
}

// Three-double records of lanes 0 .. count − 1 (p: 3 count doubles, record l of lane l).
struct RecordLayout {};
GW_LANE_INLINE RecordLayout record_layout() {
  return {};
}
struct Records3 {
  int count;
};
GW_LANE_INLINE Records3 records3(RecordLayout, int count) {
  return {count};
}
GW_LANE_INLINE V3 load_records3(const Records3& r, const double* p) {
  alignas(32) double c[3][4] = {};
  for (int l = 0; l < r.count; ++l)
    for (int k = 0; k < 3; ++k) c[k][l] = p[3 * l + k];
  return {{_mm256_load_pd(c[0])}, {_mm256_load_pd(c[1])}, {_mm256_load_pd(c[2])}};
}
GW_LANE_INLINE void store_records3(const Records3& r, double* p, const V3& a) {
  alignas(32) double c[3][4];
  spill(a, c);
  for (int l = 0; l < r.count; ++l)
    for (int k = 0; k < 3; ++k) p[3 * l + k] = c[k][l];
}

// Slot kb + l's force and torque on j, for the lanes l of m, as one 6-double record at its
// incoming position (PairSlotArrays::load_j).
GW_LANE_INLINE void store_load_j(const PairSlotArrays& a, int kb, int count, Mask m,
                                 const V3& force, const V3& torque) {
  __m256d low[4] = {force.x.v, force.y.v, force.z.v, torque.x.v};
  __m256d high[4] = {torque.y.v, torque.z.v, _mm256_setzero_pd(), _mm256_setzero_pd()};
  transpose4(low);
  transpose4(high);
  const int bits = _mm256_movemask_pd(m.m);
  for (int l = 0; l < count; ++l) {
    if (!(bits >> l & 1)) continue;
    double* const load = a.load_j + 6 * static_cast<std::ptrdiff_t>(a.incoming_position[kb + l]);
    _mm256_storeu_pd(load, low[l]);
    _mm_storeu_pd(load + 4, _mm256_castpd256_pd128(high[l]));
  }
}

// The first eight doubles of each lane's record (stride doubles apart from base, record l of lane
// l) as eight registers, one per field; lanes outside m read nothing (0). And back, for the
// lanes of m.
GW_LANE_INLINE void load_fields8(Mask m, const double* base, int stride, Lane (&field)[8]) {
  const int bits = _mm256_movemask_pd(m.m);
  __m256d rows[8];
  for (int half = 0; half < 2; ++half) {
    for (int l = 0; l < 4; ++l)
      rows[4 * half + l] =
          bits >> l & 1 ? _mm256_loadu_pd(base + stride * l + 4 * half) : _mm256_setzero_pd();
  }
  for (int half = 0; half < 2; ++half) {
    __m256d r[4] = {rows[4 * half], rows[4 * half + 1], rows[4 * half + 2], rows[4 * half + 3]};
    transpose4(r);
    for (int f = 0; f < 4; ++f) field[4 * half + f] = {r[f]};
  }
}
GW_LANE_INLINE void store_fields8(Mask m, double* base, int stride, const Lane (&field)[8]) {
  const int bits = _mm256_movemask_pd(m.m);
  for (int half = 0; half < 2; ++half) {
    __m256d r[4] = {field[4 * half].v, field[4 * half + 1].v, field[4 * half + 2].v,
                    field[4 * half + 3].v};
    transpose4(r);
    for (int l = 0; l < 4; ++l)
      if (bits >> l & 1) _mm256_storeu_pd(base + stride * l + 4 * half, r[l]);
  }
}
// The low byte of the 64-bit word at `word` (stride doubles apart) per lane, compared with
// `code`: the lanes of m whose word holds it.
GW_LANE_INLINE Mask word_byte_is(Mask m, const double* word, int stride, unsigned code) {
  const int bits = _mm256_movemask_pd(m.m);
  alignas(16) std::int32_t v[4] = {};
  for (int l = 0; l < 4; ++l) {
    if (!(bits >> l & 1)) continue;
    std::uint64_t w;
    __builtin_memcpy(&w, word + stride * l, sizeof w);
    v[l] = (w & 0xFF) == code ? -1 : 0;
  }
  return mask_of(_mm_load_si128(reinterpret_cast<const __m128i*>(v)));
}
// Zero the 64-bit word at `word` (stride doubles apart) of the lanes of m.
GW_LANE_INLINE void clear_words(Mask m, double* word, int stride) {
  const int bits = _mm256_movemask_pd(m.m);
  for (int l = 0; l < 4; ++l)
    if (bits >> l & 1) word[stride * l] = 0.0;
}

}  // namespace grainwave::dem::lanes::avx2
