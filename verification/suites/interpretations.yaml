# Issue 20's interpretation study: the cases behind the checks that failed or sat near their
# thresholds, run under each [I] reading of the paper that touches them (docs/theory.md §9),
# on a seed ensemble. interpretations.csv and the report's "Interpretations" table give each
# check under each reading; the shipped defaults follow from it (docs/theory.md §9 says how).
# The cases are paper.yaml's, with the same tolerances and reasons (stated there); the checks
# are the subset the readings can move. Readings change one thing each against the defaults.
# The rule that turns the table into defaults (fixed before the first full run finished): the
# reading whose ensemble means pass the most `paper` checks, with every `calibration` check still
# in its band, becomes the default; a tie keeps the default. A reading that changes what the
# probes or the platens measure (probes-active, soft-platens) is a measurement choice, not a
# reading of the law: it is reported, and the measurement issue's arguments decide those.
# Outcome of the first run (2026-12-24, docs/theory.md §2.4): akb-30 passes 15 of the 17 paper
# checks here, akb-60 14, the default 12, eq7-literal 11; but with akb-30 the paper suite's
# Mohr-Coulomb friction angle leaves its band (29.1° against 30-35°) and the 5 MPa
# ν_static/ν_dynamic falls from 1.76 to 0.85, so it cannot become the default without the
# recalibration of s_t, s_c, C and f_b (not yet done): the defaults are unchanged. This suite
# declares no deviation (paper.yaml does, with this table as evidence): under some reading most
# checks fail by design, and its exit status says only that some did.
# Cost: 4 cases × 6 readings × 2 seeds, about 45 min on 2 idle cores.
suite: interpretations
description: >-
  The [I] readings behind the near-threshold and failing checks of the paper suite: a_kbroken
  (0.3 and 0.6 a_k), eq 7 as printed, probes with plasticity active, soft platens; triaxial tests
  at 2 and 15 MPa, uniaxial compaction from 10 MPa and the hydrostatic cycle, two specimens each.
seeds: 2
readings:
  - name: default
    detail: The shipped defaults (a_kbroken = a_k, eq 7 read as magnitude increasing, probes
      with plasticity frozen, stiff linear platens).
  - name: akb-30
    detail: a_kbroken = 0.3 a_k (45000 1/m), the bottom of the range the paper states for a
      broken contact's stiffness coefficient (docs/theory.md §2.4).
    set: {law: {a_kbroken: 45000 1/m}}
  - name: akb-60
    detail: a_kbroken = 0.6 a_k (90000 1/m), the middle of that range.
    set: {law: {a_kbroken: 90000 1/m}}
  - name: eq7-literal
    detail: Eq 7's bonded plasticity condition as printed (ΔF_n Δu_n > 0, every loading increment
      plastic; docs/theory.md §1.2).
    set: {law: {bonded_plasticity_condition: literal}}
  - name: probes-active
    detail: The transducers' pulses see the law's plasticity (probes.freeze_plasticity false);
      the default freezes it during a pulse (docs/theory.md §1.7).
    set: {probes: {freeze_plasticity: false}}
  - name: soft-platens
    detail: Hertz-Mindlin platens at the grains' moduli (E = 2 G_s (1 + ν_s) = 90.2 GPa,
      ν = 0.1; the platens of round 1) instead of the stiff linear ones (docs/theory.md §6.4).
    set: {wall_law: {name: hertz-mindlin, youngs_modulus: 90.2 GPa, poisson_ratio: 0.1}}
