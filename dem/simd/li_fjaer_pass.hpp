// The Li–Fjær pair pass over lanes (dem/contact/lanes.hpp; no include guard: compiled once per
// vector kit, in its namespace, by dem/simd/pass_avx512.cpp and dem/simd/pass_avx2.cpp), after
// dem/simd/hertz_mindlin_pass.hpp. The geometry, the contact-frame rotation and the law are the
// scalar pass's lane code (dem/laws/li_fjaer_lanes.hpp); a contact that starts this step and a
// bond that fails this step (eq 9: crack log, failure energy, the broken state's forces) go to
// the scalar pass in their slot's turn (ScalarPairSlot), which depends on the slot's own data
// only. Every slot ends as the scalar pass leaves it, to the bit.

// LiFjaerLaw::History as 9 doubles: F_s (0–2), M (3–5), u_n,p (6), F_n of the last step (7), the
// state in the low byte of 8 (the padding bytes are zero).
inline constexpr int kLiFjaerHistoryDoubles = 9;
static_assert(sizeof(LiFjaerLaw::History) == kLiFjaerHistoryDoubles * sizeof(double));
static_assert(offsetof(LiFjaerLaw::History, moment) == 3 * sizeof(double));
static_assert(offsetof(LiFjaerLaw::History, plastic_overlap) == 6 * sizeof(double));
static_assert(offsetof(LiFjaerLaw::History, normal_force) == 7 * sizeof(double));
static_assert(offsetof(LiFjaerLaw::History, state) == 8 * sizeof(double));

// What the slots of one batch leave for the owners' sums and the chunk's energies.
struct LiFjaerLanesOut {
  Mask live;                     // contacts that go on (stored by the pass)
  Mask to_scalar;                // slots the scalar pass takes
  V3 force, torque_j, torque_i;  // on j; i's share
  LiFjaerSlot h;                 // the new history
  LiFjaerResult r;
  Lane u, elastic;
};

// The live lanes of a batch: kinematics, history, the law, the loads and the energy.
template <bool kEnergy>
inline void li_fjaer_live_lanes(const PairSlotArrays& a, const LiFjaerLaw::Prepared& law, int kb,
                                const PairBatch& b, Lane inv_dist, LiFjaerLanesOut& o) {
  const Lane half = splat(0.5), dt = splat(a.dt);
  const V3& d = b.d;
  const Lane ri = b.ri, rj = b.rj;
  const V3 n = inv_dist * d;
  const Lane li = ri - half * o.u, lj = rj - half * o.u;
  const V3 vi = gather3(o.live, b.i3, a.velocity), vj = gather3(o.live, b.j3, a.velocity);
  const V3 wi = gather3(o.live, b.i3, a.spin), wj = gather3(o.live, b.j3, a.spin);
  // Velocity of j's contact point relative to i's; twist and bending increments.
  const V3 vrel = vj - vi - cross(lj * wj + li * wi, n);
  const Lane vn = dot(vrel, n);
  const V3 vt = vrel - vn * n;
  const Lane twist = half * dot(wi + wj, d) * inv_dist * dt;
  const V3 dtheta = dt * (wj - wi);
  // The history, F_s and M rotated with the contact frame.
  double* const hist = a.history + kLiFjaerHistoryDoubles * kb;
  Lane field[8];
  load_fields8(o.live, hist, kLiFjaerHistoryDoubles, field);
  o.h.shear_force = rotate_with_contact({field[0], field[1], field[2]}, n, d, inv_dist, twist);
  o.h.moment = rotate_with_contact({field[3], field[4], field[5]}, n, d, inv_dist, twist);
  o.h.plastic_overlap = field[6];
  o.h.normal_force = field[7];
  const Lane r_small = min(ri, rj);
  const Lane r_small2 = r_small * r_small;
  const LiFjaerContact c{o.u,
                         o.u - load(b.lanes, a.pair_overlap + kb),
                         r_small2,
                         r_small2 / b.rsum,
                         n,
                         dt * vt,
                         dtheta - dot(dtheta, n) * n};
  o.r = li_fjaer(law, o.live, c, o.h);
  o.to_scalar = o.to_scalar | o.r.tensile | o.r.compressive | o.r.shear;
  o.force = o.h.normal_force * n + o.h.shear_force;
  const V3 nxf = cross(n, o.force);
  o.torque_j = o.h.moment - lj * nxf;
  o.torque_i = li * nxf + o.h.moment;
  if constexpr (kEnergy)  // from the step's stiffnesses (lanes that fail go to the scalar pass)
    o.elastic =
        li_fjaer_energy(o.r.delta, o.r.delta_plus, o.r.k_grain, o.r.k_b, o.r.ks, o.r.kbend, o.h);
}

