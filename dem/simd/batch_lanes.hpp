#pragma once
// AVX-512 register helpers of the particle kernel (dem/simd/batch_particle_step.cpp) and of the
// AVX-512 lane kit's memory moves (dem/simd/kit_avx512.hpp), eight doubles per register. Include
// only after `#pragma GCC target("avx512f,avx512dq,avx512vl,avx512bw")`, and only in those files:
// every function here is inline and compiled for that target, so no baseline code may share them.
#include <immintrin.h>

#include <cstdint>

#include "dem/simd/batch_kernels.hpp"

#define GW_AVX512_INLINE __attribute__((always_inline)) inline

namespace grainwave::dem::batch {

using D8 = __m512d;

struct V3 {
  D8 x, y, z;
};

GW_AVX512_INLINE D8 add(D8 a, D8 b) {
  return _mm512_add_pd(a, b);
}
GW_AVX512_INLINE D8 sub(D8 a, D8 b) {
  return _mm512_sub_pd(a, b);
}
GW_AVX512_INLINE D8 mul(D8 a, D8 b) {
  return _mm512_mul_pd(a, b);
}
GW_AVX512_INLINE D8 splat(double a) {
  return _mm512_set1_pd(a);
}
GW_AVX512_INLINE V3 add(const V3& a, const V3& b) {
  return {add(a.x, b.x), add(a.y, b.y), add(a.z, b.z)};
}
GW_AVX512_INLINE V3 sub(const V3& a, const V3& b) {
  return {sub(a.x, b.x), sub(a.y, b.y), sub(a.z, b.z)};
}
GW_AVX512_INLINE V3 scale(D8 s, const V3& a) {
  return {mul(s, a.x), mul(s, a.y), mul(s, a.z)};
}
// (a_x b_x + a_y b_y) + a_z b_z, the scalar code's order
GW_AVX512_INLINE D8 dot(const V3& a, const V3& b) {
  return add(add(mul(a.x, b.x), mul(a.y, b.y)), mul(a.z, b.z));
}
GW_AVX512_INLINE V3 select(__mmask8 m, const V3& yes, const V3& no) {
  return {_mm512_mask_blend_pd(m, no.x, yes.x), _mm512_mask_blend_pd(m, no.y, yes.y),
          _mm512_mask_blend_pd(m, no.z, yes.z)};
}
// Element `idx` (3 doubles each) of a Vec3 array, per lane; lanes outside m read nothing (0).
GW_AVX512_INLINE V3 gather3(__mmask8 m, __m256i idx3, const double* base) {
  const D8 z = _mm512_setzero_pd();
  return {_mm512_mask_i32gather_pd(z, m, idx3, base, 8),
          _mm512_mask_i32gather_pd(z, m, idx3, base + 1, 8),
          _mm512_mask_i32gather_pd(z, m, idx3, base + 2, 8)};
}
// Eight consecutive 3-double elements (24 doubles from base) to and from three lane registers,
// by permutes and contiguous (masked) moves instead of stride-3 gathers and scatters. Element e
// of the run is component e % 3 of lane e / 3; register b holds elements 8b .. 8b + 7.
struct Interleave {
  __m512i xy[3];       // for block b: lane index into (x, y) as permutex2var reads them (y: +8)
  __m512i z[3];        // for block b: lane index into z
  __mmask8 z_at[3];    // for block b: the positions that hold z
  __m512i from_lo[3];  // for component c: its 8 lanes in (block 0, block 1) (block 1: +8)
  __m512i from_hi[3];  // for component c: its lane in block 2
  __mmask8 in_hi[3];   // for component c: the lanes that come from block 2
};
inline Interleave make_interleave() {
  alignas(64) long long xy[3][8] = {}, z[3][8] = {}, lo[3][8] = {}, hi[3][8] = {};
  unsigned z_at[3] = {}, in_hi[3] = {};
  for (int e = 0; e < 24; ++e) {
    const int block = e / 8, pos = e % 8, lane = e / 3, comp = e % 3;
    if (comp == 2) {
      z[block][pos] = lane;
      z_at[block] |= 1u << pos;
    } else {
      xy[block][pos] = lane + 8 * comp;
    }
    if (block == 2) {
      hi[comp][lane] = pos;
      in_hi[comp] |= 1u << lane;
    } else {
      lo[comp][lane] = pos + 8 * block;
    }
  }
  Interleave t;
  for (int b = 0; b < 3; ++b) {
    t.xy[b] = _mm512_load_si512(xy[b]);
    t.z[b] = _mm512_load_si512(z[b]);
    t.z_at[b] = static_cast<__mmask8>(z_at[b]);
    t.from_lo[b] = _mm512_load_si512(lo[b]);
    t.from_hi[b] = _mm512_load_si512(hi[b]);
    t.in_hi[b] = static_cast<__mmask8>(in_hi[b]);
  }
  return t;
}
// The kernels' one table (built on first use).
inline const Interleave& interleave_table() {
  static const Interleave table = make_interleave();
  return table;
}

// The masks of the three registers for the first `count` elements (3 count doubles).
struct RunMask {
  __mmask8 block[3];
};
GW_AVX512_INLINE RunMask run_mask(int count) {
  const unsigned bits = (1u << (3 * count)) - 1u;  // count <= 8: at most 24 bits
  return {{static_cast<__mmask8>(bits), static_cast<__mmask8>(bits >> 8),
           static_cast<__mmask8>(bits >> 16)}};
}
GW_AVX512_INLINE V3 load3(const Interleave& t, const RunMask& m, const double* base) {
  const D8 b0 = _mm512_maskz_loadu_pd(m.block[0], base);
  const D8 b1 = _mm512_maskz_loadu_pd(m.block[1], base + 8);
  const D8 b2 = _mm512_maskz_loadu_pd(m.block[2], base + 16);
  D8 c[3];
  for (int k = 0; k < 3; ++k)
    c[k] = _mm512_mask_permutexvar_pd(_mm512_permutex2var_pd(b0, t.from_lo[k], b1), t.in_hi[k],
                                      t.from_hi[k], b2);
  return {c[0], c[1], c[2]};
}
GW_AVX512_INLINE void store3(const Interleave& t, const RunMask& m, double* base, const V3& a) {
  for (int b = 0; b < 3; ++b) {
    const D8 block = _mm512_mask_permutexvar_pd(_mm512_permutex2var_pd(a.x, t.xy[b], a.y),
                                                t.z_at[b], t.z[b], a.z);
    _mm512_mask_storeu_pd(base + 8 * b, m.block[b], block);
  }
}

// 8 × 8 transpose in registers (its own inverse): rows of slots ↔ one register per field.
GW_AVX512_INLINE void transpose8(D8 (&r)[8]) {
  const __m512i pair_lo = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13);
  const __m512i pair_hi = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
  const __m512i half_lo = _mm512_setr_epi64(0, 1, 2, 3, 8, 9, 10, 11);
  const __m512i half_hi = _mm512_setr_epi64(4, 5, 6, 7, 12, 13, 14, 15);
  D8 t[8], q[8];
  for (int k = 0; k < 4; ++k) {
    t[2 * k] = _mm512_unpacklo_pd(r[2 * k], r[2 * k + 1]);
    t[2 * k + 1] = _mm512_unpackhi_pd(r[2 * k], r[2 * k + 1]);
  }
  for (int k = 0; k < 2; ++k) {  // rows 4k .. 4k + 3
    q[4 * k] = _mm512_permutex2var_pd(t[4 * k], pair_lo, t[4 * k + 2]);
    q[4 * k + 2] = _mm512_permutex2var_pd(t[4 * k], pair_hi, t[4 * k + 2]);
    q[4 * k + 1] = _mm512_permutex2var_pd(t[4 * k + 1], pair_lo, t[4 * k + 3]);
    q[4 * k + 3] = _mm512_permutex2var_pd(t[4 * k + 1], pair_hi, t[4 * k + 3]);
  }
  for (int c = 0; c < 4; ++c) {
    r[c] = _mm512_permutex2var_pd(q[c], half_lo, q[c + 4]);
    r[c + 4] = _mm512_permutex2var_pd(q[c], half_hi, q[c + 4]);
  }
}

// The force and torque on j of the lanes in m (of the slots kb ..), each as one 6-double record
// at its slot's incoming position (PairSlotArrays::load_j).
GW_AVX512_INLINE void store_load_j(const PairSlotArrays& a, int kb, int count, __mmask8 m,
                                   const V3& force, const V3& torque) {
  const D8 zero = _mm512_setzero_pd();
  D8 rows[8] = {force.x, force.y, force.z, torque.x, torque.y, torque.z, zero, zero};
  transpose8(rows);
  for (int l = 0; l < count; ++l)
    if (m >> l & 1)
      _mm512_mask_storeu_pd(a.load_j + 6 * static_cast<std::ptrdiff_t>(a.incoming_position[kb + l]),
                            0x3F, rows[l]);
}

}  // namespace grainwave::dem::batch
