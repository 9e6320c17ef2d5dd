#include "analytic/fits.hpp"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_fit.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_statistics_double.h>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "analytic/gsl_error_guard.hpp"
#include "common/nan.hpp"

namespace grainwave::analytic {
namespace {

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

}  // namespace

LinearFit fit_linear(std::span<const double> x, std::span<const double> y) {
  require(x.size() == y.size(), "fit_linear: x and y differ in length");
  require(x.size() >= 2, "fit_linear: need at least two points");
  const std::size_t n = x.size();
  LinearFit fit{};
  fit.n = n;
  double cov00 = 0, cov01 = 0, cov11 = 0, sumsq = 0;
  const GslErrorGuard guard;
  // gsl_fit_linear's covariance is already scaled by the residual variance sumsq/(n − 2).
  if (gsl_fit_linear(x.data(), 1, y.data(), 1, n, &fit.intercept, &fit.slope, &cov00, &cov01,
                     &cov11, &sumsq) != GSL_SUCCESS) {
    throw std::invalid_argument("fit_linear: degenerate data (all x equal?)");
  }
  const double tss = gsl_stats_tss(y.data(), 1, n);
  fit.r_squared = tss > 0.0 ? 1.0 - sumsq / tss : 1.0;
  if (n > 2) {
    fit.intercept_error = std::sqrt(cov00);
    fit.slope_error = std::sqrt(cov11);
    fit.covariance = cov01;
    fit.residual_sd = std::sqrt(sumsq / static_cast<double>(n - 2));
  } else {  // two points: exact line, no error estimate
    fit.intercept_error = fit.slope_error = fit.covariance = fit.residual_sd = kNaN;
  }
  return fit;
}

PowerLawFit fit_power_law(std::span<const double> x, std::span<const double> y, double confidence) {
  require(x.size() == y.size(), "fit_power_law: x and y differ in length");
  require(confidence > 0.0 && confidence < 1.0, "fit_power_law: confidence must lie in (0, 1)");
  std::vector<double> lx, ly;
  for (std::size_t i = 0; i < x.size(); ++i) {
    require(x[i] > 0.0 && y[i] > 0.0, "fit_power_law: x and y must be positive");
    lx.push_back(std::log(x[i]));
    ly.push_back(std::log(y[i]));
  }
  const LinearFit line = fit_linear(lx, ly);
  PowerLawFit fit{};
  fit.prefactor = std::exp(line.intercept);
  fit.exponent = line.slope;
  fit.exponent_error = line.slope_error;
  fit.confidence = confidence;
  fit.r_squared = line.r_squared;
  fit.n = line.n;
  if (line.n > 2) {
    const double t = gsl_cdf_tdist_Pinv(0.5 + 0.5 * confidence, static_cast<double>(line.n - 2));
    fit.exponent_low = fit.exponent - t * fit.exponent_error;
    fit.exponent_high = fit.exponent + t * fit.exponent_error;
  } else {
    fit.exponent_low = fit.exponent_high = kNaN;
  }
  return fit;
}

double chord_departure(std::span<const double> x, std::span<const double> y) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (x.size() != y.size() || x.size() < 3) return nan;
  std::size_t lo = 0, hi = 0;
  for (std::size_t i = 1; i < x.size(); ++i) {
    if (x[i] < x[lo]) lo = i;
    if (x[i] > x[hi]) hi = i;
  }
  const double run = x[hi] - x[lo], rise = y[hi] - y[lo];
  if (!(run > 0.0) || rise == 0.0) return nan;
  double worst = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i)
    worst = std::max(worst, std::abs(y[i] - (y[lo] + rise * (x[i] - x[lo]) / run)));
  return worst / std::abs(rise);
}

