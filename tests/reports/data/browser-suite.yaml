# The results folder the browser test renders and screenshots (tests/reports/scripts/
# check_report_in_browser.py): a small but real suite whose report has every kind of block a
# suite's report has — the verdict with a failed check and a declared deviation, a stress-path
# case with probes, traces, picks and strain slices, a hydrostatic case, the Fig 6 loops. The
# checks exercise the report: their thresholds are chosen to pass, to fail and to deviate, and
# test nothing about the physics (the suites do that).
suite: browser-test
description: >-
  Rendering fixture of the report's browser test: 200-element triaxial and hydrostatic cases
  with probes, and the single-contact loops.
cases:
  - name: triaxial-small
    kind: stress-path
    case:
      name: triaxial-small
      specimen: {count: 200, porosity: 0.46, seed: 1, genesis: {unbalanced_force_ratio: 0.02}}
      law: {name: li-fjaer}
      wall_law: {name: linear, normal_stiffness: 1e8 N/m}
      path: {type: triaxial, stress: 2 MPa, stress_rate: 1000 MPa/s, strain_rate: 0.4 /s,
             until_strain: 0.02}
      stages: {every_strain: 0.002}
      numerics: {strain_measure: plates, local_damping: 0.7, density_scaling: true,
                 scaled_timestep: 1 us}
      probes: {every: 3, axes: z}
      strain_slice: {nx: 8, nz: 16, radius_diameters: 2.5}
    checks:
      - id: browser.cracks
        category: software
        quantity: cracks_total
        at_least: 1
        detail: A passing check (bonds break on the way to the peak).
      - id: browser.no-cracks
        category: software
        quantity: cracks_total
        equals: 0
        absolute: 0
        detail: A failing check, so the verdict lists and links one.
      - id: browser.deviation
        category: paper
        paragraph: "[73]"
        quantity: cracks_total
        at_most: 0
        expected: deviation
        detail: A check of the paper the fixture declares a deviation.
        reason: A declared deviation, so the report's deviation table has a row.
        evidence: None; this is the browser test's fixture.
  - name: hydrostatic-small
    kind: stress-path
    case:
      name: hydrostatic-small
      specimen: {count: 200, porosity: 0.46, seed: 1, genesis: {unbalanced_force_ratio: 0.02}}
      law: {name: li-fjaer}
      wall_law: {name: linear, normal_stiffness: 1e8 N/m}
      path: {type: hydrostatic, stress: 4 MPa, stress_rate: 1000 MPa/s}
      stages: {every_stress: 1 MPa}
      numerics: {strain_measure: plates, local_damping: 0.7, density_scaling: true,
                 scaled_timestep: 1 us}
      probes: {every: 1, axes: z}
    checks:
      - id: browser.hydrostatic-coordination
        category: software
        quantity: coordination_change
        at_least: -100
        detail: A passing check on the hydrostatic case.
  - name: fig6-loops
    kind: contact-loops
    radius: 0.5 mm
    steps_per_segment: 500
    checks:
      - id: browser.loop-states
        category: software
        quantity: states_visited
        at_least: 1
        detail: A passing check on the loops.
