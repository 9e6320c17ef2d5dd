// HertzMindlinLaw (dem/laws/hertz_mindlin_law.hpp) over lanes (dem/contact/lanes.hpp; no include
// guard: compiled once per lane kit, in its namespace). Its equations are that file's; this is
// the only place they are evaluated, by the scalar law and by every vector pass.

// One contact per lane, as the pass hands it over: u_n > 0, the stored shear force already in
// the new contact plane.
struct HertzMindlinContact {
  Lane r_star;             // R*
  Lane overlap;            // u_n
  Lane approach_velocity;  // v_n (> 0 approaching)
  V3 normal;               // from i towards j
  V3 shear_velocity;       // v_t
  V3 shear_increment;      // Δu_s = v_t Δt
  V3 shear_force;          // stored elastic shear force on j
};
struct HertzMindlinResult {
  V3 force;        // on j
  V3 shear_force;  // the new stored elastic shear force
  Lane normal_force, kn, kt, gamma_n;
  Lane friction_work, viscous_work;  // with kEnergy only (zero otherwise)
  Lane contact_radius;               // a = sqrt(R* u_n), for the stored energy
};

// `contact`: the lanes holding a contact (the others compute what they compute, and take no
// branch); `effective_mass()`: m* per lane, asked for only when the law is damped.
template <bool kEnergy, class EffectiveMass>
inline HertzMindlinResult hertz_mindlin(const HertzMindlinLaw::Prepared& p, Mask contact,
                                        const HertzMindlinContact& c, Lane dt,
                                        EffectiveMass effective_mass) {
  const Lane zero = splat(0.0);
  HertzMindlinResult r;
  const Lane a = sqrt(c.r_star * c.overlap);
  r.contact_radius = a;
  r.kn = splat(2.0 * p.e_star) * a;
  r.kt = splat(8.0 * p.g_star) * a;
  Lane gamma_t = zero;
  r.gamma_n = zero;
  if (p.damping > 0.0) {
    // sqrt(k_n m*) = (c u_n)^{1/4} with c = (2 E* m*)² R*: two square roots of u_n in a row
    // rather than one after the other with k_n in between (a shorter dependency chain).
    const Lane two_e_m = splat(2.0 * p.e_star) * effective_mass();
    r.gamma_n = splat(p.damping) * sqrt(sqrt(two_e_m * two_e_m * c.r_star * c.overlap));
    gamma_t = splat(p.shear_damping_ratio) * r.gamma_n;
  }
  // (4/3) E* sqrt(R*) u^{3/2} = (2/3) k_n u
  r.normal_force = splat(2.0 / 3.0) * r.kn * c.overlap + r.gamma_n * c.approach_velocity;
  V3 fs_el = c.shear_force - r.kt * c.shear_increment;
  V3 fs = fs_el - gamma_t * c.shear_velocity;
  const Lane limit = splat(p.friction) * max(r.normal_force, zero);
  const Lane fs_norm2 = dot(fs, fs);
  const Mask slip = contact & (fs_norm2 > limit * limit);
  r.friction_work = zero;
  if (any(slip)) {
    // Scaled to the Coulomb limit; the stored elastic part is the scaled total plus the dashpot
    // part, so sliding does not wind the spring up.
    const Lane fs_norm = sqrt(fs_norm2);
    if constexpr (kEnergy) r.friction_work = zero_unless(slip, (fs_norm - limit) * limit / r.kt);
    const V3 scaled = (limit / fs_norm) * fs;
    fs = select(slip, scaled, fs);
    fs_el = select(slip, scaled + gamma_t * c.shear_velocity, fs_el);
  }
  r.shear_force = fs_el;
  r.force = r.normal_force * c.normal + fs;
  r.viscous_work = zero;
  if constexpr (kEnergy)
    r.viscous_work = (r.gamma_n * c.approach_velocity * c.approach_velocity +
                      gamma_t * dot(c.shear_velocity, c.shear_velocity)) *
                     dt;
  return r;
}

// The stored elastic energy (8/15) E* sqrt(R*) u^{5/2} + |F_s|² / (2 k_t) of the new history,
// from the step's contact radius a and k_t (HertzMindlinResult).
inline Lane hertz_mindlin_energy(const HertzMindlinLaw::Prepared& p, Lane contact_radius, Lane kt,
                                 Lane overlap, const V3& shear_force) {
  return splat(8.0 / 15.0 * p.e_star) * contact_radius * overlap * overlap +
         splat(0.5) * dot(shear_force, shear_force) / kt;
}
