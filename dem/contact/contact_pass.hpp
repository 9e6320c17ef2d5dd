#pragma once
// The contact pass's definition (declared in dem/engine/simulation_kernels.hpp), included only by
// the generated contact_pass_<Law>.cpp (cmake/GrainwaveLaws.cmake): an in-class (implicitly inline)
// definition was instantiated again in the step's file for inlining, although the explicit
// instances exist (27 s of the release build's compiles). dem/engine/simulation_step.cpp calls the
// instances; a call per step costs nothing.
#include <vector>

#include "dem/engine/simulation_kernels.hpp"
#include "dem/simd/batch_kernels.hpp"

namespace grainwave::dem {

template <class PL, class WL>
template <bool kEnergy, bool kStiffness>
GRAINWAVE_FLATTEN void Kernels<PL, WL>::contact_pass(Simulation& s,
                                                     const typename PL::Params& pair_params,
                                                     const typename WL::Params& wall_params,
                                                     std::vector<PH>& ph, std::vector<WH>& wh,
                                                     std::vector<ChunkSums>& sums) {
  State& st = s.state_;
  // Local copies: nothing in the loop can alias them, so derived constants hoist.
  const auto pp = prepared_params<PL>(pair_params);
  const auto wp = prepared_params<WL>(wall_params);
  const int n = static_cast<int>(st.id.size());
  const double dt = st.dt;
  const Vec3* x = st.position.data();
  const Vec3* v = st.velocity.data();
  const Vec3* w = st.spin.data();
  const double* r = st.radius.data();
  const double* inv_m = st.inverse_mass.data();
  const std::int32_t* ps = st.pair_start.data();
  const std::int32_t* pj = st.pair_j.data();
  std::uint8_t* pa = st.pair_active.data();
  double* po = st.pair_overlap.data();
  PH* hist = ph.data();
  double* load_j = s.pair_load_j_.data();
  const std::int32_t* inc_pos = s.incoming_position_.data();
  // Slot k's force and torque on j (6 doubles at its incoming position, see Simulation).
  auto set_load_j = [&](int k, const Vec3& force, const Vec3& torque) {
    double* load = load_j + 6 * static_cast<std::ptrdiff_t>(inc_pos[k]);
    Vec3::Map(load) = force;
    Vec3::Map(load + 3) = torque;
  };
  double* pkn = s.pair_kn_.data();
  double* pkt = s.pair_kt_.data();
  double* pkb = s.pair_kb_.data();
  const std::int32_t* ws = st.wall_start.data();
  const std::uint8_t* wof = st.wall_of.data();
  std::uint8_t* wa = st.wall_active.data();
  double* wo = st.wall_overlap.data();
  WH* whist = wh.data();
  Vec3* wf = s.wall_force_on_wall_.data();
  double* wkn = s.wall_kn_.data();
  double* wkt = s.wall_kt_.data();
  Vec3* f_out = st.force.data();
  Vec3* t_out = st.torque.data();
  const std::array<double, kWallCount> wall_pos = st.wall_position;
  std::array<double, kWallCount> wall_vel;
  for (int k = 0; k < kWallCount; ++k) wall_vel[k] = st.wall_control[k].velocity;
  // Pair contacts go eight at a time through an AVX-512 kernel where the CPU has one for the law
  // (dem/simd/batch_kernels.hpp); the scalar pass otherwise.
  auto raw = [](auto* vec3s) {  // Vec3 arrays as 3 doubles per element (no padding)
    using D = std::conditional_t<std::is_const_v<std::remove_pointer_t<decltype(vec3s)>>,
                                 const double, double>;
    return reinterpret_cast<D*>(vec3s);
  };
  static_assert(sizeof(Vec3) == 3 * sizeof(double));
  [[maybe_unused]] const PairSlotArrays slots{raw(x),
                                              raw(v),
                                              raw(w),
                                              r,
                                              inv_m,
                                              ps,
                                              s.pair_owner_.data(),
                                              pj,
                                              pa,
                                              po,
                                              reinterpret_cast<double*>(hist),
                                              load_j,
                                              inc_pos,
                                              pkn,
                                              pkt,
                                              pkb,
                                              raw(f_out),
                                              raw(t_out),
                                              dt,
                                              static_cast<int>(st.pair_j.size())};
  [[maybe_unused]] const WallSlotArrays wall_slots{raw(x),
                                                   raw(v),
                                                   raw(w),
                                                   r,
                                                   inv_m,
                                                   ws,
                                                   s.wall_owner_.data(),
                                                   wof,
                                                   wa,
                                                   wo,
                                                   reinterpret_cast<double*>(whist),
                                                   raw(wf),
                                                   wkn,
                                                   wkt,
                                                   raw(f_out),
                                                   raw(t_out),
                                                   wall_pos.data(),
                                                   wall_vel.data(),
                                                   dt};
  // Once per pass (the law's Params do not change within it).
  const bool batched = s.pair_kernel_vectorized() && s.pair_owner_.size() == st.pair_j.size();
  const bool walls_batched =
      s.wall_kernel_vectorized() && s.wall_owner_.size() == st.wall_of.size();
  if constexpr (std::is_same_v<PL, HertzMindlinLaw>)
    static_assert(sizeof(PH) == 3 * sizeof(double));
  if constexpr (std::is_same_v<WL, HertzMindlinLaw>)
    static_assert(sizeof(WH) == 3 * sizeof(double));

  // One pair slot k of particle i, everything as the laws and the engine define it; subtracts the
  // slot's force and torque from the i-side sums fi, ti. The scalar pass runs it on every slot, a
  // batch kernel on the slots it hands back (ScalarPairSlot).
  auto pair_slot = [&](int i, int k, Vec3& fi, Vec3& ti, ChunkSums& cs, int c) {
    (void)c;  // the crack log's chunk (laws with bonds)
    const Vec3 xi = x[i];
    const Vec3 vi = v[i];
    const Vec3 wi = w[i];
    const double ri = r[i];
    const double inv_mi = inv_m[i];
    const int j = pj[k];
    const Vec3 d = x[j] - xi;
    const double dist2 = d.squaredNorm();
    const double rsum = ri + r[j];
    if (!pa[k] && dist2 >= rsum * rsum) {
      set_load_j(k, Vec3::Zero(), Vec3::Zero());
      if constexpr (kStiffness) pkn[k] = pkt[k] = pkb[k] = 0.0;
      return;
    }
    const double dist = std::sqrt(dist2);
    const double inv_dist = 1.0 / dist;
    const Vec3 nrm = d * inv_dist;  // one division, not three
    const double u = rsum - dist;
    PH& h = hist[k];
    if (!pa[k]) {
      h = PH{};
      pa[k] = 1;
      po[k] = 0.0;
    } else if (u <= 0.0 && !PL::persists(h)) {
      h = PH{};
      pa[k] = 0;
      po[k] = 0.0;
      set_load_j(k, Vec3::Zero(), Vec3::Zero());
      if constexpr (kStiffness) pkn[k] = pkt[k] = pkb[k] = 0.0;
      return;
    }
    const double li = ri - 0.5 * u;
    const double lj = r[j] - 0.5 * u;
    const Vec3 wj = w[j];
    // Velocity of j's contact point relative to i's.
    const Vec3 vrel = v[j] - vi - (lj * wj + li * wi).cross(nrm);
    const double vn = vrel.dot(nrm);
    const Vec3 vt = vrel - vn * nrm;
    // Projections on the normal as (· d) / |d|: they start before the normal is known.
    const double twist = 0.5 * (wi + wj).dot(d) * inv_dist * dt;
    rotate_with_contact(h.shear_force, nrm, d, inv_dist, twist);
    if constexpr (law_uses_moment<PL>()) rotate_with_contact(h.moment, nrm, d, inv_dist, twist);
    ContactKinematics kin;
    kin.normal = nrm;
    kin.overlap = u;
    kin.overlap_increment = u - po[k];
    kin.shear_increment = vt * dt;
    const Vec3 dtheta = (wj - wi) * dt;
    kin.bend_increment = dtheta - dtheta.dot(nrm) * nrm;
    kin.normal_velocity = -vn;
    kin.shear_velocity = vt;
    kin.radius_i = ri;
    kin.radius_j = r[j];
    kin.effective_mass = 1.0 / (inv_mi + inv_m[j]);
    kin.dt = dt;
    const ContactResponse resp = PL::compute(kin, pp, h);
    po[k] = u;
    if constexpr (kEnergy) {
      if constexpr (requires { PL::elastic_energy(kin, pp, h); })
        cs.elastic += PL::elastic_energy(kin, pp, h);  // the law's Prepared form
      else if constexpr (LawWithElasticEnergy<PL>)
        cs.elastic += PL::elastic_energy(kin, pair_params, h);
      cs.friction += resp.friction_dissipation;
      cs.viscous += resp.viscous_dissipation;
      cs.plastic += resp.plastic_dissipation;
      cs.bond_failure += resp.bond_failure_energy;
    }
    if constexpr (kStiffness) {
      pkn[k] = resp.normal_stiffness;
      pkt[k] = resp.shear_stiffness;
      pkb[k] = resp.bending_stiffness;
    }
    if constexpr (LawWithBond<PL>) {
      if (resp.failure != BondFailure::none) [[unlikely]] {
        Crack crack;
        crack.time = st.time;
        crack.step = st.step;
        crack.mode = resp.failure;
        crack.position = xi + li * nrm;
        crack.normal = nrm;
        crack.particle_i = static_cast<std::uint64_t>(st.id[i]);
        crack.particle_j = static_cast<std::uint64_t>(st.id[j]);
        crack.radius = std::min(ri, r[j]);
        crack.normal_stress = resp.failure_normal_stress;
        crack.shear_stress = resp.failure_shear_stress;
        s.chunk_cracks_[c].push_back(crack);
      }
    }
    if (resp.delete_contact) {
      h = PH{};
      pa[k] = 0;
      po[k] = 0.0;
    }
    const Vec3 force = resp.force_on_j;
    const Vec3 nxf = nrm.cross(force);
    set_load_j(k, force, resp.moment_on_j - lj * nxf);
    fi -= force;
    ti -= li * nxf + resp.moment_on_j;
  };

  const auto [c_first, c_last] = s.thread_block();
  for (int c = c_first; c < c_last; ++c) {
    ChunkSums cs;
    const int end = std::min(n, (c + 1) * kChunk);
    if (batched) {
      if constexpr (std::is_same_v<PL, HertzMindlinLaw>) {
        hertz_mindlin_pair_batch<kEnergy, kStiffness>(slots, pp, c * kChunk, end, cs);
      } else if constexpr (std::is_same_v<PL, LiFjaerLaw>) {
        struct Context {
          decltype(pair_slot)* slot;
          Vec3* f_out;
          Vec3* t_out;
          ChunkSums* cs;
          int c;
        } context{&pair_slot, f_out, t_out, &cs, c};
        const ScalarPairSlot scalar{&context, [](void* p, int k, int i) {
                                      auto* x = static_cast<Context*>(p);
                                      (*x->slot)(i, k, x->f_out[i], x->t_out[i], *x->cs, x->c);
                                    }};
        li_fjaer_pair_batch<kEnergy, kStiffness>(slots, pp, scalar, c * kChunk, end, cs);
      }
    }
    // The scalar pass for what no kernel took: per particle, its pairs, then its walls.
    const int scalar_end = batched && walls_batched ? c * kChunk : end;
    for (int i = c * kChunk; i < scalar_end; ++i) {
      const Vec3 xi = x[i];
      const Vec3 vi = v[i];
      const Vec3 wi = w[i];
      const double ri = r[i];
      const double inv_mi = inv_m[i];
      Vec3 fi = batched ? f_out[i] : Vec3::Zero();
      Vec3 ti = batched ? t_out[i] : Vec3::Zero();
      // --- particle pairs (i, j > i), unless a batch kernel took them ---
      if (!batched)
        for (int k = ps[i]; k < ps[i + 1]; ++k) pair_slot(i, k, fi, ti, cs, c);
      // --- walls (wall = j, radius +inf), unless the wall kernel takes them ---
      const int walls_end = walls_batched ? ws[i] : ws[i + 1];
      for (int k = ws[i]; k < walls_end; ++k) {
        const int wall = wof[k];
        const int axis = wall >> 1;
        const bool is_max = wall & 1;
        const double centre_gap = is_max ? wall_pos[wall] - xi[axis] : xi[axis] - wall_pos[wall];
        const double u = ri - centre_gap;
        WH& h = whist[k];
        if (!wa[k]) {
          if (u <= 0.0) {
            wf[k].setZero();
            wkn[k] = 0.0;
            if constexpr (kStiffness) wkt[k] = 0.0;
            continue;
          }
          h = WH{};
          wa[k] = 1;
          wo[k] = 0.0;
        } else if (u <= 0.0 && !WL::persists(h)) {
          h = WH{};
          wa[k] = 0;
          wo[k] = 0.0;
          wf[k].setZero();
          wkn[k] = 0.0;
          if constexpr (kStiffness) wkt[k] = 0.0;
          continue;
        }
        Vec3 nrm = Vec3::Zero();
        nrm[axis] = is_max ? 1.0 : -1.0;
        const double li = ri - 0.5 * u;
        Vec3 vwall = Vec3::Zero();
        vwall[axis] = wall_vel[wall];
        const Vec3 vrel = vwall - vi - li * wi.cross(nrm);
        const double vn = vrel.dot(nrm);
        const Vec3 vt = vrel - vn * nrm;
        // The wall neither tilts nor spins: the contact frame is fixed, nothing to rotate.
        ContactKinematics kin;
        kin.normal = nrm;
        kin.overlap = u;
        kin.overlap_increment = u - wo[k];
        kin.shear_increment = vt * dt;
        kin.bend_increment = -(wi * dt - (wi * dt).dot(nrm) * nrm);
        kin.normal_velocity = -vn;
        kin.shear_velocity = vt;
        kin.radius_i = ri;
        kin.radius_j = std::numeric_limits<double>::infinity();
        kin.effective_mass = 1.0 / inv_mi;
        kin.dt = dt;
        const ContactResponse resp = WL::compute(kin, wp, h);
        wo[k] = u;
        if constexpr (kEnergy) {
          if constexpr (requires { WL::elastic_energy(kin, wp, h); })
            cs.elastic += WL::elastic_energy(kin, wp, h);
          else if constexpr (LawWithElasticEnergy<WL>)
            cs.elastic += WL::elastic_energy(kin, wall_params, h);
          cs.friction += resp.friction_dissipation;
          cs.viscous += resp.viscous_dissipation;
          cs.plastic += resp.plastic_dissipation;
          cs.bond_failure += resp.bond_failure_energy;
        }
        if constexpr (kStiffness) wkt[k] = resp.shear_stiffness;
        wkn[k] = resp.normal_stiffness + resp.normal_damping / dt;
        if (resp.delete_contact) {
          h = WH{};
          wa[k] = 0;
          wo[k] = 0.0;
        }
        const Vec3 force = resp.force_on_j;
        wf[k] = force;
        fi -= force;
        ti -= li * nrm.cross(force) + resp.moment_on_j;
      }
      f_out[i] = fi;
      t_out[i] = ti;
    }
    // After the chunk's pairs, as the scalar pass takes a particle's walls after its pairs.
    if (walls_batched) {
      if constexpr (std::is_same_v<WL, HertzMindlinLaw>)
        hertz_mindlin_wall_batch<kEnergy, kStiffness>(wall_slots, wp, c * kChunk, end, cs);
    }
    sums[c] = cs;
  }
}

}  // namespace grainwave::dem
