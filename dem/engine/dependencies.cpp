#include "dem/engine/dependencies.hpp"

#include <Eigen/Core>
#include <string>

namespace grainwave::dem {

std::string dependency_versions() {
  std::string s = "Eigen " + std::to_string(EIGEN_WORLD_VERSION) + "." +
                  std::to_string(EIGEN_MAJOR_VERSION) + "." + std::to_string(EIGEN_MINOR_VERSION);
#ifdef _OPENMP
  s += ", OpenMP " + std::to_string(_OPENMP);
#else
  s += ", OpenMP off";
#endif
  return s;
}

}  // namespace grainwave::dem
