// The FFTW library the signal module links is FFTW 3.
#include <gtest/gtest.h>

#include "signal/dependencies.hpp"

TEST(SignalDependencies, LinksFftw3) {
  const std::string v = grainwave::signal::dependency_versions();
  EXPECT_EQ(v.rfind("FFTW 3.", 0), 0u) << v;
}
