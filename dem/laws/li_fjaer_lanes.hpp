// LiFjaerLaw (dem/laws/li_fjaer_law.hpp) over lanes (dem/contact/lanes.hpp; no include guard:
// compiled once per lane kit, in its namespace). The step of an unbonded, bonded or broken
// contact, eqs (1)–(8b), (10)–(13) and the bending moments, with eq (9)'s failure test, and the
// stored energy: the only place they are evaluated, by the scalar law and by every vector pass.
// The transition of a failing bond into the broken state is the scalar law's alone
// (LiFjaerLaw::compute: rare, and a vector pass hands such a slot to the scalar pass).

// One contact per lane as the pass hands it over, and its history (F_s and M already rotated
// into the new contact frame).
struct LiFjaerContact {
  Lane overlap;            // u_n
  Lane overlap_increment;  // Δu_n
  Lane r_small2;           // r_s²
  Lane area_per_length;    // r_s²/(r_1 + r_2)
  V3 normal, shear_increment, bend_increment;
};
struct LiFjaerSlot {
  V3 shear_force, moment;
  Lane plastic_overlap, normal_force;  // u_n,p and F_n of the last step
  Mask bonded, broken;                 // neither: unbonded
};
struct LiFjaerResult {
  Lane delta, delta_plus;            // δ = u_n − u_n,p and δ⁺ after the step
  Lane k_grain, k_b;                 // k_c (or k_cbroken) and k_b of the contact
  Lane kn, ks, kbend;                // tangent stiffnesses (elastic: docs/theory.md §7.1)
  Lane plastic_work, friction_work;  // eqs (3), (7), (8a); eqs (5), (13)
  Mask tensile, compressive, shear;  // eq (9) on bonded lanes, in that priority
};

// Eq (6): the bonded normal force at elastic overlap δ.
inline Lane li_fjaer_bonded_force(Lane delta, Lane k_c, Lane k_b) {
  return select(delta > splat(0.0), (k_c * delta + k_b) * delta, k_b * delta);
}

// Eq (7): the plastic overlap increment of a bonded contact. The trial force is the elastic
// force with u_n,p unchanged; |F_n| grows if it has the sign of the previous force (or that was
// zero) and a larger magnitude; a step that crosses zero is plastic only beyond zero (δ_trial).
inline Lane li_fjaer_bond_plastic_increment(const LiFjaerLaw::Prepared& p, Lane delta_trial,
                                            Lane overlap_increment, Lane k_c, Lane k_b,
                                            Lane old_force) {
  const Lane p_b = splat(p.p_b);
  if (p.freeze_plasticity) return splat(0.0);
  if (p.literal_bonded_condition) return p_b * overlap_increment;
  const Lane trial_force = li_fjaer_bonded_force(delta_trial, k_c, k_b);
  const Lane grown = zero_unless(abs(trial_force) > abs(old_force), p_b * overlap_increment);
  return select(old_force * trial_force < splat(0.0), p_b * delta_trial, grown);
}

// Eq (3) for an unbonded or broken contact, with the force of the previous step. Under
// `loaded_only` the plastic part is that of the increment at δ > 0: min(Δu_n, u_n − u_n,p).
inline Lane li_fjaer_grain_plastic_increment(const LiFjaerLaw::Prepared& p, Lane overlap,
                                             Lane overlap_increment, Lane plastic_overlap,
                                             Lane old_force) {
  const Lane zero = splat(0.0);
  if (p.freeze_plasticity) return zero;
  const Lane loaded_part = p.literal_gap_plasticity
                               ? overlap_increment
                               : min(overlap_increment, overlap - plastic_overlap);
  const Mask plastic = (overlap_increment > zero) & (loaded_part > zero);
  if (!any(plastic)) return zero;
  const Lane fraction =
      splat(p.p_b) + splat(p.fraction_numerator) / (splat(p.p_c) * old_force + splat(1.0));
  return zero_unless(plastic, fraction * loaded_part);
}

