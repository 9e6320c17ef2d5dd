// The step's gather and leapfrog eight particles at a time (see dem/simd/batch_kernels.hpp).
#include <immintrin.h>

#include <algorithm>

#include "dem/engine/simulation.hpp"
#include "dem/simd/batch_kernels.hpp"

// Everything below is AVX-512 code whatever the build's -march (see
// dem/simd/pass_avx512.cpp).
#pragma GCC push_options
#pragma GCC target("avx512f,avx512dq,avx512vl,avx512bw")
#pragma GCC diagnostic ignored "-Wpsabi"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "dem/simd/batch_lanes.hpp"

namespace grainwave::dem {

using namespace batch;

namespace {

// The local damping of one vector: −α |f_k| sign(v_k) per component, sign() as the scalar loop's
// ((v > 0) − (v < 0)), and multiplied in, so a component with v_k = 0 gets −0 as there.
GW_AVX512_INLINE D8 cundall(D8 neg_alpha, D8 f, D8 v_on) {
  const D8 zero = _mm512_setzero_pd();
  const __mmask8 up = _mm512_cmp_pd_mask(v_on, zero, _CMP_GT_OQ);
  const __mmask8 down = _mm512_cmp_pd_mask(v_on, zero, _CMP_LT_OQ);
  const D8 s = _mm512_mask_blend_pd(up, _mm512_mask_blend_pd(down, zero, splat(-1.0)), splat(1.0));
  return mul(mul(neg_alpha, _mm512_abs_pd(f)), s);
}
GW_AVX512_INLINE V3 cundall(D8 neg_alpha, const V3& f, const V3& v_on) {
  return {cundall(neg_alpha, f.x, v_on.x), cundall(neg_alpha, f.y, v_on.y),
          cundall(neg_alpha, f.z, v_on.z)};
}
// Lanes where any component is NaN or ±∞.
GW_AVX512_INLINE __mmask8 non_finite(const V3& a) {
  constexpr int kNanOrInf = 0x01 | 0x08 | 0x10 | 0x80;  // QNaN, +∞, −∞, SNaN
  return static_cast<__mmask8>(_mm512_fpclass_pd_mask(a.x, kNanOrInf) |
                               _mm512_fpclass_pd_mask(a.y, kNanOrInf) |
                               _mm512_fpclass_pd_mask(a.z, kNanOrInf));
}
GW_AVX512_INLINE int first_lane(__mmask8 m) {
  return __builtin_ctz(static_cast<unsigned>(m));
}

}  // namespace

template <bool kEnergy>
void particle_step_batch(const ParticleStepArrays& a, int first, int last, ChunkMotion& sums) {
  const Interleave t = interleave_table();  // a copy the loop keeps in registers
  const double dt_s = a.dt;
  const D8 zero = _mm512_setzero_pd();
  const D8 half = splat(0.5);
  const D8 dt = splat(dt_s);
  const D8 half_dt = splat(0.5 * dt_s);
  const D8 neg_alpha = splat(-a.local_damping);
  const bool damped = a.local_damping > 0.0;
  const V3 low = {splat(a.low[0]), splat(a.low[1]), splat(a.low[2])};
  const V3 high = {splat(a.high[0]), splat(a.high[1]), splat(a.high[2])};
  D8 max_disp2 = zero;
  for (int p0 = first; p0 < last; p0 += 8) {
    const int count = std::min(8, last - p0);
    const __mmask8 lanes = static_cast<__mmask8>(count == 8 ? 0xFF : (1u << count) - 1u);
    const RunMask run = run_mask(count);
    // The gather, particle by particle in incoming order (the scalar loop's sums), into lanes.
    alignas(64) double g[6][8];
    for (int c = 0; c < 6; ++c)  // lanes past the last particle (the chunk's tail) read as 0
      for (int l = count; l < 8; ++l) g[c][l] = 0.0;
    bool grouped = false;
    for (int l = 0; l < count; ++l) {
      const int p = p0 + l;
      double s[6];
      for (int c = 0; c < 3; ++c) {
        s[c] = a.force[3 * p + c];
        s[3 + c] = a.torque[3 * p + c];
      }
      for (int q = a.incoming_start[p]; q < a.incoming_start[p + 1]; ++q) {
        const double* load = a.load_j + 6 * static_cast<std::ptrdiff_t>(q);
        for (int c = 0; c < 6; ++c) s[c] += load[c];
      }
      for (int c = 0; c < 6; ++c) g[c][l] = s[c];
      grouped |= a.group_of[p] != 0;
    }
    const V3 f = {_mm512_load_pd(g[0]), _mm512_load_pd(g[1]), _mm512_load_pd(g[2])};
    const V3 tq = {_mm512_load_pd(g[3]), _mm512_load_pd(g[4]), _mm512_load_pd(g[5])};
    store3(t, run, a.force + 3 * p0, f);
    store3(t, run, a.torque + 3 * p0, tq);

    const D8 inv_m = _mm512_maskz_loadu_pd(lanes, a.inverse_mass + p0);
    const D8 inv_i = _mm512_maskz_loadu_pd(lanes, a.inverse_inertia + p0);
    const V3 v_old = load3(t, run, a.velocity + 3 * p0);
    const V3 w_old = load3(t, run, a.spin + 3 * p0);
    V3 fd = {zero, zero, zero}, td = fd;
    if (damped) {
      // Cundall: −α |F_k| sign(v_k), v_k the on-step estimate v_{n−½} + a Δt/2.
      const V3 v_on = add(v_old, scale(mul(half_dt, inv_m), f));
      const V3 w_on = add(w_old, scale(mul(half_dt, inv_i), tq));
      fd = cundall(neg_alpha, f, v_on);
      td = cundall(neg_alpha, tq, w_on);
    }
    V3 v_new = add(v_old, scale(mul(dt, inv_m), add(f, fd)));
    if (grouped) {
      // A group's particles take its prescribed velocity.
      __mmask8 in_group = 0;
      alignas(64) std::int32_t index[8] = {};
      for (int l = 0; l < count; ++l)
        if (const int grp = a.group_of[p0 + l]; grp != 0) {
          in_group |= static_cast<__mmask8>(1u << l);
          index[l] = 3 * (grp - 1);
        }
      const __m256i idx = _mm256_load_si256(reinterpret_cast<const __m256i*>(index));
      v_new = select(in_group, gather3(in_group, idx, a.group_velocity), v_new);
    }
    const V3 w_new = add(w_old, scale(mul(dt, inv_i), add(tq, td)));
    const V3 x_new = add(load3(t, run, a.position + 3 * p0), scale(dt, v_new));
    if constexpr (kEnergy) {
      const V3 v_mid = scale(half, add(v_old, v_new));
      const V3 w_mid = scale(half, add(w_old, w_new));
      const D8 inv_m_safe = _mm512_mask_blend_pd(lanes, splat(1.0), inv_m);
      const D8 inv_i_safe = _mm512_mask_blend_pd(lanes, splat(1.0), inv_i);
      const D8 ke = mul(half, add(_mm512_div_pd(dot(v_mid, v_mid), inv_m_safe),
                                  _mm512_div_pd(dot(w_mid, w_mid), inv_i_safe)));
      const D8 work = mul(add(dot(fd, v_mid), dot(td, w_mid)), dt);
      alignas(64) double e[2][8];
      _mm512_store_pd(e[0], ke);
      _mm512_store_pd(e[1], work);
      for (int l = 0; l < count; ++l) {
        sums.kinetic += e[0][l];
        sums.damping -= e[1][l];
      }
    }
    store3(t, run, a.velocity + 3 * p0, v_new);
    store3(t, run, a.spin + 3 * p0, w_new);
    store3(t, run, a.position + 3 * p0, x_new);
    const __mmask8 bad =
        static_cast<__mmask8>((non_finite(x_new) | non_finite(v_new) | non_finite(w_new)) & lanes);
    if (bad) sums.bad = std::min(sums.bad, p0 + first_lane(bad));
    // Through a wall <=> x < low or x > high on an axis (absent walls at ±∞).
    const __mmask8 out = static_cast<__mmask8>((_mm512_cmp_pd_mask(x_new.x, low.x, _CMP_LT_OQ) |
                                                _mm512_cmp_pd_mask(x_new.y, low.y, _CMP_LT_OQ) |
                                                _mm512_cmp_pd_mask(x_new.z, low.z, _CMP_LT_OQ) |
                                                _mm512_cmp_pd_mask(x_new.x, high.x, _CMP_GT_OQ) |
                                                _mm512_cmp_pd_mask(x_new.y, high.y, _CMP_GT_OQ) |
                                                _mm512_cmp_pd_mask(x_new.z, high.z, _CMP_GT_OQ)) &
                                               lanes);
    if (out) sums.escaped = std::min(sums.escaped, p0 + first_lane(out));
    const V3 disp = sub(x_new, load3(t, run, a.reference_position + 3 * p0));
    // (A NaN displacement leaves the maximum as it was, as std::max does; `bad` names it.)
    max_disp2 = _mm512_mask_max_pd(max_disp2, lanes, dot(disp, disp), max_disp2);
  }
  alignas(64) double lane_max[8];
  _mm512_store_pd(lane_max, max_disp2);
  for (const double d2 : lane_max) sums.max_disp2 = std::max(sums.max_disp2, d2);
}

template void particle_step_batch<true>(const ParticleStepArrays&, int, int, ChunkMotion&);
template void particle_step_batch<false>(const ParticleStepArrays&, int, int, ChunkMotion&);

}  // namespace grainwave::dem

#pragma GCC pop_options
