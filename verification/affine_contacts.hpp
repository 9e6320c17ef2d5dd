#pragma once
// The affine (Voigt) elastic estimate of a DEM packing from its own contact list: every contact's
// tangent stiffnesses k_n, k_t (the law's compute() on a copy of the contact's history with no
// increment: the elastic tangent at the present overlap), branch vector l = x_j − x_i, and the
// sums of analytic::affine_estimate (Walton 1987; Digby 1981; docs/theory.md §3.5):
//
//   C_ijkl = (1/V) Σ_c |l_c|² [k_n n_i n_j n_k n_l + k_t (δ_ik n_j n_l − n_i n_j n_k n_l)]_sym,
//   K_affine = C_iijj / 9 = (1/9V) Σ_c k_n |l_c|²,
//   G_affine = (3 C_ijij − C_iijj)/30 = (1/15V) Σ_c |l_c|² (k_n + (3/2) k_t).
//
// The estimate leaves out the initial-force (geometric) term, O(F/(k_n |l|)) ≈ overlap / |l|
// (1e-3 at tens of MPa), and every non-affine relaxation: on an FCC lattice it is exact (up to
// that term), on a random pack it bounds the moduli from above (the known non-affine softening
// of G). Pair contacts only; V is the wall box unless given. SI units.
//
// Near the walls a pack is not the bulk: a sphere there trades pair contacts for wall contacts
// and the packing is layered for a few diameters, so the box averages of Z, φ and of the affine
// sums are below the interior's (a 1500-sphere box ~9 diameters wide has a third of its spheres
// within one diameter of a wall). measure_interior() takes them over the box shrunk by a margin
// on every side — the region a probe's wave crosses.
#include <vector>

#include "analytic/effective_medium.hpp"
#include "dem/engine/simulation.hpp"

namespace grainwave::verification {

// One entry per active pair contact (bonded pairs with an open gap included): the law's tangent
// k_n, k_t at its present state, the centre distance and the unit normal from i to j.
std::vector<analytic::AffineContact> pair_contact_stiffnesses(const dem::Simulation& sim);

// analytic::affine_estimate of the contact list; volume <= 0: the wall box.
analytic::AffineEstimate contact_list_affine_estimate(const dem::Simulation& sim,
                                                      double volume = 0.0);

// The packing inside the wall box shrunk by `margin` (m) on every side, each sphere weighted by
// the fraction of its volume inside (exact per axis; the product over the axes, so approximate
// only for spheres on an edge of the region) and each contact by the fraction of its branch
// vector inside:
//   particles     spheres wholly inside
//   coordination  pair contacts per sphere, volume-weighted
//   porosity      1 − (solid volume inside) / V_region
//   affine        the sums above, branch-weighted, over V_region
// std::invalid_argument if the margin leaves no region.
struct InteriorPacking {
  int particles = 0;
  double coordination = 0.0;
  double porosity = 0.0;
  double volume = 0.0;
  analytic::AffineEstimate affine;
};
InteriorPacking measure_interior(const dem::Simulation& sim, double margin);

}  // namespace grainwave::verification