// Bending stiffness dM/dθ of a bond (after eq 8b) and of a closed broken contact (eq 12).
inline Lane li_fjaer_bond_bending(const LiFjaerLaw::Prepared& p, Lane r_small2, Lane k_b) {
  if (p.literal_bending) return splat(0.25 * std::numbers::pi) * r_small2 * r_small2 * k_b;
  return splat(0.25) * r_small2 * k_b;
}
inline Lane li_fjaer_crack_bending(const LiFjaerLaw::Prepared& p, Lane r_small2, Lane k_cbroken,
                                   Lane delta_plus) {
  if (p.literal_bending)
    return splat(0.25 * std::numbers::pi) * splat(p.h_w) * r_small2 * r_small2 * k_cbroken;
  return splat(0.25) * splat(p.h_w) * r_small2 * k_cbroken * delta_plus;
}

// Eqs (5), (13): F_s rescaled to at most `limit` (≥ 0) on the lanes of m, direction kept; the
// slip work limit (|F_s trial| − limit)/k_s where k_s > 0.
inline Lane li_fjaer_coulomb_slip(Mask m, V3& shear_force, Lane limit, Lane shear_stiffness) {
  const Lane zero = splat(0.0);
  const Lane squared = dot(shear_force, shear_force);
  const Mask slip = m & !(squared <= limit * limit);
  if (!any(slip)) return zero;
  const Lane magnitude = sqrt(squared);
  shear_force = select(slip, (limit / magnitude) * shear_force, shear_force);
  return zero_unless(slip & (shear_stiffness > zero),
                     limit * (magnitude - limit) / shear_stiffness);
}

// The stored elastic energy (the elastic unloading branches at the current plastic overlap),
// from δ, δ⁺, the stiffnesses k_grain (k_c or k_cbroken), k_b, k_s and k_m of the contact and
// its history: U_n + |F_s|²/(2 k_s) + |M|²/(2 k_m).
inline Lane li_fjaer_energy(Lane delta, Lane delta_plus, Lane k_grain, Lane k_b,
                            Lane shear_stiffness, Lane bending_stiffness, const LiFjaerSlot& h) {
  const Lane zero = splat(0.0), three = splat(3.0), half = splat(0.5);
  const Lane cube = k_grain * delta_plus * delta_plus * delta_plus;
  Lane energy = select(h.bonded, cube / three + half * k_b * delta * delta, cube / three);
  energy = select(shear_stiffness > zero,
                  energy + half * dot(h.shear_force, h.shear_force) / shear_stiffness, energy);
  energy = select(bending_stiffness > zero,
                  energy + half * dot(h.moment, h.moment) / bending_stiffness, energy);
  return energy;
}

// The same of the history h at overlap u_n, its stiffnesses derived from the contact.
inline Lane li_fjaer_stored_energy(const LiFjaerLaw::Prepared& p, Lane overlap, Lane r_small2,
                                   Lane area_per_length, const LiFjaerSlot& h) {
  const Lane zero = splat(0.0);
  const Lane delta = overlap - h.plastic_overlap;
  const Lane delta_plus = max(delta, zero);
  const Lane k_c = splat(p.grain_stiffness) * area_per_length;
  const Lane k_b = splat(p.bond_stiffness) * area_per_length;
  const Lane k_grain = select(h.broken, splat(p.crack_stiffness) * area_per_length, k_c);
  const Lane shear_stiffness =
      select(h.bonded, (k_c * delta_plus + k_b) * splat(p.inv_b_b),
             k_grain * delta_plus * select(h.broken, splat(p.inv_b_broken), splat(p.inv_b_ub)));
  const Mask bent_crack = h.broken & (delta >= zero);
  const Lane bending_stiffness =
      select(h.bonded, li_fjaer_bond_bending(p, r_small2, k_b),
             zero_unless(bent_crack, li_fjaer_crack_bending(p, r_small2, k_grain, delta_plus)));
  return li_fjaer_energy(delta, delta_plus, k_grain, k_b, shear_stiffness, bending_stiffness, h);
}

