# The default of `make verify`: the paper's default specimen (4509 elements) through the
# hydrostatic path to 15 MPa and the triaxial path at 5 MPa past the peak, with the transducers
# at stages (cross-checks 5 and 6), beside the fast exact cases. Static moduli use the interior
# strain gauge (numerics.strain_measure, lab/strain_gauge.hpp); the 200-element numerics cases
# have no interior two diameters from every plate and use the plates' strain.
suite: quick
measured: {wall_time: 136 s, threads: 2, cpu: "AMD EPYC", commit: "db4afc6551f3", date: "2026-12-25"}
description: >-
  Li & Fjær (2012) on the default specimen: hydrostatic loading to 15 MPa with P and S probes
  every 1 MPa (paper §5.1, §6) and the 5 MPa triaxial test to 1.5 % axial strain with probes
  every 0.2 % (§5.2); the checks are the paper's observations. Beside them the fast exact cases: the FCC P shot, FCC hydrostatic compression with the bonded Li–Fjær law, and the single-contact law loops of Fig 6.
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
        detail: Paper §5.1 - no bond breaks in the hydrostatic test to 15 MPa.
      - id: hydrostatic.coordination-rises
        category: paper
        paragraph: "[66]"
        quantity: coordination_change
        at_least: 0
        detail: Paper §5.1 - the coordination number rises slightly under hydrostatic loading.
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
          Vp rises with stress; the fitted exponent of Vp ∝ σ_m^n is reported beside the lab
          value 1/4 and Hertz's 1/6 (cross-check 3).
      - id: hydrostatic.k-gap-grows
        category: paper
        paragraph: "[67]"
        quantity: k_gap_growth
        at_least: 1
        detail: >-
          Paper ¶67: the difference K_dynamic - K_static exists from the start of the loading and
          grows with the volumetric strain: the difference at the last probed stage over that at
          the first.
      - id: hydrostatic.plastic-from-start
        category: paper
        paragraph: "[81]"
        quantity: plastic_at_first_stage
        at_least: 0.01
        detail: >-
          Paper ¶81: plastic deformation at the contacts (ε_c,pz, eq 16) occurs from the start of
          the loading path: its value at the first stage (σ_m = 1 MPa) over its value at 15 MPa
          is at least 1 %, far above round-off and below the 1/15 a uniform rate would give.
      - id: hydrostatic.k-dynamic-vs-affine
        category: software
        quantity: k_dynamic_affine_deviation
        at_most: 0.3
        detail: >-
          Cross-check 4: K_dyn (eq 15) within 30 % of K_affine = (1/9V) Σ_c k_n |l_c|² of the
          stage's own contact list (the law's tangent k_n, bonded contacts with k_b; Walton 1987)
          at every probed stage; the largest |K_dyn/K_affine − 1|.
      - id: hydrostatic.g-affine-above-dynamic
        category: software
        quantity: g_affine_over_dynamic_min
        at_least: 1
        detail: >-
          Cross-check 4: G_affine = (1/15V) Σ_c |l_c|² (k_n + 1.5 k_t) above G_dyn = ρ Vs² at
          every probed stage (the non-affine softening); the smallest ratio.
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
      # The checks read the triaxial loading only; the hydrostatic case probes that part.
      probes: {every: 2, from_segment: 1, axes: z}
    checks:
      - id: triaxial.e-static-vanishes-at-peak
        category: paper
        paragraph: "[71], [82]"
        quantity: e_static_at_peak_over_max
        at_most: 0.2
        detail: >-
          Paper §5.2, Figs 12-15: the static Young's modulus (eq 17) falls towards zero at the
          peak stress (here: at most 20 % of its largest value at the stage nearest the peak).
      - id: triaxial.e-dynamic-stays
        category: paper
        paragraph: "[71], [82]"
        quantity: e_dynamic_at_peak_over_max
        at_least: 0.5
        detail: >-
          Paper §5.2: the dynamic Young's modulus (eq 19) stays at 50 % or more of its maximum
          at the peak - waves see the intact grain contacts, the static test the cracking.
      - id: triaxial.gap-grows
        category: paper
        paragraph: "[71]"
        quantity: e_gap_growth
        at_least: 1
        detail: The E_dynamic - E_static gap at the peak is larger than at the start of loading.
      - id: triaxial.nu-static-exceeds-dynamic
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
      - id: triaxial.cracks
        category: paper
        paragraph: "[73]"
        quantity: cracks_total
        at_least: 1
        detail: Bonds break on the way to and past the peak (eq 9; counts by mode in stages.csv).
