# Reference models: Eigen (small dense solves), SUNDIALS CVODE v6 (Adams + fixed-point nonlinear
# solver, so no linear-solver target is needed), GSL (fits, splines, roots).
grainwave_module(NAME analytic LIBS grainwave::common Eigen3::Eigen SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
                 SUNDIALS::sunnonlinsolfixedpoint_shared GSL::gsl)
