// Hertz–Mindlin pair contacts eight at a time (see dem/hertz_mindlin_batch.hpp).
#include "dem/hertz_mindlin_batch.hpp"

#include <immintrin.h>

#include "dem/simulation.hpp"

namespace grainwave::dem {

// Baseline code: it decides whether the rest may run.
bool hertz_mindlin_batch_supported() {
  static const bool supported = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
           __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw");
  }();
  return supported;
}

}  // namespace grainwave::dem

// Everything below is AVX-512 code whatever the build's -march. Only functions defined here get
// the target (no header is included below), and the only one with external linkage is the kernel.
#pragma GCC push_options
#pragma GCC target("avx512f,avx512dq,avx512vl,avx512bw")
// The kernel's helpers pass registers by value between inline functions of this file only.
#pragma GCC diagnostic ignored "-Wpsabi"
// GCC 12 warns that the `_mm512_undefined_pd()` inside its own AVX-512 intrinsics "may be used
// uninitialized" (a false positive of the headers, not of this code).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace grainwave::dem {

#define GW_AVX512_INLINE __attribute__((always_inline)) inline

namespace {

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
Interleave make_interleave() {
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

}  // namespace

template <bool kEnergy, bool kStiffness>
void hertz_mindlin_pair_batch(const HertzMindlinPairArrays& a, int first, int last,
                              ChunkSums& sums) {
  const std::int32_t* ps = a.pair_start;
  for (int i = first; i < last; ++i)
    for (int c = 0; c < 3; ++c) a.force[3 * i + c] = a.torque[3 * i + c] = 0.0;
  const int k_end = ps[last];
  const D8 zero = _mm512_setzero_pd();
  const D8 one = splat(1.0);
  const D8 half = splat(0.5);
  const D8 dt = splat(a.dt);
  const D8 two_e_star = splat(2.0 * a.e_star);
  const D8 eight_g_star = splat(8.0 * a.g_star);
  const D8 two_thirds = splat(2.0 / 3.0);
  const D8 friction = splat(a.friction);
  const D8 damping = splat(a.damping);
  const D8 shear_ratio = splat(a.shear_damping_ratio);
  const bool damped = a.damping > 0.0;
  const __m256i three = _mm256_set1_epi32(3);
  static const Interleave interleave = make_interleave();
  const Interleave t = interleave;
  for (int kb = ps[first]; kb < k_end; kb += 8) {
    const int count = k_end - kb < 8 ? k_end - kb : 8;
    const __mmask8 lanes = static_cast<__mmask8>(count == 8 ? 0xFF : (1u << count) - 1u);
    const RunMask run = run_mask(count);
    const std::int32_t* const owner = a.pair_owner + kb;
    const __m256i vi = _mm256_maskz_loadu_epi32(lanes, owner);
    const __m256i vj = _mm256_maskz_loadu_epi32(lanes, a.pair_j + kb);
    const __m256i i3 = _mm256_mullo_epi32(vi, three);
    const __m256i j3 = _mm256_mullo_epi32(vj, three);
    double* const fj_out = a.force_j + 3 * kb;
    double* const tj_out = a.torque_j + 3 * kb;
    double* const hist = a.shear_force + 3 * kb;

    const V3 xi = gather3(lanes, i3, a.position);
    const V3 xj = gather3(lanes, j3, a.position);
    const V3 d = sub(xj, xi);
    const D8 dist2 = dot(d, d);
    const D8 ri = gather1(lanes, vi, a.radius);
    const D8 rj = gather1(lanes, vj, a.radius);
    const D8 rsum = add(ri, rj);
    const __m128i active_bytes = _mm_maskz_loadu_epi8(lanes, a.pair_active + kb);
    const __mmask8 was_active =
        static_cast<__mmask8>(_mm_test_epi8_mask(active_bytes, active_bytes) & lanes);
    const __mmask8 touching = _mm512_mask_cmp_pd_mask(lanes, dist2, mul(rsum, rsum), _CMP_LT_OQ);
    const __mmask8 candidate = was_active | touching;

    __mmask8 contact = 0;
    V3 force = {zero, zero, zero}, torque_j = force, torque_i = force, h_new = force;
    D8 u = zero, kn = zero, kt = zero;
    D8 elastic = zero, friction_work = zero, viscous_work = zero;
    if (candidate) {
      const D8 inv_dist = rsqrt(dist2);
      const D8 dist = mul(dist2, inv_dist);
      const V3 n = scale(inv_dist, d);
      u = sub(rsum, dist);
      // A pair in range with u <= 0 ends (no history kept): HertzMindlinLaw::persists is false.
      contact = _mm512_mask_cmp_pd_mask(candidate, u, zero, _CMP_GT_OQ);
      const D8 li = sub(ri, mul(half, u));
      const D8 lj = sub(rj, mul(half, u));
      const V3 vi3 = gather3(contact, i3, a.velocity);
      const V3 vj3 = gather3(contact, j3, a.velocity);
      const V3 wi = gather3(contact, i3, a.spin);
      const V3 wj = gather3(contact, j3, a.spin);
      // Velocity of j's contact point relative to i's.
      const V3 vrel = sub(sub(vj3, vi3), cross(add(scale(lj, wj), scale(li, wi)), n));
      const D8 vn = dot(vrel, n);
      const V3 vt = sub(vrel, scale(vn, n));
      const D8 twist = mul(mul(mul(half, dot(add(wi, wj), d)), inv_dist), dt);

      // Stored shear force (zero for a new contact), rotated with the contact frame.
      const __mmask8 kept = contact & was_active;
      V3 h = zero_unless(kept, load3(t, run, hist));
      {
        const D8 mag2 = dot(h, h);
        const __mmask8 loaded = _mm512_cmp_pd_mask(mag2, zero, _CMP_NEQ_UQ);
        const D8 inv_mag2 = _mm512_maskz_mov_pd(loaded, rcp(mag2));  // 0 for a zero force
        const D8 f_n = mul(dot(h, d), inv_dist);
        V3 g = sub(h, scale(f_n, n));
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
        h = scale(s, g);
      }

      // HertzMindlinLaw::compute
      const D8 r_star = mul(mul(ri, rj), rcp(rsum));
      const D8 ru = mul(r_star, u);
      const D8 contact_radius = mul(ru, rsqrt(ru));
      kn = mul(two_e_star, contact_radius);
      kt = mul(eight_g_star, contact_radius);
      D8 gamma_n = zero, gamma_t = zero;
      if (damped) {
        const D8 inv_mi = gather1(contact, vi, a.inverse_mass);
        const D8 inv_mj = gather1(contact, vj, a.inverse_mass);
        const D8 m_eff = _mm512_maskz_mov_pd(contact, rcp(add(inv_mi, inv_mj)));
        // sqrt(k_n m*) with one root (the scalar law takes sqrt(sqrt((2 E* m*)² R* u)))
        const D8 kn_m = mul(kn, m_eff);
        gamma_n = mul(damping, mul(kn_m, rsqrt(kn_m)));
        gamma_t = mul(shear_ratio, gamma_n);
      }
      const D8 approach = _mm512_xor_pd(vn, splat(-0.0));  // −v_n, as the scalar code negates
      const D8 fn = add(mul(mul(two_thirds, kn), u), mul(gamma_n, approach));
      const V3 shear_increment = scale(dt, vt);
      V3 fs_el = sub(h, scale(kt, shear_increment));
      V3 fs = sub(fs_el, scale(gamma_t, vt));
      const D8 limit = mul(friction, _mm512_max_pd(fn, zero));
      const D8 fs_norm2 = dot(fs, fs);
      const __mmask8 slip =
          _mm512_mask_cmp_pd_mask(contact, fs_norm2, mul(limit, limit), _CMP_GT_OQ);
      if (slip) {
        const D8 inv_fs_norm = rsqrt(fs_norm2);
        if constexpr (kEnergy)
          friction_work = _mm512_maskz_mov_pd(
              slip, mul(mul(sub(mul(fs_norm2, inv_fs_norm), limit), limit), rcp(kt)));
        const D8 ratio = _mm512_maskz_mov_pd(slip, mul(limit, inv_fs_norm));
        fs = select(slip, scale(ratio, fs), fs);
        fs_el = select(slip, add(fs, scale(gamma_t, vt)), fs_el);
      }
      h_new = zero_unless(contact, fs_el);
      force = zero_unless(contact, add(scale(fn, n), fs));
      const V3 nxf = cross(n, force);
      torque_j = sub({zero, zero, zero}, scale(lj, nxf));
      torque_i = add(scale(li, nxf), {zero, zero, zero});
      if constexpr (kEnergy) {
        // HertzMindlinLaw::elastic_energy, and the dashpot work of compute()
        const D8 kt_safe = _mm512_mask_blend_pd(contact, one, kt);
        elastic = add(mul(mul(mul(splat(8.0 / 15.0 * a.e_star), contact_radius), u), u),
                      mul(mul(half, dot(h_new, h_new)), rcp(kt_safe)));
        viscous_work =
            mul(add(mul(mul(gamma_n, approach), approach), mul(gamma_t, dot(vt, vt))), dt);
      }
    }
    store3(t, run, fj_out, force);
    store3(t, run, tj_out, torque_j);
    store3(t, run, hist, h_new);
    _mm512_mask_storeu_pd(a.pair_overlap + kb, lanes, _mm512_maskz_mov_pd(contact, u));
    _mm_mask_storeu_epi8(a.pair_active + kb, lanes, _mm_maskz_mov_epi8(contact, _mm_set1_epi8(1)));
    if constexpr (kStiffness) {
      _mm512_mask_storeu_pd(a.kn + kb, lanes, _mm512_maskz_mov_pd(contact, kn));
      _mm512_mask_storeu_pd(a.kt + kb, lanes, _mm512_maskz_mov_pd(contact, kt));
      _mm512_mask_storeu_pd(a.kb + kb, lanes, zero);
    }
    if (!contact) continue;
    // i-side resultants in slot order, as the scalar pass sums them.
    alignas(64) double f[3][8], t[3][8];
    _mm512_store_pd(f[0], force.x);
    _mm512_store_pd(f[1], force.y);
    _mm512_store_pd(f[2], force.z);
    _mm512_store_pd(t[0], torque_i.x);
    _mm512_store_pd(t[1], torque_i.y);
    _mm512_store_pd(t[2], torque_i.z);
    alignas(64) double e[3][8];
    if constexpr (kEnergy) {
      _mm512_store_pd(e[0], elastic);
      _mm512_store_pd(e[1], friction_work);
      _mm512_store_pd(e[2], viscous_work);
    }
    for (int l = 0; l < count; ++l) {
      if (!(contact >> l & 1)) continue;
      double* fo = a.force + 3 * owner[l];
      double* to = a.torque + 3 * owner[l];
      for (int c = 0; c < 3; ++c) {
        fo[c] -= f[c][l];
        to[c] -= t[c][l];
      }
      if constexpr (kEnergy) {
        sums.elastic += e[0][l];
        sums.friction += e[1][l];
        sums.viscous += e[2][l];
      }
    }
  }
}

template void hertz_mindlin_pair_batch<true, true>(const HertzMindlinPairArrays&, int, int,
                                                   ChunkSums&);
template void hertz_mindlin_pair_batch<true, false>(const HertzMindlinPairArrays&, int, int,
                                                    ChunkSums&);
template void hertz_mindlin_pair_batch<false, true>(const HertzMindlinPairArrays&, int, int,
                                                    ChunkSums&);
template void hertz_mindlin_pair_batch<false, false>(const HertzMindlinPairArrays&, int, int,
                                                     ChunkSums&);

}  // namespace grainwave::dem

#pragma GCC pop_options
