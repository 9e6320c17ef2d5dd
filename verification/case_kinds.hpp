#pragma once
// The kinds of case a suite can run. Each is defined in its own file; this list is the one
// place that names them all.
#include <vector>

#include "verification/suite.hpp"

namespace grainwave::verification {

// contact-loops: one Li–Fjær contact through load/unload/reload loops and failure, DEM law vs
// exact reference (verification/contact_law_check.hpp).
CaseKind contact_loops_case_kind();
// lattice-waves: a P shot along [100] through an FCC block of linear springs, every picker vs the
// exact long-wave velocity (docs/theory.md §7.4 (f), (h)).
CaseKind lattice_waves_case_kind();
// lattice-hydrostatic: FCC under hydrostatic load, Li–Fjær or Hertz–Mindlin, P, K_static and
// K_dynamic vs exact (docs/theory.md §7.4 (g)).
CaseKind lattice_hydrostatic_case_kind();
// lattice-scaling: FCC from 1 to 30 MPa, log–log slopes of V and K_dyn vs 1/6 (Hertz), 1/4
// (power-2).
CaseKind lattice_scaling_case_kind();
// stress-path: a DEM case (specimen, law, stress path, stages, probes) with the measurements of
// the paper's observations (verification/stress_path_case.cpp).
CaseKind stress_path_case_kind();
// pack-scaling: an unbonded random pack (Hertz–Mindlin or power-2) probed through hydrostatic
// stages: V–σ exponents vs EMT with the DEM's own Z(σ), K_dyn and G_dyn vs the affine estimate
// of its contact list (cross-checks 3 and 4).
CaseKind pack_scaling_case_kind();
// determinism: 1 vs n threads and snapshot round trips (memory, file) end on the same State hash
// under a bond-breaking load (cross-check 10).
CaseKind determinism_case_kind();
// rate-check: the case at its strain rate and at a fraction of it: peak stress, E_50 and stage
// stresses unchanged, inertial numbers reported (quasi-static loading; cross-check 10).
CaseKind rate_check_case_kind();
// probe-invariance: the stress path with and without dynamic probes at its stages ends on the
// same State hash with bitwise the same stage stresses (cross-check 10).
CaseKind probe_invariance_case_kind();
// energy-balance: boundary work = Δ(kinetic + elastic) + damping + friction + viscous losses over
// a stress path (cross-check 10).
CaseKind energy_balance_case_kind();
// peer-comparison: grainwave against LAMMPS or LIGGGHTS from one start state under a
// strain-controlled path (verification/peer_codes.hpp); skipped when the peer is not installed.
CaseKind peer_comparison_case_kind();

inline std::vector<CaseKind> all_case_kinds() {
  return {contact_loops_case_kind(),   lattice_waves_case_kind(),  lattice_hydrostatic_case_kind(),
          lattice_scaling_case_kind(), stress_path_case_kind(),    pack_scaling_case_kind(),
          determinism_case_kind(),     rate_check_case_kind(),     probe_invariance_case_kind(),
          energy_balance_case_kind(),  peer_comparison_case_kind()};
}

}  // namespace grainwave::verification
