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

// Vec3 arrays as 3 doubles per element (Eigen::Vector3d has no padding).
static_assert(sizeof(Vec3) == 3 * sizeof(double));
inline const double* as_doubles(const Vec3* v) {
  return reinterpret_cast<const double*>(v);
}
inline double* as_doubles(Vec3* v) {
  return reinterpret_cast<double*>(v);
}

inline PairSlotArrays PassSupport::pair_slot_arrays(Simulation& s, double* history) {
  State& st = s.state_;
  return {as_doubles(st.position.data()),
          as_doubles(st.velocity.data()),
          as_doubles(st.spin.data()),
          st.radius.data(),
          st.inverse_mass.data(),
          st.pair_start.data(),
          s.pair_owner_.data(),
          st.pair_j.data(),
          st.pair_active.data(),
          st.pair_overlap.data(),
          history,
          s.pair_load_j_.data(),
          s.incoming_position_.data(),
          s.pair_kn_.data(),
          s.pair_kt_.data(),
          s.pair_kb_.data(),
          as_doubles(st.force.data()),
          as_doubles(st.torque.data()),
          st.dt,
          static_cast<int>(st.pair_j.size())};
}

inline WallSlotArrays PassSupport::wall_slot_arrays(Simulation& s, double* history,
                                                    const double* wall_velocity) {
  State& st = s.state_;
  return {as_doubles(st.position.data()),
          as_doubles(st.velocity.data()),
          as_doubles(st.spin.data()),
          st.radius.data(),
          st.inverse_mass.data(),
          st.wall_start.data(),
          s.wall_owner_.data(),
          st.wall_of.data(),
          st.wall_active.data(),
          st.wall_overlap.data(),
          history,
          as_doubles(s.wall_force_on_wall_.data()),
          s.wall_kn_.data(),
          s.wall_kt_.data(),
          as_doubles(st.force.data()),
          as_doubles(st.torque.data()),
          st.wall_position.data(),
          wall_velocity,
          st.dt};
}

// The lane passes of the Simulation's vector kit (dem/simd/batch_kernels.hpp).
template <bool kEnergy, bool kStiffness, class Prepared>
void lane_pairs(KernelIsa isa, const PairSlotArrays& a, const Prepared& law, ScalarPairSlot scalar,
                int first, int last, ChunkSums& sums) {
  if (isa == KernelIsa::avx512)
    lanes::avx512::pairs<kEnergy, kStiffness>(a, law, scalar, first, last, sums);
  else
    lanes::avx2::pairs<kEnergy, kStiffness>(a, law, scalar, first, last, sums);
}
template <bool kEnergy, bool kStiffness, class Prepared>
void lane_walls(KernelIsa isa, const WallSlotArrays& a, const Prepared& law, int first, int last,
                ChunkSums& sums) {
  if (isa == KernelIsa::avx512)
    lanes::avx512::walls<kEnergy, kStiffness>(a, law, first, last, sums);
  else
    lanes::avx2::walls<kEnergy, kStiffness>(a, law, first, last, sums);
}

// The energies of one contact's step into the chunk's sums.
template <class Law, bool kEnergy>
inline void add_energies(ChunkSums& sums, const ContactKinematics& kin,
                         const typename Law::Params& params, const auto& prepared,
                         const typename Law::History& h, const ContactResponse& resp) {
  if constexpr (kEnergy) {
    if constexpr (requires { Law::elastic_energy(kin, prepared, h); })
      sums.elastic += Law::elastic_energy(kin, prepared, h);  // the law's Prepared form
    else if constexpr (LawWithElasticEnergy<Law>)
      sums.elastic += Law::elastic_energy(kin, params, h);
    sums.friction += resp.friction_dissipation;
    sums.viscous += resp.viscous_dissipation;
    sums.plastic += resp.plastic_dissipation;
    sums.bond_failure += resp.bond_failure_energy;
  }
}

// The scalar pass's view of one contact pass: the arrays it reads and writes, and one pair slot
// or one particle's wall slots at a time, everything as the laws and the engine define it.
// Local copies of the laws' constants: nothing in the loop can alias them, so derived constants
// hoist.
template <class PL, class WL, bool kEnergy, bool kStiffness>
struct ScalarSlots {
  using PH = typename PL::History;
  using WH = typename WL::History;
  const typename PL::Params& pair_params;
  const typename WL::Params& wall_params;
  decltype(prepared_params<PL>(pair_params)) pp;
  decltype(prepared_params<WL>(wall_params)) wp;
  double dt, time;
  std::int64_t step;
  const std::int32_t* id;
  const Vec3 *x, *v, *w;
  const double *r, *inv_m;
  const std::int32_t* pj;
  std::uint8_t* pa;
  double* po;
  PH* hist;
  double* load_j;
  const std::int32_t* inc_pos;
  double *pkn, *pkt, *pkb;
  const std::int32_t* ws;
  const std::uint8_t* wof;
  std::uint8_t* wa;
  double* wo;
  WH* whist;
  Vec3* wf;
  double *wkn, *wkt;
  std::array<double, kWallCount> wall_pos, wall_vel;
  std::vector<std::vector<Crack>>* chunk_cracks;

