# Arrival picking and spectra on plain sampled series (FFTW3, GSL). No other grainwave module but common.
grainwave_module(NAME signal LIBS grainwave::common PkgConfig::FFTW3 GSL::gsl)