# The fast exact cases (as in the lattice and contact-laws suites).
  - name: fcc-p-wave
    kind: lattice-waves
    cells: [55, 2, 2]
    radius: 0.5 mm
    density: 3310 kg/m3
    normal_stiffness: 1e7 N/m
    shear_stiffness: 3e6 N/m
    precompression: 1e-4
    wall_stiffness_factor: 100
    frequency_ratio: 0.1
    transmitter_plane: 40
    receiver_plane: 70
    settle_force_ratio: 1e-5
    checks:
      - id: lattice-waves.vp
        category: software
        quantity: vp_relative_error
        at_most: 0.01
        detail: >-
          First-peak Vp (the reference picker) within 1 % of V_L = a_c sqrt((k_n + k_t)/(2m)) at
          f/f_c = 0.1 over 30 planes (docs/theory.md §7.4 (f), (h)).
      - id: lattice-waves.vp-threshold
        category: software
        quantity: vp_relative_error_threshold
        at_most: 0.01
        detail: The threshold (onset) pick within 1 % of V_L.
      - id: lattice-waves.vp-cross-correlation
        category: software
        quantity: vp_relative_error_cross_correlation
        at_most: 0.01
        detail: The cross-correlation pick within 1 % of V_L.
      - id: lattice-waves.distance
        category: software
        quantity: distance_planes
        equals: 30
        absolute: 1e-6
        detail: The transducers sit on the planes asked for (travel distance 30 plane spacings).
      - id: lattice-waves.no-slip
        category: software
        quantity: slip_work
        at_most: 0
        detail: The pulse is linear and elastic; no contact slips.
  - name: fcc-hydrostatic-bonded
    kind: lattice-hydrostatic
    law: li-fjaer-bonded
    pressure: 15 MPa
    load_steps: 4000
    radius: 0.5 mm
    cells: 3
    checks:
      - id: lattice-hydrostatic.bonded.pressure
        category: software
        quantity: pressure_relative_error
        at_most: 1e-9
        detail: >-
          P = 2√2 F/d² along the exact path δ = (1 − p_b) d0 ε (eqs 6, 7): the constant plastic
          fraction makes the engine's update exact per step.
      - id: lattice-hydrostatic.bonded.k-static
        category: software
        quantity: k_static_relative_error
        at_most: 1e-4
        detail: Secant of the last loading step against the exact loading tangent, (1 − p_b) k_n.
      - id: lattice-hydrostatic.bonded.k-dynamic
        category: software
        quantity: k_dynamic_relative_error
        at_most: 1e-5
        detail: Small elastic unloading step against (2√2/3)(k_n d0/d² + 2F d0/d³).
      - id: lattice-hydrostatic.bonded.k-ratio
        category: software
        quantity: k_ratio_error
        at_most: 1e-3
        detail: K_static/K_dynamic = 1 − p_b up to the initial-force term 2F/(k_n d).
      - id: lattice-hydrostatic.bonded.physics-md
        category: software
        quantity: k_dynamic_physics_md_deviation
        at_most: 0.02
        detail: >-
          docs/theory.md's K_dyn = √2 k_n/(3R) drops the geometric factor (d0/d)²(1 + 2F/(k_n d)): it
          is good to this much at 15 MPa.
      - id: lattice-hydrostatic.bonded.no-failure
        category: software
        quantity: bond_failures
        at_most: 0
        detail: No bond breaks on the way to 15 MPa.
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
# Numerics (cross-check 10): bitwise reproducibility on a small bonded specimen under a load that
# breaks bonds.
  - name: determinism
    kind: determinism
    case:
      name: determinism
      specimen:
        count: 200
        radius_min: 0.40 mm
        radius_max: 0.60 mm
        porosity: 0.45
        aspect: 2
        density: 3310 kg/m3
        seed: 1
        genesis: {unbalanced_force_ratio: 0.02}
      law: {name: li-fjaer}
      wall_law: {name: linear, normal_stiffness: 1e8 N/m}  # stiff platens
      path: {type: hydrostatic, stress: 5 MPa, stress_rate: 1000 MPa/s}
      numerics: {strain_measure: plates, local_damping: 0.7, density_scaling: true,
                 scaled_timestep: 1 us}
    stress: 5 MPa
    strain_rate: 2 /s
    steps: 8000
    threads: 2
    checks:
      - id: numerics.thread-count
        category: software
        quantity: thread_hash_mismatch
        equals: 0
        absolute: 0
        detail: >-
          The full engine state (positions, velocities, contacts and histories, cracks, walls,
          energies) after 8000 steps is bitwise the same on 1 and on 2 threads.
      - id: numerics.snapshot
        category: software
        quantity: snapshot_hash_mismatch
        equals: 0
        absolute: 0
        detail: >-
          A run snapshotted in memory at step 4000 and restored into a fresh simulation ends on
          the state of the uninterrupted run.
      - id: numerics.snapshot-file
        category: software
        quantity: snapshot_file_hash_mismatch
        equals: 0
        absolute: 0
        detail: The same through a snapshot file.
      - id: numerics.determinism-covers-cracks
        category: software
        quantity: cracks
        at_least: 1
        detail: Bonds break during the run, so the comparisons cover the crack log and broken contacts.
