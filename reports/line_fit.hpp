#pragma once
// The least-squares line through a series, for the guide lines of the report's figures. The
// report draws from the results folder alone (no analytic library): this is the closed form of
// the fit the 1/P checks make with analytic::fit_linear (GSL), which
// tests/reports/test_line_fit.cpp holds it equal to.
#include <cstddef>
#include <span>

namespace grainwave::reports {

struct LineFit {
  double intercept = 0.0, slope = 0.0;
  double r_squared = 1.0;  // 1 when every y is the same
};

// Needs at least two distinct x (else the slope is NaN).
inline LineFit fit_line(std::span<const double> x, std::span<const double> y) {
  const std::size_t n = x.size() < y.size() ? x.size() : y.size();
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < n; ++i) mx += x[i], my += y[i];
  mx /= static_cast<double>(n), my /= static_cast<double>(n);
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
    syy += (y[i] - my) * (y[i] - my);
  }
  LineFit f;
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  if (syy > 0.0) f.r_squared = sxy * sxy / (sxx * syy);
  return f;
}

}  // namespace grainwave::reports
