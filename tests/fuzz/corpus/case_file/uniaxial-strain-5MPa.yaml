# The paper's uniaxial-strain (compaction) test from 5 MPa hydrostatic (Li & Fjær 2012 §5.3):
# lateral plates fixed, axial strain to 1 %. Same specimen and numerics as triaxial-5MPa.yaml.
name: uniaxial-strain-5MPa
specimen:
  source: generate
  count: 4509
  radius_min: 0.40 mm
  radius_max: 0.60 mm
  porosity: 0.39
  aspect: 2
  density: 3310 kg/m3
  seed: 1
law:
  name: li-fjaer
wall_law:  # stiff platens (case_file.hpp: stiff_platen)
  name: linear
  normal_stiffness: 1e8 N/m
path:
  type: uniaxial-strain
  stress: 5 MPa
  stress_rate: 1000 MPa/s
  strain_rate: 0.2 /s
  until_strain: 0.01
stages:
  every_strain: 0.001
numerics:
  local_damping: 0.7
  density_scaling: true
  scaled_timestep: 1 us
  moduli_strain_window: 0.0005
