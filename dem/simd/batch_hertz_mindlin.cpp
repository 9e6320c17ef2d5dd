// Hertz–Mindlin pair and wall contacts eight at a time (see dem/simd/batch_kernels.hpp).
#include <immintrin.h>

#include "dem/engine/simulation.hpp"
#include "dem/simd/batch_kernels.hpp"

// Everything below is AVX-512 code whatever the build's -march. Only functions defined below get
// the target (only the lane helpers are included below), and the only ones with external linkage
// are the two kernels.
#pragma GCC push_options
#pragma GCC target("avx512f,avx512dq,avx512vl,avx512bw")
// The kernel's helpers pass registers by value between inline functions of this file only.
#pragma GCC diagnostic ignored "-Wpsabi"
// GCC 12 warns that the `_mm512_undefined_pd()` inside its own AVX-512 intrinsics "may be used
// uninitialized" (a false positive of the headers, not of this code).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "dem/simd/batch_lanes.hpp"

namespace grainwave::dem {

using namespace batch;

namespace {

// The law's constants in lanes, once per kernel call.
struct LawLanes {
  D8 two_e_star, eight_g_star, friction, damping, shear_ratio, elastic_factor;
  bool damped;
};
LawLanes law_lanes(const HertzMindlinLaw::Prepared& law) {
  return {splat(2.0 * law.e_star), splat(8.0 * law.g_star),        splat(law.friction),
          splat(law.damping),      splat(law.shear_damping_ratio), splat(8.0 / 15.0 * law.e_star),
          law.damping > 0.0};
}

// HertzMindlinLaw::compute (and elastic_energy with kEnergy) on the lanes in `contact`: overlap
// u > 0, R*, normal n, approach... as the law's ContactKinematics, h the stored shear force
// already in the contact plane. m_eff() gives m* per lane; called only with damping.
struct Response {
  V3 force;          // on j
  V3 shear_elastic;  // the new stored shear force
  D8 kn, kt, gamma_n;
  D8 elastic, friction_work, viscous_work;  // kEnergy only; zero outside `contact`
};
template <bool kEnergy, class EffectiveMass>
GW_AVX512_INLINE Response hertz_mindlin(const LawLanes& c, __mmask8 contact, D8 r_star, D8 u,
                                        EffectiveMass m_eff, const V3& n, D8 vn, const V3& vt,
                                        const V3& h, D8 dt) {
  const D8 zero = _mm512_setzero_pd(), one = splat(1.0), half = splat(0.5);
  Response r;
  const D8 ru = mul(r_star, u);
  const D8 contact_radius = mul(ru, rsqrt(ru));
  r.kn = mul(c.two_e_star, contact_radius);
  r.kt = mul(c.eight_g_star, contact_radius);
  D8 gamma_n = zero, gamma_t = zero;
  if (c.damped) {
    // sqrt(k_n m*) with one root (the scalar law takes sqrt(sqrt((2 E* m*)² R* u)))
    const D8 kn_m = mul(r.kn, _mm512_maskz_mov_pd(contact, m_eff()));
    gamma_n = mul(c.damping, mul(kn_m, rsqrt(kn_m)));
    gamma_t = mul(c.shear_ratio, gamma_n);
  }
  r.gamma_n = gamma_n;
  const D8 approach = _mm512_xor_pd(vn, splat(-0.0));  // −v_n, as the scalar code negates
  const D8 fn = add(mul(mul(splat(2.0 / 3.0), r.kn), u), mul(gamma_n, approach));
  const V3 shear_increment = scale(dt, vt);
  V3 fs_el = sub(h, scale(r.kt, shear_increment));
  V3 fs = sub(fs_el, scale(gamma_t, vt));
  const D8 limit = mul(c.friction, _mm512_max_pd(fn, zero));
  const D8 fs_norm2 = dot(fs, fs);
  const __mmask8 slip = _mm512_mask_cmp_pd_mask(contact, fs_norm2, mul(limit, limit), _CMP_GT_OQ);
  r.friction_work = zero;
  if (slip) {
    const D8 inv_fs_norm = rsqrt(fs_norm2);
    if constexpr (kEnergy)
      r.friction_work = _mm512_maskz_mov_pd(
          slip, mul(mul(sub(mul(fs_norm2, inv_fs_norm), limit), limit), rcp(r.kt)));
    const D8 ratio = _mm512_maskz_mov_pd(slip, mul(limit, inv_fs_norm));
    fs = select(slip, scale(ratio, fs), fs);
    fs_el = select(slip, add(fs, scale(gamma_t, vt)), fs_el);
  }
  r.shear_elastic = zero_unless(contact, fs_el);
  r.force = zero_unless(contact, add(scale(fn, n), fs));
  r.elastic = r.viscous_work = zero;
  if constexpr (kEnergy) {
    // HertzMindlinLaw::elastic_energy, and the dashpot work of compute()
    const D8 kt_safe = _mm512_mask_blend_pd(contact, one, r.kt);
    r.elastic = _mm512_maskz_mov_pd(
        contact, add(mul(mul(mul(c.elastic_factor, contact_radius), u), u),
                     mul(mul(half, dot(r.shear_elastic, r.shear_elastic)), rcp(kt_safe))));
    r.viscous_work = _mm512_maskz_mov_pd(
        contact, mul(add(mul(mul(gamma_n, approach), approach), mul(gamma_t, dot(vt, vt))), dt));
  }
  return r;
}

// The i-side sums of lanes 0 .. count − 1 in slot order (lanes not in contact hold zeros), and
// the energies with kEnergy.
template <bool kEnergy>
GW_AVX512_INLINE void subtract_in_slot_order(double* force_i, double* torque_i_sums,
                                             const std::int32_t* owner, int count, const V3& force,
                                             const V3& torque_i, const Response& r,
                                             ChunkSums& sums) {
  alignas(64) double f[3][8], t[3][8];
  spill(force, f);
  spill(torque_i, t);
  alignas(64) double e[3][8];
  if constexpr (kEnergy) spill(r.elastic, r.friction_work, r.viscous_work, e);
  for (int l = 0; l < count; ++l) {
    subtract_lane(force_i, torque_i_sums, owner[l], f, t, l);
    if constexpr (kEnergy) {
      sums.elastic += e[0][l];
      sums.friction += e[1][l];
      sums.viscous += e[2][l];
    }
  }
}

}  // namespace

template <bool kEnergy, bool kStiffness>
void hertz_mindlin_pair_batch(const PairSlotArrays& a, const HertzMindlinLaw::Prepared& law,
                              int first, int last, ChunkSums& sums) {
  const std::int32_t* ps = a.pair_start;
  zero_particle_sums(a, first, last);
  const int k_end = ps[last];
  const D8 zero = _mm512_setzero_pd();
  const D8 half = splat(0.5);
  const D8 dt = splat(a.dt);
  const LawLanes c = law_lanes(law);
  const Interleave t = interleave_table();  // a copy the loop keeps in registers
  for (int kb = ps[first]; kb < k_end; kb += 8) {
    if (kb + kSlotsAhead < a.slot_count) {
      // The slot streams kSlotsAhead slots ahead, into L1 (see kSlotsAhead). Written out here and
      // in the Li–Fjær kernel: one shared helper, an inline function or a macro, measured
      // 0.94–0.98× at 50 000 for both kernels (4 tries, interleaved), the same instructions
      // notwithstanding.
      const int k = kb + kSlotsAhead;
      _mm_prefetch(reinterpret_cast<const char*>(a.pair_active + k), _MM_HINT_T0);
      _mm_prefetch(reinterpret_cast<const char*>(a.pair_overlap + k), _MM_HINT_T0);
      _mm_prefetch(reinterpret_cast<const char*>(a.history + 3 * k), _MM_HINT_T0);
      _mm_prefetch(reinterpret_cast<const char*>(a.history + 3 * k + 8), _MM_HINT_T0);
      _mm_prefetch(reinterpret_cast<const char*>(a.history + 3 * k + 16), _MM_HINT_T0);
      _mm_prefetch(reinterpret_cast<const char*>(a.pair_j + k), _MM_HINT_T0);
      _mm_prefetch(reinterpret_cast<const char*>(a.pair_owner + k), _MM_HINT_T0);
    }
    const SlotBatch b = load_slot_batch(a, kb, k_end);
    const int count = b.count;
    const __mmask8 lanes = b.lanes, was_active = b.was_active, touching = b.touching;
    const __m256i vi = b.vi, vj = b.vj, i3 = b.i3, j3 = b.j3;
    const V3 d = b.d;
    const D8 dist2 = b.dist2, ri = b.ri, rj = b.rj, rsum = b.rsum;
    const RunMask run = run_mask(count);
    double* const hist = a.history + 3 * kb;
    const __mmask8 candidate = was_active | touching;

    __mmask8 contact = 0;
    V3 torque_j = {zero, zero, zero}, torque_i = torque_j;
    Response resp{torque_j, torque_j, zero, zero, zero, zero, zero, zero};
    D8 u = zero;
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

      const D8 r_star = mul(mul(ri, rj), rcp(rsum));
      auto m_eff = [&] {
        return rcp(add(gather1(contact, vi, a.inverse_mass), gather1(contact, vj, a.inverse_mass)));
      };
      resp = hertz_mindlin<kEnergy>(c, contact, r_star, u, m_eff, n, vn, vt, h, dt);
      const V3 nxf = cross(n, resp.force);
      torque_j = sub({zero, zero, zero}, scale(lj, nxf));
      torque_i = add(scale(li, nxf), {zero, zero, zero});
    }
    store_load_j(a, kb, count, lanes, resp.force, torque_j);
    store3(t, run, hist, resp.shear_elastic);
    _mm512_mask_storeu_pd(a.pair_overlap + kb, lanes, _mm512_maskz_mov_pd(contact, u));
    _mm_mask_storeu_epi8(a.pair_active + kb, lanes, _mm_maskz_mov_epi8(contact, _mm_set1_epi8(1)));
    if constexpr (kStiffness) {
      _mm512_mask_storeu_pd(a.kn + kb, lanes, _mm512_maskz_mov_pd(contact, resp.kn));
      _mm512_mask_storeu_pd(a.kt + kb, lanes, _mm512_maskz_mov_pd(contact, resp.kt));
      _mm512_mask_storeu_pd(a.kb + kb, lanes, zero);
    }
    if (!contact) continue;
    // i-side resultants in slot order, as the scalar pass sums them (torque_i: +0 where not in
    // contact, as (±0) + (+0) is +0).
    subtract_in_slot_order<kEnergy>(a.force, a.torque, b.owner, count, resp.force, torque_i, resp,
                                    sums);
  }
}

