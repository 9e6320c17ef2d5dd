# A small version of triaxial-5MPa.yaml (200 elements, for a quick look and for CI): in a box
# only ~5 diameters wide the wall layers keep the frictionless packing near porosity 0.45
# (genesis-v2; 0.46 with genesis-v1, which stopped earlier on its creep towards jamming), so that
# is the target here. Same law, path and numerics as the full case, except that the strain is the
# plates': a box 5 diameters wide has no interior two diameters from every plate for the gauge.
name: triaxial-5MPa-small
specimen:
  source: generate
  count: 200
  radius_min: 0.40 mm
  radius_max: 0.60 mm
  porosity: 0.45
  aspect: 2
  density: 3310 kg/m3
  seed: 1
  genesis: {unbalanced_force_ratio: 0.02}
law:
  name: li-fjaer
wall_law:  # stiff platens (case_file.hpp: stiff_platen)
  name: linear
  normal_stiffness: 1e8 N/m
path:
  type: triaxial
  stress: 5 MPa
  stress_rate: 1000 MPa/s
  strain_rate: 0.4 /s
  until_strain: 0.015
stages:
  every_strain: 0.001
numerics:
  local_damping: 0.7
  density_scaling: true
  scaled_timestep: 1 us
  moduli_strain_window: 0.0005
  strain_measure: plates
