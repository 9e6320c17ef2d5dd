#pragma once
// Bounded nonlinear least squares: minimise χ² = Σ r_k(p)² over parameters p with lo ≤ p ≤ hi,
// for residuals that are expensive, noisy in p and best evaluated several points at once (each
// point a batch of simulations). Nothing here knows what the residuals are.
//
// The optimiser is GSL's trust-region solver (gsl_multifit_nlinear; Levenberg–Marquardt or
// dogleg) on unbounded variables t, each parameter p = lo + (hi − lo)(1 + tanh t)/2: every t maps
// into the bounds, so the solver needs none, and a bound is approached smoothly (dp/dt → 0
// there). The map is monotonic: a step too long for the bounds ends near the bound it points to
// (p = lo + (hi − lo)(1 + sin t)/2, the other usual choice, folds such a step back into the range:
// a one-parameter calibration whose first step overshot its lower bound then spent three trials,
// the trust region shrinking, within 0.01 MPa of one another). The start t0 maps to the start
// values exactly.
// The Jacobian is ours, by forward differences in p with a step that is a fixed fraction of each
// parameter's bound range (backwards where the step would leave the range): the n steps of one
// Jacobian are handed to the evaluator as one batch (the centre is the point the solver has just
// evaluated, and is not evaluated again: every point is evaluated once, cached by its exact
// value). A fixed, large step (a few % of the range rather than √ε) is what a noisy objective
// needs: the difference then measures the trend over the step, not the noise between two
// neighbouring points. The Jacobian in t is the one in p times dp/dt.
//
// Stopping (tested in p, so that a parameter near its range's middle — t ≈ 0 — is not held to a
// relative test on t): an accepted step smaller than xtol × the bound range in every parameter,
// or a trial step the shrinking trust region proposes within that of the current point or of a
// trial already rejected from it (the trial is then not evaluated: on a noisy objective the
// region shrinks around a minimum of the noise's size, and points closer than that only sample
// the noise — Levenberg–Marquardt's first rejections barely shorten its step, and two DEM
// trials 90 Pa of cohesion apart gave χ² 12.4 and 10.3); a relative χ² decrease below ftol on an
// accepted step; GSL's gradient test with gtol; or the evaluation budget spent (no new point is
// evaluated past max_evaluations).
//
// Uncertainty: the covariance of p is (J^T J)^-1 with J = ∂r/∂p (the residuals are normalised by
// their 1σ, so this is the covariance for errors of the size the σ claim), multiplied by the
// reduced χ² = χ²/(n − m) when there are more residuals n than parameters m (the σ then checked
// against the scatter the fit leaves); with n = m it is left unscaled and said so.
#include <functional>
#include <string>
#include <vector>

namespace grainwave::analytic {

struct BoundedParameter {
  std::string name;
  double start = 0.0, lo = 0.0, hi = 1.0;  // lo < start < hi
};

// One batch: the points to evaluate, and why (a trial step or a Jacobian's differences).
struct ResidualBatch {
  std::vector<std::vector<double>> points;
  enum class Purpose { trial, jacobian } purpose = Purpose::trial;
};
// Each point's residuals (r_k, normalised), in the batch's order. An exception stops the fit and
// is rethrown by bounded_least_squares.
using BatchEvaluator = std::function<std::vector<std::vector<double>>(const ResidualBatch&)>;

struct LeastSquaresOptions {
  enum class Method { levenberg_marquardt, dogleg } method = Method::levenberg_marquardt;
  int max_evaluations = 50;  // distinct points evaluated, the start and every difference included
  double xtol = 1e-3;        // step test, relative to each parameter's bound range
  double ftol = 1e-4;        // relative χ² decrease of an accepted step
  double gtol = 1e-6;        // GSL's gradient test
  double fd_step = 0.05;     // forward-difference step, relative to each bound range
};

struct LeastSquaresResult {
  // The best point: the solver's last accepted; at a budget stop, the least χ² of that point and
  // the trials evaluated after it (the budget may end before a better trial's Jacobian).
  std::vector<double> parameters;
  std::vector<double> residuals;  // there
  double chi_square = 0.0;
  int dof = 0;  // residuals − parameters
  // ∂r_k/∂p_j at the best point (rows: residuals), by the differences above.
  std::vector<std::vector<double>> jacobian;
  // Where it was taken: the best point, or the last point with one when the budget ran out
  // between the best point's acceptance and its Jacobian.
  std::vector<double> jacobian_point;
  std::vector<std::vector<double>> covariance;  // of p, scaled as said above
  std::vector<double> uncertainty;              // √diagonal; +inf where J^T J is singular
  bool covariance_scaled = false;               // by the reduced χ² (dof > 0)
  // Within max(xtol, 0.001) × range of lo or hi: the fit pressed against that bound.
  std::vector<bool> at_bound;
  int evaluations = 0, iterations = 0;
  enum class Stop { step, chi_square, gradient, max_evaluations, no_progress } stop = Stop::step;
  std::string reason;  // the stop in words
  bool converged() const {
    return stop == Stop::step || stop == Stop::chi_square || stop == Stop::gradient;
  }
};

// Throws std::invalid_argument for bad bounds, starts or options, or fewer residuals than
// parameters; rethrows what the evaluator throws.
LeastSquaresResult bounded_least_squares(const std::vector<BoundedParameter>& parameters,
                                         std::size_t residual_count, const BatchEvaluator& evaluate,
                                         const LeastSquaresOptions& options = {});

// "step", "chi-square", "gradient", "max-evaluations", "no-progress".
const char* stop_name(LeastSquaresResult::Stop stop);

}  // namespace grainwave::analytic
