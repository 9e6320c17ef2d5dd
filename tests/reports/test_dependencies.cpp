// The configured gnuplot can be run and reports its version.
#include <gtest/gtest.h>

#include "reports/dependencies.hpp"

TEST(ReportsDependencies, GnuplotRuns) {
  const std::string v = grainwave::reports::dependency_versions();
  EXPECT_EQ(v.rfind("gnuplot ", 0), 0u) << v;
}