// The owners' sums and the chunk's energies in slot order, as the scalar pass adds them: a slot
// handed back runs in its place; lanes not live subtract and add zeros (x − (+0) = x).
template <bool kEnergy>
inline void li_fjaer_slot_order(const PairSlotArrays& a, ScalarPairSlot scalar, int kb, int count,
                                const LiFjaerLanesOut& o, ChunkSums& sums) {
  const Mask summed = o.live & !o.to_scalar;
  alignas(64) double f[3][kWidth], t[3][kWidth], e[3][kWidth];
  spill(zero_unless(summed, o.force), f);
  spill(zero_unless(summed, o.torque_i), t);
  if constexpr (kEnergy) {
    spill(zero_unless(summed, o.elastic), e[0]);
    spill(zero_unless(summed, o.r.friction_work), e[1]);
    spill(zero_unless(summed, o.r.plastic_work), e[2]);
  }
  const int hand_back = bits_of(o.to_scalar);
  for (int l = 0; l < count; ++l) {
    const int owner = a.pair_owner[kb + l];
    if (hand_back >> l & 1) [[unlikely]] {
      scalar.run(scalar.context, kb + l, owner);
      continue;
    }
    for (int c = 0; c < 3; ++c) {
      a.force[3 * owner + c] -= f[c][l];
      a.torque[3 * owner + c] -= t[c][l];
    }
    if constexpr (kEnergy) {
      sums.elastic += e[0][l];
      sums.friction += e[1][l];
      sums.plastic += e[2][l];
    }
  }
}

template <bool kEnergy, bool kStiffness>
void li_fjaer_pairs(const PairSlotArrays& a, const LiFjaerLaw::Prepared& law, ScalarPairSlot scalar,
                    int first, int last, ChunkSums& sums) {
  constexpr int kH = kLiFjaerHistoryDoubles;
  zero_owner_sums(a, first, last);
  const int k_end = a.pair_start[last];
  const Lane zero = splat(0.0), one = splat(1.0);
  const unsigned bonded_code = static_cast<unsigned>(LiFjaerLaw::State::bonded);
  const unsigned broken_code = static_cast<unsigned>(LiFjaerLaw::State::broken);
  for (int kb = a.pair_start[first]; kb < k_end; kb += kWidth) {
    if (kb + kSlotsAhead < a.slot_count) {
      // The slot streams kSlotsAhead slots ahead, into L1 (dem/simd/batch_kernels.hpp).
      const int k = kb + kSlotsAhead;
      prefetch(a.pair_active + k);
      prefetch(a.pair_overlap + k);
      for (int h = 0; h < kH * kWidth; h += 8) prefetch(a.history + kH * k + h);
      prefetch(a.pair_j + k);
      prefetch(a.pair_owner + k);
    }
    const PairBatch b = load_pair_batch(a, kb, k_end);
    const int count = b.count;
    const Mask lanes = b.lanes, was_active = b.was_active;
    double* const hist = a.history + kH * kb;

    LiFjaerLanesOut o;
    o.live = lanes & !lanes;
    o.to_scalar = b.touching & !was_active;  // a contact that starts now: a fresh history
    o.force = o.torque_j = o.torque_i = zero_vector();
    o.h = {zero_vector(), zero_vector(), zero, zero, o.live, o.live};
    o.r = {zero, zero, zero, zero, zero, zero, zero, zero, zero, o.live, o.live, o.live};
    o.u = o.elastic = zero;
    if (any(was_active)) {
      const Mask bonded = word_byte_is(was_active, hist + 8, kH, bonded_code);
      o.h.bonded = bonded;
      o.h.broken = word_byte_is(was_active, hist + 8, kH, broken_code);
      const Lane dist = sqrt(b.dist2);
      o.u = b.rsum - dist;
      // A bond persists with an open gap; an unbonded or broken pair with u <= 0 ends.
      o.live = was_active & (bonded | (o.u > zero));
      if (any(o.live)) li_fjaer_live_lanes<kEnergy>(a, law, kb, b, one / dist, o);
    }

    // Stores of every slot the scalar pass does not take; ended and idle slots get zeros.
    const Mask kept = lanes & !o.to_scalar;
    store_load_j(a, kb, count, kept, zero_unless(o.live, o.force), zero_unless(o.live, o.torque_j));
    const V3 f_kept = zero_unless(o.live, o.h.shear_force),
             m_kept = zero_unless(o.live, o.h.moment);
    const Lane fields[8] = {f_kept.x,
                            f_kept.y,
                            f_kept.z,
                            m_kept.x,
                            m_kept.y,
                            m_kept.z,
                            zero_unless(o.live, o.h.plastic_overlap),
                            zero_unless(o.live, o.h.normal_force)};
    store_fields8(kept, hist, kH, fields);
    // The state word changes only where a contact ended (to unbonded: 0).
    const Mask ended = kept & was_active & !o.live;
    if (any(ended)) clear_words(ended, hist + 8, kH);
    store(kept, a.pair_overlap + kb, zero_unless(o.live, o.u));
    store_flags(kept, a.pair_active + kb, o.live);
    if constexpr (kStiffness) {
      store(kept, a.kn + kb, zero_unless(o.live, o.r.kn));
      store(kept, a.kt + kb, zero_unless(o.live, o.r.ks));
      store(kept, a.kb + kb, zero_unless(o.live, o.r.kbend));
    }
    if (!any(o.live | o.to_scalar)) continue;
    li_fjaer_slot_order<kEnergy>(a, scalar, kb, count, o, sums);
  }
}
