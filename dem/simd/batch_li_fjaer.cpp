// Li–Fjær pair contacts eight at a time (see dem/simd/batch_kernels.hpp): eqs (1)–(8b), (10)–(13)
// and the bond's bending moment for unbonded, bonded and broken contacts in one pass with masks; a
// contact that starts this step or a bond that fails this step (eq 9) goes to the scalar pass.
#include <immintrin.h>

#include "dem/engine/simulation.hpp"
#include "dem/simd/batch_kernels.hpp"

// Everything below is AVX-512 code whatever the build's -march (see
// dem/simd/batch_hertz_mindlin.cpp).
#pragma GCC push_options
#pragma GCC target("avx512f,avx512dq,avx512vl,avx512bw")
#pragma GCC diagnostic ignored "-Wpsabi"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "dem/simd/batch_lanes.hpp"

namespace grainwave::dem {

using namespace batch;

namespace {

// LiFjaerLaw::History as 9 doubles: F_s (0–2), M (3–5), u_n,p (6), F_n of the last step (7), the
// state in the low byte of 8 (the padding bytes are zero).
constexpr int kHistoryDoubles = 9;
static_assert(sizeof(LiFjaerLaw::History) == kHistoryDoubles * sizeof(double));
static_assert(offsetof(LiFjaerLaw::History, moment) == 3 * sizeof(double));
static_assert(offsetof(LiFjaerLaw::History, plastic_overlap) == 6 * sizeof(double));
static_assert(offsetof(LiFjaerLaw::History, normal_force) == 7 * sizeof(double));
static_assert(offsetof(LiFjaerLaw::History, state) == 8 * sizeof(double));

GW_AVX512_INLINE D8 select(__mmask8 m, D8 yes, D8 no) {
  return _mm512_mask_blend_pd(m, no, yes);
}
GW_AVX512_INLINE D8 max0(D8 a) {
  return _mm512_max_pd(a, _mm512_setzero_pd());
}
GW_AVX512_INLINE __mmask8 gt(D8 a, D8 b) {
  return _mm512_cmp_pd_mask(a, b, _CMP_GT_OQ);
}

}  // namespace

template <bool kEnergy, bool kStiffness>
void li_fjaer_pair_batch(const PairSlotArrays& a, const LiFjaerLaw::Prepared& p,
                         ScalarPairSlot scalar, int first, int last, ChunkSums& sums) {
  const std::int32_t* ps = a.pair_start;
  zero_particle_sums(a, first, last);
  const int k_end = ps[last];
  const D8 zero = _mm512_setzero_pd();
  const D8 one = splat(1.0);
  const D8 half = splat(0.5);
  const D8 dt = splat(a.dt);
  const D8 third = splat(1.0 / 3.0);
  const bool frozen = p.freeze_plasticity;
  const __m256i lane9 = _mm256_setr_epi32(0, 9, 18, 27, 36, 45, 54, 63);
  const __m512i state_bits = _mm512_set1_epi64(0xFF);
  const __m512i bonded_code = _mm512_set1_epi64(static_cast<long long>(LiFjaerLaw::State::bonded));
  const __m512i broken_code = _mm512_set1_epi64(static_cast<long long>(LiFjaerLaw::State::broken));
  for (int kb = ps[first]; kb < k_end; kb += 8) {
    if (kb + kSlotsAhead < a.slot_count) {
      // The slot streams kSlotsAhead slots ahead, into L1 (see kSlotsAhead; why written out: the
      // Hertz–Mindlin kernel's copy).
      const int k = kb + kSlotsAhead;
      _mm_prefetch(reinterpret_cast<const char*>(a.pair_active + k), _MM_HINT_T0);
      _mm_prefetch(reinterpret_cast<const char*>(a.pair_overlap + k), _MM_HINT_T0);
      for (int d = 0; d < 8 * kHistoryDoubles; d += 8)
        _mm_prefetch(reinterpret_cast<const char*>(a.history + kHistoryDoubles * k + d),
                     _MM_HINT_T0);
      _mm_prefetch(reinterpret_cast<const char*>(a.pair_j + k), _MM_HINT_T0);
      _mm_prefetch(reinterpret_cast<const char*>(a.pair_owner + k), _MM_HINT_T0);
    }
    const SlotBatch b = load_slot_batch(a, kb, k_end);
    const int count = b.count;
    const __mmask8 lanes = b.lanes, was_active = b.was_active, touching = b.touching;
    const std::int32_t* const owner = b.owner;
    const __m256i i3 = b.i3, j3 = b.j3;
    const V3 d = b.d;
    const D8 dist2 = b.dist2, ri = b.ri, rj = b.rj, rsum = b.rsum;
    double* const hist = a.history + kHistoryDoubles * kb;
    // A contact that starts now: the scalar pass (a fresh history; rare).
    __mmask8 to_scalar = static_cast<__mmask8>(touching & ~was_active);

    __mmask8 live = 0;
    V3 force = {zero, zero, zero}, torque_j = force, torque_i = force;
    V3 fs = force, m = force;
    D8 u = zero, up = zero, fn = zero, kn = zero, ks = zero, kbend = zero;
    D8 elastic = zero, friction_work = zero, plastic_work = zero;
    __m512i state = _mm512_setzero_si512();
    if (was_active) {
      const __m512i state_word =
          _mm512_mask_i32gather_epi64(_mm512_setzero_si512(), was_active, lane9, hist + 8, 8);
      state = _mm512_and_si512(state_word, state_bits);
      const __mmask8 bonded = _mm512_mask_cmpeq_epi64_mask(was_active, state, bonded_code);
      const __mmask8 broken = _mm512_mask_cmpeq_epi64_mask(was_active, state, broken_code);
      // |d| correctly rounded, as the scalar pass takes it: the overlap is the same to the bit.
      const D8 dist = _mm512_sqrt_pd(dist2);
      const D8 inv_dist = rcp(dist);
      const V3 n = scale(inv_dist, d);
      u = sub(rsum, dist);
      // A bond persists with an open gap; an unbonded or broken pair with u <= 0 ends.
      live = static_cast<__mmask8>(was_active & (bonded | gt(u, zero)));
      if (live) {
        const D8 li = sub(ri, mul(half, u));
        const D8 lj = sub(rj, mul(half, u));
        const V3 vi3 = gather3(live, i3, a.velocity);
        const V3 vj3 = gather3(live, j3, a.velocity);
        const V3 wi = gather3(live, i3, a.spin);
        const V3 wj = gather3(live, j3, a.spin);
        // Velocity of j's contact point relative to i's; twist and bending increments.
        const V3 vrel = sub(sub(vj3, vi3), cross(add(scale(lj, wj), scale(li, wi)), n));
        const D8 vn = dot(vrel, n);
        const V3 vt = sub(vrel, scale(vn, n));
        const D8 twist = mul(mul(mul(half, dot(add(wi, wj), d)), inv_dist), dt);
        const V3 dtheta = scale(dt, sub(wj, wi));
        const V3 bend = sub(dtheta, scale(dot(dtheta, n), n));
        const V3 shear_increment = scale(dt, vt);
        const D8 overlap_increment = sub(u, _mm512_maskz_loadu_pd(lanes, a.pair_overlap + kb));

        // The history: each slot's first 8 doubles as a row, transposed to one register per field;
        // F_s and M rotated with the contact frame.
        D8 h[8];
        for (int l = 0; l < 8; ++l)
          h[l] = _mm512_maskz_loadu_pd(static_cast<__mmask8>(live >> l & 1 ? 0xFF : 0),
                                       hist + kHistoryDoubles * l);
        transpose8(h);
        fs = rotate_with_contact({h[0], h[1], h[2]}, n, d, inv_dist, twist);
        m = rotate_with_contact({h[3], h[4], h[5]}, n, d, inv_dist, twist);
        up = h[6];
        const D8 fn_old = h[7];

        // Geometry: r_s², r_s²/(r_1 + r_2).
        const D8 r_small = _mm512_min_pd(ri, rj);
        const D8 r_small2 = mul(r_small, r_small);
        const D8 area_per_length = mul(r_small2, rcp(rsum));
        const D8 k_b = mul(splat(p.bond_stiffness), area_per_length);
        const D8 k_grain = mul(select(broken, splat(p.crack_stiffness), splat(p.grain_stiffness)),
                               area_per_length);

        // Plastic overlap increments: eq (7) for bonds (|F_n| grows, judged on the elastic trial
        // force; past a zero crossing only the part beyond zero), eq (3) for grains (the loaded
        // part of the approach, with the previous force's plastic fraction).
        D8 plastic_increment = zero;
        if (!frozen) {
          const D8 delta_trial = sub(u, up);
          const D8 trial_force =
              select(gt(delta_trial, zero), mul(add(mul(k_grain, delta_trial), k_b), delta_trial),
                     mul(k_b, delta_trial));
          const __mmask8 crossing = _mm512_cmp_pd_mask(mul(fn_old, trial_force), zero, _CMP_LT_OQ);
          const __mmask8 growing = gt(_mm512_abs_pd(trial_force), _mm512_abs_pd(fn_old));
          const D8 p_b = splat(p.p_b);
          const D8 bond_increment =
              select(crossing, mul(p_b, delta_trial),
                     _mm512_maskz_mov_pd(growing, mul(p_b, overlap_increment)));
          plastic_increment = bond_increment;
          if (live & ~bonded) {  // any unbonded or broken contact (none in a fresh specimen)
            const D8 loaded_part = _mm512_min_pd(overlap_increment, sub(u, up));
            const __mmask8 plastic =
                static_cast<__mmask8>(gt(overlap_increment, zero) & gt(loaded_part, zero));
            const D8 fraction = add(
                p_b, mul(splat(p.fraction_numerator), rcp(add(mul(splat(p.p_c), fn_old), one))));
            const D8 grain_increment = _mm512_maskz_mov_pd(plastic, mul(fraction, loaded_part));
            plastic_increment = select(bonded, bond_increment, grain_increment);
          }
        }
        up = add(up, plastic_increment);
        const D8 delta = sub(u, up);
        const D8 delta_plus = max0(delta);
        const __mmask8 compressed = gt(delta, zero);
        // Eq (6) bonded; eqs (1), (10) unbonded and broken.
        const D8 bond_force =
            select(compressed, mul(add(mul(k_grain, delta), k_b), delta), mul(k_b, delta));
        const D8 grain_force = mul(mul(k_grain, delta_plus), delta_plus);
        fn = select(bonded, bond_force, grain_force);
        plastic_work = mul(mul(half, add(fn_old, fn)), plastic_increment);

        // Shear: eqs (8a), (8b) bonded; (4), (11) with the Coulomb limits (5), (13).
        const D8 bond_shear = mul(add(mul(k_grain, delta_plus), k_b), splat(p.inv_b_b));
        const D8 grain_shear =
            mul(mul(k_grain, delta_plus), select(broken, splat(p.inv_b_broken), splat(p.inv_b_ub)));
        ks = select(bonded, bond_shear, grain_shear);
        V3 increment = scale(_mm512_xor_pd(ks, splat(-0.0)), shear_increment);
        const V3 trial = add(fs, increment);
        const __mmask8 shear_grows =
            static_cast<__mmask8>(bonded & gt(dot(trial, trial), dot(fs, fs)));
        if (shear_grows) {
          const D8 growth = select(shear_grows, splat(p.shear_growth_factor), one);
          increment = scale(growth, increment);
          const V3 grown = add(fs, increment);
          // Eq (8a): the part h_p Δu_s that loads no spring is plastic slip.
          const D8 slip_work = mul(mul(half, dot(add(fs, grown), shear_increment)),
                                   sub(one, splat(p.shear_growth_factor)));
          plastic_work = _mm512_mask_sub_pd(plastic_work, shear_grows, plastic_work, slip_work);
          fs = grown;
        } else {
          fs = trial;
        }
        const D8 limit = mul(select(broken, splat(p.f_broken), splat(p.f_ub)), fn);
        const D8 fs2 = dot(fs, fs);
        const __mmask8 slip = static_cast<__mmask8>(~bonded & live & gt(fs2, mul(limit, limit)));
        if (slip) {
          const D8 inv_magnitude = rsqrt(fs2);
          fs = select(slip, scale(mul(limit, inv_magnitude), fs), fs);
          if constexpr (kEnergy) {
            const __mmask8 stiff = static_cast<__mmask8>(slip & gt(ks, zero));
            friction_work = _mm512_maskz_mov_pd(
                stiff, mul(mul(limit, sub(mul(fs2, inv_magnitude), limit)), rcp(ks)));
          }
        }

        // Bending: the bond's (after eq 8b), a closed broken contact's (eq 12), none unbonded.
        const __mmask8 bent_crack =
            static_cast<__mmask8>(broken & _mm512_cmp_pd_mask(delta, zero, _CMP_GE_OQ));
        const D8 bond_bending = mul(mul(splat(0.25), r_small2), k_b);
        const D8 crack_bending = mul(mul(mul(splat(0.25 * p.h_w), r_small2), k_grain), delta_plus);
        kbend = select(bonded, bond_bending, _mm512_maskz_mov_pd(bent_crack, crack_bending));
        const __mmask8 has_moment = static_cast<__mmask8>(bonded | bent_crack);
        m = zero_unless(has_moment, sub(m, scale(kbend, bend)));
        kn = select(bonded, select(compressed, add(mul(mul(splat(2.0), k_grain), delta), k_b), k_b),
                    mul(mul(splat(2.0), k_grain), delta_plus));

        // Eq (9) on the average stresses: a failing bond goes to the scalar pass.
        const D8 strength = add(mul(splat(p.cohesion), r_small2), mul(splat(p.f_b), fn));
        const __mmask8 fails = static_cast<__mmask8>(
            bonded &
            (_mm512_cmp_pd_mask(fn, mul(splat(-p.tensile_strength), r_small2), _CMP_LE_OQ) |
             _mm512_cmp_pd_mask(fn, mul(splat(p.compressive_strength), r_small2), _CMP_GE_OQ) |
             _mm512_cmp_pd_mask(strength, zero, _CMP_LE_OQ) |
             _mm512_cmp_pd_mask(dot(fs, fs), mul(strength, strength), _CMP_GE_OQ)));
        to_scalar |= fails;

        force = add(scale(fn, n), fs);
        const V3 nxf = cross(n, force);
        torque_j = sub(m, scale(lj, nxf));
        torque_i = add(scale(li, nxf), m);
        if constexpr (kEnergy) {
          // LiFjaerLaw::elastic_energy: the elastic unloading branches at the new u_n,p.
          const D8 cube = mul(mul(mul(k_grain, delta_plus), delta_plus), delta_plus);
          const D8 normal =
              select(bonded, add(mul(cube, third), mul(mul(mul(half, k_b), delta), delta)),
                     mul(cube, third));
          const __mmask8 shear_stiff = gt(ks, zero), bend_stiff = gt(kbend, zero);
          elastic = add(
              add(normal, _mm512_maskz_mov_pd(shear_stiff, mul(mul(half, dot(fs, fs)), rcp(ks)))),
              _mm512_maskz_mov_pd(bend_stiff, mul(mul(half, dot(m, m)), rcp(kbend))));
        }
      }
    }

    // Stores of every slot the scalar pass does not take; ended and idle slots get zeros.
    const __mmask8 store = static_cast<__mmask8>(lanes & ~to_scalar);
    store_load_j(a, kb, count, store, zero_unless(live, force), zero_unless(live, torque_j));
    {
      const V3 f_kept = zero_unless(live, fs), m_kept = zero_unless(live, m);
      D8 h[8] = {f_kept.x,
                 f_kept.y,
                 f_kept.z,
                 m_kept.x,
                 m_kept.y,
                 m_kept.z,
                 _mm512_maskz_mov_pd(live, up),
                 _mm512_maskz_mov_pd(live, fn)};
      transpose8(h);
      for (int l = 0; l < 8; ++l)
        _mm512_mask_storeu_pd(hist + kHistoryDoubles * l,
                              static_cast<__mmask8>(store >> l & 1 ? 0xFF : 0), h[l]);
      // The state word changes only where a contact ended (to unbonded: 0).
      const __mmask8 ended = static_cast<__mmask8>(store & was_active & ~live);
      if (ended) _mm512_mask_i32scatter_epi64(hist + 8, ended, lane9, _mm512_setzero_si512(), 8);
    }
    _mm512_mask_storeu_pd(a.pair_overlap + kb, store, _mm512_maskz_mov_pd(live, u));
    _mm_mask_storeu_epi8(a.pair_active + kb, store, _mm_maskz_mov_epi8(live, _mm_set1_epi8(1)));
    if constexpr (kStiffness) {
      _mm512_mask_storeu_pd(a.kn + kb, store, _mm512_maskz_mov_pd(live, kn));
      _mm512_mask_storeu_pd(a.kt + kb, store, _mm512_maskz_mov_pd(live, ks));
      _mm512_mask_storeu_pd(a.kb + kb, store, _mm512_maskz_mov_pd(live, kbend));
    }

    if (!(live | to_scalar)) continue;
    // i-side resultants and energies in slot order, as the scalar pass sums them; lanes not live
    // subtract and add zeros (subtract_lane), a slot handed back runs in its place.
    const __mmask8 summed = static_cast<__mmask8>(live & ~to_scalar);
    alignas(64) double f[3][8], tq[3][8], e[3][8];
    spill(zero_unless(summed, force), f);
    spill(zero_unless(summed, torque_i), tq);
    if constexpr (kEnergy) {
      spill(_mm512_maskz_mov_pd(summed, elastic), _mm512_maskz_mov_pd(summed, friction_work),
            _mm512_maskz_mov_pd(summed, plastic_work), e);
    }
    for (int l = 0; l < count; ++l) {
      if (to_scalar >> l & 1) [[unlikely]] {
        scalar.run(scalar.context, kb + l, owner[l]);
        continue;
      }
      subtract_lane(a.force, a.torque, owner[l], f, tq, l);
      if constexpr (kEnergy) {
        sums.elastic += e[0][l];
        sums.friction += e[1][l];
        sums.plastic += e[2][l];
      }
    }
  }
}

template void li_fjaer_pair_batch<true, true>(const PairSlotArrays&, const LiFjaerLaw::Prepared&,
                                              ScalarPairSlot, int, int, ChunkSums&);
template void li_fjaer_pair_batch<true, false>(const PairSlotArrays&, const LiFjaerLaw::Prepared&,
                                               ScalarPairSlot, int, int, ChunkSums&);
template void li_fjaer_pair_batch<false, true>(const PairSlotArrays&, const LiFjaerLaw::Prepared&,
                                               ScalarPairSlot, int, int, ChunkSums&);
template void li_fjaer_pair_batch<false, false>(const PairSlotArrays&, const LiFjaerLaw::Prepared&,
                                                ScalarPairSlot, int, int, ChunkSums&);

}  // namespace grainwave::dem

#pragma GCC pop_options
