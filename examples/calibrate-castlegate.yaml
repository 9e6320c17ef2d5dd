# The Castlegate calibration of the Li-Fjaer bond strengths (docs/theory.md sections 2.5 and 5.2;
# README "Calibration"): s_c, C and f_b, the three the shipped defaults were tuned by hand on
# (200 MPa, 9 MPa, 1.0), fitted from the reconstruction's starting point (s_c 100 MPa, C 10 MPa,
# f_b 0.6; s_t stays 5 MPa) to the triaxial tests on the default specimen (4509 elements,
# verification/cases/triaxial-5MPa.yaml) at 2, 5 and 15 MPa confinement.
#
# Targets: the calibration bands of docs/theory.md section 5.2, each band's half-width taken as
# its 1 sigma (the bands are estimates, not measurements: the laboratory data behind the paper's
# Figs 8-9 could not be retrieved): peak axial stress 23 +- 2.5, 33 +- 3.5, 60 +- 8 MPa; E50
# 5.5 +- 1.5, 6.5 +- 1.5, 9 +- 2 GPa; nu50 0.30, 0.25, 0.20 +- 0.05. No target here needed the
# stated-5 % fallback: the docs give every uncertainty.
#
# Cost (README "Calibration", measured on 2 shared cores): one evaluation is the three tests, two
# at a time, about 2 min (each run ~1 min on one core; the first evaluation also generates the
# specimen: 167 s); a Jacobian is three evaluations run as one batch of nine runs, ~6 min; the
# budget of 40 evaluations about an hour, more when trial steps are rejected.
#
#   grainwave calibrate examples/calibrate-castlegate.yaml --out runs/castlegate
#   grainwave calibrate examples/calibrate-castlegate.yaml --out runs/castlegate --resume
calibrate: castlegate
description: Li-Fjaer s_c, C and f_b against the Castlegate bands (docs/theory.md 5.2)
parameters:
  law.s_c: {start: 100 MPa, min: 30 MPa, max: 400 MPa}
  law.C: {start: 10 MPa, min: 2 MPa, max: 30 MPa}
  law.f_b: {start: 0.6, min: 0.2, max: 1.5}
targets:
  triaxial-2MPa:
    case: ../verification/cases/triaxial-5MPa.yaml
    overrides: {path.stress: 2 MPa}
    peak_axial_stress: {value: 23 MPa, sigma: 2.5 MPa}
    E50: {value: 5.5 GPa, sigma: 1.5 GPa}
    nu50: {value: 0.30, sigma: 0.05}
  triaxial-5MPa:
    case: ../verification/cases/triaxial-5MPa.yaml
    peak_axial_stress: {value: 33 MPa, sigma: 3.5 MPa}
    E50: {value: 6.5 GPa, sigma: 1.5 GPa}
    nu50: {value: 0.25, sigma: 0.05}
  triaxial-15MPa:
    case: ../verification/cases/triaxial-5MPa.yaml
    # The peak comes later at high confinement: 2 % axial strain, as the hand calibration ran.
    overrides: {path.stress: 15 MPa, path.until_strain: 0.02}
    peak_axial_stress: {value: 60 MPa, sigma: 8 MPa}
    E50: {value: 9 GPa, sigma: 2 GPa}
    nu50: {value: 0.20, sigma: 0.05}
optimiser:
  method: levenberg-marquardt
  max_evaluations: 40
  # 5 % of each range (s_c 18.5 MPa, C 1.4 MPa, f_b 0.065): differences over many bond
  # failures, not the jitter of a few (README "Calibration", the noise measured on the small case).
  fd_step: 0.05
  xtol: 0.005
  ftol: 0.001
