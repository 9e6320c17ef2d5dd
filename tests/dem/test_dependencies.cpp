// The engine reports the Eigen it was compiled with.
#include <gtest/gtest.h>
#include <Eigen/Core>

#include "dem/engine/dependencies.hpp"

TEST(DemDependencies, NamesEigenVersionFromHeaders) {
  const std::string expected = "Eigen " + std::to_string(EIGEN_WORLD_VERSION) + "." +
                               std::to_string(EIGEN_MAJOR_VERSION) + "." +
                               std::to_string(EIGEN_MINOR_VERSION);
  EXPECT_EQ(grainwave::dem::dependency_versions().rfind(expected, 0), 0u);
  EXPECT_NE(grainwave::dem::dependency_versions().find("OpenMP 20"), std::string::npos);
}
