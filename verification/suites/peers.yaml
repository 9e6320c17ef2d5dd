# Agreement with the field's standard DEM codes (issue 22 item 4): grainwave against LAMMPS
# (Debian `lammps`, 20220106) and LIGGGHTS-PUBLIC 3.8 (Debian `liggghts`) from one start state.
# The suite's own packing (1000 spheres, seed 21, not the bench data), loaded by grainwave to
# 0.8 MPa and settled (unbalanced-force ratio < 1e-4): each code starts there at rest, its plates
# on the box, true masses, no local damping, Δt 0.1 µs, the plates moving at constant speed to
# 0.3 % strain at 2 /s (inertial number ~1e-4: quasi-static). A peer not installed: its cases are
# skipped with a line naming the package (`scripts/setup --peers` installs both).
#
# The differences known before any run (verification/peer_codes.hpp), and the tolerances they
# allow, fixed before the values were seen:
#  * frictionless grains and plates: the normal Hertz law is the same formula in all three; the
#    codes differ in the dashpot (LAMMPS: Tsuji's polynomial in e; the others −2 sqrt(5/6) β
#    sqrt(k m*)), whose force at these rates is ~γ ε̇ d ≈ 0.3 % of a contact force, and in
#    round-off, which a quasi-static packing does not amplify much over 15 000 steps. Plate
#    stresses within 1 %, coordination within 1 %, the stored normal energy (∝ δ^{5/2}, so 5/3 of
#    a force difference) within 2 %.
#  * frictional grains (μ 0.3): LIGGGHTS stores the tangential force and increments it by
#    −k_t Δξ as grainwave does (k_t = 8 G* a, Coulomb scaling of the stored part): 2 % for the
#    stresses and the coordination, 4 % for the energy. LAMMPS's mindlin spring stores the
#    displacement (F_t = −k_t ξ with the current k_t: stiffer as the contacts grow under load)
#    and rotates it differently: 5 % for the stresses, 3 % for the coordination, 8 % for the
#    energy.
#  * the plates: LAMMPS's wall fix uses E* = E/(2(1 − ν)) (20 % stiffer at ν 0.2) and is given
#    E/(1 + ν) to match; LIGGGHTS's plates are STL meshes of the same planes. Frictional plates
#    (μ 0.3) add the tangential conventions above at the plates.
# Energy: the stored normal (Hertz) energy of the end positions, pairs and plates, evaluated for
# every code by the same function; the tangential energy needs each code's history, which the
# peers do not write. Stresses: plate force over the plate area, largest relative difference over
# 30 samples.
suite: peers
measured: {wall_time: 30 s, threads: 2, cpu: "AMD EPYC", commit: "db4afc6551f3", date: "2026-12-25"}
description: >-
  grainwave against LAMMPS and LIGGGHTS on Hertz-Mindlin packings from one start state:
  uniaxial strain with frictionless and frictional plates, an isotropic path; plate stresses,
  coordination and stored elastic energy.
