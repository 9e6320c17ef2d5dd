sweep: sets-grid
case:
  specimen: {count: 200, porosity: 0.46}
  path:
    type: general
    segments:
      - {x: {stress: 1 MPa, stress_rate: 500 MPa/s}, y: hold, z: {strain_rate: 0.1 /s},
         until_strain: 0.001}
sets:
  - {law.s_t: 2.5 MPa, law.gap_plasticity: literal}
  - {probes.every: 1, probes.axes: xz}
grid:
  path.segments.0.until_strain: [0.002, 0.003]
seeds: [1, 7]
