grainwave_module(NAME analytic LIBS Eigen3::Eigen SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared GSL::gsl)