cases:
  - name: uniaxial-frictionless-lammps
    kind: peer-comparison
    peer: lammps
    case:
      specimen: {count: 1000, radius_min: 0.40 mm, radius_max: 0.60 mm, porosity: 0.39, aspect: 1,
                 density: 2650 kg/m3, seed: 21, bonds: false}
      law: {name: hertz-mindlin, youngs_modulus: 10 GPa, poisson_ratio: 0.2, friction_coefficient: 0, restitution: 0.5}
      wall_law: {name: hertz-mindlin, youngs_modulus: 10 GPa, poisson_ratio: 0.2, friction_coefficient: 0, restitution: 0.5}
      path: {type: hydrostatic, stress: 0.8 MPa, stress_rate: 200 MPa/s}
    path: uniaxial-strain
    strain_rate: 2 /s
    until_strain: 0.003
    timestep: 0.1 us
    samples: 30
    checks:
      - id: peers.uniaxial-frictionless-lammps.axial-stress
        category: software
        quantity: stress_difference_axial
        at_most: 0.01
        detail: >-
          Largest |σ_z(lammps) / σ_z(grainwave) − 1| over the path (frictionless grains and plates, z plates in, lateral plates still).
      - id: peers.uniaxial-frictionless-lammps.lateral-stress
        category: software
        quantity: stress_difference_lateral
        at_most: 0.01
        detail: The same for the lateral plates' mean stress.
      - id: peers.uniaxial-frictionless-lammps.coordination
        category: software
        quantity: coordination_difference
        at_most: 0.01
        detail: Pair coordination 2C/N of the end positions, the same evaluation for both codes.
      - id: peers.uniaxial-frictionless-lammps.elastic-energy
        category: software
        quantity: elastic_energy_difference
        at_most: 0.02
        detail: Stored normal (Hertz) energy of the end positions, pairs and plates.
  - name: uniaxial-frictionless-liggghts
    kind: peer-comparison
    peer: liggghts
    case:
      specimen: {count: 1000, radius_min: 0.40 mm, radius_max: 0.60 mm, porosity: 0.39, aspect: 1,
                 density: 2650 kg/m3, seed: 21, bonds: false}
      law: {name: hertz-mindlin, youngs_modulus: 10 GPa, poisson_ratio: 0.2, friction_coefficient: 0, restitution: 0.5}
      wall_law: {name: hertz-mindlin, youngs_modulus: 10 GPa, poisson_ratio: 0.2, friction_coefficient: 0, restitution: 0.5}
      path: {type: hydrostatic, stress: 0.8 MPa, stress_rate: 200 MPa/s}
    path: uniaxial-strain
    strain_rate: 2 /s
    until_strain: 0.003
    timestep: 0.1 us
    samples: 30
    checks:
      - id: peers.uniaxial-frictionless-liggghts.axial-stress
        category: software
        quantity: stress_difference_axial
        at_most: 0.01
        detail: >-
          Largest |σ_z(liggghts) / σ_z(grainwave) − 1| over the path (frictionless grains and plates, z plates in, lateral plates still).
      - id: peers.uniaxial-frictionless-liggghts.lateral-stress
        category: software
        quantity: stress_difference_lateral
        at_most: 0.01
        detail: The same for the lateral plates' mean stress.
      - id: peers.uniaxial-frictionless-liggghts.coordination
        category: software
        quantity: coordination_difference
        at_most: 0.01
        detail: Pair coordination 2C/N of the end positions, the same evaluation for both codes.
      - id: peers.uniaxial-frictionless-liggghts.elastic-energy
        category: software
        quantity: elastic_energy_difference
        at_most: 0.02
        detail: Stored normal (Hertz) energy of the end positions, pairs and plates.
  - name: uniaxial-frictional-lammps
    kind: peer-comparison
    peer: lammps
    case:
      specimen: {count: 1000, radius_min: 0.40 mm, radius_max: 0.60 mm, porosity: 0.39, aspect: 1,
                 density: 2650 kg/m3, seed: 21, bonds: false}
      law: {name: hertz-mindlin, youngs_modulus: 10 GPa, poisson_ratio: 0.2, friction_coefficient: 0.3, restitution: 0.5}
      wall_law: {name: hertz-mindlin, youngs_modulus: 10 GPa, poisson_ratio: 0.2, friction_coefficient: 0.3, restitution: 0.5}
      path: {type: hydrostatic, stress: 0.8 MPa, stress_rate: 200 MPa/s}
    path: uniaxial-strain
    strain_rate: 2 /s
    until_strain: 0.003
    timestep: 0.1 us
    samples: 30
    checks:
      - id: peers.uniaxial-frictional-lammps.axial-stress
        category: software
        quantity: stress_difference_axial
        at_most: 0.05
        detail: >-
          Largest |σ_z(lammps) / σ_z(grainwave) − 1| over the path (grains and plates with friction 0.3).
      - id: peers.uniaxial-frictional-lammps.lateral-stress
        category: software
        quantity: stress_difference_lateral
        at_most: 0.05
        detail: The same for the lateral plates' mean stress.
      - id: peers.uniaxial-frictional-lammps.coordination
        category: software
        quantity: coordination_difference
        at_most: 0.03
        detail: Pair coordination 2C/N of the end positions, the same evaluation for both codes.
      - id: peers.uniaxial-frictional-lammps.elastic-energy
        category: software
        quantity: elastic_energy_difference
        at_most: 0.08
        detail: Stored normal (Hertz) energy of the end positions, pairs and plates.
  - name: uniaxial-frictional-liggghts
    kind: peer-comparison
    peer: liggghts
    case:
      specimen: {count: 1000, radius_min: 0.40 mm, radius_max: 0.60 mm, porosity: 0.39, aspect: 1,
                 density: 2650 kg/m3, seed: 21, bonds: false}
      law: {name: hertz-mindlin, youngs_modulus: 10 GPa, poisson_ratio: 0.2, friction_coefficient: 0.3, restitution: 0.5}
      wall_law: {name: hertz-mindlin, youngs_modulus: 10 GPa, poisson_ratio: 0.2, friction_coefficient: 0.3, restitution: 0.5}
      path: {type: hydrostatic, stress: 0.8 MPa, stress_rate: 200 MPa/s}
    path: uniaxial-strain
    strain_rate: 2 /s
    until_strain: 0.003
    timestep: 0.1 us
    samples: 30
    checks:
      - id: peers.uniaxial-frictional-liggghts.axial-stress
        category: software
        quantity: stress_difference_axial
        at_most: 0.02
        detail: >-
          Largest |σ_z(liggghts) / σ_z(grainwave) − 1| over the path (grains and plates with friction 0.3).
      - id: peers.uniaxial-frictional-liggghts.lateral-stress
        category: software
        quantity: stress_difference_lateral
        at_most: 0.02
        detail: The same for the lateral plates' mean stress.
      - id: peers.uniaxial-frictional-liggghts.coordination
        category: software
        quantity: coordination_difference
        at_most: 0.02
        detail: Pair coordination 2C/N of the end positions, the same evaluation for both codes.
      - id: peers.uniaxial-frictional-liggghts.elastic-energy
        category: software
        quantity: elastic_energy_difference
        at_most: 0.04
        detail: Stored normal (Hertz) energy of the end positions, pairs and plates.
  - name: isotropic-lammps
    kind: peer-comparison
    peer: lammps
    case:
      specimen: {count: 1000, radius_min: 0.40 mm, radius_max: 0.60 mm, porosity: 0.39, aspect: 1,
                 density: 2650 kg/m3, seed: 21, bonds: false}
      law: {name: hertz-mindlin, youngs_modulus: 10 GPa, poisson_ratio: 0.2, friction_coefficient: 0.3, restitution: 0.5}
      wall_law: {name: hertz-mindlin, youngs_modulus: 10 GPa, poisson_ratio: 0.2, friction_coefficient: 0, restitution: 0.5}
      path: {type: hydrostatic, stress: 0.8 MPa, stress_rate: 200 MPa/s}
    path: isotropic
    strain_rate: 2 /s
    until_strain: 0.003
    timestep: 0.1 us
    samples: 30
    checks:
      - id: peers.isotropic-lammps.axial-stress
        category: software
        quantity: stress_difference_axial
        at_most: 0.05
        detail: >-
          Largest |σ_z(lammps) / σ_z(grainwave) − 1| over the path (frictional grains (0.3), frictionless plates, all six plates in).
      - id: peers.isotropic-lammps.lateral-stress
        category: software
        quantity: stress_difference_lateral
        at_most: 0.05
        detail: The same for the lateral plates' mean stress.
      - id: peers.isotropic-lammps.coordination
        category: software
        quantity: coordination_difference
        at_most: 0.03
        detail: Pair coordination 2C/N of the end positions, the same evaluation for both codes.
      - id: peers.isotropic-lammps.elastic-energy
        category: software
        quantity: elastic_energy_difference
        at_most: 0.08
        detail: Stored normal (Hertz) energy of the end positions, pairs and plates.
  - name: isotropic-liggghts
    kind: peer-comparison
    peer: liggghts
    case:
      specimen: {count: 1000, radius_min: 0.40 mm, radius_max: 0.60 mm, porosity: 0.39, aspect: 1,
                 density: 2650 kg/m3, seed: 21, bonds: false}
      law: {name: hertz-mindlin, youngs_modulus: 10 GPa, poisson_ratio: 0.2, friction_coefficient: 0.3, restitution: 0.5}
      wall_law: {name: hertz-mindlin, youngs_modulus: 10 GPa, poisson_ratio: 0.2, friction_coefficient: 0, restitution: 0.5}
      path: {type: hydrostatic, stress: 0.8 MPa, stress_rate: 200 MPa/s}
    path: isotropic
    strain_rate: 2 /s
    until_strain: 0.003
    timestep: 0.1 us
    samples: 30
    checks:
      - id: peers.isotropic-liggghts.axial-stress
        category: software
        quantity: stress_difference_axial
        at_most: 0.02
        detail: >-
          Largest |σ_z(liggghts) / σ_z(grainwave) − 1| over the path (frictional grains (0.3), frictionless plates, all six plates in).
      - id: peers.isotropic-liggghts.lateral-stress
        category: software
        quantity: stress_difference_lateral
        at_most: 0.02
        detail: The same for the lateral plates' mean stress.
      - id: peers.isotropic-liggghts.coordination
        category: software
        quantity: coordination_difference
        at_most: 0.02
        detail: Pair coordination 2C/N of the end positions, the same evaluation for both codes.
      - id: peers.isotropic-liggghts.elastic-energy
        category: software
        quantity: elastic_energy_difference
        at_most: 0.04
        detail: Stored normal (Hertz) energy of the end positions, pairs and plates.
