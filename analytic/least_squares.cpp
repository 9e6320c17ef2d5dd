#include "analytic/least_squares.hpp"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_multifit_nlinear.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>

#include "analytic/gsl_error_guard.hpp"

namespace grainwave::analytic {
namespace {

using Point = std::vector<double>;

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument("bounded_least_squares: " + message);
}

// The state the GSL callbacks share: every point evaluated once, the budget, the Jacobians in p.
struct Fit {
  const std::vector<BoundedParameter>& parameters;
  std::size_t n;
  const BatchEvaluator& evaluate;
  const LeastSquaresOptions& options;
  std::map<Point, Point> residuals;              // by the exact point
  std::map<Point, std::vector<Point>> jacobian;  // ∂r/∂p rows, by the point
  Point last_jacobian_point;  // the solver's current point (it takes a Jacobian on each accept)
  bool budget_spent = false;
  bool small_trial = false;  // a trial step below xtol: not evaluated, the fit stops
  std::exception_ptr error;

  double range(std::size_t j) const { return parameters[j].hi - parameters[j].lo; }
  Point t0;  // the start in t, which maps to the start values exactly (not to within rounding)
  Point to_p(const gsl_vector* t) const {
    Point p(parameters.size());
    bool start = true;
    for (std::size_t j = 0; j < p.size(); ++j) {
      start = start && gsl_vector_get(t, j) == t0[j];
      p[j] = parameters[j].lo + range(j) * (1.0 + std::tanh(gsl_vector_get(t, j))) / 2.0;
    }
    if (start)
      for (std::size_t j = 0; j < p.size(); ++j) p[j] = parameters[j].start;
    return p;
  }
  double dp_dt(std::size_t j, const gsl_vector* t) const {
    const double c = std::cosh(gsl_vector_get(t, j));
    return range(j) / (2.0 * c * c);
  }
  int evaluations() const { return static_cast<int>(residuals.size()); }
  std::vector<Point> rejected;  // the trials since the last accepted step
  bool near(const Point& a, const Point& b) const {
    for (std::size_t j = 0; j < a.size(); ++j)
      if (std::abs(a[j] - b[j]) > options.xtol * range(j)) return false;
    return true;
  }
  // A trial within xtol × range, in every parameter, of the current point or of a trial already
  // rejected from it (not the current point itself: the solver evaluates that first).
  bool is_small_step(const Point& p) const {
    if (last_jacobian_point.empty() || p == last_jacobian_point) return false;
    if (near(p, last_jacobian_point)) return true;
    return std::any_of(rejected.begin(), rejected.end(),
                       [&](const Point& r) { return near(p, r); });
  }

  // Evaluates the points not yet evaluated, as one batch; false when they exceed the budget.
  bool ensure(const std::vector<Point>& points, ResidualBatch::Purpose purpose) {
    ResidualBatch batch;
    batch.purpose = purpose;
    for (const Point& p : points)
      if (!residuals.count(p)) batch.points.push_back(p);
    if (batch.points.empty()) return true;
    if (evaluations() + static_cast<int>(batch.points.size()) > options.max_evaluations) {
      budget_spent = true;
      return false;
    }
    const std::vector<Point> r = evaluate(batch);
    if (r.size() != batch.points.size())
      throw std::runtime_error("bounded_least_squares: the evaluator returned " +
                               std::to_string(r.size()) + " residual vectors for " +
                               std::to_string(batch.points.size()) + " points");
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (r[i].size() != n)
        throw std::runtime_error("bounded_least_squares: " + std::to_string(r[i].size()) +
                                 " residuals where " + std::to_string(n) + " were expected");
      for (double v : r[i])
        if (!std::isfinite(v))
          throw std::runtime_error("bounded_least_squares: a residual is not finite");
      residuals.emplace(batch.points[i], r[i]);
    }
    return true;
  }
};

