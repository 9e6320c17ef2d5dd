# Arrival picking and spectra on plain sampled series (FFTW3, GSL). No other grainwave module.
grainwave_module(NAME signal LIBS PkgConfig::FFTW3 GSL::gsl)