SampleMean sample_mean(std::span<const double> values, double confidence) {
  SampleMean m;
  m.n = static_cast<int>(values.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (m.n == 0) return {0, nan, nan, nan, nan};
  double sum = 0.0;
  for (double v : values) sum += v;
  m.mean = sum / m.n;
  if (m.n < 2) return {m.n, m.mean, nan, nan, nan};
  double ss = 0.0;
  for (double v : values) ss += (v - m.mean) * (v - m.mean);
  m.sd = std::sqrt(ss / (m.n - 1));
  const double half =
      gsl_cdf_tdist_Pinv(0.5 + 0.5 * confidence, m.n - 1.0) * m.sd / std::sqrt(double(m.n));
  m.low = m.mean - half;
  m.high = m.mean + half;
  return m;
}

double inverse_p_from_moduli(double k_static, double k_dynamic) {
  return 3.0 * k_static * k_dynamic / (k_dynamic - k_static);
}

MohrCoulombFit fit_mohr_coulomb(std::span<const double> sigma3,
                                std::span<const double> sigma1_peak) {
  const LinearFit line = fit_linear(sigma3, sigma1_peak);
  require(line.slope > 0.0, "fit_mohr_coulomb: peak stress must rise with confining stress");
  MohrCoulombFit fit{};
  fit.n = line.n;
  fit.ucs = line.intercept;
  fit.n_phi = line.slope;
  fit.ucs_error = line.intercept_error;
  fit.n_phi_error = line.slope_error;
  fit.r_squared = line.r_squared;
  const double n = fit.n_phi;
  fit.friction_angle = std::asin((n - 1.0) / (n + 1.0));
  fit.cohesion = fit.ucs / (2.0 * std::sqrt(n));
  // dφ/dN = 1/(sqrt(N)(N + 1)); dc/dUCS = 1/(2 sqrt(N)), dc/dN = −UCS/(4 N^{3/2}).
  fit.friction_angle_error = line.slope_error / (std::sqrt(n) * (n + 1.0));
  const double dc_du = 1.0 / (2.0 * std::sqrt(n));
  const double dc_dn = -fit.ucs / (4.0 * n * std::sqrt(n));
  fit.cohesion_error = std::sqrt(dc_du * dc_du * line.intercept_error * line.intercept_error +
                                 2.0 * dc_du * dc_dn * line.covariance +
                                 dc_dn * dc_dn * line.slope_error * line.slope_error);
  return fit;
}

std::array<double, 2> fjaer_responses(const FjaerSample& s) {
  switch (s.kind) {
    case LegKind::hydrostatic:
      return {s.eps_z, s.eps_x};
    case LegKind::triaxial:
      return {s.sigma_z, s.eps_x};
    case LegKind::uniaxial_strain:
      return {s.sigma_z, s.sigma_x};
  }
  return {kNaN, kNaN};
}

// ---- Fjær-model fit -------------------------------------------------------------------------

namespace {

struct FitProblem {
  std::span<const FjaerRecord> records;
  std::vector<FjaerPath> paths;  // the records' paths with outputs at the observations
  std::vector<std::vector<std::vector<std::size_t>>> observations_by_leg;  // [record][leg]
  FjaerParameters base;
  const DynamicModuli* dynamic;
  std::vector<int> free_index;  // parameter index of each fit variable
  std::array<double, 4> scale;  // fit variable = parameter / scale
  FjaerSolverOptions options;
  std::size_t n_residuals = 0;

  FjaerParameters parameters(const gsl_vector* x) const {
    FjaerParameters p = base;
    std::array<double*, 4> fields{&p.inv_p0, &p.p1, &p.d, &p.beta_d};
    for (std::size_t k = 0; k < free_index.size(); ++k) {
      const int i = free_index[k];
      *fields[static_cast<std::size_t>(i)] =
          gsl_vector_get(x, k) * scale[static_cast<std::size_t>(i)];
    }
    return p;
  }

  // Weighted residuals; a parameter set outside the model's domain gets a large constant
  // residual, so the trust-region step is rejected and shortened.
  void residuals(const gsl_vector* x, gsl_vector* f) const {
    std::size_t k = 0;
    try {
      const FjaerModel model(parameters(x), *dynamic);
      for (std::size_t r = 0; r < records.size(); ++r) {
        const FjaerResult result = model.run(paths[r], options);
        const auto& by_leg = observations_by_leg[r];
        std::vector<std::size_t> seen(by_leg.size(), 0);
        for (const FjaerSample& s : result.samples) {
          // Legs without observations are run with one output, which is skipped here.
          const auto leg = static_cast<std::size_t>(s.leg);
          if (s.event != FjaerEvent::none || by_leg[leg].empty()) continue;
          const FjaerRecord::Observation& o = records[r].observations[by_leg[leg][seen[leg]++]];
          const std::array<double, 2> model_values = fjaer_responses(s);
          const double r1 = std::isnan(o.response_1)
                                ? 0.0
                                : (model_values[0] - o.response_1) / records[r].noise_1;
          const double r2 = std::isnan(o.response_2)
                                ? 0.0
                                : (model_values[1] - o.response_2) / records[r].noise_2;
          gsl_vector_set(f, k++, r1);
          gsl_vector_set(f, k++, r2);
        }
      }
    } catch (const std::exception&) {
      for (std::size_t i = 0; i < n_residuals; ++i) gsl_vector_set(f, i, 1e10);
    }
  }
};

int residual_callback(const gsl_vector* x, void* data, gsl_vector* f) {
  static_cast<const FitProblem*>(data)->residuals(x, f);
  return GSL_SUCCESS;
}

// Central differences: the residuals come from an adaptive ODE solve, so the forward
// differences GSL would take (step sqrt(ε)) sit in the solver's noise.
int jacobian_callback(const gsl_vector* x, void* data, gsl_matrix* jac) {
  const auto& problem = *static_cast<const FitProblem*>(data);
  const std::size_t n = problem.n_residuals;
  std::unique_ptr<gsl_vector, decltype(&gsl_vector_free)> xp(gsl_vector_alloc(x->size),
                                                             &gsl_vector_free);
  std::unique_ptr<gsl_vector, decltype(&gsl_vector_free)> fp(gsl_vector_alloc(n), &gsl_vector_free);
  std::unique_ptr<gsl_vector, decltype(&gsl_vector_free)> fm(gsl_vector_alloc(n), &gsl_vector_free);
  for (std::size_t j = 0; j < x->size; ++j) {
    const double xj = gsl_vector_get(x, j);
    const double h = 1e-5 * std::max(std::abs(xj), 1e-2);
    gsl_vector_memcpy(xp.get(), x);
    gsl_vector_set(xp.get(), j, xj + h);
    problem.residuals(xp.get(), fp.get());
    gsl_vector_set(xp.get(), j, xj - h);
    problem.residuals(xp.get(), fm.get());
    for (std::size_t i = 0; i < n; ++i) {
      gsl_matrix_set(jac, i, j,
                     (gsl_vector_get(fp.get(), i) - gsl_vector_get(fm.get(), i)) / (2.0 * h));
    }
  }
  return GSL_SUCCESS;
}

}  // namespace

FjaerPath observation_path(const FjaerRecord& record) {
  FjaerPath path = record.path;
  for (Leg& leg : path.legs) leg.output_at.clear();
  for (const FjaerRecord::Observation& o : record.observations) {
    require(o.leg >= 0 && o.leg < static_cast<int>(path.legs.size()),
            "fit_fjaer: observation on a leg the path does not have");
    path.legs[static_cast<std::size_t>(o.leg)].output_at.push_back(o.control);
  }
  for (Leg& leg : path.legs) {
    if (leg.output_at.empty()) leg.samples = 1;  // a leg without data: run it, ignore it
  }
  return path;
}

FjaerFit fit_fjaer(std::span<const FjaerRecord> records, const FjaerParameters& initial,
                   const DynamicModuli& dynamic, std::array<bool, 4> free,
                   FjaerSolverOptions options) {
  require(!records.empty(), "fit_fjaer: no records");
  FitProblem problem;
  problem.records = records;
  problem.base = initial;
  problem.dynamic = &dynamic;
  problem.options = options;
  problem.options.relative_tolerance = std::min(options.relative_tolerance, 1e-11);
  const std::array<double, 4> start{initial.inv_p0, initial.p1, initial.d, initial.beta_d};
  const std::array<double, 4> typical{1e9, 1e3, 1e5, 1.0};
  for (int i = 0; i < 4; ++i) {
    const auto u = static_cast<std::size_t>(i);
    problem.scale[u] = start[u] != 0.0 ? std::abs(start[u]) : typical[u];
    if (free[u]) problem.free_index.push_back(i);
  }
  require(!problem.free_index.empty(), "fit_fjaer: no free parameter");

  // Outputs of every path at its observations.
  std::size_t n_observations = 0;
  for (const FjaerRecord& record : records) {
    FjaerPath path = observation_path(record);
    std::vector<std::vector<std::size_t>> by_leg(path.legs.size());
    for (std::size_t i = 0; i < record.observations.size(); ++i)
      by_leg[static_cast<std::size_t>(record.observations[i].leg)].push_back(i);
    problem.observations_by_leg.push_back(std::move(by_leg));
    require(record.noise_1 > 0.0 && record.noise_2 > 0.0, "fit_fjaer: noise must be positive");
    problem.paths.push_back(std::move(path));
    n_observations += record.observations.size();
  }
  problem.n_residuals = 2 * n_observations;
  const std::size_t p = problem.free_index.size();
  require(problem.n_residuals > p, "fit_fjaer: fewer residuals than free parameters");

  const GslErrorGuard guard;
  gsl_multifit_nlinear_fdf fdf;
  fdf.f = &residual_callback;
  fdf.df = &jacobian_callback;
  fdf.fvv = nullptr;
  fdf.n = problem.n_residuals;
  fdf.p = p;
  fdf.params = &problem;
  gsl_multifit_nlinear_parameters settings = gsl_multifit_nlinear_default_parameters();
  settings.trs = gsl_multifit_nlinear_trs_lm;
  std::unique_ptr<gsl_multifit_nlinear_workspace, decltype(&gsl_multifit_nlinear_free)> work(
      gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &settings, fdf.n, p),
      &gsl_multifit_nlinear_free);
  std::unique_ptr<gsl_vector, decltype(&gsl_vector_free)> x(gsl_vector_alloc(p), &gsl_vector_free);
  for (std::size_t k = 0; k < p; ++k) {
    const auto i = static_cast<std::size_t>(problem.free_index[k]);
    gsl_vector_set(x.get(), k, start[i] / problem.scale[i]);
  }
  gsl_multifit_nlinear_init(x.get(), &fdf, work.get());
  int info = 0;
  const int status =
      gsl_multifit_nlinear_driver(200, 1e-10, 1e-10, 1e-12, nullptr, nullptr, &info, work.get());

  FjaerFit fit{};
  const gsl_vector* solution = gsl_multifit_nlinear_position(work.get());
  fit.parameters = problem.parameters(solution);
  fit.values = {fit.parameters.inv_p0, fit.parameters.p1, fit.parameters.d, fit.parameters.beta_d};
  fit.errors = {kNaN, kNaN, kNaN, kNaN};
  const gsl_vector* residual = gsl_multifit_nlinear_residual(work.get());
  gsl_blas_ddot(residual, residual, &fit.chi_squared);
  fit.degrees_of_freedom = static_cast<int>(problem.n_residuals - p);
  fit.iterations = static_cast<int>(gsl_multifit_nlinear_niter(work.get()));
  fit.converged = status == GSL_SUCCESS;
  fit.status = gsl_strerror(status);

  std::unique_ptr<gsl_matrix, decltype(&gsl_matrix_free)> covar(gsl_matrix_alloc(p, p),
                                                                &gsl_matrix_free);
  if (gsl_multifit_nlinear_covar(gsl_multifit_nlinear_jac(work.get()), 0.0, covar.get()) ==
      GSL_SUCCESS) {
    const double variance = fit.chi_squared / fit.degrees_of_freedom;
    for (std::size_t k = 0; k < p; ++k) {
      const auto i = static_cast<std::size_t>(problem.free_index[k]);
      fit.errors[i] = std::sqrt(gsl_matrix_get(covar.get(), k, k) * variance) * problem.scale[i];
    }
  }
  return fit;
}

}  // namespace grainwave::analytic
