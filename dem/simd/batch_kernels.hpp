#pragma once
// The engine's vector kernels, for its contact pass and step (private to dem/).
//
// The pair and wall passes: the lane passes (dem/simd/hertz_mindlin_pass.hpp,
// dem/simd/li_fjaer_pass.hpp), the laws' and the contact frame's own lane code compiled per vector
// kit (AVX2: dem/simd/pass_avx2.cpp, AVX-512: dem/simd/pass_avx512.cpp), bitwise the scalar pass
// (dem/contact/lanes.hpp says how). Rare Li–Fjær slots go back to the scalar pass through
// ScalarPairSlot: a contact that starts this step and a bond that fails this step (crack log,
// failure energy, the broken state's forces). Which slots those are depends on the slot's own
// data only.
//
// The step's gather and integration (dem/simd/batch_particle_step.cpp): an AVX-512 kernel written
// apart from the scalar step, in the same operations and order (bitwise the same: tests/golden/).
//
// In every kernel the slots of a particle chunk are taken in slot order, a register's width at a
// time whatever particle owns them (the tail of a chunk is a masked batch, not a scalar loop), and
// the i-side resultants are summed slot by slot in the scalar pass's order; chunks do not depend
// on the thread count, so results are bitwise the same for any number of threads.
//
// Compiled for their instruction sets in any build (a target pragma in the kernels' files); the
// engine calls them only when the CPU has those (kernel_isa_supported()) and the Simulation's
// kit (Simulation::set_kernel_isa) is theirs.
#include <cstdint>

#include "dem/engine/kernel_choice.hpp"
#include "dem/laws/hertz_mindlin_law.hpp"
#include "dem/laws/li_fjaer_law.hpp"

namespace grainwave::dem {

struct ChunkSums;
struct ChunkMotion;

// How far ahead the pair kernels prefetch their slot streams (active flags, overlaps, histories,
// partners, owners). At 50 000 spheres the hardware prefetchers did not keep up with them: the
// load of the active flags alone held 6 % of the Hertz–Mindlin kernel's samples, 4.4 ns a
// particle-step against 0.2 at 4 500. Interleaved: Hertz–Mindlin 50 000 1.05–1.09× (five sets;
// 128 and 256 alike, 512 less), 4 500 within ±2 %; Li–Fjær bonded 50 000 1.7×, 4 500 1.055×.
inline constexpr int kSlotsAhead = 256;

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

// The lane passes (dem/simd/hertz_mindlin_pass.hpp, dem/simd/li_fjaer_pass.hpp), one copy per
// vector kit (dem/simd/pass_avx512.cpp, dem/simd/pass_avx2.cpp); call a kit's only if the CPU has
// its instructions (kernel_isa_supported). The law's constants as its prepare() derives them;
// History as the law's History per slot, as doubles (Hertz–Mindlin: the stored elastic shear
// force, 3; Li–Fjær: 9).
//
// pairs (Hertz–Mindlin, Li–Fjær): the pair contacts of particles [first, last). Write
// force/torque of those particles (the i-side sums of their pair slots, from zero), the loads on
// j, histories, activity and overlap of their slots, the stiffnesses with kStiffness, and add the
// chunk's stored elastic energy and dissipation to `sums` with kEnergy; Li–Fjær's hands new
// contacts and failing bonds to `scalar` in their slot's turn (Hertz–Mindlin's needs none).
// walls (Hertz–Mindlin): their wall contacts, after their pair contacts: subtracts each slot's
// force and torque from force/torque (in slot order, as the scalar pass), writes force_on_wall,
// histories, activity, overlap and stiffnesses of their wall slots, adds the energies.
#define GW_DECLARE_LANE_PASSES(kit)                                                                \
  namespace lanes::kit {                                                                           \
  template <bool kEnergy, bool kStiffness>                                                         \
  void pairs(const PairSlotArrays& a, const HertzMindlinLaw::Prepared& law, ScalarPairSlot scalar, \
             int first, int last, ChunkSums& sums);                                                \
  template <bool kEnergy, bool kStiffness>                                                         \
  void pairs(const PairSlotArrays& a, const LiFjaerLaw::Prepared& law, ScalarPairSlot scalar,      \
             int first, int last, ChunkSums& sums);                                                \
  template <bool kEnergy, bool kStiffness>                                                         \
  void walls(const WallSlotArrays& a, const HertzMindlinLaw::Prepared& law, int first, int last,   \
             ChunkSums& sums);                                                                     \
  }
GW_DECLARE_LANE_PASSES(avx512)
GW_DECLARE_LANE_PASSES(avx2)
#undef GW_DECLARE_LANE_PASSES

// A law has a lane pass for its pairs or walls: an overload of pairs() or walls() above for its
// prepared constants. The engine asks this, never the law's name.
template <class Law>
inline constexpr bool kLanePairs = requires(const PairSlotArrays& a,
                                            const typename Law::Prepared& p, ScalarPairSlot s,
                                            ChunkSums& sums) {
  lanes::avx512::pairs<false, false>(a, p, s, 0, 0, sums);
};
template <class Law>
inline constexpr bool kLaneWalls = requires(const WallSlotArrays& a,
                                            const typename Law::Prepared& p, ChunkSums& sums) {
  lanes::avx512::walls<false, false>(a, p, 0, 0, sums);
};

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

}  // namespace grainwave::dem
