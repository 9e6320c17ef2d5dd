// The report's guide-line fit (reports/line_fit.hpp) is the fit the 1/P checks make
// (analytic::fit_linear, GSL): same line, same R², on exact and on scattered data.
#include <gtest/gtest.h>

#include <vector>

#include "analytic/fits.hpp"
#include "reports/line_fit.hpp"

namespace gr = grainwave::reports;

TEST(LineFit, ExactLineIsRecovered) {
  const std::vector<double> x{1, 2, 3, 4}, y{3.5, 5.5, 7.5, 9.5};
  const gr::LineFit f = gr::fit_line(x, y);
  EXPECT_DOUBLE_EQ(f.slope, 2.0);
  EXPECT_DOUBLE_EQ(f.intercept, 1.5);
  EXPECT_DOUBLE_EQ(f.r_squared, 1.0);
}

TEST(LineFit, AgreesWithTheChecksFit) {
  const std::vector<double> x{0.5, 1.0, 2.0, 3.5, 5.0, 8.0}, y{0.91, 0.80, 0.62, 0.49, 0.33, 0.02};
  const gr::LineFit f = gr::fit_line(x, y);
  const grainwave::analytic::LinearFit g = grainwave::analytic::fit_linear(x, y);
  EXPECT_NEAR(f.slope, g.slope, 1e-12 * std::abs(g.slope));
  EXPECT_NEAR(f.intercept, g.intercept, 1e-12 * std::abs(g.intercept));
  EXPECT_NEAR(f.r_squared, g.r_squared, 1e-12);
  EXPECT_LT(f.r_squared, 0.999) << "scattered data: the test must see R² below 1";
}
