# The paper's triaxial test at 5 MPa confinement (Li & Fjær 2012 §3, Fig 8): the default
# specimen (4509 elements, radii 0.40-0.60 mm, porosity 0.39, 3310 kg/m3), hydrostatic to 5 MPa,
# then axial strain at constant rate with the lateral plates servo-held at 5 MPa, to 1.5 % axial
# strain of the deviatoric loading. Density scaling (every element's critical step = 1 us) is on;
# tests/verification/test_case_rate.cpp checks that halving the strain rate changes peak and E50
# by less than 2 % and 3 % on a small specimen, test_case_rate_full.cpp (label long) on this one:
# 0.4 /s against 0.2 /s gave peak 33.21 / 33.17 MPa (+0.1 %), E50 6.771 / 6.744 GPa (+0.4 %)
# (the paper suite's rate-check; interior strain gauge, calibrated bond strengths).
name: triaxial-5MPa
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
