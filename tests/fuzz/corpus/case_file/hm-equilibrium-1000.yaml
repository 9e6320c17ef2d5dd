# The run that made hm-equilibrium-1000.txt (then: grainwave export OUT --format xyzr).
name: hm-pack-1000
specimen:
  source: generate
  count: 1000
  radius_min: 0.40 mm
  radius_max: 0.60 mm
  porosity: 0.39
  aspect: 1
  density: 2650 kg/m3
  seed: 11
  bonds: false
law: {name: hertz-mindlin, youngs_modulus: 10 GPa, poisson_ratio: 0.2, friction_coefficient: 0, restitution: 0.5}
wall_law: {name: hertz-mindlin, youngs_modulus: 10 GPa, poisson_ratio: 0.2, friction_coefficient: 0, restitution: 0.5}
path:
  type: general
  segments:
    - {name: load, x: {stress: 0.8 MPa, stress_rate: 200 MPa/s}, y: {stress: 0.8 MPa, stress_rate: 200 MPa/s}, z: {stress: 0.8 MPa, stress_rate: 200 MPa/s}}
    - {name: settle, x: hold, y: hold, z: hold, until_quiet: {unbalanced_force_ratio: 1e-4}, until_time: 20 ms}
stages: {every_stress: 0.2 MPa}
numerics: {local_damping: 0.7, density_scaling: true, scaled_timestep: 1 us}
strain_slice: {nx: 0}
