#include "signal/dependencies.hpp"

#include <fftw3.h>

#include <string>

namespace grainwave::signal {

std::string dependency_versions() {
  // fftw_version reads "fftw-3.3.10-sse2-avx"; keep the number and the SIMD flags.
  std::string v = fftw_version;
  if (v.rfind("fftw-", 0) == 0) v = v.substr(5);
  return "FFTW " + v;
}

}  // namespace grainwave::signal
