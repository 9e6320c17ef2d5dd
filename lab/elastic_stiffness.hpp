#pragma once
// The relaxed elastic stiffness of the present state: the 6×6 tangent C of the packing with its
// plasticity frozen, for infinitesimal strains and at static equilibrium — the reference that the
// wave moduli (ρV², which sample a few grains per wavelength at a fraction of the cut-off
// frequency) and the static tangent moduli of the stress–strain record are compared with.
//
// Method: six strain-increment tests (ε_xx, ε_yy, ε_zz, then the engineering shears γ_yz, γ_xz,
// γ_xy, each of size strain_increment), from one reference state, each restored before the next:
//  1. reference: walls held, plasticity frozen where the pair law has the switch, the boundary
//     layer (every element whose centre is within `boundary_layer` of a plate) clamped where it
//     is (prescribed zero velocity, spins held at zero: affine in every degree of freedom), the
//     interior relaxed (true masses, local damping) to the interior unbalanced-force ratio
//     relax_force_ratio;
//  2. per test: every element moved by the affine displacement u = −ε (x − x_centre) (compression
//     positive), with the velocity of that move over one Δt for one force evaluation, so that the
//     tangential contact springs see the shear part too; the plates of a normal test move with
//     the affine field; the boundary layer stays clamped at its affine position and the interior
//     relaxes to the same force ratio;
//  3. ΔΣ: the Love–Weber stress of the interior region (the box shrunk by boundary_layer on every
//     side; each contact weighted by the fraction of its branch vector inside the region, over
//     the region's volume: the convention of verification/affine_contacts.hpp, so that the
//     relaxed moduli and K_affine, G_affine differ by the non-affine relaxation only), minus the
//     reference's; ΔE: the interior gauge's full strain tensor (lab/strain_gauge.hpp, the same
//     elements); C = ΔΣ ΔE⁻¹ in Voigt notation.
// Why a kinematic boundary: flat frictionless plates carry no shear traction, so a plate-driven
// test (elastic_tangent() in lab/probe.hpp) can only give the normal block; a clamped affine
// boundary layer imposes any strain, and the interior, away from it, relaxes as the bulk would
// (its non-affine fluctuations decay within a few grains, which is why the layer is 1.5 mean
// diameters deep and the stress and strain are measured inside it only). Why the reference
// relaxation with the same clamp: the stage's own residual imbalance then does not drift into the
// increments. On a Bravais lattice the relaxed answer is the affine one (every site is a centre
// of symmetry), which the unit test checks against analytic/lattice.hpp.
//
// Non-destructive: the simulation is restored bitwise (same state_hash()) and the pair law set
// back. Conventions: SI units; stresses and strains compression positive; Voigt order xx, yy, zz,
// yz, xz, xy with engineering shear strains (γ = 2ε_ij), so C44 = G for an isotropic solid.
#include <string>

#include <Eigen/Core>

#include "dem/engine/simulation.hpp"

namespace grainwave::lab {

using Voigt6 = Eigen::Matrix<double, 6, 1>;
using Stiffness6 = Eigen::Matrix<double, 6, 6>;

struct StiffnessOptions {
  // |ε| of each test. 1e-5: the overlaps change by ~1 % at δ/d ~ 1e-3 (the Hertz stiffness by
  // ~0.5 %), far below any bond strength, while the increment forces stay ~1e3 times above the
  // relaxation's residual at the default force ratio.
  double strain_increment = 1e-5;
  double boundary_layer = 0.0;  // m from each plate, clamped; 0: 1.5 mean element diameters
  double damping = 0.7;         // local damping of the relaxations
  int relax_min_steps = 20;
  int relax_max_steps = 4000;  // per relaxation (the reference and each test)
  // mean interior |ΣF| / mean contact force, checked every 10 steps (dem/engine/simulation.hpp's
  // unbalanced_force_ratio restricted to the free elements). The affine move leaves ~1e-2; on the
  // 4509-element specimen at 1–5 MPa, C at 1e-5 agreed with C at 1e-6 within 2e-4 of every
  // entry, for 40 % fewer steps.
  double relax_force_ratio = 1e-5;
  bool freeze_plasticity = true;
};

// Moduli of C along a propagation axis a.
struct ElasticModuli {
  double p_wave = 0.0;   // M = C_aa: the long-wave P modulus (ρ V_p² for V_p along a)
  double shear = 0.0;    // G: mean of the two shear moduli of the S waves along a (z: C44, C55)
  double bulk = 0.0;     // K = (1/9) Σ_{i,j ≤ 3} C_ij: bulk modulus under isotropic strain
  double young = 0.0;    // E = 1 / S_aa, S = C⁻¹
  double poisson = 0.0;  // ν: mean over the other two axes b of −S_ba / S_aa
};

struct ElasticStiffness {
  Stiffness6 stiffness = Stiffness6::Zero();  // Pa
  double asymmetry = 0.0;  // ‖C − Cᵀ‖ / ‖C‖ (Frobenius): a diagnostic
  int interior_particles = 0, boundary_particles = 0;
  int relax_steps = 0;       // all relaxations: the reference and the six tests
  double force_ratio = 0.0;  // the largest interior ratio at the end of a relaxation
  bool converged = false;    // every relaxation reached relax_force_ratio
  bool plasticity_frozen = false;
  ElasticModuli along(int axis) const;
};

// Throws std::invalid_argument for bad options or a specimen too small for the boundary layer,
// SimulationFailure from the engine (the simulation is restored before rethrowing).
ElasticStiffness elastic_stiffness(dem::Simulation& sim, const StiffnessOptions& options = {});

// Why the tests cannot run on this specimen (the boundary layer leaves fewer than 20 interior
// elements, or clamps none); empty if they can. Cheap: a pass over the positions.
std::string elastic_stiffness_unfit(const dem::Simulation& sim,
                                    const StiffnessOptions& options = {});

// Voigt vectors: stress (σxx, σyy, σzz, σyz, σxz, σxy) of the symmetric part, strain with
// engineering shears (εxx, εyy, εzz, 2εyz, 2εxz, 2εxy); and back (the symmetric tensor).
Voigt6 voigt_stress(const Eigen::Matrix3d& stress);
Voigt6 voigt_strain(const Eigen::Matrix3d& strain);
Eigen::Matrix3d strain_from_voigt(const Voigt6& strain);
// C from six tests: column k of `stresses` and of `strains` are test k's Voigt increments;
// C = ΔΣ ΔE⁻¹. std::invalid_argument if the strains are not independent.
Stiffness6 stiffness_from_increments(const Stiffness6& stresses, const Stiffness6& strains);
// The moduli of C along `axis` (NaN for E and ν if C is singular).
ElasticModuli moduli_along(const Stiffness6& stiffness, int axis);

}  // namespace grainwave::lab