  // Slot k's force and torque on j (6 doubles at its incoming position, see Simulation).
  void set_load_j(int k, const Vec3& force, const Vec3& torque) const {
    double* load = load_j + 6 * static_cast<std::ptrdiff_t>(inc_pos[k]);
    Vec3::Map(load) = force;
    Vec3::Map(load + 3) = torque;
  }
  void end_pair(int k) const {
    set_load_j(k, Vec3::Zero(), Vec3::Zero());
    if constexpr (kStiffness) pkn[k] = pkt[k] = pkb[k] = 0.0;
  }
  void end_wall(int k) const {
    wf[k].setZero();
    wkn[k] = 0.0;
    if constexpr (kStiffness) wkt[k] = 0.0;
  }
  void log_crack(const ContactResponse& resp, int i, int j, const Vec3& at, const Vec3& nrm,
                 int c) const {
    Crack crack;
    crack.time = time;
    crack.step = step;
    crack.mode = resp.failure;
    crack.position = at;
    crack.normal = nrm;
    crack.particle_i = static_cast<std::uint64_t>(id[i]);
    crack.particle_j = static_cast<std::uint64_t>(id[j]);
    crack.radius = std::min(r[i], r[j]);
    crack.normal_stress = resp.failure_normal_stress;
    crack.shear_stress = resp.failure_shear_stress;
    (*chunk_cracks)[c].push_back(crack);
  }

