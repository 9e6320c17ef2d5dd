#pragma once
// Pair contacts eight at a time (AVX-512), for the engine's contact pass: Hertz–Mindlin
// (dem/simd/batch_hertz_mindlin.cpp) and Li–Fjær (dem/simd/batch_li_fjaer.cpp); Hertz–Mindlin wall
// contacts (dem/simd/batch_hertz_mindlin.cpp); and the step's gather and integration eight
// particles at a time (dem/simd/batch_particle_step.cpp).
//
// The same equations as the laws' compute() (dem/laws/hertz_mindlin_law.hpp,
// dem/laws/li_fjaer_law.hpp) and the pass's geometry and objective rotation
// (dem/contact/contact_pass.hpp, rotate_with_contact), written over eight pair slots in AVX-512
// registers with masks instead of branches. The scalar pass spends ~290 instructions per
// Hertz–Mindlin contact in code that no compiler vectorises (3-vectors, branches); here the slots
// of a particle chunk are taken in slot order, eight per batch whatever particle owns them, and the
// i-side resultants are summed slot by slot in the scalar pass's order.
//
// Every slot is computed the same way in whichever lane it falls (the tail of a chunk is a masked
// batch, not a scalar loop), and chunks do not depend on the thread count: results are bitwise
// the same for any number of threads. They are not bitwise those of the scalar pass (other
// rounding: roots and divisions from Newton-refined estimates, multiplies and adds where the
// scalar code may fuse, and the reverse); tests/dem/test_batch_kernels.cpp holds them to it
// within round-off.
//
// Rare slots go back to the scalar pass through ScalarPairSlot: in the Li–Fjær kernel a contact
// that starts this step and a bond that fails this step (crack log, failure energy, the broken
// state's forces). Which slots those are depends on the slot's own data only, so this keeps the
// thread-count independence.
//
// Compiled for AVX-512 F/DQ/VL/BW in any build (a target pragma in the kernels' files); the
// engine calls them only when the CPU has those (batch_kernels_supported()) and
// Simulation::set_vector_kernels() has not switched them off.
#include <cstdint>

#include "dem/engine/kernel_choice.hpp"
#include "dem/laws/hertz_mindlin_law.hpp"
#include "dem/laws/li_fjaer_law.hpp"