template <bool kEnergy, bool kStiffness>
void hertz_mindlin_wall_batch(const WallSlotArrays& a, const HertzMindlinLaw::Prepared& law,
                              int first, int last, ChunkSums& sums) {
  const std::int32_t* ws = a.wall_start;
  const int k_end = ws[last];
  const D8 zero = _mm512_setzero_pd();
  const D8 one = splat(1.0);
  const D8 half = splat(0.5);
  const D8 dt = splat(a.dt);
  const D8 inv_dt = splat(1.0 / a.dt);
  const LawLanes c = law_lanes(law);
  const D8 wall_position = _mm512_maskz_loadu_pd(0x3F, a.wall_position);
  const D8 wall_velocity = _mm512_maskz_loadu_pd(0x3F, a.wall_velocity);
  const Interleave t = interleave_table();  // a copy the loop keeps in registers
  const __m256i three = _mm256_set1_epi32(3);
  for (int kb = ws[first]; kb < k_end; kb += 8) {
    const int count = k_end - kb < 8 ? k_end - kb : 8;
    const __mmask8 lanes = static_cast<__mmask8>(count == 8 ? 0xFF : (1u << count) - 1u);
    const RunMask run = run_mask(count);
    const std::int32_t* const owner = a.wall_owner + kb;
    const __m256i vi = _mm256_maskz_loadu_epi32(lanes, owner);
    const __m256i i3 = _mm256_mullo_epi32(vi, three);
    const __m256i wall = _mm256_cvtepu8_epi32(_mm_maskz_loadu_epi8(lanes, a.wall_of + kb));
    const __m256i axis = _mm256_srli_epi32(wall, 1);
    const __mmask8 is_max = _mm256_test_epi32_mask(wall, _mm256_set1_epi32(1));
    __mmask8 on_axis[3];
    for (int k = 0; k < 3; ++k) on_axis[k] = _mm256_cmpeq_epi32_mask(axis, _mm256_set1_epi32(k));
    const __m512i wall64 = _mm512_cvtepu32_epi64(wall);
    // The centre's distance from the wall plane, towards the box.
    const D8 x_axis = gather1(lanes, _mm256_add_epi32(i3, axis), a.position);
    const D8 plane = _mm512_permutexvar_pd(wall64, wall_position);
    const D8 centre_gap = _mm512_mask_blend_pd(is_max, sub(x_axis, plane), sub(plane, x_axis));
    const D8 ri = gather1(lanes, vi, a.radius);
    const D8 u = sub(ri, centre_gap);
    const __m128i active_bytes = _mm_maskz_loadu_epi8(lanes, a.wall_active + kb);
    const __mmask8 was_active =
        static_cast<__mmask8>(_mm_test_epi8_mask(active_bytes, active_bytes) & lanes);
    // A slot in contact now: u > 0 (no history is kept beyond: persists() is false).
    const __mmask8 contact = _mm512_mask_cmp_pd_mask(lanes, u, zero, _CMP_GT_OQ);
    double* const hist = a.history + 3 * kb;
    Response resp{{zero, zero, zero}, {zero, zero, zero}, zero, zero, zero, zero, zero, zero};
    V3 torque_i = {zero, zero, zero};
    if (contact) {
      // Outward normal ±e_axis, and the wall's velocity along it.
      const D8 sign = _mm512_mask_blend_pd(is_max, splat(-1.0), one);
      const D8 wall_speed = _mm512_permutexvar_pd(wall64, wall_velocity);
      const V3 n = {_mm512_maskz_mov_pd(on_axis[0], sign), _mm512_maskz_mov_pd(on_axis[1], sign),
                    _mm512_maskz_mov_pd(on_axis[2], sign)};
      const V3 v_wall = {_mm512_maskz_mov_pd(on_axis[0], wall_speed),
                         _mm512_maskz_mov_pd(on_axis[1], wall_speed),
                         _mm512_maskz_mov_pd(on_axis[2], wall_speed)};
      const D8 li = sub(ri, mul(half, u));
      const V3 vi3 = gather3(contact, i3, a.velocity);
      const V3 wi = gather3(contact, i3, a.spin);
      // Velocity of the wall at the contact point relative to i's.
      const V3 vrel = sub(sub(v_wall, vi3), scale(li, cross(wi, n)));
      const D8 vn = dot(vrel, n);
      const V3 vt = sub(vrel, scale(vn, n));
      // The wall neither tilts nor spins: the contact frame is fixed, nothing to rotate.
      const V3 h = zero_unless(contact & was_active, load3(t, run, hist));
      auto m_eff = [&] { return rcp(gather1(contact, vi, a.inverse_mass)); };
      resp = hertz_mindlin<kEnergy>(c, contact, ri, u, m_eff, n, vn, vt, h, dt);
      torque_i = zero_unless(contact, scale(li, cross(n, resp.force)));
    }
    store3(t, run, a.force_on_wall + 3 * kb, resp.force);
    store3(t, run, hist, resp.shear_elastic);
    _mm512_mask_storeu_pd(a.wall_overlap + kb, lanes, _mm512_maskz_mov_pd(contact, u));
    _mm_mask_storeu_epi8(a.wall_active + kb, lanes, _mm_maskz_mov_epi8(contact, _mm_set1_epi8(1)));
    // The servo's stiffness: a dashpot answers the wall's speed within the step.
    _mm512_mask_storeu_pd(a.kn + kb, lanes,
                          _mm512_maskz_mov_pd(contact, add(resp.kn, mul(resp.gamma_n, inv_dt))));
    if constexpr (kStiffness)
      _mm512_mask_storeu_pd(a.kt + kb, lanes, _mm512_maskz_mov_pd(contact, resp.kt));
    if (!contact) continue;
    subtract_in_slot_order<kEnergy>(a.force, a.torque, owner, count, resp.force, torque_i, resp,
                                    sums);
  }
}