  // Pair slot k of particle i; subtracts its force and torque from the i-side sums fi, ti. The
  // scalar pass runs it on every slot, a vector pass on the slots it hands back (ScalarPairSlot).
  void pair(int i, int k, Vec3& fi, Vec3& ti, ChunkSums& cs, int c) const {
    const Vec3 xi = x[i], vi = v[i], wi = w[i];
    const double ri = r[i];
    const int j = pj[k];
    const Vec3 d = x[j] - xi;
    const double dist2 = d.squaredNorm();
    const double rsum = ri + r[j];
    if (!pa[k] && dist2 >= rsum * rsum) return end_pair(k);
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
      return end_pair(k);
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
    kin.effective_mass = 1.0 / (inv_m[i] + inv_m[j]);
    kin.dt = dt;
    const ContactResponse resp = PL::compute(kin, pp, h);
    po[k] = u;
    add_energies<PL, kEnergy>(cs, kin, pair_params, pp, h, resp);
    if constexpr (kStiffness) {
      pkn[k] = resp.normal_stiffness;
      pkt[k] = resp.shear_stiffness;
      pkb[k] = resp.bending_stiffness;
    }
    if constexpr (LawWithBond<PL>) {
      if (resp.failure != BondFailure::none) [[unlikely]]
        log_crack(resp, i, j, xi + li * nrm, nrm, c);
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
  }

  // Wall slots [k_first, k_last) of particle i (wall = j, radius +∞); subtracts their forces and
  // torques from fi, ti.
  void walls(int i, int k_first, int k_last, Vec3& fi, Vec3& ti, ChunkSums& cw) const {
    const Vec3 xi = x[i], vi = v[i], wi = w[i];
    const double ri = r[i];
    for (int k = k_first; k < k_last; ++k) {
      const int wall = wof[k];
      const int axis = wall >> 1;
      const bool is_max = wall & 1;
      const double centre_gap = is_max ? wall_pos[wall] - xi[axis] : xi[axis] - wall_pos[wall];
      const double u = ri - centre_gap;
      WH& h = whist[k];
      if (!wa[k]) {
        if (u <= 0.0) {
          end_wall(k);
          continue;
        }
        h = WH{};
        wa[k] = 1;
        wo[k] = 0.0;
      } else if (u <= 0.0 && !WL::persists(h)) {
        h = WH{};
        wa[k] = 0;
        wo[k] = 0.0;
        end_wall(k);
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
      kin.effective_mass = 1.0 / inv_m[i];
      kin.dt = dt;
      const ContactResponse resp = WL::compute(kin, wp, h);
      wo[k] = u;
      add_energies<WL, kEnergy>(cw, kin, wall_params, wp, h, resp);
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
  }
};

template <class PL, class WL>
template <bool kEnergy, bool kStiffness>
GRAINWAVE_FLATTEN void Kernels<PL, WL>::contact_pass(Simulation& s,
                                                     const typename PL::Params& pair_params,
                                                     const typename WL::Params& wall_params,
                                                     std::vector<PH>& ph, std::vector<WH>& wh,
                                                     std::vector<ChunkSums>& sums) {
  State& st = s.state_;
  std::array<double, kWallCount> wall_vel;
  for (int k = 0; k < kWallCount; ++k) wall_vel[k] = st.wall_control[k].velocity;
  const ScalarSlots<PL, WL, kEnergy, kStiffness> scalar_slots{
      .pair_params = pair_params,
      .wall_params = wall_params,
      .pp = prepared_for_step<PL>(pair_params, st.controls.freeze_plasticity),
      .wp = prepared_for_step<WL>(wall_params, st.controls.freeze_plasticity),
      .dt = st.dt,
      .time = st.time,
      .step = st.step,
      .id = st.id.data(),
      .x = st.position.data(),
      .v = st.velocity.data(),
      .w = st.spin.data(),
      .r = st.radius.data(),
      .inv_m = st.inverse_mass.data(),
      .pj = st.pair_j.data(),
      .pa = st.pair_active.data(),
      .po = st.pair_overlap.data(),
      .hist = ph.data(),
      .load_j = s.pair_load_j_.data(),
      .inc_pos = s.incoming_position_.data(),
      .pkn = s.pair_kn_.data(),
      .pkt = s.pair_kt_.data(),
      .pkb = s.pair_kb_.data(),
      .ws = st.wall_start.data(),
      .wof = st.wall_of.data(),
      .wa = st.wall_active.data(),
      .wo = st.wall_overlap.data(),
      .whist = wh.data(),
      .wf = s.wall_force_on_wall_.data(),
      .wkn = s.wall_kn_.data(),
      .wkt = s.wall_kt_.data(),
      .wall_pos = st.wall_position,
      .wall_vel = wall_vel,
      .chunk_cracks = &s.chunk_cracks_};
  const auto& pp = scalar_slots.pp;
  const auto& wp = scalar_slots.wp;
  const int n = static_cast<int>(st.id.size());
  const std::int32_t* ps = st.pair_start.data();
  const std::int32_t* ws = st.wall_start.data();
  Vec3* f_out = st.force.data();
  Vec3* t_out = st.torque.data();
  // Pair contacts go four or eight at a time through a vector pass where the Simulation's kit has
  // one for the law (dem/simd/batch_kernels.hpp); the scalar pass otherwise. Once per pass (the
  // laws' Params do not change within it).
  [[maybe_unused]] const PairSlotArrays slots =
      PassSupport::pair_slot_arrays(s, reinterpret_cast<double*>(ph.data()));
  [[maybe_unused]] const WallSlotArrays wall_slots =
      PassSupport::wall_slot_arrays(s, reinterpret_cast<double*>(wh.data()), wall_vel.data());
  [[maybe_unused]] const KernelIsa isa = s.kernel_isa();
  const bool batched = s.pair_kernel_vectorized() && s.pair_owner_.size() == st.pair_j.size();
  const bool walls_batched =
      s.wall_kernel_vectorized() && s.wall_owner_.size() == st.wall_of.size();

  const auto [c_first, c_last] = s.thread_block();
  for (int c = c_first; c < c_last; ++c) {
    // The pairs' and the walls' energies apart, each in slot order, so that the vector passes
    // (a chunk's pairs, then its walls) add them as this loop does (per particle, pairs then
    // walls): bit for bit the same sums.
    ChunkSums cs, cw;
    const int first = c * kChunk, end = std::min(n, (c + 1) * kChunk);
    if constexpr (kLanePairs<PL>) {
      if (batched) {
        // A slot the lane pass hands back runs here, in its turn.
        struct Context {
          const ScalarSlots<PL, WL, kEnergy, kStiffness>* slots;
          Vec3* f_out;
          Vec3* t_out;
          ChunkSums* cs;
          int c;
        } context{&scalar_slots, f_out, t_out, &cs, c};
        const ScalarPairSlot scalar{&context, [](void* p, int k, int i) {
                                      auto* x = static_cast<Context*>(p);
                                      x->slots->pair(i, k, x->f_out[i], x->t_out[i], *x->cs, x->c);
                                    }};
        lane_pairs<kEnergy, kStiffness>(isa, slots, pp, scalar, first, end, cs);
      }
    }
    // The scalar pass for what no kernel took: per particle, its pairs, then its walls.
    const int scalar_end = batched && walls_batched ? first : end;
    for (int i = first; i < scalar_end; ++i) {
      Vec3 fi = batched ? f_out[i] : Vec3::Zero();
      Vec3 ti = batched ? t_out[i] : Vec3::Zero();
      if (!batched)
        for (int k = ps[i]; k < ps[i + 1]; ++k) scalar_slots.pair(i, k, fi, ti, cs, c);
      scalar_slots.walls(i, ws[i], walls_batched ? ws[i] : ws[i + 1], fi, ti, cw);
      f_out[i] = fi;
      t_out[i] = ti;
    }
    // After the chunk's pairs, as the scalar pass takes a particle's walls after its pairs.
    if constexpr (kLaneWalls<WL>) {
      if (walls_batched) lane_walls<kEnergy, kStiffness>(isa, wall_slots, wp, first, end, cw);
    }
    cs += cw;
    sums[c] = cs;
  }
}

}  // namespace grainwave::dem
