// The Hertz–Mindlin pair and wall passes over lanes (dem/contact/lanes.hpp; no include guard:
// compiled once per vector kit, in its namespace, by dem/simd/pass_avx512.cpp and
// dem/simd/pass_avx2.cpp). The slots of a particle chunk go kWidth at a time whatever particle
// owns them; the geometry, the contact-frame rotation and the law are the scalar pass's own lane
// code (dem/contact/contact_frame_lanes.hpp, dem/laws/hertz_mindlin_lanes.hpp), and the i-side
// sums and energies are added slot by slot in the scalar pass's order, so every slot ends as the
// scalar pass (dem/contact/contact_pass.hpp) leaves it, to the bit.

static_assert(sizeof(HertzMindlinLaw::History) == 3 * sizeof(double));  // the stored F_s

// What the scalar pass subtracts from the owners' sums and adds to the chunk's energies, slot by
// slot: lanes outside a contact hold zeros (x − (+0) = x for every x, −0 included).
template <bool kEnergy>
inline void subtract_in_slot_order(double* force, double* torque, const std::int32_t* owner,
                                   int count, const V3& f, const V3& t, const HertzMindlinResult& r,
                                   Lane elastic, ChunkSums& sums) {
  alignas(64) double fo[3][kWidth], to[3][kWidth], e[3][kWidth];
  spill(f, fo);
  spill(t, to);
  if constexpr (kEnergy) {
    spill(elastic, e[0]);
    spill(r.friction_work, e[1]);
    spill(r.viscous_work, e[2]);
  }
  for (int l = 0; l < count; ++l) {
    double* const fi = force + 3 * owner[l];
    double* const ti = torque + 3 * owner[l];
    for (int c = 0; c < 3; ++c) {
      fi[c] -= fo[c][l];
      ti[c] -= to[c][l];
    }
    if constexpr (kEnergy) {
      sums.elastic += e[0][l];
      sums.friction += e[1][l];
      sums.viscous += e[2][l];
    }
  }
}

// The law on the lanes in `contact`, and its energies with kEnergy (zero outside `contact`).
template <bool kEnergy, class EffectiveMass>
inline HertzMindlinResult hertz_mindlin_lanes(const HertzMindlinLaw::Prepared& law, Mask contact,
                                              const HertzMindlinContact& c, Lane dt,
                                              EffectiveMass effective_mass, Lane& elastic) {
  HertzMindlinResult r = hertz_mindlin<kEnergy>(law, contact, c, dt, effective_mass);
  r.force = zero_unless(contact, r.force);
  r.shear_force = zero_unless(contact, r.shear_force);
  elastic = splat(0.0);
  if constexpr (kEnergy) {
    elastic = zero_unless(
        contact, hertz_mindlin_energy(law, r.contact_radius, r.kt, c.overlap, r.shear_force));
    r.viscous_work = zero_unless(contact, r.viscous_work);
  }
  return r;
}

template <bool kEnergy, bool kStiffness>
void hertz_mindlin_pairs(const PairSlotArrays& a, const HertzMindlinLaw::Prepared& law, int first,
                         int last, ChunkSums& sums) {
  zero_owner_sums(a, first, last);
  const int k_end = a.pair_start[last];
  const Lane zero = splat(0.0), one = splat(1.0), half = splat(0.5), dt = splat(a.dt);
  const RecordLayout layout = record_layout();
  for (int kb = a.pair_start[first]; kb < k_end; kb += kWidth) {
    if (kb + kSlotsAhead < a.slot_count) {
      // The slot streams kSlotsAhead slots ahead, into L1 (dem/simd/batch_kernels.hpp).
      const int k = kb + kSlotsAhead;
      prefetch(a.pair_active + k), prefetch(a.pair_overlap + k);
      for (int h = 0; h < 3 * kWidth; h += 8) prefetch(a.history + 3 * k + h);
      prefetch(a.pair_j + k), prefetch(a.pair_owner + k);
    }
    const PairBatch b = load_pair_batch(a, kb, k_end);
    const int count = b.count;
    const Mask lanes = b.lanes, was_active = b.was_active;
    const Index vi = b.vi, vj = b.vj, i3 = b.i3, j3 = b.j3;
    const V3 d = b.d;
    const Lane ri = b.ri, rj = b.rj, rsum = b.rsum;
    const Mask candidate = was_active | b.touching;
    const Records3 records = records3(layout, count);
    double* const hist = a.history + 3 * kb;

    Mask contact = candidate & !candidate;
    Lane u = zero;
    HertzMindlinResult r{zero_vector(), zero_vector(), zero, zero, zero, zero, zero, zero, zero};
    Lane elastic = zero;
    V3 torque_j = zero_vector(), torque_i = zero_vector();
    if (any(candidate)) {
      const Lane dist = sqrt(b.dist2);
      const Lane inv_dist = one / dist;
      const V3 n = inv_dist * d;
      u = rsum - dist;
      // A pair in range with u <= 0 ends (no history kept): HertzMindlinLaw::persists is false.
      contact = candidate & (u > zero);
      const Lane li = ri - half * u, lj = rj - half * u;
      const V3 vi3 = gather3(contact, i3, a.velocity), vj3 = gather3(contact, j3, a.velocity);
      const V3 wi = gather3(contact, i3, a.spin), wj = gather3(contact, j3, a.spin);
      // Velocity of j's contact point relative to i's.
      const V3 vrel = vj3 - vi3 - cross(lj * wj + li * wi, n);
      const Lane vn = dot(vrel, n);
      const V3 vt = vrel - vn * n;
      const Lane twist = half * dot(wi + wj, d) * inv_dist * dt;
      // The stored shear force (zero for a new contact), rotated with the contact frame.
      const V3 h = zero_unless(contact & was_active, load_records3(records, hist));
      const HertzMindlinContact c{
          ri * rj / rsum, u, -vn, n, vt, dt * vt, rotate_with_contact(h, n, d, inv_dist, twist)};
      auto effective_mass = [&] {
        return one / (gather(contact, vi, a.inverse_mass) + gather(contact, vj, a.inverse_mass));
      };
      r = hertz_mindlin_lanes<kEnergy>(law, contact, c, dt, effective_mass, elastic);
      const V3 nxf = cross(n, r.force);
      torque_j = zero_vector() - lj * nxf;
      torque_i = li * nxf + zero_vector();
    }
    store_load_j(a, kb, count, lanes, r.force, zero_unless(contact, torque_j));
    store_records3(records, hist, r.shear_force);
    store(lanes, a.pair_overlap + kb, zero_unless(contact, u));
    store_flags(lanes, a.pair_active + kb, contact);
    if constexpr (kStiffness) {
      store(lanes, a.kn + kb, zero_unless(contact, r.kn));
      store(lanes, a.kt + kb, zero_unless(contact, r.kt));
      store(lanes, a.kb + kb, zero);
    }
    if (!any(contact)) continue;
    subtract_in_slot_order<kEnergy>(a.force, a.torque, a.pair_owner + kb, count, r.force,
                                    zero_unless(contact, torque_i), r, elastic, sums);
  }
}

