sweep: refusals
case: {specimen: {count: 200}, path: {type: hydrostatic, stress: 1 MPa, stress_rate: 1 GPa/s}}
grid:
  law.s_cc: [1 MPa]
  path.stress.x: [1 MPa]
  lw.s_c: [[1 MPa]]
sets:
  - {specimen.count: 1, name: x}
seeds: [1, x]