// One step of the lanes in `live` (contacts that go on: bonded, or unbonded and broken with
// u_n ≥ 0): updates h (u_n,p, F_s, M, F_n; the state is the failure test's to change) and
// returns what the pass and the energy budget need. The order of the operations is the scalar
// law's of old, so its results did not move when it became this code.
inline LiFjaerResult li_fjaer(const LiFjaerLaw::Prepared& p, Mask live, const LiFjaerContact& c,
                              LiFjaerSlot& h) {
  const Lane zero = splat(0.0), half = splat(0.5), two = splat(2.0);
  const Mask bonded = live & h.bonded, loose = live & !h.bonded;
  LiFjaerResult r;
  const Lane k_c = splat(p.grain_stiffness) * c.area_per_length;
  const Lane k_b = splat(p.bond_stiffness) * c.area_per_length;
  const Lane k_grain = select(h.broken, splat(p.crack_stiffness) * c.area_per_length, k_c);
  r.k_grain = k_grain;
  r.k_b = k_b;

  // Plastic overlap: eq (7) bonded, eq (3) unbonded and broken; then δ and F_n (eqs 6, 1, 10).
  Lane increment = zero;
  if (any(bonded))
    increment = li_fjaer_bond_plastic_increment(p, c.overlap - h.plastic_overlap,
                                                c.overlap_increment, k_c, k_b, h.normal_force);
  if (any(loose))
    increment = select(bonded, increment,
                       li_fjaer_grain_plastic_increment(p, c.overlap, c.overlap_increment,
                                                        h.plastic_overlap, h.normal_force));
  h.plastic_overlap = h.plastic_overlap + increment;
  r.delta = c.overlap - h.plastic_overlap;
  r.delta_plus = max(r.delta, zero);
  const Lane fn = select(h.bonded, li_fjaer_bonded_force(r.delta, k_c, k_b),
                         k_grain * r.delta_plus * r.delta_plus);
  r.plastic_work = half * (h.normal_force + fn) * increment;

  // Shear: eqs (8a), (8b) bonded (reduced by 1 − h_p while |F_s| grows); eqs (4), (11) with the
  // Coulomb limits (5), (13).
  r.ks =
      select(h.bonded, (k_c * r.delta_plus + k_b) * splat(p.inv_b_b),
             k_grain * r.delta_plus * select(h.broken, splat(p.inv_b_broken), splat(p.inv_b_ub)));
  const V3 bond_increment = (-r.ks) * c.shear_increment;
  const Mask grows = bonded & (dot(h.shear_force + bond_increment, h.shear_force + bond_increment) >
                               dot(h.shear_force, h.shear_force));
  V3 shear =
      select(h.bonded, h.shear_force + bond_increment, h.shear_force - r.ks * c.shear_increment);
  if (any(grows)) {
    const V3 grown = h.shear_force + splat(p.shear_growth_factor) * bond_increment;
    // Eq (8a): the part h_p Δu_s of the displacement that loads no spring is plastic slip.
    const Lane slip_work =
        half * dot(h.shear_force + grown, c.shear_increment) * splat(1.0 - p.shear_growth_factor);
    r.plastic_work = select(grows, r.plastic_work - slip_work, r.plastic_work);
    shear = select(grows, grown, shear);
  }
  r.friction_work = li_fjaer_coulomb_slip(
      loose, shear, select(h.broken, splat(p.f_broken), splat(p.f_ub)) * fn, r.ks);
  h.shear_force = shear;

  // Bending: the bond's (after eq 8b), a closed broken contact's (eq 12), none unbonded.
  const Mask bent_crack = h.broken & (r.delta >= zero);
  r.kbend =
      select(h.bonded, li_fjaer_bond_bending(p, c.r_small2, k_b),
             zero_unless(bent_crack, li_fjaer_crack_bending(p, c.r_small2, k_grain, r.delta_plus)));
  h.moment = zero_unless(h.bonded | bent_crack, h.moment - r.kbend * c.bend_increment);
  r.kn = select(h.bonded, select(r.delta > zero, two * k_c * r.delta + k_b, k_b),
                two * k_grain * r.delta_plus);
  h.normal_force = fn;

  // Eq (9) on the average stresses, compared as forces on A_b = π r_s².
  const Lane strength = splat(p.cohesion) * c.r_small2 + splat(p.f_b) * fn;
  r.tensile = bonded & (fn <= splat(-p.tensile_strength) * c.r_small2);
  r.compressive = bonded & !r.tensile & (fn >= splat(p.compressive_strength) * c.r_small2);
  r.shear = bonded & !(r.tensile | r.compressive) &
            ((strength <= zero) | (dot(shear, shear) >= strength * strength));
  return r;
}
