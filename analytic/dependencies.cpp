#include "analytic/dependencies.hpp"

#include <gsl/gsl_version.h>
#include <sundials/sundials_version.h>

#include <array>
#include <string>

namespace grainwave::analytic {

std::string dependency_versions() {
  std::array<char, 64> sundials{};
  SUNDIALSGetVersion(sundials.data(), static_cast<int>(sundials.size()));
  return std::string("SUNDIALS ") + sundials.data() + ", GSL " + gsl_version;
}

}  // namespace grainwave::analytic