namespace grainwave::dem {

struct ChunkSums;
struct ChunkMotion;

// What the pair slots of a chunk read and write, as raw arrays. Vec3 arrays are 3 doubles per
// element (Eigen::Vector3d has no padding).
struct PairSlotArrays {
  const double* position;      // 3 per particle
  const double* velocity;      // 3 per particle, v_{n−½}
  const double* spin;          // 3 per particle
  const double* radius;        // per particle
  const double* inverse_mass;  // per particle
  const std::int32_t* pair_start;
  const std::int32_t* pair_owner;  // particle i of each slot
  const std::int32_t* pair_j;
  std::uint8_t* pair_active;
  double* pair_overlap;
  double* history;  // the law's History per slot, as doubles (see each kernel)
  // Force and torque on j, 6 doubles per slot at the slot's place in the incoming lists
  // (incoming_position[k]), so that the gather reads a particle's in one run.
  double* load_j;
  const std::int32_t* incoming_position;
  double* kn;  // per slot (written only with stiffness)
  double* kt;
  double* kb;
  double* force;   // 3 per particle: i-side resultant of the pairs (the pass adds the walls)
  double* torque;  // 3 per particle
  double dt;
  int slot_count;  // pair slots in all (the prefetch stays inside the arrays)
};

// A slot handed back to the scalar pass: `run` computes everything of pair slot `slot` of
// particle `particle` as the scalar pass does (forces, history, stiffnesses, energies, crack log)
// and subtracts its force and torque from the particle's sums in PairSlotArrays::force/torque.
struct ScalarPairSlot {
  void* context;
  void (*run)(void* context, int slot, int particle);
};

// Hertz–Mindlin: History = the stored elastic shear force (3 doubles per slot); the law's
// constants as HertzMindlinLaw::prepare() derives them.

// Pair contacts of particles [first, last): writes force/torque of those particles (the i-side
// sums of their pair slots, from zero), force_j/torque_j, histories, activity and overlap of
// their slots, the stiffnesses with kStiffness, and adds the chunk's stored elastic energy and
// dissipation to `sums` with kEnergy. Call only if batch_kernels_supported().
template <bool kEnergy, bool kStiffness>
void hertz_mindlin_pair_batch(const PairSlotArrays& a, const HertzMindlinLaw::Prepared& law,
                              int first, int last, ChunkSums& sums);

// What the wall slots of a chunk read and write. A wall is a plane at wall_position[w] normal to
// axis w / 2, facing the box (its outward normal, from the particle to the wall: −e for w even, +e
// for w odd), translating at wall_velocity[w] along that axis; radius +∞, so R* = r_i, m* = m_i.
struct WallSlotArrays {
  const double* position;  // 3 per particle
  const double* velocity;  // 3 per particle, v_{n−½}
  const double* spin;      // 3 per particle
  const double* radius;
  const double* inverse_mass;
  const std::int32_t* wall_start;  // per particle
  const std::int32_t* wall_owner;  // particle of each slot
  const std::uint8_t* wall_of;     // wall of each slot (Wall: 2 axis + is-max)
  std::uint8_t* wall_active;
  double* wall_overlap;
  double* history;        // 3 per slot: the stored elastic shear force (on the wall)
  double* force_on_wall;  // 3 per slot
  double* kn;             // per slot: k_n + γ_n / Δt, the servo's stiffness (always written)
  double* kt;             // per slot (written only with stiffness)
  double* force;          // 3 per particle: the pairs' i-side sums, from which the walls are taken
  double* torque;         // 3 per particle
  const double* wall_position;  // 6
  const double* wall_velocity;  // 6
  double dt;
};

// Hertz–Mindlin wall contacts of particles [first, last), after their pair contacts: subtracts
// each slot's force and torque from force/torque (in slot order, as the scalar pass), writes
// force_on_wall, histories, activity, overlap and stiffnesses of their wall slots, and adds the
// energies to `sums` with kEnergy. Call only if batch_kernels_supported().
template <bool kEnergy, bool kStiffness>
void hertz_mindlin_wall_batch(const WallSlotArrays& a, const HertzMindlinLaw::Prepared& law,
                              int first, int last, ChunkSums& sums);

// The step's gather and leapfrog of the particles (dem/engine/simulation_step.cpp, phase 4).
struct ParticleStepArrays {
  double* position;                  // 3 per particle: x_n in, x_{n+1} out
  double* velocity;                  // 3 per particle: v_{n−½} in, v_{n+½} out
  double* spin;                      // 3 per particle
  double* force;                     // 3 per particle: the i-side sums in, the whole resultant out
  double* torque;                    // 3 per particle
  const double* reference_position;  // 3 per particle, of the neighbour list
  const double* load_j;  // force and torque on j, 6 per incoming position (PairSlotArrays)
  const std::int32_t* incoming_start;
  const double* inverse_mass;
  const double* inverse_inertia;
  const std::uint16_t* group_of;  // 0, or 1 + the group whose velocity the particle takes
  const double* group_velocity;   // 3 per group
  double dt;
  double local_damping;    // Cundall's α
  double low[3], high[3];  // escape bounds (±∞ where no wall)
};
// Particles [first, last): adds to force/torque the j-side forces and torques of their incoming
// slots (in incoming order), integrates them as particle_step_scalar
// (dem/engine/simulation_step.cpp) does, and updates `sums` (dem/engine/simulation.hpp). Call only
// if batch_kernels_supported().
template <bool kEnergy>
void particle_step_batch(const ParticleStepArrays& a, int first, int last, ChunkMotion& sums);

// Li–Fjær: History = LiFjaerLaw::History (9 doubles per slot: F_s, M, u_n,p, F_n, and the state
// in the low byte of the last). The kernel follows the recommended switches of the law's
// Params; li_fjaer_batch_applies() says whether a parameter set uses only those (others take the
// scalar pass).
bool li_fjaer_batch_applies(const LiFjaerLaw::Prepared& law);
template <bool kEnergy, bool kStiffness>
void li_fjaer_pair_batch(const PairSlotArrays& a, const LiFjaerLaw::Prepared& law,
                         ScalarPairSlot scalar, int first, int last, ChunkSums& sums);

}  // namespace grainwave::dem
