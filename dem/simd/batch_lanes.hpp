#pragma once
// AVX-512 lane helpers of the batch kernels (dem/simd/batch_*.cpp), eight doubles per register.
// Include only after `#pragma GCC target("avx512f,avx512dq,avx512vl,avx512bw")`, and only in those
// files: every function here is inline and compiled for that target, so no baseline code may share
// them.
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
// The same sum with every product and sum rounded on its own (embedded-rounding forms, which the
// compiler never fuses into an FMA): bitwise Eigen's squaredNorm() of the portable build, so
// |d| = sqrt of it is the scalar pass's and bond()'s, and a contact bonded at u_n,p = u_n starts
// at exactly zero force.
GW_AVX512_INLINE D8 dot_unfused(const V3& a, const V3& b) {
  constexpr int kNearest = _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC;
  const D8 xx = _mm512_mul_round_pd(a.x, b.x, kNearest);
  const D8 yy = _mm512_mul_round_pd(a.y, b.y, kNearest);
  const D8 zz = _mm512_mul_round_pd(a.z, b.z, kNearest);
  return _mm512_add_round_pd(_mm512_add_round_pd(xx, yy, kNearest), zz, kNearest);
}
GW_AVX512_INLINE V3 cross(const V3& a, const V3& b) {
  return {sub(mul(a.y, b.z), mul(a.z, b.y)), sub(mul(a.z, b.x), mul(a.x, b.z)),
          sub(mul(a.x, b.y), mul(a.y, b.x))};
}
GW_AVX512_INLINE V3 select(__mmask8 m, const V3& yes, const V3& no) {
  return {_mm512_mask_blend_pd(m, no.x, yes.x), _mm512_mask_blend_pd(m, no.y, yes.y),
          _mm512_mask_blend_pd(m, no.z, yes.z)};
}
GW_AVX512_INLINE V3 zero_unless(__mmask8 m, const V3& a) {
  const D8 z = _mm512_setzero_pd();
  return {_mm512_mask_blend_pd(m, z, a.x), _mm512_mask_blend_pd(m, z, a.y),
          _mm512_mask_blend_pd(m, z, a.z)};
}
// Element `idx` (3 doubles each) of a Vec3 array, per lane; lanes outside m read nothing (0).
GW_AVX512_INLINE V3 gather3(__mmask8 m, __m256i idx3, const double* base) {
  const D8 z = _mm512_setzero_pd();
  return {_mm512_mask_i32gather_pd(z, m, idx3, base, 8),
          _mm512_mask_i32gather_pd(z, m, idx3, base + 1, 8),
          _mm512_mask_i32gather_pd(z, m, idx3, base + 2, 8)};
}
GW_AVX512_INLINE D8 gather1(__mmask8 m, __m256i idx, const double* base) {
  return _mm512_mask_i32gather_pd(_mm512_setzero_pd(), m, idx, base, 8);
}
// 1/sqrt(x) and 1/x to about an ulp: the 14-bit estimates and two Newton steps (14 → 28 → 56
// bits). The divider would take ~16–24 cycles per 8-lane division or root, and each contact needs
// six of them.
GW_AVX512_INLINE D8 rsqrt(D8 x) {
  const D8 half_x = mul(splat(0.5), x);
  D8 y = _mm512_rsqrt14_pd(x);
  for (int step = 0; step < 2; ++step) y = mul(y, _mm512_fnmadd_pd(mul(half_x, y), y, splat(1.5)));
  return y;
}
GW_AVX512_INLINE D8 rcp(D8 x) {
  D8 y = _mm512_rcp14_pd(x);
  for (int step = 0; step < 2; ++step) y = mul(y, _mm512_fnmadd_pd(x, y, splat(2.0)));
  return y;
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

// Subtracts lane l's force and torque (spilled rows) from its particle's i-side sums, in memory.
// The kernels take every lane up to the batch's count this way, in slot order, without a test:
// a lane not in contact holds +0, which subtracts exactly (x − (+0) = x for every x, −0
// included). A branch on the lane's contact, or on whether the particle changed (to keep its sums
// in registers meanwhile), is mispredicted often enough to cost 7–9 % of a Hertz–Mindlin step
// each (bench/NOTES.md, third session); the store-to-load forwarding between a particle's
// consecutive slots costs less.
GW_AVX512_INLINE void subtract_lane(double* force, double* torque, int particle,
                                    const double (&f)[3][8], const double (&t)[3][8], int l) {
  double* const fo = force + 3 * particle;
  double* const to = torque + 3 * particle;
  for (int c = 0; c < 3; ++c) {
    fo[c] -= f[c][l];
    to[c] -= t[c][l];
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

// What every pair kernel reads first of the slots kb .. kb + count − 1 of a chunk: the two
// bodies, their positions and radii, |d|² (unfused, as the scalar pass) and whether a slot was in
// contact or now touches.
struct SlotBatch {
  int count;
  __mmask8 lanes;
  const std::int32_t* owner;  // particle i of each lane
  __m256i vi, vj, i3, j3;     // i, j and their Vec3 offsets (3 i, 3 j)
  V3 d;                       // x_j − x_i
  D8 dist2, ri, rj, rsum;
  __mmask8 was_active, touching;
};
GW_AVX512_INLINE SlotBatch load_slot_batch(const PairSlotArrays& a, int kb, int k_end) {
  SlotBatch b;
  b.count = k_end - kb < 8 ? k_end - kb : 8;
  b.lanes = static_cast<__mmask8>(b.count == 8 ? 0xFF : (1u << b.count) - 1u);
  b.owner = a.pair_owner + kb;
  const __m256i three = _mm256_set1_epi32(3);
  b.vi = _mm256_maskz_loadu_epi32(b.lanes, b.owner);
  b.vj = _mm256_maskz_loadu_epi32(b.lanes, a.pair_j + kb);
  b.i3 = _mm256_mullo_epi32(b.vi, three);
  b.j3 = _mm256_mullo_epi32(b.vj, three);
  b.d = sub(gather3(b.lanes, b.j3, a.position), gather3(b.lanes, b.i3, a.position));
  b.dist2 = dot_unfused(b.d, b.d);
  b.ri = gather1(b.lanes, b.vi, a.radius);
  b.rj = gather1(b.lanes, b.vj, a.radius);
  b.rsum = add(b.ri, b.rj);
  const __m128i active_bytes = _mm_maskz_loadu_epi8(b.lanes, a.pair_active + kb);
  b.was_active = static_cast<__mmask8>(_mm_test_epi8_mask(active_bytes, active_bytes) & b.lanes);
  b.touching = _mm512_mask_cmp_pd_mask(b.lanes, b.dist2, mul(b.rsum, b.rsum), _CMP_LT_OQ);
  return b;
}

// How far ahead the pair kernels prefetch their slot streams (active flags, overlaps, histories,
// partners, owners). At 50 000 spheres the hardware prefetchers did not keep up with them: the
// load of the active flags alone held 6 % of the Hertz–Mindlin kernel's samples, 4.4 ns a
// particle-step against 0.2 at 4 500. Interleaved: Hertz–Mindlin 50 000 1.05–1.09× (five sets;
// 128 and 256 alike, 512 less), 4 500 within ±2 %; Li–Fjær bonded 50 000 1.7×, 4 500 1.055×.
inline constexpr int kSlotsAhead = 256;

// The i-side sums of particles [first, last) start at zero.
GW_AVX512_INLINE void zero_particle_sums(const PairSlotArrays& a, int first, int last) {
  for (int i = first; i < last; ++i)
    for (int c = 0; c < 3; ++c) a.force[3 * i + c] = a.torque[3 * i + c] = 0.0;
}

// Three registers to three rows of eight doubles, for the kernels' slot-order scalar loops.
GW_AVX512_INLINE void spill(D8 x, D8 y, D8 z, double (&out)[3][8]) {
  _mm512_store_pd(out[0], x);
  _mm512_store_pd(out[1], y);
  _mm512_store_pd(out[2], z);
}
GW_AVX512_INLINE void spill(const V3& v, double (&out)[3][8]) {
  spill(v.x, v.y, v.z, out);
}

// rotate_with_contact (dem/engine/simulation_kernels.hpp) per lane: the stored vector f projected
// onto the new contact plane (n = d / |d|, inv_dist = 1/|d|), turned by `twist` about n, rescaled
// to its old magnitude (one Newton step of the root where the plane turned by < ~1e-4 rad, the root
// itself beyond). Zero vectors stay zero.
GW_AVX512_INLINE V3 rotate_with_contact(const V3& f, const V3& n, const V3& d, D8 inv_dist,
                                        D8 twist) {
  const D8 zero = _mm512_setzero_pd(), one = splat(1.0), half = splat(0.5);
  const D8 mag2 = dot(f, f);
  const __mmask8 loaded = _mm512_cmp_pd_mask(mag2, zero, _CMP_NEQ_UQ);
  const D8 inv_mag2 = _mm512_maskz_mov_pd(loaded, rcp(mag2));  // 0 for a zero vector
  const D8 f_n = mul(dot(f, d), inv_dist);
  V3 g = sub(f, scale(f_n, n));
  g = add(g, scale(twist, cross(n, g)));
  const D8 q = mul(sub(one, mul(mul(f_n, f_n), inv_mag2)), add(one, mul(twist, twist)));
  D8 s = sub(splat(1.5), mul(half, q));
  const D8 q_off = _mm512_abs_pd(sub(q, one));
  const __mmask8 far =
      static_cast<__mmask8>(loaded & _mm512_cmp_pd_mask(q_off, splat(1e-8), _CMP_NLT_UQ));
  if (far) [[unlikely]] {
    const D8 g2 = dot(g, g);
    const __mmask8 vanished =
        static_cast<__mmask8>(far & ~_mm512_cmp_pd_mask(g2, zero, _CMP_GT_OQ));
    s = _mm512_mask_mov_pd(s, far, rsqrt(mul(g2, inv_mag2)));
    s = _mm512_mask_blend_pd(vanished, s, zero);
  }
  return scale(s, g);
}

}  // namespace grainwave::dem::batch
