#pragma once
// The AVX-512 lane kit (dem/contact/lanes.hpp): eight doubles per lane register, a bit per lane
// per mask. Include only inside the `#pragma GCC target("avx512f,avx512dq,avx512vl,avx512bw")`
// region of a kernels' file (dem/simd/pass_avx512.cpp): every function here is compiled for that
// target and belongs to this kit's namespace.
#include <immintrin.h>

#include <cstddef>
#include <cstdint>

#include "dem/simd/batch_kernels.hpp"
#include "dem/simd/batch_lanes.hpp"

#define GW_LANE_INLINE __attribute__((always_inline)) inline

namespace grainwave::dem::lanes::avx512 {

inline constexpr int kWidth = 8;

struct Lane {
  __m512d v;
};
struct Mask {
  __mmask8 m;
};
using Index = __m256i;  // eight int32

GW_LANE_INLINE Lane splat(double a) {
  return {_mm512_set1_pd(a)};
}
GW_LANE_INLINE Lane operator+(Lane a, Lane b) {
  return {_mm512_add_pd(a.v, b.v)};
}
GW_LANE_INLINE Lane operator-(Lane a, Lane b) {
  return {_mm512_sub_pd(a.v, b.v)};
}
GW_LANE_INLINE Lane operator*(Lane a, Lane b) {
  return {_mm512_mul_pd(a.v, b.v)};
}
GW_LANE_INLINE Lane operator/(Lane a, Lane b) {
  return {_mm512_div_pd(a.v, b.v)};
}
GW_LANE_INLINE Lane operator-(Lane a) {
  return {_mm512_xor_pd(a.v, _mm512_set1_pd(-0.0))};
}
GW_LANE_INLINE Lane sqrt(Lane a) {
  return {_mm512_sqrt_pd(a.v)};
}
GW_LANE_INLINE Lane abs(Lane a) {
  return {_mm512_abs_pd(a.v)};
}
GW_LANE_INLINE Mask operator<(Lane a, Lane b) {
  return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_LT_OQ)};
}
GW_LANE_INLINE Mask operator<=(Lane a, Lane b) {
  return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_LE_OQ)};
}
GW_LANE_INLINE Mask operator>(Lane a, Lane b) {
  return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_GT_OQ)};
}
GW_LANE_INLINE Mask operator>=(Lane a, Lane b) {
  return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_GE_OQ)};
}
GW_LANE_INLINE Mask operator==(Lane a, Lane b) {
  return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_EQ_OQ)};
}
GW_LANE_INLINE Mask operator!=(Lane a, Lane b) {
  return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_NEQ_UQ)};
}
GW_LANE_INLINE Mask operator&(Mask a, Mask b) {
  return {static_cast<__mmask8>(a.m & b.m)};
}
GW_LANE_INLINE Mask operator|(Mask a, Mask b) {
  return {static_cast<__mmask8>(a.m | b.m)};
}
GW_LANE_INLINE Mask operator!(Mask a) {
  return {static_cast<__mmask8>(~a.m)};
}
GW_LANE_INLINE bool any(Mask m) {
  return m.m != 0;
}
GW_LANE_INLINE int bits_of(Mask m) {  // bit l: lane l
  return m.m;
}
GW_LANE_INLINE Lane select(Mask m, Lane yes, Lane no) {
  return {_mm512_mask_blend_pd(m.m, no.v, yes.v)};
}

#include "dem/contact/lane_vec3.hpp"
// (after the 3-vectors it is written in)
#include "dem/contact/contact_frame_lanes.hpp"

// --- memory, for the pass drivers (dem/simd/hertz_mindlin_pass.hpp, dem/simd/li_fjaer_pass.hpp)
// ---

GW_LANE_INLINE Mask first_lanes(int count) {
  return {static_cast<__mmask8>(count >= 8 ? 0xFF : (1u << count) - 1u)};
}
GW_LANE_INLINE Index load_index(Mask m, const std::int32_t* p) {
  return _mm256_maskz_loadu_epi32(m.m, p);
}
GW_LANE_INLINE Index load_index(Mask m, const std::uint8_t* p) {
  return _mm256_cvtepu8_epi32(_mm_maskz_loadu_epi8(m.m, p));
}
GW_LANE_INLINE Index times3(Index i) {
  return _mm256_mullo_epi32(i, _mm256_set1_epi32(3));
}
GW_LANE_INLINE Index add(Index a, Index b) {
  return _mm256_add_epi32(a, b);
}
GW_LANE_INLINE Index half_of(Index a) {
  return _mm256_srli_epi32(a, 1);
}
GW_LANE_INLINE Mask odd(Index a) {
  return {_mm256_test_epi32_mask(a, _mm256_set1_epi32(1))};
}
GW_LANE_INLINE Mask equal(Index a, int b) {
  return {_mm256_cmpeq_epi32_mask(a, _mm256_set1_epi32(b))};
}
// Element idx of an array of doubles, per lane; lanes outside m read nothing (0).
GW_LANE_INLINE Lane gather(Mask m, Index idx, const double* base) {
  return {_mm512_mask_i32gather_pd(_mm512_setzero_pd(), m.m, idx, base, 8)};
}
GW_LANE_INLINE Lane load(Mask m, const double* p) {
  return {_mm512_maskz_loadu_pd(m.m, p)};
}
GW_LANE_INLINE void store(Mask m, double* p, Lane a) {
  _mm512_mask_storeu_pd(p, m.m, a.v);
}
GW_LANE_INLINE Mask load_flags(Mask m, const std::uint8_t* p) {
  const __m128i bytes = _mm_maskz_loadu_epi8(m.m, p);
  return {static_cast<__mmask8>(_mm_test_epi8_mask(bytes, bytes) & m.m)};
}
// 1 where `value`, 0 elsewhere, in the lanes of m.
GW_LANE_INLINE void store_flags(Mask m, std::uint8_t* p, Mask value) {
  _mm_mask_storeu_epi8(p, m.m, _mm_maskz_mov_epi8(value.m, _mm_set1_epi8(1)));
}
GW_LANE_INLINE void spill(Lane a, double* out) {
  _mm512_store_pd(out, a.v);
}

