grainwave_module(NAME dem LIBS Eigen3::Eigen OpenMP::OpenMP_CXX)
