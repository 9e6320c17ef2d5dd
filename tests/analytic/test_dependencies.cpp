// The runtime SUNDIALS and GSL libraries are the versions whose headers we compiled against.
#include <gsl/gsl_version.h>
#include <gtest/gtest.h>
#include <sundials/sundials_config.h>

#include "analytic/dependencies.hpp"

TEST(AnalyticDependencies, RuntimeMatchesHeaders) {
  const std::string v = grainwave::analytic::dependency_versions();
  EXPECT_NE(v.find(std::string("SUNDIALS ") + SUNDIALS_VERSION), std::string::npos) << v;
  EXPECT_NE(v.find(std::string("GSL ") + GSL_VERSION), std::string::npos) << v;
  EXPECT_EQ(SUNDIALS_VERSION_MAJOR, 6) << "the v6 API with SUNContext is required";
}
