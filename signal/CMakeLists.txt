grainwave_module(NAME signal LIBS Eigen3::Eigen PkgConfig::FFTW3 GSL::gsl)
