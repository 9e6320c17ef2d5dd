#pragma once
// Hertz–Mindlin pair contacts eight at a time (AVX-512), for the engine's contact pass.
//
// The same equations as HertzMindlinLaw::compute (dem/hertz_mindlin_law.hpp) and the pass's
// geometry and objective rotation (dem/contact_pass.hpp, rotate_with_contact), written once over
// eight pair slots in AVX-512 registers with masks instead of branches. The scalar pass spends
// ~290 instructions per contact in code that no compiler vectorises (3-vectors, branches); here
// the slots of a particle chunk are taken in slot order, eight per batch, whatever particle owns
// them, so the i-side resultants are summed slot by slot in the scalar pass's order.
//
// Every slot is computed the same way in whichever lane it falls (the tail of a chunk is a masked
// batch, not a scalar loop), and chunks do not depend on the thread count: results are bitwise
// the same for any number of threads. They are not bitwise those of the scalar pass (other
// rounding: the kernel multiplies and adds where the scalar code may fuse, and the reverse);
// tests/dem/test_hertz_mindlin_batch.cpp holds them to it within round-off.
//
// Compiled for AVX-512 F/DQ/VL/BW in any build (a function target attribute); the engine calls
// it only when the CPU has those (hertz_mindlin_batch_supported()) and
// Simulation::set_vector_kernels() has not switched it off.
#include <cstdint>

namespace grainwave::dem {

struct ChunkSums;

// What the pair slots of a chunk read and write, as raw arrays. Vec3 arrays are 3 doubles per
// element (Eigen::Vector3d has no padding); shear_force is HertzMindlinLaw::History per slot.
struct HertzMindlinPairArrays {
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
  double* shear_force;  // 3 per slot: the stored elastic shear force on j
  double* force_j;      // 3 per slot: force on j
  double* torque_j;     // 3 per slot: torque on j
  double* kn;           // per slot (written only with stiffness)
  double* kt;
  double* kb;
  double* force;   // 3 per particle: i-side resultant of the pairs (the pass adds the walls)
  double* torque;  // 3 per particle
  double dt;
  // HertzMindlinLaw::Prepared, and E* again for the stored energy
  double e_star, g_star, damping, friction, shear_damping_ratio;
};

// This CPU runs the AVX-512 kernel (F, DQ, VL, BW).
bool hertz_mindlin_batch_supported();

// Pair contacts of particles [first, last): writes force/torque of those particles (the i-side
// sums of their pair slots, from zero), force_j/torque_j, histories, activity and overlap of
// their slots, the stiffnesses with kStiffness, and adds the chunk's stored elastic energy and
// dissipation to `sums` with kEnergy. Call only if hertz_mindlin_batch_supported().
template <bool kEnergy, bool kStiffness>
void hertz_mindlin_pair_batch(const HertzMindlinPairArrays& a, int first, int last,
                              ChunkSums& sums);

}  // namespace grainwave::dem
