# The paper's whole programme (Li & Fjær 2012 §5) on the default specimen (4509 elements; the
# specimen block is the quick suite's, so the specimen is generated once and shared): hydrostatic
# loading to 15 MPa, triaxial tests at 2 and 5 MPa to 1.5 % axial strain (past the peak) and at
# 15 MPa to 0.5 % past its peak (at most 2.5 %: the peak comes later at high confinement),
# uniaxial compaction from 5 and 10 MPa, unload-reload cycles on the hydrostatic and the 5 MPa
# triaxial paths; P and S probes along z at stages. Case checks are the paper's single-test
# observations (issue 9 cross-checks 5-7), `comparisons` those that need several cases (6, 7, 8, 9;
# verification/cross_case_checks.hpp). Tolerances are stated here and nowhere else. Strain rate
# 0.4 /s (as quick.yaml): at full size halving it changed the 5 MPa peak by 0.1 % and E50 by 0.4 %;
# the triaxial tests probe their deviatoric loading only (no check reads the approach's probes).
suite: paper
measured: {wall_time: 470 s, threads: 2, cpu: "AMD EPYC", commit: "db4afc6551f3", date: "2026-12-25"}
description: >-
  Li & Fjær (2012) §5 on the default specimen: hydrostatic to 15 MPa, triaxial at 2, 5 and
  15 MPa past the peak, uniaxial compaction from 5 and 10 MPa, unload-reload cycles on the
  hydrostatic and 5 MPa triaxial paths, probes at stages; the paper's observations per test,
  across tests (confinement trends, initial-stress effect), Castlegate calibration bands with the
  Mohr-Coulomb fit, and Fjær's model calibrated on two tests predicting a third.
