#pragma once
// y(x) from a table, for tabulated inputs of the reference models (coordination number vs
// pressure, dynamic moduli vs stress measured by the DEM or in the lab). GSL's Steffen spline for
// three or more points (monotone between the nodes, continuous first derivative, no overshoot),
// linear for two, constant for one. Outside the table the end values are held (clamped), and the
// derivative there is zero.
#include <memory>
#include <span>
#include <vector>

namespace grainwave::analytic {

class TableInterpolation {
 public:
  // x strictly increasing; x and y of equal, non-zero length.
  TableInterpolation(std::span<const double> x, std::span<const double> y);

  double operator()(double x) const;
  double derivative(double x) const;
  double x_min() const { return x_.front(); }
  double x_max() const { return x_.back(); }

 private:
  struct Spline;
  std::vector<double> x_, y_;
  std::shared_ptr<const Spline> spline_;  // immutable after construction: copies share it
};

}  // namespace grainwave::analytic