int residual_callback(const gsl_vector* t, void* data, gsl_vector* f) {
  Fit& fit = *static_cast<Fit*>(data);
  try {
    const Point p = fit.to_p(t);
    if (fit.is_small_step(p)) {
      fit.small_trial = true;
      return GSL_EMAXITER;
    }
    if (!fit.ensure({p}, ResidualBatch::Purpose::trial)) return GSL_EMAXITER;
    fit.rejected.push_back(p);  // until the solver accepts it (its Jacobian clears the list)
    const Point& r = fit.residuals.at(p);
    for (std::size_t k = 0; k < r.size(); ++k) gsl_vector_set(f, k, r[k]);
    return GSL_SUCCESS;
  } catch (...) {
    fit.error = std::current_exception();
    return GSL_EBADFUNC;
  }
}

// Forward differences in p, one batch of m steps; J in t = J in p × dp/dt.
int jacobian_callback(const gsl_vector* t, void* data, gsl_matrix* jt) {
  Fit& fit = *static_cast<Fit*>(data);
  try {
    const Point p = fit.to_p(t);
    const std::size_t m = p.size();
    std::vector<Point> steps(m, p);
    for (std::size_t j = 0; j < m; ++j) {
      const double h = fit.options.fd_step * fit.range(j);
      steps[j][j] = p[j] + h <= fit.parameters[j].hi ? p[j] + h : p[j] - h;
    }
    std::vector<Point> batch{p};
    batch.insert(batch.end(), steps.begin(), steps.end());
    if (!fit.ensure(batch, ResidualBatch::Purpose::jacobian)) return GSL_EMAXITER;
    const Point& centre = fit.residuals.at(p);
    std::vector<Point> jp(fit.n, Point(m));
    for (std::size_t j = 0; j < m; ++j) {
      const Point& r = fit.residuals.at(steps[j]);
      const double dp = steps[j][j] - p[j];
      for (std::size_t k = 0; k < fit.n; ++k) {
        jp[k][j] = (r[k] - centre[k]) / dp;
        gsl_matrix_set(jt, k, j, jp[k][j] * fit.dp_dt(j, t));
      }
    }
    fit.jacobian[p] = std::move(jp);
    fit.last_jacobian_point = p;
    fit.rejected.clear();
    return GSL_SUCCESS;
  } catch (...) {
    fit.error = std::current_exception();
    return GSL_EBADFUNC;
  }
}

double chi_square_of(const Point& r) {
  double s = 0.0;
  for (double v : r) s += v * v;
  return s;
}

// (J^T J)^-1, scaled by χ²/dof where dof > 0; +inf variances where J^T J is singular. Solved in
// units of each parameter's range (u = p / range), so that parameters of unlike sizes (a
// strength in Pa beside a friction coefficient: columns 1e-8 and 10) do not make J^T J look
// singular to the rank test.
void fill_covariance(LeastSquaresResult& out, const std::vector<double>& ranges) {
  const std::size_t n = out.jacobian.size(), m = out.parameters.size();
  Eigen::MatrixXd j(n, m);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < m; ++i) j(k, i) = out.jacobian[k][i] * ranges[i];
  const Eigen::MatrixXd jtj = j.transpose() * j;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(jtj);
  out.covariance.assign(m, Point(m, std::numeric_limits<double>::infinity()));
  out.uncertainty.assign(m, std::numeric_limits<double>::infinity());
  out.covariance_scaled = out.dof > 0;
  if (n == 0 || !lu.isInvertible()) return;
  const double scale = out.dof > 0 ? out.chi_square / out.dof : 1.0;
  const Eigen::MatrixXd c = lu.inverse() * scale;
  for (std::size_t a = 0; a < m; ++a) {
    for (std::size_t b = 0; b < m; ++b) out.covariance[a][b] = c(a, b) * ranges[a] * ranges[b];
    out.uncertainty[a] = std::sqrt(std::max(0.0, c(a, a))) * ranges[a];
  }
}