// What every vector kit says in the same words (min, max, gather3, spill of a V3, prefetch).
#include "dem/simd/kit_common.hpp"

// Three-double records of lanes 0 .. count − 1 (p: 3 count doubles, record l of lane l) to and
// from three registers, by permutes and contiguous masked moves instead of stride-3 gathers and
// scatters (dem/simd/batch_lanes.hpp: Interleave).
using RecordLayout = batch::Interleave;
// The permutes' table, a copy a pass keeps in registers.
GW_LANE_INLINE RecordLayout record_layout() {
  return batch::interleave_table();
}
struct Records3 {
  const batch::Interleave& table;
  batch::RunMask run;
};
GW_LANE_INLINE Records3 records3(const RecordLayout& table, int count) {
  return {table, batch::run_mask(count)};
}
GW_LANE_INLINE V3 load_records3(const Records3& r, const double* p) {
  const batch::V3 a = batch::load3(r.table, r.run, p);
  return {{a.x}, {a.y}, {a.z}};
}
GW_LANE_INLINE void store_records3(const Records3& r, double* p, const V3& a) {
  batch::store3(r.table, r.run, p, {a.x.v, a.y.v, a.z.v});
}

// Slot kb + l's force and torque on j, for the lanes l of m, as one 6-double record at its
// incoming position (PairSlotArrays::load_j).
GW_LANE_INLINE void store_load_j(const PairSlotArrays& a, int kb, int count, Mask m,
                                 const V3& force, const V3& torque) {
  batch::store_load_j(a, kb, count, m.m, {force.x.v, force.y.v, force.z.v},
                      {torque.x.v, torque.y.v, torque.z.v});
}

// The first eight doubles of each lane's record (stride doubles apart from base, record l of lane
// l) as eight registers, one per field; lanes outside m read nothing (0). And back, for the
// lanes of m.
GW_LANE_INLINE void load_fields8(Mask m, const double* base, int stride, Lane (&field)[8]) {
  __m512d rows[8];
  for (int l = 0; l < 8; ++l)
    rows[l] =
        _mm512_maskz_loadu_pd(static_cast<__mmask8>(m.m >> l & 1 ? 0xFF : 0), base + stride * l);
  batch::transpose8(rows);
  for (int f = 0; f < 8; ++f) field[f] = {rows[f]};
}
GW_LANE_INLINE void store_fields8(Mask m, double* base, int stride, const Lane (&field)[8]) {
  __m512d rows[8];
  for (int f = 0; f < 8; ++f) rows[f] = field[f].v;
  batch::transpose8(rows);
  for (int l = 0; l < 8; ++l)
    _mm512_mask_storeu_pd(base + stride * l, static_cast<__mmask8>(m.m >> l & 1 ? 0xFF : 0),
                          rows[l]);
}
// The low byte of the 64-bit word at `word` (stride doubles apart) per lane, compared with
// `code`: the lanes of m whose word holds it.
GW_LANE_INLINE Mask word_byte_is(Mask m, const double* word, int stride, unsigned code) {
  const __m256i offsets =
      _mm256_mullo_epi32(_mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7), _mm256_set1_epi32(stride));
  const __m512i words = _mm512_mask_i32gather_epi64(_mm512_setzero_si512(), m.m, offsets, word, 8);
  const __m512i bytes = _mm512_and_si512(words, _mm512_set1_epi64(0xFF));
  return {_mm512_mask_cmpeq_epi64_mask(m.m, bytes, _mm512_set1_epi64(code))};
}
// Zero the 64-bit word at `word` (stride doubles apart) of the lanes of m.
GW_LANE_INLINE void clear_words(Mask m, double* word, int stride) {
  for (int l = 0; l < 8; ++l)
    if (m.m >> l & 1) word[stride * l] = 0.0;
}

}  // namespace grainwave::dem::lanes::avx512
