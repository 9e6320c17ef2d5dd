calibrate: seed
parameters:
  law.C: {start: 6 MPa, min: 2 MPa, max: 20 MPa}
  law.f_b: {start: 0.8, min: 0.3, max: 1.5}
targets:
  low:
    case: {specimen: {count: 200}, path: {type: triaxial, stress: 1 MPa, stress_rate: 1 GPa/s, strain_rate: 0.4 /s, until_strain: 0.003}, numerics: {strain_measure: plates}}
    overrides: {path.stress: 2 MPa}
    peak_axial_stress: {value: 23 MPa, sigma: 2.5 MPa}
    E50: {value: 5.5 GPa, sigma: 1.5 GPa}
  high:
    case: {specimen: {count: 200}, path: {type: triaxial, stress: 1 MPa, stress_rate: 1 GPa/s, strain_rate: 0.4 /s, until_strain: 0.003}, numerics: {strain_measure: plates}}
    overrides: {path.stress: 15 MPa}
    nu50: {value: 0.2, sigma: 0.05}
optimiser: {method: dogleg, max_evaluations: 20, fd_step: 0.1, xtol: 0.01}