void validate(const std::vector<BoundedParameter>& parameters, std::size_t n,
              const LeastSquaresOptions& o) {
  require(!parameters.empty(), "no parameters");
  require(n >= parameters.size(), "fewer residuals than parameters");
  for (const BoundedParameter& p : parameters)
    require(std::isfinite(p.lo) && std::isfinite(p.hi) && p.lo < p.start && p.start < p.hi,
            "parameter '" + p.name + "' needs lo < start < hi");
  require(o.fd_step > 0.0 && o.fd_step <= 0.5, "fd_step must be in (0, 0.5]");
  require(o.xtol > 0.0 && o.ftol >= 0.0 && o.gtol >= 0.0, "tolerances must be > 0");
  require(o.max_evaluations >= 1, "max_evaluations must be >= 1");
}

// The solver's iterations until a stop (out.stop, out.reason, out.iterations).
void iterate(Fit& fit, gsl_multifit_nlinear_workspace* work, LeastSquaresResult& out) {
  const LeastSquaresOptions& options = fit.options;
  const std::size_t m = fit.parameters.size();
  double chi2 = chi_square_of(fit.residuals.at(fit.to_p(gsl_multifit_nlinear_position(work))));
  for (;;) {
    const Point before = fit.to_p(gsl_multifit_nlinear_position(work));
    const int status = gsl_multifit_nlinear_iterate(work);
    if (fit.error) std::rethrow_exception(fit.error);
    const Point after = fit.to_p(gsl_multifit_nlinear_position(work));
    if (fit.small_trial) {
      out.stop = LeastSquaresResult::Stop::step;
      out.reason =
          "the trust region's next trial came within xtol x each bound range of the current point "
          "or of a trial already rejected: no better point beyond that";
      break;
    }
    if (fit.budget_spent) {
      out.stop = LeastSquaresResult::Stop::max_evaluations;
      out.reason =
          "the evaluation budget (" + std::to_string(options.max_evaluations) + ") is spent";
      break;
    }
    if (status != GSL_SUCCESS) {
      out.stop = LeastSquaresResult::Stop::no_progress;
      out.reason =
          std::string("the trust region found no better point (GSL: ") + gsl_strerror(status) + ")";
      break;
    }
    ++out.iterations;
    const double chi2_after = chi_square_of(fit.residuals.at(after));
    bool small_step = true;
    for (std::size_t j = 0; j < m; ++j)
      small_step = small_step && std::abs(after[j] - before[j]) <= options.xtol * fit.range(j);
    int info = 0;
    gsl_multifit_nlinear_test(1e-300, options.gtol, 0.0, &info, work);
    if (small_step) {
      out.stop = LeastSquaresResult::Stop::step;
      out.reason = "every parameter moved less than xtol x its bound range";
    } else if (chi2 - chi2_after <= options.ftol * chi2) {
      out.stop = LeastSquaresResult::Stop::chi_square;
      out.reason = "chi-square fell by less than ftol (relative)";
    } else if (info == 2) {
      out.stop = LeastSquaresResult::Stop::gradient;
      out.reason = "the gradient is below gtol";
    }
    chi2 = chi2_after;
    if (!out.reason.empty()) break;
  }
}

// The best point's residuals, χ², Jacobian, covariance and bounds.
void finish(const Fit& fit, std::size_t residual_count, LeastSquaresResult& out) {
  const std::size_t m = fit.parameters.size();
  const LeastSquaresOptions& options = fit.options;
  out.residuals = fit.residuals.at(out.parameters);
  out.chi_square = chi_square_of(out.residuals);
  out.dof = static_cast<int>(residual_count) - static_cast<int>(m);
  out.evaluations = fit.evaluations();
  const auto j = fit.jacobian.find(out.parameters);
  if (j != fit.jacobian.end()) {
    out.jacobian = j->second;
    out.jacobian_point = out.parameters;
  } else if (!fit.last_jacobian_point.empty()) {
    out.jacobian = fit.jacobian.at(fit.last_jacobian_point);
    out.jacobian_point = fit.last_jacobian_point;
  }
  std::vector<double> ranges;
  for (std::size_t i = 0; i < m; ++i) ranges.push_back(fit.range(i));
  fill_covariance(out, ranges);
  for (std::size_t i = 0; i < m; ++i) {
    const double tol = std::max(options.xtol, 1e-3) * fit.range(i);
    out.at_bound.push_back(out.parameters[i] - fit.parameters[i].lo <= tol ||
                           fit.parameters[i].hi - out.parameters[i] <= tol);
  }
}

}  // namespace