cases:
  - name: triaxial-2MPa
    kind: stress-path
    case:
      control: elastic
      name: triaxial-2MPa
      specimen:
        count: 4509
        radius_min: 0.40 mm
        radius_max: 0.60 mm
        porosity: 0.39
        aspect: 2
        density: 3310 kg/m3
        seed: 1
      law: {name: li-fjaer}
      wall_law: {name: linear, normal_stiffness: 1e8 N/m}
      path: {type: triaxial, stress: 2 MPa, stress_rate: 1000 MPa/s, strain_rate: 0.4 /s,
             until_strain: 0.015}
      stages: {every_strain: 0.001}
      numerics: {local_damping: 0.7, density_scaling: true, scaled_timestep: 1 us,
                 moduli_strain_window: 0.0005}
      probes: {every: 2, from_segment: 1, axes: z}
    checks:
      - id: triaxial-2MPa.nu-equal-at-start
        category: paper
        paragraph: "[72]"
        quantity: nu_static_over_dynamic_start
        equals: 1
        relative: 0.25
        detail: ν_static/ν_dynamic at the first stage of the deviatoric loading with both (paper.yaml).
      - id: triaxial-2MPa.nu-equal-at-start-normalised
        category: diagnostic
        quantity: nu_ratio_normalised_start
        equals: 1
        relative: 0.25
        detail: The same ratio over the elastic control's at that stage (the measurement's floor).
      - id: triaxial-2MPa.nu-static-exceeds-dynamic
        category: paper
        paragraph: "[72]"
        quantity: nu_static_over_dynamic_max
        at_least: 1.5
        detail: Largest ν_static/ν_dynamic over the admissible probed stages from the onset on.
      - id: triaxial-2MPa.crack-onset
        category: paper
        paragraph: "[73]"
        quantity: crack_onset_axial_strain_total
        equals: 0.005
        absolute: 0.0015
        detail: Crack onset at about 0.5 % axial strain (counted from the start of the path).
      - id: triaxial-2MPa.e-static-drops-at-onset
        category: paper
        paragraph: "[71], [73]"
        quantity: e_static_drop_after_onset
        equals: 0
        absolute: 0.002
        detail: E_static falls to half its maximum within two stages of the crack onset.
      - id: triaxial-2MPa.e-static-vanishes-at-peak
        category: paper
        paragraph: "[71], [82]"
        quantity: e_static_at_peak_over_max
        at_most: 0.2
        detail: E_static at the peak over its largest value.
      - id: triaxial-2MPa.e-dynamic-stays
        category: paper
        paragraph: "[71], [82]"
        quantity: e_dynamic_at_peak_over_max
        at_least: 0.5
        detail: E_dynamic at the peak over its largest value.
      - id: calibration.peak-2MPa
        category: calibration
        quantity: peak_axial_stress_MPa
        equals: 23
        absolute: 2.5
        detail: Peak axial stress in the Castlegate band (paper.yaml).
  - name: triaxial-15MPa
    kind: stress-path
    case:
      control: elastic
      name: triaxial-15MPa
      specimen:
        count: 4509
        radius_min: 0.40 mm
        radius_max: 0.60 mm
        porosity: 0.39
        aspect: 2
        density: 3310 kg/m3
        seed: 1
      law: {name: li-fjaer}
      wall_law: {name: linear, normal_stiffness: 1e8 N/m}
      path: {type: triaxial, stress: 15 MPa, stress_rate: 1000 MPa/s, strain_rate: 0.4 /s,
             until_strain: 0.025, past_peak_strain: 0.005}
      stages: {every_strain: 0.001}
      numerics: {local_damping: 0.7, density_scaling: true, scaled_timestep: 1 us,
                 moduli_strain_window: 0.0005}
      probes: {every: 2, from_segment: 1, axes: z}
    checks:
      - id: triaxial-15MPa.nu-equal-at-start
        category: paper
        paragraph: "[72], [74]"
        quantity: nu_static_over_dynamic_start
        equals: 1
        relative: 0.25
        detail: ν_static/ν_dynamic at the first stage of the deviatoric loading with both.
      - id: triaxial-15MPa.crack-onset
        category: paper
        paragraph: "[74]"
        quantity: crack_onset_axial_strain_total
        equals: 0.007
        absolute: 0.0015
        detail: Crack onset at about 0.7 % axial strain (counted from the start of the path).
      - id: triaxial-15MPa.e-static-vanishes-at-peak
        category: paper
        paragraph: "[71], [74], [82]"
        quantity: e_static_at_peak_over_max
        at_most: 0.2
        detail: E_static at the peak over its largest value.
      - id: calibration.peak-15MPa
        category: calibration
        quantity: peak_axial_stress_MPa
        equals: 60
        absolute: 8
        detail: Peak axial stress in the Castlegate band (paper.yaml).
  - name: uniaxial-10MPa
    kind: stress-path
    case:
      name: uniaxial-10MPa
      specimen:
        count: 4509
        radius_min: 0.40 mm
        radius_max: 0.60 mm
        porosity: 0.39
        aspect: 2
        density: 3310 kg/m3
        seed: 1
      law: {name: li-fjaer}
      wall_law: {name: linear, normal_stiffness: 1e8 N/m}
      path: {type: uniaxial-strain, stress: 10 MPa, stress_rate: 1000 MPa/s, strain_rate: 0.4 /s,
             until_strain: 0.01}
      stages: {every_strain: 0.001}
      numerics: {local_damping: 0.7, density_scaling: true, scaled_timestep: 1 us,
                 moduli_strain_window: 0.0005}
      probes: {every: 2, axes: z}
    checks:
      - id: uniaxial-10MPa.stress-path-bends-over
        category: paper
        paragraph: "[77]"
        quantity: sigma_h_slope_late_over_early
        at_most: 0.9
        detail: Late over early slope of σ_h against σ_z (paper.yaml).
      - id: uniaxial-10MPa.nu-drops-after-cracking
        category: paper
        paragraph: "[76]"
        quantity: nu_uniaxial_after_over_before_onset
        at_most: 1
        detail: Mean ν_static (eq 21) from the crack onset on over its mean before.
      - id: uniaxial-10MPa.nu-static-below-dynamic
        category: paper
        paragraph: "[76]"
        quantity: nu_uniaxial_static_below_dynamic_fraction
        equals: 1
        absolute: 0
        detail: ν_static (eq 21) below ν_dynamic at every probed compaction stage.
  - name: hydrostatic-cycle
    kind: stress-path
    case:
      control: elastic
      name: hydrostatic-cycle
      specimen:
        count: 4509
        radius_min: 0.40 mm
        radius_max: 0.60 mm
        porosity: 0.39
        aspect: 2
        density: 3310 kg/m3
        seed: 1
      law: {name: li-fjaer}
      wall_law: {name: linear, normal_stiffness: 1e8 N/m}
      path:
        type: general
        segments:
          - name: load
            x: {stress: 10 MPa, stress_rate: 1000 MPa/s}
            y: {stress: 10 MPa, stress_rate: 1000 MPa/s}
            z: {stress: 10 MPa, stress_rate: 1000 MPa/s}
          - name: unload
            x: {stress: 6 MPa, stress_rate: 1000 MPa/s}
            y: {stress: 6 MPa, stress_rate: 1000 MPa/s}
            z: {stress: 6 MPa, stress_rate: 1000 MPa/s}
          - name: reload
            x: {stress: 15 MPa, stress_rate: 1000 MPa/s}
            y: {stress: 15 MPa, stress_rate: 1000 MPa/s}
            z: {stress: 15 MPa, stress_rate: 1000 MPa/s}
      stages: {every_stress: 1 MPa}
      numerics: {local_damping: 0.7, density_scaling: true, scaled_timestep: 1 us}
      probes: {every: 1, axes: z}
    checks:
      - id: hydrostatic-cycle.unloading-closes-gap
        category: paper
        paragraph: "[18]"
        quantity: unloading_gap_closed
        at_least: 0.7
        detail: Fraction of the gap to the elastic control's ratio closed on unloading (paper.yaml).
      - id: hydrostatic-cycle.reload-memory
        category: paper
        paragraph: "[18]"
        quantity: reload_stiffening
        at_least: 1.3
        detail: K_static/K_dynamic reloading below the earlier maximum over its virgin value.
      - id: hydrostatic-cycle.plastic-from-start
        category: paper
        paragraph: "[81]"
        quantity: plastic_at_first_stage
        at_least: 0.01
        detail: ε_c,pz at the first stage over its value at the end of the loading.
      - id: hydrostatic-cycle.k-ratio-trend
        category: diagnostic
        quantity: k_ratio_trend
        at_least: 1
        detail: K_static/K_dynamic last over first (> 1 as ¶68 says, < 1 as ¶80 says).
comparisons:
  - id: triaxial.crack-onset-later-with-confinement
    category: paper
    paragraph: "[74]"
    measure: ratio
    quantity: crack_onset_axial_strain_total
    cases: triaxial-2MPa, triaxial-15MPa
    at_least: 1
    detail: Onset at 15 MPa over onset at 2 MPa, both counted from the start of the path.
  - id: triaxial.nu-rises-less-at-high-confinement
    category: paper
    paragraph: "[74]"
    measure: ratio
    quantity: nu_static_rise
    cases: triaxial-2MPa, triaxial-15MPa
    at_most: 1
    detail: The rise of ν_static up to the peak at 15 MPa over that at 2 MPa.
