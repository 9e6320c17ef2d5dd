// Hertz–Mindlin pair contacts eight at a time (see dem/batch_kernels.hpp).
#include <immintrin.h>

#include "dem/batch_kernels.hpp"
#include "dem/simulation.hpp"

// Everything below is AVX-512 code whatever the build's -march. Only functions defined below get
// the target (only the lane helpers are included below), and the only one with external linkage
// is the kernel.
#pragma GCC push_options
#pragma GCC target("avx512f,avx512dq,avx512vl,avx512bw")
// The kernel's helpers pass registers by value between inline functions of this file only.
#pragma GCC diagnostic ignored "-Wpsabi"
// GCC 12 warns that the `_mm512_undefined_pd()` inside its own AVX-512 intrinsics "may be used
// uninitialized" (a false positive of the headers, not of this code).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "dem/batch_lanes.hpp"

namespace grainwave::dem {

using namespace batch;

template <bool kEnergy, bool kStiffness>
void hertz_mindlin_pair_batch(const PairSlotArrays& a, const HertzMindlinConstants& law, int first,
                              int last, ChunkSums& sums) {
  const std::int32_t* ps = a.pair_start;
  zero_particle_sums(a, first, last);
  const int k_end = ps[last];
  const D8 zero = _mm512_setzero_pd();
  const D8 one = splat(1.0);
  const D8 half = splat(0.5);
  const D8 dt = splat(a.dt);
  const D8 two_e_star = splat(2.0 * law.e_star);
  const D8 eight_g_star = splat(8.0 * law.g_star);
  const D8 two_thirds = splat(2.0 / 3.0);
  const D8 friction = splat(law.friction);
  const D8 damping = splat(law.damping);
  const D8 shear_ratio = splat(law.shear_damping_ratio);
  const bool damped = law.damping > 0.0;
  static const Interleave interleave = make_interleave();
  const Interleave t = interleave;
  OwnerSums sums_i{a.force, a.torque};
  for (int kb = ps[first]; kb < k_end; kb += 8) {
    const SlotBatch b = load_slot_batch(a, kb, k_end);
    const int count = b.count;
    const __mmask8 lanes = b.lanes, was_active = b.was_active, touching = b.touching;
    const std::int32_t* const owner = b.owner;
    const __m256i vi = b.vi, vj = b.vj, i3 = b.i3, j3 = b.j3;
    const V3 d = b.d;
    const D8 dist2 = b.dist2, ri = b.ri, rj = b.rj, rsum = b.rsum;
    const RunMask run = run_mask(count);
    double* const fj_out = a.force_j + 3 * kb;
    double* const tj_out = a.torque_j + 3 * kb;
    double* const hist = a.history + 3 * kb;
    const __mmask8 candidate = was_active | touching;

    __mmask8 contact = 0;
    V3 force = {zero, zero, zero}, torque_j = force, torque_i = force, h_new = force;
    D8 u = zero, kn = zero, kt = zero;
    D8 elastic = zero, friction_work = zero, viscous_work = zero;
    if (candidate) {
      // |d| correctly rounded, as the scalar pass takes it: the overlap is the same to the bit.
      const D8 dist = _mm512_sqrt_pd(dist2);
      const D8 inv_dist = rcp(dist);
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
      h = rotate_with_contact(h, n, d, inv_dist, twist);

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
        elastic = add(mul(mul(mul(splat(8.0 / 15.0 * law.e_star), contact_radius), u), u),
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
    spill(force, f);
    spill(torque_i, t);
    alignas(64) double e[3][8];
    if constexpr (kEnergy) {
      spill(elastic, friction_work, viscous_work, e);
    }
    for (int l = 0; l < count; ++l) {
      if (!(contact >> l & 1)) continue;
      sums_i.subtract(owner[l], f[0][l], f[1][l], f[2][l], t[0][l], t[1][l], t[2][l]);
      if constexpr (kEnergy) {
        sums.elastic += e[0][l];
        sums.friction += e[1][l];
        sums.viscous += e[2][l];
      }
    }
  }
  sums_i.flush();
}

template void hertz_mindlin_pair_batch<true, true>(const PairSlotArrays&,
                                                   const HertzMindlinConstants&, int, int,
                                                   ChunkSums&);
template void hertz_mindlin_pair_batch<true, false>(const PairSlotArrays&,
                                                    const HertzMindlinConstants&, int, int,
                                                    ChunkSums&);
template void hertz_mindlin_pair_batch<false, true>(const PairSlotArrays&,
                                                    const HertzMindlinConstants&, int, int,
                                                    ChunkSums&);
template void hertz_mindlin_pair_batch<false, false>(const PairSlotArrays&,
                                                     const HertzMindlinConstants&, int, int,
                                                     ChunkSums&);

}  // namespace grainwave::dem

#pragma GCC pop_options