template void hertz_mindlin_pair_batch<true, true>(const PairSlotArrays&,
                                                   const HertzMindlinLaw::Prepared&, int, int,
                                                   ChunkSums&);
template void hertz_mindlin_pair_batch<true, false>(const PairSlotArrays&,
                                                    const HertzMindlinLaw::Prepared&, int, int,
                                                    ChunkSums&);
template void hertz_mindlin_pair_batch<false, true>(const PairSlotArrays&,
                                                    const HertzMindlinLaw::Prepared&, int, int,
                                                    ChunkSums&);
template void hertz_mindlin_pair_batch<false, false>(const PairSlotArrays&,
                                                     const HertzMindlinLaw::Prepared&, int, int,
                                                     ChunkSums&);

template void hertz_mindlin_wall_batch<true, true>(const WallSlotArrays&,
                                                   const HertzMindlinLaw::Prepared&, int, int,
                                                   ChunkSums&);
template void hertz_mindlin_wall_batch<true, false>(const WallSlotArrays&,
                                                    const HertzMindlinLaw::Prepared&, int, int,
                                                    ChunkSums&);
template void hertz_mindlin_wall_batch<false, true>(const WallSlotArrays&,
                                                    const HertzMindlinLaw::Prepared&, int, int,
                                                    ChunkSums&);
template void hertz_mindlin_wall_batch<false, false>(const WallSlotArrays&,
                                                     const HertzMindlinLaw::Prepared&, int, int,
                                                     ChunkSums&);

}  // namespace grainwave::dem

#pragma GCC pop_options
