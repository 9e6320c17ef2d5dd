# The paper's hydrostatic test to 15 MPa (Li & Fjær 2012 §5.1): no bond breaks, coordination
# rises slightly. Same specimen and numerics as triaxial-5MPa.yaml.
name: hydrostatic-15MPa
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
  type: hydrostatic
  stress: 15 MPa
  stress_rate: 1000 MPa/s
stages:
  every_stress: 1 MPa
numerics:
  local_damping: 0.7
  density_scaling: true
  scaled_timestep: 1 us
  moduli_strain_window: 0.0005
# The paper's transducers at every stage: P at 600 kHz and two S at 400 kHz along z.
probes:
  every: 1
  axes: z