cases:
  - name: hydrostatic-15MPa
    kind: stress-path
    case:
      control: elastic  # frozen-plasticity control beside it (elastic_control.hpp)
      name: hydrostatic-15MPa
      specimen:
        count: 4509
        radius_min: 0.40 mm
        radius_max: 0.60 mm
        porosity: 0.39
        aspect: 2
        density: 3310 kg/m3
        seed: 1
      law: {name: li-fjaer}
      wall_law: {name: linear, normal_stiffness: 1e8 N/m}  # stiff platens
      path: {type: hydrostatic, stress: 15 MPa, stress_rate: 1000 MPa/s}
      stages: {every_stress: 1 MPa}
      numerics: {local_damping: 0.7, density_scaling: true, scaled_timestep: 1 us}
      probes: {every: 1, axes: z}
    checks:
      - id: numerics.hydrostatic-15MPa.plates-match-interior
        category: software
        quantity: plates_over_interior_volumetric_strain
        equals: 1
        relative: 0.2
        detail: >-
          The platens' compliance is negligible (stiff linear platens, case_file.hpp): at the end
          of the hydrostatic loading the plates' volumetric strain is within 20 % of the interior
          gauge's. 20 %: the looser layer of spheres along a flat plate (porosity 0.39 against
          0.36 inside) remains and no platen removes it; with the former Hertz–Mindlin plates
          at the grains' E the ratio was 2.4.
      - id: hydrostatic.k-static-below-dynamic
        category: paper
        paragraph: "[67], [80]"
        quantity: k_static_below_dynamic_fraction
        equals: 1
        absolute: 0
        detail: >-
          Paper §5.1: the static bulk modulus (eq 14, local fit of σ_m against ε_v) is below the
          dynamic one (eq 15 from the first-peak Vp and Vs) at every probed stage.
      - id: hydrostatic.no-bond-breaks
        category: paper
        paragraph: "[81]"
        quantity: cracks_total
        equals: 0
        absolute: 0
        detail: >-
          Paper §5.1: no bond breaks in the hydrostatic test to 15 MPa.
      - id: hydrostatic.coordination-rises
        category: paper
        paragraph: "[66]"
        quantity: coordination_change
        at_least: 0
        detail: >-
          Paper §5.1: the coordination number rises slightly under hydrostatic loading.
      - id: hydrostatic.inverse-p-linear
        category: paper
        paragraph: "[80]"
        expected: deviation
        reason: >-
          Eq 7 makes a constant fraction p_b of every loading increment of a bonded contact's
          overlap plastic (on a monotonic path both readings of eq 7 agree: |F_n| always grows),
          so on the bonded contacts that carry the load K_static/K_dynamic does not depend on the
          stress, and 1/P = 3 K_s K_d/(K_d - K_s) = 3 K_s/(1 - K_s/K_d) grows as the moduli do, as
          σ^~1/2 for the law's power-2 contacts (docs/theory.md §1.2, §3.6), not linearly. The
          law as the paper writes it cannot give a straight 1/P(σ_m); Fig 19 shows a trend line
          through the paper's points, which a √σ curve also fits with R² 0.97.
        evidence: >-
          Exact bonded FCC lattice: K_static/K_dynamic = 1 - p_b within 1e-3 (lattice suite,
          lattice-hydrostatic.bonded.k-ratio), so 1/P follows K_dynamic there. This specimen,
          seed 1: chord departure 0.113, fitted exponent b = 0.36, R² 0.983. Interpretation study
          (hydrostatic cycle, 2 specimens): b = 0.51 / 0.42 with the defaults, 0.36 / 0.31 with
          eq 7 as printed, 0.44 / 0.41 with soft platens; a_kbroken plays no part (no bond
          breaks): no reading straightens it.
        quantity: inv_p_chord_departure
        at_most: 0.05
        detail: >-
          Paper ¶80, Fig 19: 1/P (eq 24) increases linearly with σ_m - the premise of Fjær's model.
          Measured as the largest distance of a probed stage's 1/P from the straight line through
          the first and last, over that line's rise; at most 5 %: over 1-15 MPa a σ^0.85 curve
          departs by 4.2 %, σ^0.8 by 5.6 % and √σ by 14.7 %, so what a plot like Fig 19 shows as
          a line passes and a visibly bent curve fails. (The former test, R² ≥ 0.95 of a fitted
          line, passed a pure √σ curve at 0.974: it could not fail on the shape it was about; it
          stays below as a diagnostic, beside the fitted exponent.)
      - id: hydrostatic.inverse-p-r-squared
        category: diagnostic
        quantity: inv_p_r_squared
        at_least: 0.95
        detail: >-
          R² of the least-squares line of 1/P against σ_m over the probed stages (a √σ curve
          scores 0.974 over 1-15 MPa: reported, not a test of straightness).
      - id: hydrostatic.inverse-p-exponent
        category: diagnostic
        quantity: inv_p_stress_exponent
        equals: 1
        absolute: 0.15
        detail: >-
          The curvature of 1/P(σ_m): b of a fitted power law 1/P ∝ σ_m^b (1 for the paper's line,
          0.5 for √σ).
      - id: hydrostatic.vp-rises
        category: paper
        paragraph: "[66]"
        quantity: vp_stress_exponent
        at_least: 0
        detail: >-
          Vp rises with stress; the fitted exponent of Vp ∝ σ_m^n is reported beside the lab value
          1/4 and Hertz's 1/6 (cross-check 3).
      - id: hydrostatic.k-gap-grows
        category: paper
        paragraph: "[67]"
        quantity: k_gap_growth
        at_least: 1
        detail: >-
          Paper ¶67: the difference K_dynamic - K_static exists from the start of the loading and
          grows with the volumetric strain: the difference at the last probed stage over that at
          the first.
      - id: hydrostatic.k-ratio-trend
        category: diagnostic
        quantity: k_ratio_trend
        at_least: 1
        detail: >-
          The paper contradicts itself on K_static/K_dynamic under hydrostatic loading: rising
          (¶68, the results) or falling (¶80, the discussion, "in agreement with ... weak
          sandstones"). The ratio at the last probed stage over that at the first: passes (≥ 1)
          where the data side with ¶68, fails where they side with ¶80. Reported, not gating:
          the check settles which paragraph the model follows.
      - id: hydrostatic.plastic-from-start
        category: paper
        paragraph: "[81]"
        quantity: plastic_at_first_stage
        at_least: 0.01
        detail: >-
          Paper ¶81: plastic deformation at the contacts (ε_c,pz, eq 16) occurs from the start of
          the loading path: its value at the first stage (σ_m = 1 MPa) over its value at 15 MPa
          is at least 1 %, far above round-off and below the 1/15 a uniform rate would give.
  - name: hydrostatic-cycle
    kind: stress-path
    case:
      control: elastic  # the elastic floor the unloading is measured against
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
      wall_law: {name: linear, normal_stiffness: 1e8 N/m}  # stiff platens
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
      - id: numerics.hydrostatic-cycle.plates-match-interior
        category: software
        quantity: plates_over_interior_volumetric_strain
        equals: 1
        relative: 0.2
        detail: >-
          The platens' compliance is negligible (stiff linear platens, case_file.hpp): at the end
          of the hydrostatic loading the plates' volumetric strain is within 20 % of the interior
          gauge's. 20 %: the looser layer of spheres along a flat plate (porosity 0.39 against
          0.36 inside) remains and no platen removes it; with the former Hertz–Mindlin plates
          at the grains' E the ratio was 2.4.
      - id: hydrostatic-cycle.unloading-closes-gap
        category: paper
        paragraph: "[18]"
        quantity: unloading_gap_closed
        at_least: 0.7
        detail: >-
          Paper ¶18 (Fjær's stress-history rule from laboratory tests, docs/theory.md §4.4; the
          paper itself runs no cycle): on unloading the non-elastic strain stops, so
          K_static/K_dynamic rises from its virgin value to what the measurement gives for an
          elastic specimen - the elastic control's ratio at the same stage, not 1 (the static
          fit and the wave pick differ even without plasticity). The fraction of that gap closed,
          averaged over the unloading stages; at least 0.7: the rule predicts 1, and the first
          unloading stages carry the relaxation of the loading rate.
      - id: hydrostatic-cycle.unloading-stiffens
        category: diagnostic
        quantity: unloading_stiffening
        at_least: 1.3
        detail: >-
          The former form of the check above: mean K_static/K_dynamic on unloading over the ratio at
          the last virgin stage (≥ 1.3 came from an assumed virgin ratio ≤ 0.75, not from the
          elastic floor).
      - id: hydrostatic-cycle.reload-memory
        category: paper
        paragraph: "[18]"
        expected: deviation
        reason: >-
          Eq 7 (and eq 3 for unbonded contacts) decides plasticity on the current step alone -
          plastic whenever |F_n| grows - and keeps no memory of the largest force a contact has
          carried, so reloading below the previous maximum is as plastic as virgin loading.
          Fjær's memory rule (¶18, docs/theory.md §4.4) needs such a memory; the law as the paper
          writes it has none.
        evidence: >-
          Interpretation study, 2 specimens: K_static/K_dynamic reloading below the earlier
          maximum over its virgin value 1.008 with the defaults and with a_kbroken 0.3 and
          0.6 a_k, 1.007 with eq 7 as printed, 1.000 with soft platens (≥ 1.3 asked). The same
          cycle's unloading closes 92 % of the gap to the elastic control, so the measurement
          sees an elastic branch where there is one.
        quantity: reload_stiffening
        at_least: 1.3
        detail: >-
          Paper ¶18 (Fjær's memory rule): reloading below the previous maximum stress is as stiff
          as unloading, the non-elastic strain returning only past that maximum. Mean
          K_static/K_dynamic over the reloading stages below the earlier maximum ε_z over its value
          at the last virgin stage; at least 1.3, the factor the unloading-stiffens check asks of
          the unloading branch.
      - id: hydrostatic-cycle.no-bond-breaks
        category: paper
        paragraph: "[81]"
        quantity: cracks_total
        equals: 0
        absolute: 0
        detail: >-
          No bond breaks on the hydrostatic cycle either (paper §5.1).
  - name: triaxial-2MPa
    kind: stress-path
    case:
      control: elastic  # frozen-plasticity control beside it (elastic_control.hpp)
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
      wall_law: {name: linear, normal_stiffness: 1e8 N/m}  # stiff platens
      path: {type: triaxial, stress: 2 MPa, stress_rate: 1000 MPa/s, strain_rate: 0.4 /s,
             until_strain: 0.015}
      stages: {every_strain: 0.001}
      numerics: {local_damping: 0.7, density_scaling: true, scaled_timestep: 1 us,
                 moduli_strain_window: 0.0005}
      probes: {every: 2, from_segment: 1, axes: z}
    checks:
      - id: triaxial-2MPa.e-static-vanishes-at-peak
        category: paper
        paragraph: "[71], [82]"
        quantity: e_static_at_peak_over_max
        at_most: 0.2
        detail: >-
          Paper §5.2, Figs 12-15: the static Young's modulus (eq 17) falls towards zero at the
          peak stress (at most 20 % of its largest value at the stage nearest the peak).
      - id: triaxial-2MPa.e-dynamic-stays
        category: paper
        paragraph: "[71], [82]"
        quantity: e_dynamic_at_peak_over_max
        at_least: 0.5
        detail: >-
          Paper §5.2: the dynamic Young's modulus (eq 19) stays at 50 % or more of its maximum at
          the peak.
      - id: triaxial-2MPa.gap-grows
        category: paper
        paragraph: "[71]"
        quantity: e_gap_growth
        at_least: 1
        detail: >-
          Paper §5.2: the E_dynamic - E_static gap at the peak is larger than at the start of the
          deviatoric loading.
      - id: triaxial-2MPa.nu-equal-at-start
        category: paper
        paragraph: "[72]"
        expected: deviation
        reason: >-
          Under deviatoric loading eq 7's plastic overlap accrues on the contacts loaded in
          compression, mostly along the axis, and no plastic lateral expansion goes with it at
          small strain, so ν_static = Δε_h/Δε_z starts near ν_dynamic E_static/E_dynamic (as in
          Fjær's model, docs/theory.md §4.2), not near ν_dynamic. Only the printed reading of
          eq 7 (every step plastic) passes, and it removes the hysteresis: it fails ¶18's
          unloading (gap closed -0.001, ≥ 0.7 asked) and ¶74 (ν_static rising 1.37 times more at
          15 than at 2 MPa). Each reading of the law as printed fails one of the paper's
          observations.
        evidence: >-
          Interpretation study, 2 specimens, 2 MPa: 0.724 with the defaults and with a_kbroken
          0.3 and 0.6 a_k (the start precedes any crack), 0.572 with probes active, 0.770 with
          soft platens (a measurement the platen check rejects), 0.785 with eq 7 as printed.
          The elastic controls give 0.97 and 1.60 at the same stage (seeds 1, 2), so the
          measurement is not what lowers it; E_static/E_dynamic there is 0.82 (seed 1).
        quantity: nu_static_over_dynamic_start
        equals: 1
        relative: 0.25
        detail: >-
          Paper ¶72: ν_static and ν_dynamic are almost equal at the start of the deviatoric loading
          (ratio at the first stage with both, within 25 %).
      - id: triaxial-2MPa.nu-static-exceeds-dynamic
        category: paper
        paragraph: "[72]"
        quantity: nu_static_over_dynamic_max
        at_least: 1.5
        detail: >-
          Paper ¶72: after the onset of microcracking the static Poisson's ratio (eq 18, dilatancy)
          becomes much larger than the dynamic one (eq 20): the largest ν_static/ν_dynamic over the
          admissible probed stages from the crack onset on (the stage nearest the peak is often
          not probed or its pick not admissible, and ¶72 does not say "at the peak"); "much
          larger" read as at least 1.5.
      - id: triaxial-2MPa.cracks
        category: paper
        paragraph: "[73]"
        quantity: cracks_total
        at_least: 1
        detail: >-
          Bonds break on the way to and past the peak (eq 9; counts by mode in stages.csv).
      - id: triaxial-2MPa.crack-onset
        category: paper
        paragraph: "[73]"
        quantity: crack_onset_axial_strain_total
        equals: 0.005
        absolute: 0.0015
        detail: >-
          Paper ¶73: a clear onset of microcracking at about 0.5 % axial strain: the axial strain
          (from the start of the path, see triaxial.crack-onset-later-with-confinement) where the
          bonds broken in the deviatoric loading pass 1 % of the bonds, within 0.15 % of 0.5 %:
          the stage grid is 0.1 %, and "about" is worth half a stage more.
      - id: triaxial-2MPa.e-static-drops-at-onset
        category: paper
        paragraph: "[71], [73]"
        quantity: e_static_drop_after_onset
        equals: 0
        absolute: 0.002
        detail: >-
          Paper ¶71, ¶73: the dramatic change of E_static starts with the crack onset: the strain
          where E_static has fallen to half its maximum minus the onset strain, within two stages
          (0.2 %) of each other.
      - id: triaxial-2MPa.nu-rises-at-onset
        category: paper
        paragraph: "[72], [73]"
        quantity: nu_static_rise_after_onset
        equals: 0
        absolute: 0.002
        detail: >-
          Paper ¶72, ¶73: the rapid rise of ν_static starts with the crack onset: the knee of
          ν_static up to the peak (the stage farthest below the chord from its first to its
          largest value) minus the onset strain, within two stages (0.2 %).
      - id: triaxial-2MPa.nu-equal-at-start-normalised
        category: diagnostic
        quantity: nu_ratio_normalised_start
        equals: 1
        relative: 0.25
        detail: >-
          ν_static/ν_dynamic at the first stage with both over the elastic control's at that stage
          (what the measurement gives with plasticity frozen).
      - id: triaxial-2MPa.coordination-after-onset
        category: diagnostic
        quantity: coordination_change_after_onset
        at_most: 0
        detail: >-
          Fig 12c plots the coordination number beside the cracks (the text says nothing of it):
          its change from the onset to the last stage (falls as bonds break and the specimen
          dilates).
      - id: triaxial-2MPa.plastic-after-onset
        category: diagnostic
        quantity: plastic_growth_after_onset
        at_least: 1
        detail: >-
          Fig 12c's ε_c,pz (eq 16): its value at the last stage over at the onset.
      - id: calibration.peak-2MPa
        category: calibration
        quantity: peak_axial_stress_MPa
        equals: 23
        absolute: 2.5
        detail: >-
          Cross-check 9: peak axial stress at σ_3 = 2 MPa in the Castlegate target band 23 ± 2.5 MPa
          (docs/theory.md §5.2: Mohr-Coulomb with UCS 16.5 MPa, φ 30-35°; the paper's Fig 8 data are
          not retrievable).
      - id: calibration.e50-2MPa
        category: calibration
        quantity: E50_GPa
        equals: 5.5
        absolute: 1.5
        detail: >-
          Figs 8-9: E_50 (tangent at 50 % of the peak differential stress) in the indicative
          Castlegate band 5.5 ± 1.5 GPa (docs/theory.md §5.2 [I], order of magnitude; the paper reports
          that model and lab E_50 do not agree well).
      - id: calibration.nu50-2MPa
        category: calibration
        quantity: nu50
        equals: 0.3
        absolute: 0.05
        detail: >-
          Fig 9: ν_50 in the indicative Castlegate band 0.3 ± 0.05 (docs/theory.md §5.2 [I]; the paper
          reports that model and lab ν_50 do not agree well).
  - name: triaxial-5MPa
    kind: stress-path
    case:
      control: elastic  # frozen-plasticity control beside it (elastic_control.hpp)
      name: triaxial-5MPa
      specimen:
        count: 4509
        radius_min: 0.40 mm
        radius_max: 0.60 mm
        porosity: 0.39
        aspect: 2
        density: 3310 kg/m3
        seed: 1
      law: {name: li-fjaer}
      wall_law: {name: linear, normal_stiffness: 1e8 N/m}  # stiff platens
      path: {type: triaxial, stress: 5 MPa, stress_rate: 1000 MPa/s, strain_rate: 0.4 /s,
             until_strain: 0.015}
      stages: {every_strain: 0.001}
      numerics: {local_damping: 0.7, density_scaling: true, scaled_timestep: 1 us,
                 moduli_strain_window: 0.0005}
      probes: {every: 2, from_segment: 1, axes: xyz}  # x, y: the anisotropy of ¶69
    checks:
      - id: triaxial-5MPa.e-static-vanishes-at-peak
        category: paper
        paragraph: "[71], [82]"
        quantity: e_static_at_peak_over_max
        at_most: 0.2
        detail: >-
          Paper §5.2, Figs 12-15: the static Young's modulus (eq 17) falls towards zero at the
          peak stress (at most 20 % of its largest value at the stage nearest the peak).
      - id: triaxial-5MPa.e-dynamic-stays
        category: paper
        paragraph: "[71], [82]"
        quantity: e_dynamic_at_peak_over_max
        at_least: 0.5
        detail: >-
          Paper §5.2: the dynamic Young's modulus (eq 19) stays at 50 % or more of its maximum at
          the peak.
      - id: triaxial-5MPa.gap-grows
        category: paper
        paragraph: "[71]"
        quantity: e_gap_growth
        at_least: 1
        detail: >-
          Paper §5.2: the E_dynamic - E_static gap at the peak is larger than at the start of the
          deviatoric loading.
      - id: triaxial-5MPa.nu-equal-at-start
        category: paper
        paragraph: "[72]"
        quantity: nu_static_over_dynamic_start
        equals: 1
        relative: 0.25
        detail: >-
          Paper ¶72: ν_static and ν_dynamic are almost equal at the start of the deviatoric loading
          (ratio at the first stage with both, within 25 %).
      - id: triaxial-5MPa.nu-static-exceeds-dynamic
        category: paper
        paragraph: "[72]"
        quantity: nu_static_over_dynamic_max
        at_least: 1.5
        detail: >-
          Paper ¶72: after the onset of microcracking the static Poisson's ratio (eq 18, dilatancy)
          becomes much larger than the dynamic one (eq 20): the largest ν_static/ν_dynamic over the
          admissible probed stages from the crack onset on (the stage nearest the peak is often
          not probed or its pick not admissible, and ¶72 does not say "at the peak"); "much
          larger" read as at least 1.5.
      - id: triaxial-5MPa.cracks
        category: paper
        paragraph: "[73]"
        quantity: cracks_total
        at_least: 1
        detail: >-
          Bonds break on the way to and past the peak (eq 9; counts by mode in stages.csv).
      - id: triaxial-5MPa.vp-anisotropic
        category: paper
        paragraph: "[69]"
        quantity: vp_axial_over_lateral
        at_least: 1.05
        detail: >-
          Paper ¶69: under an anisotropic stress the model is not isotropic (eqs 17-20 are
          approximations): Vp along the axial stress over the mean of Vp along x and y, largest
          over the probed stages up to the peak, at least 1.05 - a contact-stiffness anisotropy of
          σ_z/σ_x ≈ 5 is several times that (Hertz, V ∝ σ^(1/6): 1.3), and 5 % is well above the
          probes' resolution.
      - id: triaxial-5MPa.e-static-drops-at-onset
        category: diagnostic
        quantity: e_static_drop_after_onset
        equals: 0
        absolute: 0.002
        detail: As triaxial-2MPa.e-static-drops-at-onset, at 5 MPa (¶74 says the tests are alike).
      - id: triaxial-5MPa.nu-rises-at-onset
        category: diagnostic
        quantity: nu_static_rise_after_onset
        equals: 0
        absolute: 0.002
        detail: As triaxial-2MPa.nu-rises-at-onset, at 5 MPa.
      - id: calibration.peak-5MPa
        category: calibration
        quantity: peak_axial_stress_MPa
        equals: 33
        absolute: 3.5
        detail: >-
          Cross-check 9: peak axial stress at σ_3 = 5 MPa in the Castlegate target band 33 ± 3.5 MPa
          (docs/theory.md §5.2: Mohr-Coulomb with UCS 16.5 MPa, φ 30-35°; the paper's Fig 8 data are
          not retrievable).
      - id: calibration.e50-5MPa
        category: calibration
        quantity: E50_GPa
        equals: 6.5
        absolute: 1.5
        detail: >-
          Figs 8-9: E_50 (tangent at 50 % of the peak differential stress) in the indicative
          Castlegate band 6.5 ± 1.5 GPa (docs/theory.md §5.2 [I], order of magnitude; the paper reports
          that model and lab E_50 do not agree well).
      - id: calibration.nu50-5MPa
        category: calibration
        quantity: nu50
        equals: 0.25
        absolute: 0.05
        detail: >-
          Fig 9: ν_50 in the indicative Castlegate band 0.25 ± 0.05 (docs/theory.md §5.2 [I]; the paper
          reports that model and lab ν_50 do not agree well).
  - name: triaxial-15MPa
    kind: stress-path
    case:
      control: elastic  # frozen-plasticity control beside it (elastic_control.hpp)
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
      wall_law: {name: linear, normal_stiffness: 1e8 N/m}  # stiff platens
      path: {type: triaxial, stress: 15 MPa, stress_rate: 1000 MPa/s, strain_rate: 0.4 /s,
             until_strain: 0.025, past_peak_strain: 0.005}
      stages: {every_strain: 0.001}
      numerics: {local_damping: 0.7, density_scaling: true, scaled_timestep: 1 us,
                 moduli_strain_window: 0.0005}
      probes: {every: 2, from_segment: 1, axes: z}
    checks:
      - id: triaxial-15MPa.e-static-vanishes-at-peak
        category: paper
        paragraph: "[71], [74], [82]"
        quantity: e_static_at_peak_over_max
        at_most: 0.2
        detail: >-
          Paper §5.2, Figs 12-15: the static Young's modulus (eq 17) falls towards zero at the
          peak stress (at most 20 % of its largest value at the stage nearest the peak).
      - id: triaxial-15MPa.e-dynamic-stays
        category: paper
        paragraph: "[71], [74], [82]"
        quantity: e_dynamic_at_peak_over_max
        at_least: 0.5
        detail: >-
          Paper §5.2: the dynamic Young's modulus (eq 19) stays at 50 % or more of its maximum at
          the peak.
      - id: triaxial-15MPa.gap-grows
        category: paper
        paragraph: "[71], [74]"
        quantity: e_gap_growth
        at_least: 1
        detail: >-
          Paper §5.2: the E_dynamic - E_static gap at the peak is larger than at the start of the
          deviatoric loading.
      - id: triaxial-15MPa.nu-equal-at-start
        category: paper
        paragraph: "[72], [74]"
        quantity: nu_static_over_dynamic_start
        equals: 1
        relative: 0.25
        detail: >-
          Paper ¶72: ν_static and ν_dynamic are almost equal at the start of the deviatoric loading
          (ratio at the first stage with both, within 25 %).
      - id: triaxial-15MPa.cracks
        category: paper
        paragraph: "[73], [74]"
        quantity: cracks_total
        at_least: 1
        detail: >-
          Bonds break on the way to and past the peak (eq 9; counts by mode in stages.csv).
      - id: triaxial-15MPa.crack-onset
        category: paper
        paragraph: "[74]"
        quantity: crack_onset_axial_strain_total
        equals: 0.007
        absolute: 0.0015
        detail: >-
          Paper ¶74: the onset of microcracking at about 0.7 % axial strain at 15 MPa confinement,
          measured and toleranced as triaxial-2MPa.crack-onset.
      - id: triaxial-15MPa.e-static-drops-at-onset
        category: diagnostic
        quantity: e_static_drop_after_onset
        equals: 0
        absolute: 0.002
        detail: As triaxial-2MPa.e-static-drops-at-onset, at 15 MPa.
      - id: calibration.peak-15MPa
        category: calibration
        quantity: peak_axial_stress_MPa
        equals: 60
        absolute: 8
        detail: >-
          Cross-check 9: peak axial stress at σ_3 = 15 MPa in the Castlegate target band 60 ± 8 MPa
          (docs/theory.md §5.2: Mohr-Coulomb with UCS 16.5 MPa, φ 30-35°; the paper's Fig 8 data are
          not retrievable).
      - id: calibration.e50-15MPa
        category: calibration
        quantity: E50_GPa
        equals: 9
        absolute: 2
        detail: >-
          Figs 8-9: E_50 (tangent at 50 % of the peak differential stress) in the indicative
          Castlegate band 9 ± 2 GPa (docs/theory.md §5.2 [I], order of magnitude; the paper reports
          that model and lab E_50 do not agree well).
      - id: calibration.nu50-15MPa
        category: calibration
        quantity: nu50
        equals: 0.2
        absolute: 0.05
        detail: >-
          Fig 9: ν_50 in the indicative Castlegate band 0.2 ± 0.05 (docs/theory.md §5.2 [I]; the paper
          reports that model and lab ν_50 do not agree well).
  - name: triaxial-5MPa-cycle
    kind: stress-path
    case:
      control: elastic  # the elastic floor the unloading is measured against
      name: triaxial-5MPa-cycle
      specimen:
        count: 4509
        radius_min: 0.40 mm
        radius_max: 0.60 mm
        porosity: 0.39
        aspect: 2
        density: 3310 kg/m3
        seed: 1
      law: {name: li-fjaer}
      wall_law: {name: linear, normal_stiffness: 1e8 N/m}  # stiff platens
      path: {type: triaxial, stress: 5 MPa, stress_rate: 1000 MPa/s, strain_rate: 0.4 /s,
             until_strain: 0.01, cycles: [{at_strain: 0.004, unload_by: 8 MPa}]}
      # Stages every 2 MPa of axial stress, so that the unloading branch has stages (an 8 MPa
      # unloading spans less than 0.1 % of strain: strain stages every 0.1 % missed it).
      stages: {every_stress: 2 MPa}
      numerics: {local_damping: 0.7, density_scaling: true, scaled_timestep: 1 us,
                 moduli_strain_window: 0.0005}
      probes: {every: 1, axes: z}
    checks:
      - id: triaxial-cycle.unloading-closes-gap
        category: paper
        paragraph: "[18]"
        quantity: unloading_gap_closed
        at_least: 0.7
        detail: >-
          Paper ¶18 (docs/theory.md §4.4): on unloading from 0.4 % axial strain E_static/E_dynamic
          closes the gap from its virgin value to the elastic control's at the same stage, as for
          the hydrostatic cycle (fraction ≥ 0.7, the reason given there).
      - id: triaxial-cycle.unloading-stiffens
        category: diagnostic
        quantity: unloading_stiffening
        at_least: 1.3
        detail: >-
          The former form: mean E_static/E_dynamic on unloading over its last virgin value.
      - id: triaxial-cycle.reload-memory
        category: paper
        paragraph: "[18]"
        quantity: reload_stiffening
        at_least: 1.3
        detail: >-
          Paper ¶18 (Fjær's memory rule): reloading below the previous maximum is as stiff as the
          unloading, as for the hydrostatic cycle (factor ≥ 1.3 over the last virgin ratio).
  - name: uniaxial-5MPa
    kind: stress-path
    case:
      name: uniaxial-5MPa
      specimen:
        count: 4509
        radius_min: 0.40 mm
        radius_max: 0.60 mm
        porosity: 0.39
        aspect: 2
        density: 3310 kg/m3
        seed: 1
      law: {name: li-fjaer}
      wall_law: {name: linear, normal_stiffness: 1e8 N/m}  # stiff platens
      path: {type: uniaxial-strain, stress: 5 MPa, stress_rate: 1000 MPa/s, strain_rate: 0.4 /s,
             until_strain: 0.01}
      stages: {every_strain: 0.001}
      numerics: {local_damping: 0.7, density_scaling: true, scaled_timestep: 1 us,
                 moduli_strain_window: 0.0005}
      probes: {every: 2, axes: z}
    checks:
      - id: numerics.uniaxial-5MPa.interior-uniaxial-strain
        category: software
        quantity: uniaxial_lateral_over_axial
        at_most: 0.02
        detail: >-
          A uniaxial-strain test inside the specimen, not only at its fixed plates: the interior
          gauge's lateral strain over its axial strain across the compaction, |Δε_lat/Δε_ax| (the
          larger lateral axis), at most 0.02 - the resolution of a lateral gauge in a laboratory
          K0 test. With the former soft plates it was 0.13-0.14.
      - id: uniaxial-5MPa.nu-static-below-dynamic
        category: paper
        paragraph: "[76]"
        quantity: nu_uniaxial_static_below_dynamic_fraction
        equals: 1
        absolute: 0
        detail: >-
          Paper §5.3, Figs 14-15: in uniaxial compaction the static Poisson ratio (eq 21,
          Δσ_h/(Δσ_h + Δσ_v)) is below the dynamic one (eq 20) at every probed compaction stage.
      - id: uniaxial-5MPa.nu-drops-after-cracking
        category: paper
        paragraph: "[76]"
        quantity: nu_uniaxial_after_over_before_onset
        at_most: 1
        detail: >-
          Paper ¶76: after the onset of microcracking the static Poisson ratio (eq 21) becomes
          bumpy and drops slightly (more clearly from 10 MPa, Fig 15), the compactive local
          failure reducing the lateral response: its mean over the compaction stages from the
          crack onset on over its mean before, at most 1.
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
      wall_law: {name: linear, normal_stiffness: 1e8 N/m}  # stiff platens
      path: {type: uniaxial-strain, stress: 10 MPa, stress_rate: 1000 MPa/s, strain_rate: 0.4 /s,
             until_strain: 0.01}
      stages: {every_strain: 0.001}
      numerics: {local_damping: 0.7, density_scaling: true, scaled_timestep: 1 us,
                 moduli_strain_window: 0.0005}
      probes: {every: 2, axes: z}
    checks:
      - id: numerics.uniaxial-10MPa.interior-uniaxial-strain
        category: software
        quantity: uniaxial_lateral_over_axial
        at_most: 0.02
        detail: >-
          A uniaxial-strain test inside the specimen, not only at its fixed plates: the interior
          gauge's lateral strain over its axial strain across the compaction, |Δε_lat/Δε_ax| (the
          larger lateral axis), at most 0.02 - the resolution of a lateral gauge in a laboratory
          K0 test. With the former soft plates it was 0.13-0.14.
      - id: uniaxial-10MPa.nu-static-below-dynamic
        category: paper
        paragraph: "[76]"
        quantity: nu_uniaxial_static_below_dynamic_fraction
        equals: 1
        absolute: 0
        detail: >-
          Paper §5.3, Figs 14-15: in uniaxial compaction the static Poisson ratio (eq 21,
          Δσ_h/(Δσ_h + Δσ_v)) is below the dynamic one (eq 20) at every probed compaction stage.
      - id: uniaxial-10MPa.nu-drops-after-cracking
        category: paper
        paragraph: "[76]"
        quantity: nu_uniaxial_after_over_before_onset
        at_most: 1
        detail: >-
          Paper ¶76: after the onset of microcracking the static Poisson ratio (eq 21) becomes
          bumpy and drops slightly (more clearly from 10 MPa, Fig 15), the compactive local
          failure reducing the lateral response: its mean over the compaction stages from the
          crack onset on over its mean before, at most 1.
      - id: uniaxial-10MPa.stress-path-bends-over
        category: paper
        paragraph: "[77]"
        quantity: sigma_h_slope_late_over_early
        at_most: 0.9
        detail: >-
          Paper ¶77, Fig 17: the σ_h-σ_z path of the 10 MPa start bends over at high stress -
          the slope dσ_h/dσ_z over the second half of the compaction is at least 10 % below that
          over the first half (compactive local failure reduces the lateral response).
      - id: uniaxial-10MPa.strain-localises
        category: diagnostic
        quantity: slice_localisation_growth
        at_least: 1
        detail: >-
          Fig 16 (¶76): the local volumetric strain of the ZOX mid-slice localises in this test:
          the share of the slice's strain scatter carried by its most-deviating tenth of cells
          in the compaction over that in the hydrostatic approach (the packing's own scatter;
          a Gaussian scatter gives a share of 0.27 in both). Reported: the paper shows a picture,
          not a number.
# Numerics (cross-check 10) on the paper's specimen: quasi-static loading, non-destructive
# probes and the energy budget.
  - name: rate-check
    kind: rate-check
    case:
      name: rate-check
      specimen:
        count: 4509
        radius_min: 0.40 mm
        radius_max: 0.60 mm
        porosity: 0.39
        aspect: 2
        density: 3310 kg/m3
        seed: 1
      law: {name: li-fjaer}
      wall_law: {name: linear, normal_stiffness: 1e8 N/m}  # stiff platens
      path: {type: triaxial, stress: 5 MPa, stress_rate: 1000 MPa/s, strain_rate: 0.4 /s,
             until_strain: 0.015}
      stages: {every_strain: 0.001}
      numerics: {local_damping: 0.7, density_scaling: true, scaled_timestep: 1 us,
                 moduli_strain_window: 0.0005}
      strain_slice: {nx: 0}
    rate_factor: 0.5
    checks:
      - id: numerics.rate-peak
        category: software
        quantity: peak_change
        at_most: 0.02
        detail: >-
          Quasi-static loading (docs/theory.md §6.5): the 5 MPa triaxial test at the suite's 0.4 /s
          and at 0.2 /s (density scaling to a 1 us step) reach peak axial stresses within 2 % of
          each other.
      - id: numerics.rate-e50
        category: software
        quantity: e50_change
        at_most: 0.03
        detail: E_50 of the two runs within 3 % of each other.
      - id: numerics.rate-stress-at-strain
        category: software
        quantity: stress_at_strain_change
        at_most: 0.02
        detail: >-
          At every stage strain of the deviatoric loading up to its first softening (the last
          stage before the stress first drops, in either run) the two runs' axial stresses
          differ by at most 2 % of the peak (the slower run's record interpolated in ε_z). From
          the first drop on the stress follows the timing of discrete crack avalanches, on a
          small specimen often before the largest stress (quick.yaml's 200 elements, seeds 2 and
          3: 3.7 % and 3.5 % up to the peak, after drops of 10 % and 2 %): reported beside it (numerics.rate-stress-to-peak and
          stress_at_strain_change_post_peak in case.json), not mixed into it.
      - id: numerics.rate-stress-to-peak
        category: diagnostic
        quantity: stress_at_strain_change_to_peak
        at_most: 0.02
        detail: >-
          The same difference up to the peak, crack avalanches before it included.
      - id: numerics.inertial-number
        category: software
        quantity: inertial_number
        at_most: 1e-3
        detail: >-
          The inertial number I = ε̇ d̄ sqrt(ρ/σ_m) of the deviatoric loading at 0.4 /s, with the
          scaled density the dynamics see, is below the DEM practice's 1e-3 for quasi-static flow.
  - name: probe-invariance
    kind: probe-invariance
    case:
      name: probe-invariance
      specimen:
        count: 4509
        radius_min: 0.40 mm
        radius_max: 0.60 mm
        porosity: 0.39
        aspect: 2
        density: 3310 kg/m3
        seed: 1
      law: {name: li-fjaer}
      wall_law: {name: linear, normal_stiffness: 1e8 N/m}  # stiff platens
      path: {type: triaxial, stress: 5 MPa, stress_rate: 1000 MPa/s, strain_rate: 0.4 /s,
             until_strain: 0.004}
      stages: {every_strain: 0.001}
      numerics: {local_damping: 0.7, density_scaling: true, scaled_timestep: 1 us}
      probes: {every: 1, axes: z}
    checks:
      - id: numerics.probes-leave-path-unchanged
        category: software
        quantity: final_hash_mismatch
        equals: 0
        absolute: 0
        detail: >-
          Probes are non-destructive (lab/probe.hpp): the 5 MPa triaxial path with P and S probes
          and the relaxed elastic tangent (lab/elastic_stiffness.hpp) at every stage ends on
          bitwise the same engine state (State hash) as without them.
      - id: numerics.probes-leave-stages-unchanged
        category: software
        quantity: stage_stress_mismatches
        equals: 0
        absolute: 0
        detail: Every stage's plate stresses and strains are bitwise those of the run without probes.
      - id: numerics.probes-leave-record-unchanged
        category: software
        quantity: record_mismatches
        equals: 0
        absolute: 0
        detail: So is every sample of the stress-strain record the static moduli are fitted on.
      - id: numerics.probes-fired
        category: software
        quantity: pulses_arrived
        at_least: 3
        detail: >-
          The comparison covers real probes: pulses were fired and reached the receiver (at least
          the P and both S pulses of one stage).
      - id: numerics.tangents-measured
        category: software
        quantity: tangents
        at_least: 1
        detail: >-
          The comparison covers the relaxed elastic tangent too: it was measured at a probed
          stage at least (every probed stage whose interior holds enough elements).
      - id: numerics.probes-and-tangents-restore
        category: software
        quantity: restore_mismatches
        equals: 0
        absolute: 0
        detail: >-
          Every probe and every tangent hands the simulation back with the State hash it found
          (the promise of lab::probe and lab::elastic_stiffness, checked where it is made).
  - name: energy-balance-hertz-mindlin
    kind: energy-balance
    case:
      name: energy-balance-hertz-mindlin
      specimen:
        count: 4509
        radius_min: 0.40 mm
        radius_max: 0.60 mm
        porosity: 0.39
        aspect: 2
        density: 3310 kg/m3
        seed: 1
        bonds: false
      law: {name: hertz-mindlin, youngs_modulus: 90.2 GPa, poisson_ratio: 0.1,
            friction_coefficient: 0.3, restitution: 0.5}
      # Hertz–Mindlin plates here, not the stiff linear platens: with them this unbonded pack's
      # balance does not close (error 470, 1840, 5.5e4 of the boundary work at stages 7–9) and the
      # run then stalls at stage 9. Not the density scaling's mass changes: with their kinetic
      # energy booked (mass_scaling_J) the figures are the same, and that term is 4e-6 J here.
      # An open finding about stiff plates on a loose unbonded pack; this case checks the pack's
      # bookkeeping.
      wall_law: {name: hertz-mindlin}
      path: {type: triaxial, stress: 5 MPa, stress_rate: 1000 MPa/s, strain_rate: 0.4 /s,
             until_strain: 0.01}
      stages: {every_strain: 0.001}
      numerics: {local_damping: 0.7, density_scaling: true, scaled_timestep: 1 us}
    checks:
      - id: numerics.energy-balance
        category: software
        quantity: energy_balance_error
        at_most: 0.01
        detail: >-
          The paper's specimen as an unbonded Hertz-Mindlin pack (friction 0.3, restitution 0.5),
          hydrostatic to 5 MPa and triaxial to 1 % axial strain: the work of the walls equals
          Δ(kinetic + elastic) + local damping + Coulomb slip + dashpot losses, each accumulated
          by the engine, within 1 % of the work.
      - id: numerics.energy-balance-stages
        category: software
        quantity: energy_balance_error_max
        at_most: 0.01
        detail: The same at every stage once the walls have done 10 % of the final work.
      - id: numerics.energy-balance-covers-slip
        category: software
        quantity: friction_fraction
        at_least: 0.01
        detail: Coulomb slip takes a part of the work, so the balance covers the friction term.
  - name: energy-balance-li-fjaer
    kind: energy-balance
    case:
      name: energy-balance-li-fjaer
      specimen:
        count: 4509
        radius_min: 0.40 mm
        radius_max: 0.60 mm
        porosity: 0.39
        aspect: 2
        density: 3310 kg/m3
        seed: 1
      law: {name: li-fjaer}
      wall_law: {name: linear, normal_stiffness: 1e8 N/m}  # stiff platens
      path: {type: triaxial, stress: 5 MPa, stress_rate: 1000 MPa/s, strain_rate: 0.4 /s,
             until_strain: 0.01}
      stages: {every_strain: 0.001}
      numerics: {local_damping: 0.7, density_scaling: true, scaled_timestep: 1 us}
    checks:
      - id: numerics.energy-balance-li-fjaer
        category: software
        quantity: energy_balance_error
        at_most: 0.01
        detail: >-
          The paper's specimen with the paper's law, hydrostatic to 5 MPa and triaxial to
          1 % axial strain: the work of the walls equals Δ(kinetic + stored) + local
          damping + Coulomb slip + plastic work (eqs 3, 7, 8a) + the energy released by bond
          failures (eq 9), each accumulated by the engine (dem/laws/li_fjaer_law.hpp), within 1 % of
          the work.
      - id: numerics.energy-balance-li-fjaer-stages
        category: software
        quantity: energy_balance_error_max
        at_most: 0.01
        detail: The same at every stage once the walls have done 10 % of the final work.
      - id: numerics.energy-balance-li-fjaer-covers-plasticity
        category: software
        quantity: plastic_fraction
        at_least: 0.01
        detail: Plastic work takes a part of the boundary work, so the balance covers it.
      - id: numerics.energy-balance-li-fjaer-covers-cracks
        category: software
        quantity: cracks
        at_least: 1
        detail: Bonds break on the way, so the balance covers the bond-failure term.
# Checks across cases (verification/cross_case_checks.hpp: measures, how each is taken).
comparisons:
  - id: hydrostatic.fjaer-model-fits
    category: paper
    paragraph: "[80]"
    measure: fjaer_hydrostatic_fit
    cases: hydrostatic-15MPa
    at_most: 0.05
    detail: >-
      Cross-check 5: Fjær's model (docs/theory.md §4) with this test's dynamic moduli and 1/P_0, P_1
      fitted on its volumetric strain against σ_m (the model is isotropic, as the interior strain
      nearly is) reproduces the DEM's compaction: RMS of the volumetric-strain misfit over the largest
      volumetric strain, at most 5 %.
  - id: triaxial.crack-onset-later-with-confinement
    category: paper
    paragraph: "[74]"
    measure: ratio
    quantity: crack_onset_axial_strain_total
    cases: triaxial-2MPa, triaxial-15MPa
    at_least: 1
    detail: >-
      Paper ¶74: the onset of microcracking (the strain where the bonds broken in the deviatoric
      loading pass 1 % of the bonds) comes later at 15 MPa than at 2 MPa confinement (0.7 % vs
      0.5 % in the paper): onset at 15 MPa over onset at 2 MPa. The axis is the axial strain from
      the start of the simulation, the hydrostatic approach included, because the paper's
      figures and text count so: ¶71 and ¶72 describe the curves of Figs 12-13 "at the beginning
      of the simulation", not of the deviatoric loading, and the strains of eq 16 and of the
      model's walls are taken from the specimen as generated. (Counted from the start of the
      deviatoric loading the onset is crack_onset_axial_strain in case.json.)
  - id: triaxial.nu-rises-less-at-high-confinement
    category: paper
    paragraph: "[74]"
    measure: ratio
    quantity: nu_static_rise
    cases: triaxial-2MPa, triaxial-15MPa
    at_most: 1
    detail: >-
      Paper ¶74: at 15 MPa the lateral expansion is suppressed and ν_static does not increase so
      much as at 2 MPa: the rise of ν_static over the deviatoric loading up to the peak (its
      largest value minus its first) at 15 MPa over that at 2 MPa, at most 1. (This replaces a
      check that ν_static exceed ν_dynamic 1.5-fold at 15 MPa too, which ¶74 contradicts.)
  - id: triaxial.peak-rises-with-confinement
    category: paper
    paragraph: "[57]"
    measure: rising
    quantity: peak_axial_stress_MPa
    cases: triaxial-2MPa, triaxial-5MPa, triaxial-15MPa
    at_least: 0
    detail: >-
      Paper Fig 8 (docs/theory.md §5.2): the peak axial stress rises with the confining stress (smallest rise
      between successive confinements, MPa).
  - id: triaxial.e50-rises-with-confinement
    category: paper
    paragraph: "[57]"
    measure: rising
    quantity: E50_GPa
    cases: triaxial-2MPa, triaxial-5MPa, triaxial-15MPa
    at_least: 0
    detail: >-
      Paper Fig 9 (docs/theory.md §5.2): E_50 (tangent Young's modulus at 50 % of the peak differential stress)
      rises with the confining stress, in the model as in the lab (smallest rise, GPa).
  - id: triaxial.nu50-falls-with-confinement
    category: paper
    paragraph: "[57]"
    measure: falling
    quantity: nu50
    cases: triaxial-2MPa, triaxial-5MPa, triaxial-15MPa
    at_least: 0
    detail: >-
      Paper Fig 9 (docs/theory.md §5.2): ν_50 falls with the confining stress, in the model as in the lab
      (smallest fall between successive confinements).
  - id: uniaxial.vs-higher-for-higher-initial-stress
    category: paper
    paragraph: "[78]"
    measure: ratio_at_equal
    column: Vs_m_s
    at_equal: sigma_z_MPa
    cases: uniaxial-5MPa, uniaxial-10MPa
    at_least: 1
    detail: >-
      Paper ¶78, Fig 18: at the same axial stress the compaction from 10 MPa has the higher
      S-wave velocity (mean Vs(10 MPa start) / Vs(5 MPa start) over the compaction stages at a
      common σ_z, the 5 MPa case interpolated in σ_z).
  - id: uniaxial.paths-parallel-at-low-stress
    category: paper
    paragraph: "[77]"
    measure: ratio
    quantity: sigma_h_slope_early
    cases: uniaxial-5MPa, uniaxial-10MPa
    equals: 1
    relative: 0.1
    detail: >-
      Paper ¶77, Fig 17: the σ_h-σ_z paths of the two compactions are almost parallel at lower
      stresses: the slope dσ_h/dσ_z over the first half of the compaction from 10 MPa over that
      from 5 MPa, within 10 % of 1 (the bend-over check calls a 10 % change of slope a visible
      bend; parallel is its converse).
  - id: uniaxial.vp-less-sensitive-than-vs
    category: paper
    paragraph: "[78]"
    measure: ratio_at_equal
    column: Vp_m_s
    relative_to: Vs_m_s
    at_equal: sigma_z_MPa
    cases: uniaxial-5MPa, uniaxial-10MPa
    at_most: 1
    detail: >-
      Paper ¶78, Fig 18: at the same axial stress the higher initial stress raises Vs, while the
      effect is less significant for Vp: how much the 10 MPa start changes Vp (|mean ratio at
      equal σ_z minus 1|, either sign) over how much it changes Vs, at most 1.
  - id: calibration.mohr-coulomb-friction-angle
    category: calibration
    measure: mohr_coulomb_friction_angle_deg
    cases: triaxial-2MPa, triaxial-5MPa, triaxial-15MPa
    equals: 32.5
    absolute: 2.5
    detail: >-
      Cross-check 9: friction angle of the least-squares Mohr-Coulomb line σ_1 = UCS + N_φ σ_3
      through the three peaks, against the 30-35° of the Castlegate target bands (docs/theory.md
      §5.2), degrees.
  - id: calibration.mohr-coulomb-cohesion
    category: calibration
    measure: mohr_coulomb_cohesion_MPa
    cases: triaxial-2MPa, triaxial-5MPa, triaxial-15MPa
    equals: 4.5
    absolute: 0.7
    detail: >-
      Cross-check 9: cohesion c = UCS/(2 sqrt(N_φ)) of the same fit, against the Castlegate
      estimate (UCS 16.5 ± 1.5 MPa with φ 30-35°: c 3.9-5.2 MPa; docs/theory.md §5.2), MPa.
  - id: fjaer.predicts-triaxial-5MPa
    category: diagnostic
    measure: fjaer_prediction_error
    cases: hydrostatic-15MPa, triaxial-2MPa, triaxial-5MPa
    at_most: 0.25
    detail: >-
      Cross-check 8: Fjær's model (docs/theory.md §4) with the hydrostatic test's dynamic moduli and
      1/P_0, P_1, D fitted (β_d = 1.5) on the hydrostatic test's strains and the 2 MPa triaxial
      σ_z-ε_z curve to its peak predicts the 5 MPa triaxial E_static curve up to the peak:
      RMS(E_model − E_DEM) over the DEM's largest E_static, at most 25 %. A diagnostic: the
      paper never uses Fjær's model as a predictor, and here it runs on the hydrostatic test's
      E_d(σ_m), not the predicted test's own.
  - id: fjaer.predicts-triaxial-5MPa-own-moduli
    category: diagnostic
    measure: fjaer_prediction_error_own_moduli
    cases: hydrostatic-15MPa, triaxial-2MPa, triaxial-5MPa
    at_most: 0.25
    detail: >-
      The same calibration, the prediction fed the 5 MPa test's own dynamic moduli E_d(σ_z),
      ν_d(σ_z) from its probed stages up to the peak (what a laboratory measuring velocities
      during the test would use).
