#pragma once
// Internal to the engine (included by the engine's step, neighbour list, snapshot and contact
// pass files only): the law-specific kernels.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "dem/contact/lanes.hpp"
#include "dem/engine/simulation.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace grainwave::dem {

struct PairSlotArrays;
struct WallSlotArrays;

// The contact pass is flattened (every call inlined into the loop) for speed. The sanitizer
// build leaves it unflattened: instrumented and flattened, the Li–Fjær pass alone takes ~3 CPU
// minutes to compile (~1 without), and the checks do not depend on the inlining.
#if defined(__SANITIZE_ADDRESS__)
#define GRAINWAVE_FLATTEN
#else
#define GRAINWAVE_FLATTEN [[gnu::flatten]]
#endif

// Particles are processed in fixed chunks; per-chunk partial sums are added in chunk order, so
// reductions do not depend on the number of threads. 128 (a multiple of the kernels' eight):
// the threads' blocks move a chunk at a time, and with 256 the smallest move at 4 500 particles
// was 1/18 of the work.
inline constexpr int kChunk = 128;

// Rotates a stored contact vector (shear force or bending moment) with the contact frame: the
// lanes' rotation (dem/contact/contact_frame_lanes.hpp) on one contact.
inline void rotate_with_contact(Vec3& f, const Vec3& n, const Vec3& d, double inv_dist,
                                double twist) {
  using namespace lanes::scalar;
  f = vec3_of(
      lanes::scalar::rotate_with_contact(lanes_of(f), lanes_of(n), lanes_of(d), inv_dist, twist));
}

// What the passes share whatever the laws: the team size, the stiffness scratch, the contacts a
// rebuild carries over.
struct PassSupport {
  // Threads for a loop over `chunks` chunks: never more threads than chunks (results do not
  // depend on the count, and idle threads only cost synchronisation).
  static int thread_count(const Simulation& s, int chunks) {
#ifdef _OPENMP
    const int requested = s.threads_ > 0 ? s.threads_ : omp_get_max_threads();
    return std::max(1, std::min(requested, chunks));
#else
    (void)chunks;
    (void)s;
    return 1;
#endif
  }

  static void size_stiffness_scratch(Simulation& s) {
    // The tangent stiffnesses per slot (24 B per pair) are written and read only on the steps that
    // re-estimate the time step; with a fixed Δt and no density scaling they are not held at all.
    // Every slot is written in the contact pass before it is read, so the contents never matter.
    const Controls& ctl = s.state_.controls;
    const bool needed = !(ctl.fixed_timestep > 0.0) || ctl.density_scaling;
    const std::size_t pairs = needed ? s.state_.pair_j.size() : 0;
    const std::size_t walls = needed ? s.state_.wall_of.size() : 0;
    for (std::vector<double>* v : {&s.pair_kn_, &s.pair_kt_, &s.pair_kb_}) {
      v->assign(pairs, 0.0);
      if (!needed) v->shrink_to_fit();
    }
    s.wall_kt_.assign(walls, 0.0);
    if (!needed) s.wall_kt_.shrink_to_fit();
  }

  // What the vector passes read and write, as raw arrays (defined in
  // dem/contact/contact_pass.hpp); `history` is the law's History array as doubles.
  static PairSlotArrays pair_slot_arrays(Simulation& s, double* history);
  static WallSlotArrays wall_slot_arrays(Simulation& s, double* history,
                                         const double* wall_velocity);

  // A contact that must survive the rebuild, keyed by the ids of its two bodies.
  struct OldContact {
    std::int32_t id_a, id_b;  // id_a < id_b (pairs); (particle id, wall) for walls
    std::int32_t slot;
    bool i_is_a;  // the stored orientation had i = id_a
    bool keep;    // persists(): keep even out of neighbour range
  };
};

template <class PL, class WL>
struct Kernels {
  using PH = typename PL::History;
  using WH = typename WL::History;

  // Contact forces of every pair and wall contact at the current positions. Writes the force
  // and torque on j per pair slot, the i-side resultant into State::force/torque, per wall slot
  // the force on the wall and k_n. Each thread takes its Simulation::thread_block; no barrier at
  // the end: the caller has one.
  // Defined in dem/contact/contact_pass.hpp, compiled per pair law in the generated
  // contact_pass_<Law>.cpp.
  template <bool kEnergy, bool kStiffness>
  GRAINWAVE_FLATTEN static void contact_pass(Simulation& s, const typename PL::Params& pair_params,
                                             const typename WL::Params& wall_params,
                                             std::vector<PH>& ph, std::vector<WH>& wh,
                                             std::vector<ChunkSums>& sums);

  // --- rebuild support --------------------------------------------------------------------
  using OldContact = PassSupport::OldContact;

