# Velocity–stress scaling (cross-check 3) and EMT magnitude (cross-check 4).
# Lattice half: FCC lattices of Hertz–Mindlin and power-2 contacts, whose exponents are exact.
# Random-pack half: unbonded packs of the same two laws (1500 elements, genesis-v2, one specimen
# shared by both) probed at 1, 2, 5, 10, 20, 30 MPa; their exponents against the EMT exponents
# of the same stages with the DEM's own coordination number Z(σ) and porosity φ(σ) (of the
# interior, two diameters from every wall: stages.csv coordination_interior, porosity_interior),
# beside the fixed-Z EMT (exactly 1/6, 1/4) and the lab value 1/4; the wave moduli against the
# affine estimate of each stage's own contact list and against the relaxed tangent.
#
# Probe frequencies. The packs are slow (Vp ≈ 1 km/s at 1 MPa for the Hertz quartz pack, 1.6
# km/s for power-2) and the path between the transducers is only ~9 mm (9 diameters). The
# frequencies put the P wavelength between ~3.5 and ~6 diameters on the Hertz pack (300 kHz)
# and the power-2 pack (500 kHz): shorter and the pulse is in the scattering regime; longer and
# the path is under 1.5 wavelengths. On the Hertz pack the picked Vp at 2 MPa was 1066, 1151 and
# 1192 m/s at 150, 300 and 600 kHz (the exponent 0.150, 0.156, 0.168): the picks depend on the
# frequency, so these packs are not in the long-wave regime that EMT and the affine (Voigt) bound
# describe.
#
# What the comparisons read (issue 19 item 5; the reasons hold before any number):
#  * The EMT exponents are compared with the relaxed elastic tangent of each stage (stages.csv
#    M_elastic, K_elastic, G_elastic: the static, plasticity-frozen 6×6 stiffness of the
#    interior; Vp_el = sqrt(M_el/ρ) with M_el = C33 along the probe axis, Vs_el = sqrt(G_el/ρ),
#    ρ = (1 − φ_interior) ρ_s). EMT is a static long-wave theory, and the relaxed tangent is the
#    DEM's static long-wave limit; the waves are not. At a fixed probe frequency f/f_c falls as
#    V rises (f/f_c ∝ σ^{−n}: here from ~0.7 to ~0.35 over 1–30 MPa), so a wave exponent carries
#    the slope of the dispersion over that range: on a lattice alone V_ph/V_L = x/asin x and
#    V_g/V_L = sqrt(1 − x²) add +0.024 (phase) to +0.08 (group) to n between x = 0.7 and 0.35,
#    and in a random pack the non-affine relaxation, which a wave of a few grains cannot fully
#    follow, adds a frequency dependence of the opposite sign. Either is as large as the 0.02
#    tolerance, so a fixed-frequency wave exponent cannot test EMT to 0.02; the wave exponents
#    are reported beside the relaxed ones in every note. K_dyn = ρ(Vp² − 4/3 Vs²) is worse: the
#    difference of two wave moduli in different regimes, its error amplified by M/K ≈ 1.7–2.
#    The tolerances are the ones set before the runs, not widened: |n − n_EMT,Z(σ)| ≤ 0.02 for
#    Vp (≈ 10 % of the exponent: the non-affine softening of G, relaxing as Z grows, reaches Vp
#    through 4G/3), 0.04 for K (twice); Vs not below EMT-with-Z by more than 0.02.
#  * The wave moduli M_wave = ρVp², G_wave = ρVs² (ρ of the interior: the region whose affine
#    sums and relaxed tangent they are compared with; the transducer path lies inside it along
#    the axis and the slabs stop one diameter from the lateral walls, where most of the box's
#    excess porosity is) are bounded, at every stage with an admissible pick:
#      above by the affine (Voigt) estimate M_affine = K_affine + 4/3 G_affine, G_affine: the
#      affine field is the stiffest the contacts allow, and a wave can only relax from it; at
#      the probes' f/f_c ≈ 0.35–0.75 the discreteness lowers, not raises, the wave moduli (the
#      lattice's phase velocity at f/f_c = 0.6 is 7 % below the long-wave one, its group
#      velocity 20 %, and the first-peak pick lies between: lattice-waves.probe-regime). No
#      allowance above 1: a pick above the bound is a finding about the pick or the regime;
#      `_front_max` gives the ratio with the path from the transmitter's front face.
#      below by the relaxed tangent dispersed as on a lattice: ρV² ≥ (1 − (f/f_c)²) × M_el (or
#      G_el), the group-velocity floor at the stage's own f/f_c; the relaxed modulus is the
#      long-wave one and a pulse centred at f travels no slower than the group velocity of f.
#      For S the floor also carries the guide. The lateral plates hold the displacement normal
#      to them, and an S wave along z polarized along x moves the grains normal to the x plates:
#      the specimen is a wave guide of width W (the wall spacing along the polarization, stages
#      .csv probe_box_x_m, probe_box_y_m), whose lowest mode has k² = (ω/V)² − (π/W)² and group
#      velocity V sqrt(1 − (V/2fW)²). A P wave along z moves the grains along the frictionless
#      plates and feels no guide. This term was missing when the check was first written and
#      it failed (ρVs²/floor 0.966 Hertz, 0.994 power-2, both at 30 MPa, the stage of the widest
#      V/2fW); the control that identified it: the Hertz pack probed at 100 instead of 200 kHz
#      gave ρVs²/G_el 0.57–0.69 instead of 0.75–0.81 — slower at the lower frequency, against
#      the lattice dispersion (which would bring it towards 1) and as the guide predicts (its
#      factor 0.61–0.89 at 100 kHz, 0.90–0.97 at 200 kHz); friction 10 instead of 0.3 (no
#      Coulomb slip in the wave) left the ratio at 0.75–0.79, so slip is not the cause. What is
#      left, ρVs²/(guide × G_el) ≈ 0.81–0.86 at 200 kHz, is within the lattice floor at every
#      stage; the floor's ≥ 1 is unchanged.
#    This replaces |K_dyn/K_affine − 1| ≤ 0.3: the affine estimate is a one-sided bound, and
#    K_dyn mixes the two regimes above.
suite: scaling
measured: {wall_time: 20 s, threads: 2, cpu: "AMD EPYC", commit: "db4afc6551f3", date: "2026-12-25"}
description: >-
  FCC lattices of Hertz–Mindlin (E = 70 GPa, ν = 0.2) and power-2 (the Li–Fjær unbonded state
  with p_a = p_b = 0) contacts at hydrostatic stresses from 1 to 30 MPa: long-wave [100] Vp, Vs
  from the engine's tangent C11, C44 and K_dyn from its hydrostatic tangent; fitted log–log
  exponents against exactly 1/6 (Hertz) and 1/4 (power-2). Unbonded random packs of the same
  two laws (quartz grains, G_s = 41 GPa, ν_s = 0.1, friction 0.3) probed at six hydrostatic
  stages from 1 to 30 MPa: fitted Vp, Vs and K_dyn exponents against effective-medium theory
  with the DEM's own Z(σ) and φ(σ), and K_dyn, G_dyn against the affine (Voigt) estimate of
  the pack's own contact list.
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
        category: software
        quantity: exponent_error
        at_most: 0.005
        detail: >-
          |fitted d ln Vp / d ln σ − 1/6| on the Hertz lattice; what is left is the finite-strain
          (density and geometry) change, O(ε) with ε ≤ 0.6 % at 30 MPa.
      - id: scaling.fcc-hertz.vs-exponent
        category: software
        quantity: vs_exponent_error
        at_most: 0.005
        detail: The same for Vs (Mindlin no-slip k_t ∝ a, like k_n).
      - id: scaling.fcc-hertz.k-exponent
        category: software
        quantity: k_exponent_error
        at_most: 0.01
        detail: K_dyn ∝ σ^{1/3} (twice the velocity exponent, so twice its tolerance).
      - id: scaling.fcc-hertz.velocities
        category: software
        quantity: max_velocity_relative_error
        at_most: 0.005
        detail: >-
          Vp, Vs from the engine's tangent against docs/theory.md §7.4 (f) with the tangent k_n, k_t
          at the overlap; the formula drops the initial-force term F/(k d), 0.2 % at 30 MPa.
      - id: scaling.fcc-hertz.k-dynamic
        category: software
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
        category: software
        quantity: exponent_error
        at_most: 0.005
        detail: >-
          |fitted d ln Vp / d ln σ − 1/4| on the power-2 lattice (the paper's default k_c).
      - id: scaling.fcc-power-2.vs-exponent
        category: software
        quantity: vs_exponent_error
        at_most: 0.005
        detail: The same for Vs (k_s = k_c δ / b_ub ∝ δ, like k_n).
      - id: scaling.fcc-power-2.k-exponent
        category: software
        quantity: k_exponent_error
        at_most: 0.01
        detail: K_dyn ∝ σ^{1/2}.
      - id: scaling.fcc-power-2.velocities
        category: software
        quantity: max_velocity_relative_error
        at_most: 0.005
        detail: Vp, Vs from the engine's tangent against docs/theory.md §7.4 (f) at the overlap.
      - id: scaling.fcc-power-2.k-dynamic
        category: software
        quantity: max_k_dynamic_relative_error
        at_most: 1e-5
        detail: K_dyn against the exact hydrostatic tangent (2√2/3)(k_n d0/d² + 2F d0/d³).
  - name: pack-hertz-mindlin
    kind: pack-scaling
    case:
      name: pack-hertz-mindlin
      specimen: &pack-specimen
        count: 1500
        radius_min: 0.40 mm
        radius_max: 0.60 mm
        porosity: 0.40
        aspect: 2
        density: 2650 kg/m3
        seed: 1
        bonds: false
      law: {name: hertz-mindlin, youngs_modulus: 90.2 GPa, poisson_ratio: 0.1,
            friction_coefficient: 0.3}
      wall_law: {name: linear, normal_stiffness: 1e8 N/m}  # stiff platens
      path:
        type: general
        segments:
          - {name: 1MPa, x: &s1 {stress: 1 MPa, stress_rate: 1000 MPa/s}, y: *s1, z: *s1}
          - {name: 2MPa, x: &s2 {stress: 2 MPa, stress_rate: 1000 MPa/s}, y: *s2, z: *s2}
          - {name: 5MPa, x: &s5 {stress: 5 MPa, stress_rate: 1000 MPa/s}, y: *s5, z: *s5}
          - {name: 10MPa, x: &s10 {stress: 10 MPa, stress_rate: 1000 MPa/s}, y: *s10, z: *s10}
          - {name: 20MPa, x: &s20 {stress: 20 MPa, stress_rate: 1000 MPa/s}, y: *s20, z: *s20}
          - {name: 30MPa, x: &s30 {stress: 30 MPa, stress_rate: 1000 MPa/s}, y: *s30, z: *s30}
      stages: {every_stress: 1000 MPa}
      numerics: {local_damping: 0.7, density_scaling: true, scaled_timestep: 1 us}
      strain_slice: {nx: 0}
      probes: {every: 1, axes: z, shear_waves: true, p_frequency: 300 kHz, s_frequency: 200 kHz}
    checks:
      - id: scaling.pack-hertz.all-stages-probed
        category: software
        quantity: stages_probed
        equals: 6
        absolute: 0
        detail: Every stage (1, 2, 5, 10, 20, 30 MPa) gave an admissible Vp and Vs pick.
      - id: scaling.pack-hertz.coordination-rises
        category: software
        quantity: coordination_exponent
        at_least: 0
        detail: >-
          The premise of the comparison: the pack's coordination number Z = 2 × pair contacts / N
          rises with stress (new contacts form as the overlaps grow).
      - id: scaling.pack-hertz.vp-above-fixed-z
        category: software
        quantity: vp_elastic_exponent_above_fixed_z
        at_least: 0
        detail: >-
          The known random-pack result, a long-wave one: the DEM's Vp exponent (of the relaxed
          tangent, sqrt(M_el/ρ)) exceeds the fixed-Z EMT one (1/6), because Z rises with stress.
      - id: scaling.pack-hertz.vp-exponent-vs-emt
        category: software
        quantity: vp_elastic_exponent_emt_error
        at_most: 0.02
        detail: >-
          Cross-check 3: |DEM Vp exponent − the Hertz–Mindlin (no slip) EMT exponent with the
          DEM's own Z(σ) and φ(σ)| over the stages, the DEM's from its relaxed tangent (the
          long-wave limit EMT describes; the waves' exponent is in the note). 0.02 (~10 % of the exponent) is what
          the Z(σ) correction is expected to leave: the non-affine softening of G, which relaxes
          as Z grows, raises the DEM's exponent further, and through 4G/3 in M it reaches Vp.
      - id: scaling.pack-hertz.vp-emt-tracks-better
        category: software
        quantity: vp_elastic_exponent_emt_gain
        at_least: 0
        detail: >-
          The EMT with the DEM's Z(σ) is nearer the DEM's (relaxed) Vp exponent than the fixed-Z
          EMT (|n_DEM − n_fixed| − |n_DEM − n_Z(σ)| ≥ 0).
      - id: scaling.pack-hertz.k-exponent-vs-emt
        category: software
        quantity: k_elastic_exponent_emt_error
        at_most: 0.04
        detail: >-
          |DEM K exponent − EMT-with-Z(σ) K exponent| (twice the velocity tolerance), the DEM's
          from the relaxed tangent's K_elastic (isotropic strain) rather than K_dyn = ρ(Vp² −
          4/3 Vs²), which subtracts two wave moduli of different regimes: the bulk modulus
          carries no non-affine softening in EMT terms, so Z(σ) should account for it.
      - id: scaling.pack-hertz.vs-exponent-not-below-emt
        category: software
        quantity: vs_elastic_exponent_minus_emt
        at_least: -0.02
        detail: >-
          The DEM's (relaxed, sqrt(G_el/ρ)) Vs exponent is not below the EMT-with-Z(σ) one by
          more than 0.02: the non-affine softening of G lessens as the pack stiffens, so if
          anything the DEM's Vs exponent is the higher.
      - id: scaling.pack-hertz.p-modulus-below-affine
        category: software
        quantity: p_modulus_over_affine_max
        at_most: 1
        detail: >-
          Cross-check 4: ρVp² ≤ M_affine = K_affine + 4/3 G_affine of the stage's own contact
          list (verification/affine_contacts.hpp) at every stage with an admissible P pick, ρ of
          the interior; the largest ratio. The affine (Voigt) field is the stiffest the contacts
          allow and dispersion at the probes' f/f_c lowers the wave modulus further (header).
      - id: scaling.pack-hertz.s-modulus-below-affine
        category: software
        quantity: s_modulus_over_affine_max
        at_most: 1
        detail: >-
          Cross-check 4: ρVs² ≤ G_affine = (1/15V) Σ_c |l_c|² (k_n + 1.5 k_t) at every stage
          with an admissible S pick (the known non-affine softening of G); the largest ratio.
      - id: scaling.pack-hertz.p-modulus-above-dispersed-relaxed
        category: software
        quantity: p_modulus_over_dispersed_elastic_min
        at_least: 1
        detail: >-
          ρVp² ≥ (1 − (f/f_c)²) M_el at every stage with a P pick: the relaxed tangent is the
          long-wave P modulus and a pulse centred at f travels no slower than the lattice's
          group velocity of f (the floor of the band whose ceiling is the affine bound above).
      - id: scaling.pack-hertz.s-modulus-above-dispersed-relaxed
        category: software
        quantity: s_modulus_over_dispersed_elastic_min
        at_least: 1
        detail: >-
          ρVs² ≥ (1 − (f/f_c)²) (1 − (V_el/2fW)²) G_el at every stage with an S pick: as for P,
          times the guide's factor (header: the plates hold the polarization at the walls).
      - id: scaling.pack-hertz.g-affine-above-dynamic
        category: software
        quantity: g_affine_over_dynamic_min
        at_least: 1
        detail: >-
          Cross-check 4: G_affine = (1/15V) Σ_c |l_c|² (k_n + 1.5 k_t) is above G_dyn = ρ Vs² at
          every stage (the known non-affine softening); the smallest ratio (ρ of the wall box, as
          stages.csv's G_dynamic; s-modulus-below-affine is the same with the interior's).
  - name: pack-power-2
    kind: pack-scaling
    case:
      name: pack-power-2
      specimen: *pack-specimen
      law: {name: li-fjaer, p_a: 0, p_b: 0}
      wall_law: {name: linear, normal_stiffness: 1e8 N/m}  # stiff platens
      path:
        type: general
        segments:
          - {name: 1MPa, x: &s1 {stress: 1 MPa, stress_rate: 1000 MPa/s}, y: *s1, z: *s1}
          - {name: 2MPa, x: &s2 {stress: 2 MPa, stress_rate: 1000 MPa/s}, y: *s2, z: *s2}
          - {name: 5MPa, x: &s5 {stress: 5 MPa, stress_rate: 1000 MPa/s}, y: *s5, z: *s5}
          - {name: 10MPa, x: &s10 {stress: 10 MPa, stress_rate: 1000 MPa/s}, y: *s10, z: *s10}
          - {name: 20MPa, x: &s20 {stress: 20 MPa, stress_rate: 1000 MPa/s}, y: *s20, z: *s20}
          - {name: 30MPa, x: &s30 {stress: 30 MPa, stress_rate: 1000 MPa/s}, y: *s30, z: *s30}
      stages: {every_stress: 1000 MPa}
      numerics: {local_damping: 0.7, density_scaling: true, scaled_timestep: 1 us}
      strain_slice: {nx: 0}
      # S at 200 kHz, as on the Hertz pack: the relaxed tangent's Vs/Vp = sqrt(G_el/M_el) is ≈ 0.5
      # here (power-2 k_t/k_n = 0.1 and a strong non-affine softening of G), Vs_el ≈ 630 m/s at
      # 1 MPa. 333 kHz (2/3 of P, as on the Hertz pack) put the S pulse at f/f_c ≈ 1 at 1–2 MPa,
      # above the cut-off, and 250 kHz at f/f_c ≈ 0.88 at 1 MPa, where the six pickers spread
      # from 619 to 1766 m/s and no S pick was admissible; 200 kHz keeps f/f_c ≤ 0.75 at 1 MPa.
      probes: {every: 1, axes: z, shear_waves: true, p_frequency: 500 kHz, s_frequency: 200 kHz}
    checks:
      - id: scaling.pack-power-2.all-stages-probed
        category: software
        quantity: stages_probed
        equals: 6
        absolute: 0
        detail: Every stage (1, 2, 5, 10, 20, 30 MPa) gave an admissible Vp and Vs pick.
      - id: scaling.pack-power-2.coordination-rises
        category: software
        quantity: coordination_exponent
        at_least: 0
        detail: >-
          The premise of the comparison: the pack's coordination number Z = 2 × pair contacts / N
          rises with stress (new contacts form as the overlaps grow).
      - id: scaling.pack-power-2.vp-above-fixed-z
        category: software
        quantity: vp_elastic_exponent_above_fixed_z
        at_least: 0
        detail: >-
          The known random-pack result, a long-wave one: the DEM's Vp exponent (of the relaxed
          tangent, sqrt(M_el/ρ)) exceeds the fixed-Z EMT one (1/4), because Z rises with stress.
      - id: scaling.pack-power-2.vp-exponent-vs-emt
        category: software
        quantity: vp_elastic_exponent_emt_error
        at_most: 0.02
        detail: >-
          Cross-check 3: |DEM Vp exponent − the power-2 EMT exponent with the DEM's own Z(σ) and
          φ(σ)| over the stages, the DEM's from its relaxed tangent (the long-wave limit EMT
          describes; the waves' exponent is in the note). 0.02 (~10 % of the exponent) is what
          the Z(σ) correction is expected to leave: the non-affine softening of G, which relaxes
          as Z grows, raises the DEM's exponent further, and through 4G/3 in M it reaches Vp.
      - id: scaling.pack-power-2.vp-emt-tracks-better
        category: software
        quantity: vp_elastic_exponent_emt_gain
        at_least: 0
        detail: >-
          The EMT with the DEM's Z(σ) is nearer the DEM's (relaxed) Vp exponent than the fixed-Z
          EMT (|n_DEM − n_fixed| − |n_DEM − n_Z(σ)| ≥ 0).
      - id: scaling.pack-power-2.k-exponent-vs-emt
        category: software
        quantity: k_elastic_exponent_emt_error
        at_most: 0.04
        detail: >-
          |DEM K exponent − EMT-with-Z(σ) K exponent| (twice the velocity tolerance), the DEM's
          from the relaxed tangent's K_elastic (isotropic strain) rather than K_dyn = ρ(Vp² −
          4/3 Vs²), which subtracts two wave moduli of different regimes: the bulk modulus
          carries no non-affine softening in EMT terms, so Z(σ) should account for it.
      - id: scaling.pack-power-2.vs-exponent-not-below-emt
        category: software
        quantity: vs_elastic_exponent_minus_emt
        at_least: -0.02
        detail: >-
          The DEM's (relaxed, sqrt(G_el/ρ)) Vs exponent is not below the EMT-with-Z(σ) one by
          more than 0.02: the non-affine softening of G lessens as the pack stiffens, so if
          anything the DEM's Vs exponent is the higher.
      - id: scaling.pack-power-2.p-modulus-below-affine
        category: software
        quantity: p_modulus_over_affine_max
        at_most: 1
        detail: >-
          Cross-check 4: ρVp² ≤ M_affine = K_affine + 4/3 G_affine of the stage's own contact
          list (verification/affine_contacts.hpp) at every stage with an admissible P pick, ρ of
          the interior; the largest ratio. The affine (Voigt) field is the stiffest the contacts
          allow and dispersion at the probes' f/f_c lowers the wave modulus further (header).
      - id: scaling.pack-power-2.s-modulus-below-affine
        category: software
        quantity: s_modulus_over_affine_max
        at_most: 1
        detail: >-
          Cross-check 4: ρVs² ≤ G_affine = (1/15V) Σ_c |l_c|² (k_n + 1.5 k_t) at every stage
          with an admissible S pick (the known non-affine softening of G); the largest ratio.
      - id: scaling.pack-power-2.p-modulus-above-dispersed-relaxed
        category: software
        quantity: p_modulus_over_dispersed_elastic_min
        at_least: 1
        detail: >-
          ρVp² ≥ (1 − (f/f_c)²) M_el at every stage with a P pick: the relaxed tangent is the
          long-wave P modulus and a pulse centred at f travels no slower than the lattice's
          group velocity of f (the floor of the band whose ceiling is the affine bound above).
      - id: scaling.pack-power-2.s-modulus-above-dispersed-relaxed
        category: software
        quantity: s_modulus_over_dispersed_elastic_min
        at_least: 1
        detail: >-
          ρVs² ≥ (1 − (f/f_c)²) (1 − (V_el/2fW)²) G_el at every stage with an S pick: as for P,
          times the guide's factor (header: the plates hold the polarization at the walls).
      - id: scaling.pack-power-2.g-affine-above-dynamic
        category: software
        quantity: g_affine_over_dynamic_min
        at_least: 1
        detail: >-
          Cross-check 4: G_affine = (1/15V) Σ_c |l_c|² (k_n + 1.5 k_t) is above G_dyn = ρ Vs² at
          every stage (the known non-affine softening); the smallest ratio (ρ of the wall box, as
          stages.csv's G_dynamic; s-modulus-below-affine is the same with the interior's).
