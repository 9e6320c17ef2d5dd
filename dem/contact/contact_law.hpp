#pragma once
// The contract between the engine and a contact law.
//
// A law is a struct with
//   struct Params  { ... };                  // what does not change during a run (SI units)
//   struct History { Vec3 shear_force; Vec3 moment; ...law-specific scalars... };
//       (no `moment` in a law with kUsesMoment = false: a slot's history is read and written
//       every step, so a field that is always zero only costs memory traffic)
//   static constexpr const char* kName;      // registry name, e.g. "hertz-mindlin"
//   static constexpr const char* kSummary;   // one line for `grainwave params`
//   static ContactResponse compute(const ContactKinematics&, const Params&, History&);
//   static bool persists(const History&);    // keep the contact while the gap is open (bonds)
// and nothing virtual: the engine picks the law once per run (templates), never per contact.
//
// Optional hooks, detected at compile time (dem/contact/law_registry.hpp); a law without them still
// works:
//   static void bond(History&, const ContactKinematics&);   // Simulation::bond_touching_pairs():
//       install a bond on a pair whose gap is within the tolerance (specimen genesis)
//   static double elastic_energy(const ContactKinematics&, const Params&, const History&);
//       stored elastic energy (J), for the energy budget
//   static void swap_sides(History&);   // the engine swapped i and j (re-ordering); the default
//       negates shear_force and moment, which is right for any history of scalars plus these two
//   static constexpr bool kUsesMoment;  // false: History has no moment, M = 0 (default true)
//   static Prepared prepare(const Params&);  // with compute(kin, const Prepared&, History&):
//       constants derived once per step rather than once per contact
//   static void freeze_plasticity(Prepared&);  // Controls::freeze_plasticity: the law's
//       plastic increments off for the step (elastic wave probes); without it the control is moot
//
// Life of a contact: it starts (History{} value-initialised) on the first step the spheres
// overlap (or when bond() is called on it); while persists(history) is true it is kept even with
// an open gap and even if the pair leaves the neighbour list's range; otherwise it ends when the
// overlap is <= 0 or when compute() sets delete_contact, and History is reset.
//
// Division of labour. The engine computes the geometry and the kinematic increments of the step,
// rotates the stored History::shear_force and History::moment objectively into the new contact
// plane (rigid-body rotation of the pair changes nothing), then calls compute(), which updates the
// history and returns the forces. The engine applies force_on_j to j, −force_on_j to i, the
// lever-arm torques of the shear force on both, and ±moment_on_j.
//
// Sign conventions (as in the paper): overlap u_n > 0 means interpenetration; the normal force
// F_n is positive in compression; the stored shear force and moment are those acting on j.
// Compressive stress and strain are positive in every output of grainwave.
#include <Eigen/Core>

#include <cstdint>

namespace grainwave::dem {

using Vec3 = Eigen::Vector3d;

// Kinematics of one contact over one time step, in the global frame.
struct ContactKinematics {
  Vec3 normal;     // unit contact normal, from particle i towards particle j
  double overlap;  // u_n = r_i + r_j − |x_j − x_i| at the end of the step (> 0: overlap)
  double overlap_increment;  // Δu_n over this step (> 0: approaching)
  Vec3 shear_increment;      // Δu_s: tangential displacement of j's contact point relative to i's
  Vec3 bend_increment;     // Δθ_b: relative rotation increment (ω_j − ω_i)Δt, twist removed
  double normal_velocity;  // approach velocity −d|x_j − x_i|/dt (for viscous damping)
  Vec3 shear_velocity;     // tangential relative velocity of the contact points
  double radius_i;         // r_i
  double radius_j;         // r_j; walls are passed as +infinity
  double effective_mass;   // m_i m_j / (m_i + m_j) (m_i for a wall contact)
  double dt;               // time step
};

// Which criterion broke a bond (Li & Fjær 2012, eq 9 and the two lines before it).
enum class BondFailure : std::uint8_t { none = 0, tensile = 1, compressive = 2, shear = 3 };

// What a law returns for one contact and one step.
struct ContactResponse {
  Vec3 force_on_j = Vec3::Zero();   // total contact force on j (normal + shear); i gets −force
  Vec3 moment_on_j = Vec3::Zero();  // contact moment on j (bending); i gets −moment
  double normal_force = 0.0;        // F_n, compression > 0 (for stress, stiffness, diagnostics)
  double normal_stiffness = 0.0;    // tangent dF_n/du_n, for the critical time step and servo
  double shear_stiffness = 0.0;     // tangent dF_s/du_s
  double bending_stiffness = 0.0;   // dM/dθ (0 if the law has no moment)
  bool delete_contact = false;      // the pair has separated and the law keeps no history
  BondFailure failure = BondFailure::none;  // set on the step a bond breaks
  double failure_normal_stress = 0.0;       // σ_n = F_n / A_b at failure (compression > 0)
  double failure_shear_stress = 0.0;        // τ = |F_s| / A_b at failure
  // Energy dissipated at this contact during this step (J), for the engine's energy bookkeeping;
  // laws that do not report it leave 0 (the budget then shows it as unaccounted).
  double friction_dissipation = 0.0;  // Coulomb slip work
  double viscous_dissipation = 0.0;   // dashpot work
  double plastic_dissipation = 0.0;   // work of the force on plastic displacements (Li–Fjær)
  // Stored energy lost (> 0) or gained (< 0) as a bond fails: the jump from the bonded to the
  // broken state's stored energy at the same displacements (Li–Fjær eq 9 → eqs 10-13).
  double bond_failure_energy = 0.0;
  double normal_damping = 0.0;  // γ_n = ∂F_n/∂(approach velocity) (N s/m), for the servo
};

}  // namespace grainwave::dem