# Numerics (cross-check 10): quasi-static loading, non-destructive probes and the energy budget,
# on the determinism case's specimen (one genesis for all of them).
  - name: rate-check
    kind: rate-check
    case:
      name: rate-check
      specimen:
        count: 200
        radius_min: 0.40 mm
        radius_max: 0.60 mm
        porosity: 0.45
        aspect: 2
        density: 3310 kg/m3
        seed: 1
        genesis: {unbalanced_force_ratio: 0.02}
      law: {name: li-fjaer}
      wall_law: {name: linear, normal_stiffness: 1e8 N/m}  # stiff platens
      path: {type: triaxial, stress: 5 MPa, stress_rate: 1000 MPa/s, strain_rate: 0.4 /s,
             until_strain: 0.015}
      stages: {every_strain: 0.001}
      # E_50 is a tangent; on 200 elements its local fit is noise-limited: for the same two runs
      # the E_50 change is 0.4, 5.9, 4.5, 2.0 and 1.0 % with half windows 0.00025, 0.0005,
      # 0.00075, 0.001 and 0.0015 while their stresses at equal strain differ by 0.8 % of the peak.
      # The check keeps the window of every triaxial case (0.0005) and so can fail on that noise;
      # the paper suite's check on the full specimen gives 0.4 %.
      numerics: {strain_measure: plates, local_damping: 0.7, density_scaling: true,
                 scaled_timestep: 1 us, moduli_strain_window: 0.0005}
      strain_slice: {nx: 0}
    rate_factor: 0.5
    checks:
      - id: numerics.rate-peak
        category: software
        quantity: peak_change
        at_most: 0.02
        detail: >-
          Quasi-static loading (docs/theory.md §6.5): the 5 MPa triaxial test at the suite's 0.4 /s
          and at 0.2 /s (density scaling to a 1 us step, as in every triaxial case) reach peak
          axial stresses within 2 % of each other.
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
          the first drop on the stress follows the timing of discrete crack avalanches, on 200
          elements often before the largest stress (seeds 2 and 3: 3.7 % and 3.5 % up to the
          peak, after drops of 10 % and 2 %, against at most 1 % at equal stage strains before
          them): reported beside it (numerics.rate-stress-to-peak and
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
        count: 200
        radius_min: 0.40 mm
        radius_max: 0.60 mm
        porosity: 0.45
        aspect: 2
        density: 3310 kg/m3
        seed: 1
        genesis: {unbalanced_force_ratio: 0.02}
      law: {name: li-fjaer}
      wall_law: {name: linear, normal_stiffness: 1e8 N/m}  # stiff platens
      path: {type: triaxial, stress: 2 MPa, stress_rate: 1000 MPa/s, strain_rate: 0.4 /s,
             until_strain: 0.004}
      stages: {every_strain: 0.001}
      numerics: {strain_measure: plates, local_damping: 0.7, density_scaling: true,
                 scaled_timestep: 1 us}
      # The relaxed tangent too, so the invariance covers it: its clamped layer one mean
      # diameter deep (the default 1.5 leaves ~13 interior elements of 200, under the 20 needed).
      probes: {every: 1, axes: z, elastic_boundary_layer: 1 mm}
    checks:
      - id: numerics.probes-leave-path-unchanged
        category: software
        quantity: final_hash_mismatch
        equals: 0
        absolute: 0
        detail: >-
          Probes are non-destructive (lab/probe.hpp): the 2 MPa triaxial path with P and S probes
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
        count: 200
        radius_min: 0.40 mm
        radius_max: 0.60 mm
        porosity: 0.45
        aspect: 2
        density: 3310 kg/m3
        seed: 1
        genesis: {unbalanced_force_ratio: 0.02}
        bonds: false
      law: {name: hertz-mindlin, youngs_modulus: 90.2 GPa, poisson_ratio: 0.1,
            friction_coefficient: 0.3, restitution: 0.5}
      # Hertz–Mindlin plates here, not the stiff linear platens: on this loose pack
      # (porosity 0.45, 11 floaters) under density scaling the linear platens stall the servo
      # near 1.5 MPa (the bodies along the plates are sized for 1e8 N/m and move slowly); the
      # case checks the energy bookkeeping, which the plates' law does not change.
      wall_law: {name: hertz-mindlin}
      path: {type: triaxial, stress: 2 MPa, stress_rate: 1000 MPa/s, strain_rate: 0.4 /s,
             until_strain: 0.01}
      stages: {every_strain: 0.001}
      numerics: {strain_measure: plates, local_damping: 0.7, density_scaling: true,
                 scaled_timestep: 1 us}
    checks:
      - id: numerics.energy-balance
        category: software
        quantity: energy_balance_error
        at_most: 0.01
        detail: >-
          Unbonded Hertz-Mindlin pack (friction 0.3, restitution 0.5), hydrostatic to 2 MPa and
          triaxial to 1 % axial strain: the work of the walls equals Δ(kinetic + elastic) +
          local damping + Coulomb slip + dashpot losses, each accumulated by the engine, within
          1 % of the work.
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
        count: 200
        radius_min: 0.40 mm
        radius_max: 0.60 mm
        porosity: 0.45
        aspect: 2
        density: 3310 kg/m3
        seed: 1
        genesis: {unbalanced_force_ratio: 0.02}
      law: {name: li-fjaer}
      wall_law: {name: linear, normal_stiffness: 1e8 N/m}  # stiff platens
      path: {type: triaxial, stress: 5 MPa, stress_rate: 1000 MPa/s, strain_rate: 0.4 /s,
             until_strain: 0.012}
      stages: {every_strain: 0.001}
      numerics: {strain_measure: plates, local_damping: 0.7, density_scaling: true,
                 scaled_timestep: 1 us}
    checks:
      - id: numerics.energy-balance-li-fjaer
        category: software
        quantity: energy_balance_error
        at_most: 0.01
        detail: >-
          The 200-element bonded specimen with the paper's law, hydrostatic to 5 MPa and triaxial to
          1.2 % axial strain: the work of the walls equals Δ(kinetic + stored) + local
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
