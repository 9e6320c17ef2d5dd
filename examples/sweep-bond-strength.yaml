# README's worked example of `grainwave sweep` (verification/sweep_spec.hpp): the small
# triaxial case (200 elements, 5 MPa confinement) at two bond cohesions C of the Li–Fjær law
# (eq 9: a bond fails in shear at tau >= C + f_b sigma_n), each on two specimens, so that the
# report shows peak stress, E50 and nu50 against C with the spread of the seeds.
#
#   grainwave sweep examples/sweep-bond-strength.yaml --out results/sweep-bond-strength
sweep: bond-strength
description: peak stress, E50 and nu50 of the small triaxial case against the bond cohesion C
case: ../verification/cases/triaxial-5MPa-small.yaml
grid:
  law.C: [4.5 MPa, 9 MPa]   # half the calibrated value, and the calibrated 9 MPa
seeds: 2                    # specimens seed 1 and 2 (the case's seed is 1)