  static void collect_old_pairs(const State& st, const std::vector<PH>& ph,
                                std::vector<OldContact>& out) {
    const int n = static_cast<int>(st.id.size());
    for (int i = 0; i < n; ++i)
      for (int k = st.pair_start[i]; k < st.pair_start[i + 1]; ++k) {
        if (!st.pair_active[k]) continue;
        const std::int32_t a = st.id[i], b = st.id[st.pair_j[k]];
        out.push_back({std::min(a, b), std::max(a, b), k, a < b, PL::persists(ph[k])});
      }
  }
  static void collect_old_walls(const State& st, const std::vector<WH>& wh,
                                std::vector<OldContact>& out) {
    const int n = static_cast<int>(st.id.size());
    for (int i = 0; i < n; ++i)
      for (int k = st.wall_start[i]; k < st.wall_start[i + 1]; ++k) {
        if (!st.wall_active[k]) continue;
        out.push_back({st.id[i], st.wall_of[k], k, true, WL::persists(wh[k])});
      }
  }
  // new slot → (old slot or −1, swap sides)
  template <class H, class L>
  static std::vector<H> remap(const std::vector<H>& old, const std::vector<std::int32_t>& from,
                              const std::vector<std::uint8_t>& swap) {
    std::vector<H> out(from.size());
    for (std::size_t k = 0; k < from.size(); ++k) {
      if (from[k] < 0) continue;
      out[k] = old[from[k]];
      if (swap[k]) swap_history_sides<L>(out[k]);
    }
    return out;
  }

  // Bond every pair with gap <= tolerance.
  static int bond_pass(Simulation& s, std::vector<PH>& ph, double tolerance) {
    State& st = s.state_;
    int bonded = 0;
    if constexpr (LawWithBond<PL>) {
      const int n = static_cast<int>(st.id.size());
      for (int i = 0; i < n; ++i)
        for (int k = st.pair_start[i]; k < st.pair_start[i + 1]; ++k) {
          const int j = st.pair_j[k];
          const Vec3 d = st.position[j] - st.position[i];
          const double dist = d.norm();
          const double u = st.radius[i] + st.radius[j] - dist;
          if (-u > tolerance) continue;
          ContactKinematics kin;
          kin.normal = d / dist;
          kin.overlap = u;
          kin.overlap_increment = 0.0;
          kin.shear_increment = Vec3::Zero();
          kin.bend_increment = Vec3::Zero();
          kin.normal_velocity = 0.0;
          kin.shear_velocity = Vec3::Zero();
          kin.radius_i = st.radius[i];
          kin.radius_j = st.radius[j];
          kin.effective_mass = 1.0 / (st.inverse_mass[i] + st.inverse_mass[j]);
          kin.dt = st.dt;
          if (!st.pair_active[k]) ph[k] = PH{};
          PL::bond(ph[k], kin);
          st.pair_active[k] = 1;
          st.pair_overlap[k] = u;
          ++bonded;
        }
    } else {
      (void)s;
      (void)ph;
      (void)tolerance;
      throw std::logic_error(std::string("bond_touching_pairs: the contact law '") + PL::kName +
                             "' has no bond() hook");
    }
    return bonded;
  }
};

// contact_pass is the flattened hot loop: the costliest code of the engine to compile (minutes
// under the sanitizers). Each pair law's instances live in their own translation unit
// (contact_pass_<Law>.cpp, generated from the law table by cmake/GrainwaveLaws.cmake; the
// definition is dem/contact/contact_pass.hpp), declared extern
// in dem/engine/simulation_step.cpp (the step calls them), so a parallel build compiles them side
// by side instead of in one serial file.
#define GRAINWAVE_CONTACT_PASS_INSTANCE(PREFIX, PL, WL, ENERGY, STIFFNESS)          \
  PREFIX template void Kernels<PL, WL>::contact_pass<ENERGY, STIFFNESS>(            \
      Simulation&, const PL::Params&, const WL::Params&, std::vector<PL::History>&, \
      std::vector<WL::History>&, std::vector<ChunkSums>&);
#define GRAINWAVE_CONTACT_PASS_WALL_LAW(PREFIX, PL, WL)        \
  GRAINWAVE_CONTACT_PASS_INSTANCE(PREFIX, PL, WL, true, true)  \
  GRAINWAVE_CONTACT_PASS_INSTANCE(PREFIX, PL, WL, true, false) \
  GRAINWAVE_CONTACT_PASS_INSTANCE(PREFIX, PL, WL, false, true) \
  GRAINWAVE_CONTACT_PASS_INSTANCE(PREFIX, PL, WL, false, false)
// Every wall law of the law table (dem/laws/laws.cmake) for pair law PL.
#define GRAINWAVE_CONTACT_PASS_PAIR_LAW(PREFIX, PL) \
  GRAINWAVE_WALL_LAWS(GRAINWAVE_CONTACT_PASS_WALL_LAW, PREFIX, PL)

}  // namespace grainwave::dem
