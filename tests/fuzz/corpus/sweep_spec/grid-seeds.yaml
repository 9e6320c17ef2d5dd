sweep: grid-seeds
case:
  specimen: {count: 200, porosity: 0.46, seed: 3}
  law: {name: li-fjaer, s_c: 200 MPa}
  path: {type: triaxial, stress: 1 MPa, stress_rate: 1000 MPa/s, strain_rate: 0.4 /s,
         until_strain: 0.002}
  numerics: {strain_measure: plates}
grid:
  law.C: [4.5 MPa, 9 MPa]
  path.strain_rate: [0.2 /s, 2e-4 /ms]
seeds: 2
