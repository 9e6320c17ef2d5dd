calibrate: refusals
parameters:
  law.name: {start: a, min: b, max: c}
  law.C: {start: 1 MPa, min: 2 MPa, max: 1 MPa}
  lw.C: [1 MPa]
targets:
  t/1:
    case: {specimen: {count: 200}, path: {type: hydrostatic, stress: 1 MPa, stress_rate: 1 GPa/s}}
    overrides: {law.C: 2 MPa, name: x}
    peak: {value: 1 MPa}
    E50: 5 GPa
optimiser: {max_evaluations: 1, fd_step: 2, method: simplex}