template <bool kEnergy, bool kStiffness>
void hertz_mindlin_walls(const WallSlotArrays& a, const HertzMindlinLaw::Prepared& law, int first,
                         int last, ChunkSums& sums) {
  const int k_end = a.wall_start[last];
  const Lane zero = splat(0.0), one = splat(1.0), half = splat(0.5), dt = splat(a.dt);
  const RecordLayout layout = record_layout();
  for (int kb = a.wall_start[first]; kb < k_end; kb += kWidth) {
    const int count = k_end - kb < kWidth ? k_end - kb : kWidth;
    const Mask lanes = first_lanes(count);
    const Index vi = load_index(lanes, a.wall_owner + kb);
    const Index i3 = times3(vi);
    const Index wall = load_index(lanes, a.wall_of + kb);
    const Index axis = half_of(wall);
    const Mask is_max = odd(wall);
    // The centre's distance from the wall plane, towards the box.
    const Lane x_axis = gather(lanes, add(i3, axis), a.position);
    const Lane plane = gather(lanes, wall, a.wall_position);
    const Lane centre_gap = select(is_max, plane - x_axis, x_axis - plane);
    const Lane ri = gather(lanes, vi, a.radius);
    const Lane u = ri - centre_gap;
    // A slot in contact now: u > 0 (no history is kept beyond: persists() is false).
    const Mask was_active = load_flags(lanes, a.wall_active + kb);
    const Mask contact = lanes & (u > zero);
    const Records3 records = records3(layout, count);
    double* const hist = a.history + 3 * kb;
    HertzMindlinResult r{zero_vector(), zero_vector(), zero, zero, zero, zero, zero, zero, zero};
    Lane elastic = zero;
    V3 torque_i = zero_vector();
    if (any(contact)) {
      // Outward normal ±e_axis, and the wall's velocity along it.
      const Lane sign = select(is_max, one, splat(-1.0));
      const Lane wall_speed = gather(contact, wall, a.wall_velocity);
      const Mask on_x = equal(axis, 0), on_y = equal(axis, 1), on_z = equal(axis, 2);
      const V3 n{zero_unless(on_x, sign), zero_unless(on_y, sign), zero_unless(on_z, sign)};
      const V3 v_wall{zero_unless(on_x, wall_speed), zero_unless(on_y, wall_speed),
                      zero_unless(on_z, wall_speed)};
      const Lane li = ri - half * u;
      const V3 vi3 = gather3(contact, i3, a.velocity), wi = gather3(contact, i3, a.spin);
      // Velocity of the wall at the contact point relative to i's.
      const V3 vrel = v_wall - vi3 - li * cross(wi, n);
      const Lane vn = dot(vrel, n);
      const V3 vt = vrel - vn * n;
      // The wall neither tilts nor spins: the contact frame is fixed, nothing to rotate.
      const V3 h = zero_unless(contact & was_active, load_records3(records, hist));
      const HertzMindlinContact c{ri, u, -vn, n, vt, dt * vt, h};
      auto effective_mass = [&] { return one / gather(contact, vi, a.inverse_mass); };
      r = hertz_mindlin_lanes<kEnergy>(law, contact, c, dt, effective_mass, elastic);
      torque_i = zero_unless(contact, li * cross(n, r.force) + zero_vector());
    }
    store_records3(records, a.force_on_wall + 3 * kb, r.force);
    store_records3(records, hist, r.shear_force);
    store(lanes, a.wall_overlap + kb, zero_unless(contact, u));
    store_flags(lanes, a.wall_active + kb, contact);
    // The servo's stiffness: a dashpot answers the wall's speed within the step.
    store(lanes, a.kn + kb, zero_unless(contact, r.kn + r.gamma_n / dt));
    if constexpr (kStiffness) store(lanes, a.kt + kb, zero_unless(contact, r.kt));
    if (!any(contact)) continue;
    subtract_in_slot_order<kEnergy>(a.force, a.torque, a.wall_owner + kb, count, r.force, torque_i,
                                    r, elastic, sums);
  }
}
