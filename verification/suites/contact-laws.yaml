# Each Li–Fjær contact state through load / unload / reload loops and bond failure: the DEM's
# incremental law against the exact reference of the same equations (paper Fig 6; cross-check 1).
suite: contact-laws
measured: {wall_time: 0.2 s, threads: 2, cpu: "AMD EPYC", commit: "db4afc6551f3", date: "2026-12-25"}
description: >-
  Li–Fjær contact law on one contact: bonded load/unload into tension/reload, tensile failure,
  the broken contact reloaded and separated, a fresh unbonded contact, unbonded Coulomb slip and
  bonded shear failure; DEM incremental update vs CVODE / closed-form reference.
cases:
  - name: fig6-loops
    kind: contact-loops
    radius: 0.5 mm
    steps_per_segment: 2000
    checks:
      - id: contact-laws.normal-force
        category: software
        quantity: max_normal_force_error
        at_most: 2e-3
        detail: >-
          Largest |F_n(DEM) - F_n(exact)| over the normal loops, relative to the largest force;
          the explicit plastic update is first order in the step, so this is the step's error.
      - id: contact-laws.shear-force
        category: software
        quantity: max_shear_force_error
        at_most: 1e-9
        detail: At constant overlap the shear laws (eqs 4, 5, 8, 11, 13) are exact per step.
      - id: contact-laws.states
        category: software
        quantity: state_mismatches
        at_most: 2
        detail: The DEM and the reference agree on the contact state at (nearly) every step.
      - id: contact-laws.all-states
        category: software
        quantity: states_visited
        equals: 3
        absolute: 0
        detail: The loops pass through the unbonded, bonded and broken states.
