#include "analytic/table_interpolation.hpp"

#include <gsl/gsl_interp.h>

#include <stdexcept>

namespace grainwave::analytic {

struct TableInterpolation::Spline {
  gsl_interp* interp = nullptr;
  ~Spline() {
    if (interp) gsl_interp_free(interp);
  }
};

TableInterpolation::TableInterpolation(std::span<const double> x, std::span<const double> y)
    : x_(x.begin(), x.end()), y_(y.begin(), y.end()) {
  if (x_.empty() || x_.size() != y_.size()) {
    throw std::invalid_argument("table: x and y need the same, non-zero number of values");
  }
  for (std::size_t i = 1; i < x_.size(); ++i) {
    if (!(x_[i] > x_[i - 1])) throw std::invalid_argument("table: x must be strictly increasing");
  }
  if (x_.size() < 2) return;
  auto spline = std::make_shared<Spline>();
  spline->interp =
      gsl_interp_alloc(x_.size() >= 3 ? gsl_interp_steffen : gsl_interp_linear, x_.size());
  if (!spline->interp) throw std::runtime_error("table: gsl_interp_alloc failed");
  gsl_interp_init(spline->interp, x_.data(), y_.data(), x_.size());
  spline_ = std::move(spline);
}

double TableInterpolation::operator()(double x) const {
  if (!spline_ || x <= x_.front()) return y_.front();
  if (x >= x_.back()) return y_.back();
  // No accelerator: evaluation does not mutate shared state, so copies are thread-safe.
  return gsl_interp_eval(spline_->interp, x_.data(), y_.data(), x, nullptr);
}

double TableInterpolation::derivative(double x) const {
  if (!spline_ || x < x_.front() || x > x_.back()) return 0.0;
  return gsl_interp_eval_deriv(spline_->interp, x_.data(), y_.data(), x, nullptr);
}

}  // namespace grainwave::analytic