const char* stop_name(LeastSquaresResult::Stop stop) {
  switch (stop) {
    case LeastSquaresResult::Stop::step:
      return "step";
    case LeastSquaresResult::Stop::chi_square:
      return "chi-square";
    case LeastSquaresResult::Stop::gradient:
      return "gradient";
    case LeastSquaresResult::Stop::max_evaluations:
      return "max-evaluations";
    default:
      return "no-progress";
  }
}

LeastSquaresResult bounded_least_squares(const std::vector<BoundedParameter>& parameters,
                                         std::size_t residual_count, const BatchEvaluator& evaluate,
                                         const LeastSquaresOptions& options) {
  validate(parameters, residual_count, options);
  const std::size_t m = parameters.size();
  Fit fit{parameters, residual_count, evaluate, options, {}, {}, {}, false, false, nullptr, {}, {}};
  using Vector = std::unique_ptr<gsl_vector, decltype(&gsl_vector_free)>;
  Vector t0(gsl_vector_alloc(m), &gsl_vector_free);
  for (std::size_t j = 0; j < m; ++j) {
    fit.t0.push_back(
        std::atanh(2.0 * (parameters[j].start - parameters[j].lo) / fit.range(j) - 1.0));
    gsl_vector_set(t0.get(), j, fit.t0[j]);
  }
  gsl_multifit_nlinear_fdf fdf{};
  fdf.f = residual_callback;
  fdf.df = jacobian_callback;
  fdf.fvv = nullptr;
  fdf.n = residual_count;
  fdf.p = m;
  fdf.params = &fit;
  gsl_multifit_nlinear_parameters settings = gsl_multifit_nlinear_default_parameters();
  settings.trs = options.method == LeastSquaresOptions::Method::dogleg
                     ? gsl_multifit_nlinear_trs_dogleg
                     : gsl_multifit_nlinear_trs_lm;
  const GslErrorGuard guard;
  std::unique_ptr<gsl_multifit_nlinear_workspace, decltype(&gsl_multifit_nlinear_free)> work(
      gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &settings, residual_count, m),
      &gsl_multifit_nlinear_free);
  require(work != nullptr, "cannot allocate the GSL workspace");
  const int status = gsl_multifit_nlinear_init(t0.get(), &fdf, work.get());
  if (fit.error) std::rethrow_exception(fit.error);
  LeastSquaresResult out;
  if (fit.budget_spent) {  // a budget below m + 1: the start alone, no Jacobian
    out.stop = LeastSquaresResult::Stop::max_evaluations;
    out.reason = "the evaluation budget (" + std::to_string(options.max_evaluations) +
                 ") ends before the start's Jacobian";
    out.parameters = fit.to_p(t0.get());
  } else {
    if (status != GSL_SUCCESS) throw std::runtime_error("bounded_least_squares: the start failed");
    iterate(fit, work.get(), out);
    out.parameters = fit.to_p(gsl_multifit_nlinear_position(work.get()));
    // The budget can end between a better trial and its Jacobian, the solver still at the point
    // before: the best is the least χ² of that point and the trials evaluated since.
    if (out.stop == LeastSquaresResult::Stop::max_evaluations)
      for (const Point& p : fit.rejected)
        if (chi_square_of(fit.residuals.at(p)) < chi_square_of(fit.residuals.at(out.parameters)))
          out.parameters = p;
  }
  finish(fit, residual_count, out);
  return out;
}

}  // namespace grainwave::analytic
