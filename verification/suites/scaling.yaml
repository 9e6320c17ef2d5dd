# Velocity–stress scaling (cross-check 3). Lattice half only: FCC lattices of Hertz–Mindlin and
# power-2 contacts, whose exponents are exact. The random-pack half (unbonded packs probed from 1
# to 30 MPa, DEM exponent vs the EMT exponent with the DEM's own Z(σ), lab value 1/4) is not here
# yet.
suite: scaling
description: >-
  FCC lattices of Hertz–Mindlin (E = 70 GPa, ν = 0.2) and power-2 (the Li–Fjær unbonded state
  with p_a = p_b = 0) contacts at hydrostatic stresses from 1 to 30 MPa; long-wave [100] Vp, Vs
  from the engine's tangent C11, C44 and K_dyn from its hydrostatic tangent; fitted log–log
  exponents against exactly 1/6 (Hertz) and 1/4 (power-2). The random-pack half of the
  cross-check (unbonded packs against EMT with the DEM's own coordination number) is not in this
  suite yet.
cases:
  - name: fcc-hertz-mindlin
    kind: lattice-scaling
    law: hertz-mindlin
    youngs_modulus: 70 GPa
    poisson_ratio: 0.2
    radius: 0.5 mm
    density: 2650 kg/m3
    cells: 3
    stresses: [1 MPa, 2 MPa, 3 MPa, 5 MPa, 7 MPa, 10 MPa, 15 MPa, 20 MPa, 30 MPa]
    checks:
      - id: scaling.fcc-hertz.vp-exponent
        quantity: exponent_error
        at_most: 0.005
        detail: >-
          |fitted d ln Vp / d ln σ − 1/6| on the Hertz lattice; what is left is the finite-strain
          (density and geometry) change, O(ε) with ε ≤ 0.6 % at 30 MPa.
      - id: scaling.fcc-hertz.vs-exponent
        quantity: vs_exponent_error
        at_most: 0.005
        detail: The same for Vs (Mindlin no-slip k_t ∝ a, like k_n).
      - id: scaling.fcc-hertz.k-exponent
        quantity: k_exponent_error
        at_most: 0.01
        detail: K_dyn ∝ σ^{1/3} (twice the velocity exponent, so twice its tolerance).
      - id: scaling.fcc-hertz.velocities
        quantity: max_velocity_relative_error
        at_most: 0.005
        detail: >-
          Vp, Vs from the engine's tangent against physics.md §7.4 (f) with the tangent k_n, k_t
          at the overlap; the formula drops the initial-force term F/(k d), 0.2 % at 30 MPa.
      - id: scaling.fcc-hertz.k-dynamic
        quantity: max_k_dynamic_relative_error
        at_most: 1e-5
        detail: K_dyn against the exact hydrostatic tangent (2√2/3)(k_n d0/d² + 2F d0/d³).
  - name: fcc-power-2
    kind: lattice-scaling
    law: power-2
    radius: 0.5 mm
    density: 2650 kg/m3
    cells: 3
    stresses: [1 MPa, 2 MPa, 3 MPa, 5 MPa, 7 MPa, 10 MPa, 15 MPa, 20 MPa, 30 MPa]
    checks:
      - id: scaling.fcc-power-2.vp-exponent
        quantity: exponent_error
        at_most: 0.005
        detail: >-
          |fitted d ln Vp / d ln σ − 1/4| on the power-2 lattice (the paper's default k_c).
      - id: scaling.fcc-power-2.vs-exponent
        quantity: vs_exponent_error
        at_most: 0.005
        detail: The same for Vs (k_s = k_c δ / b_ub ∝ δ, like k_n).
      - id: scaling.fcc-power-2.k-exponent
        quantity: k_exponent_error
        at_most: 0.01
        detail: K_dyn ∝ σ^{1/2}.
      - id: scaling.fcc-power-2.velocities
        quantity: max_velocity_relative_error
        at_most: 0.005
        detail: Vp, Vs from the engine's tangent against physics.md §7.4 (f) at the overlap.
      - id: scaling.fcc-power-2.k-dynamic
        quantity: max_k_dynamic_relative_error
        at_most: 1e-5
        detail: K_dyn against the exact hydrostatic tangent (2√2/3)(k_n d0/d² + 2F d0/d³).
