// The bounded least-squares driver (analytic/least_squares.hpp) on functions with known minima:
// an exponential decay fitted to its own exact samples (bounds inactive: the minimum is χ² = 0
// at the true parameters), Rosenbrock's valley with a bound cutting it (the minimum then sits on
// the bound, at a point known in closed form), and a straight line whose covariance is known
// exactly (a linear model: forward differences are exact, so the covariance must match the
// normal equations'). The batches it hands out, its evaluation budget and its refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <stdexcept>
#include <vector>

#include "analytic/least_squares.hpp"

namespace ga = grainwave::analytic;

namespace {

// Each point of a batch through f, with a log of the batches.
struct Recorder {
  std::function<std::vector<double>(const std::vector<double>&)> f;
  std::vector<ga::ResidualBatch> batches;
  ga::BatchEvaluator evaluator() {
    return [this](const ga::ResidualBatch& b) {
      batches.push_back(b);
      std::vector<std::vector<double>> out;
      for (const auto& p : b.points) out.push_back(f(p));
      return out;
    };
  }
};

// y = A exp(-λ x) + c at 12 points on [0, 3], residuals with σ = 0.01.
std::vector<double> decay_residuals(const std::vector<double>& p) {
  std::vector<double> r;
  for (int i = 0; i < 12; ++i) {
    const double x = 0.25 * i;
    const double truth = 5.0 * std::exp(-1.5 * x) + 1.0;
    r.push_back((p[0] * std::exp(-p[1] * x) + p[2] - truth) / 0.01);
  }
  return r;
}

}  // namespace

// Started 40-60 % off, bounds far from the answer: the exact parameters. Exact data make the
// minimum χ² = 0, where an approximate (forward-difference) Jacobian still converges to the root;
// the step tolerance 1e-9 of the ranges (~1e-8 absolute) bounds what is left, so 1e-6 is the
// tolerance, with margin.
TEST(LeastSquares, RecoversAnExponentialDecayWithTheBoundsInactive) {
  Recorder rec{decay_residuals, {}};
  ga::LeastSquaresOptions o;
  o.xtol = 1e-9;
  o.ftol = 0.0;
  o.max_evaluations = 400;
  const ga::LeastSquaresResult r = ga::bounded_least_squares(
      {{"A", 3.0, 0.5, 20.0}, {"lambda", 0.6, 0.1, 10.0}, {"c", 0.5, -5.0, 5.0}}, 12,
      rec.evaluator(), o);
  EXPECT_TRUE(r.converged()) << r.reason;
  EXPECT_NEAR(r.parameters[0], 5.0, 1e-6);
  EXPECT_NEAR(r.parameters[1], 1.5, 1e-6);
  EXPECT_NEAR(r.parameters[2], 1.0, 1e-6);
  EXPECT_LT(r.chi_square, 1e-6);
  EXPECT_EQ(r.dof, 9);
  EXPECT_TRUE(r.covariance_scaled);
  for (bool b : r.at_bound) EXPECT_FALSE(b);
  EXPECT_LE(r.evaluations, o.max_evaluations);
}

// Rosenbrock, r = (10 (y − x²), 1 − x), minimum (1, 1); with x ≤ 0.5 the minimum is on the bound
// at (0.5, 0.25) (y = x² zeroes the first residual for any x, leaving (1 − x)², least at the
// largest x allowed), χ² = 0.25. The transform approaches a bound as t → ∞, the distance
// shrinking like e^(-2t): the steps toward it shrink with it, and 1e-4 in x is a distance the
// solver covers in a few steps of t ~ 1 before a step test of 1e-8 of the range stops it.
TEST(LeastSquares, StopsOnAnActiveBoundOfRosenbrocksValley) {
  Recorder rec{[](const std::vector<double>& p) {
                 return std::vector<double>{10.0 * (p[1] - p[0] * p[0]), 1.0 - p[0]};
               },
               {}};
  ga::LeastSquaresOptions o;
  o.xtol = 1e-8;
  o.ftol = 0.0;
  o.max_evaluations = 600;
  const ga::LeastSquaresResult r = ga::bounded_least_squares(
      {{"x", -1.2, -2.0, 0.5}, {"y", 1.0, -1.0, 2.0}}, 2, rec.evaluator(), o);
  EXPECT_NEAR(r.parameters[0], 0.5, 1e-4) << r.reason;
  EXPECT_NEAR(r.parameters[1], 0.25, 1e-3);
  EXPECT_NEAR(r.chi_square, 0.25, 1e-3);
  EXPECT_LE(r.parameters[0], 0.5);
  EXPECT_TRUE(r.at_bound[0]);
  EXPECT_FALSE(r.at_bound[1]);
  EXPECT_EQ(r.dof, 0);
  EXPECT_FALSE(r.covariance_scaled);  // n = m: unscaled
}

// A straight line through noisy points: the fit and its covariance are the weighted normal
// equations' (exact to rounding: differences of a linear function are exact), the covariance
// scaled by χ²/dof.
TEST(LeastSquares, LinearModelCovarianceIsTheNormalEquationsScaledByReducedChiSquare) {
  std::mt19937_64 rng(42);
  std::normal_distribution<double> noise(0.0, 0.2);
  std::vector<double> x, y;
  for (int i = 0; i < 10; ++i) {
    x.push_back(i);
    y.push_back(1.0 + 0.5 * i + noise(rng));
  }
  const double sigma = 0.2;
  Recorder rec{[&](const std::vector<double>& p) {
                 std::vector<double> r;
                 for (std::size_t i = 0; i < x.size(); ++i)
                   r.push_back((p[0] + p[1] * x[i] - y[i]) / sigma);
                 return r;
               },
               {}};
  ga::LeastSquaresOptions o;
  o.xtol = 1e-10;
  o.ftol = 0.0;
  o.max_evaluations = 200;
  const ga::LeastSquaresResult r = ga::bounded_least_squares(
      {{"a", 0.0, -5.0, 5.0}, {"b", 1.0, -2.0, 2.0}}, x.size(), rec.evaluator(), o);
  // Normal equations of the weighted line.
  double s = 0, sx = 0, sxx = 0, sy = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double w = 1.0 / (sigma * sigma);
    s += w, sx += w * x[i], sxx += w * x[i] * x[i], sy += w * y[i], sxy += w * x[i] * y[i];
  }
  const double det = s * sxx - sx * sx;
  const double a = (sxx * sy - sx * sxy) / det, b = (s * sxy - sx * sy) / det;
  double chi2 = 0;
  for (std::size_t i = 0; i < x.size(); ++i) chi2 += std::pow((a + b * x[i] - y[i]) / sigma, 2);
  const double scale = chi2 / 8.0;
  EXPECT_NEAR(r.parameters[0], a, 1e-7);
  EXPECT_NEAR(r.parameters[1], b, 1e-7);
  EXPECT_NEAR(r.chi_square, chi2, 1e-7 * chi2);
  EXPECT_TRUE(r.covariance_scaled);
  EXPECT_NEAR(r.covariance[0][0], sxx / det * scale, 1e-6 * sxx / det * scale);
  EXPECT_NEAR(r.covariance[1][1], s / det * scale, 1e-6 * s / det * scale);
  EXPECT_NEAR(r.covariance[0][1], -sx / det * scale, 1e-6 * sx / det * scale);
  EXPECT_NEAR(r.uncertainty[1], std::sqrt(s / det * scale), 1e-6);
}

// Every point is evaluated once; a Jacobian is one batch of m points (its centre was the trial
// just evaluated), a trial one point; the budget is never exceeded, and a spent budget says so.
TEST(LeastSquares, BatchesAreOneTrialOrOneJacobianAndTheBudgetHolds) {
  Recorder rec{decay_residuals, {}};
  ga::LeastSquaresOptions o;
  o.max_evaluations = 12;
  o.ftol = 0.0;
  o.xtol = 1e-12;
  const ga::LeastSquaresResult r = ga::bounded_least_squares(
      {{"A", 3.0, 0.5, 20.0}, {"lambda", 0.6, 0.1, 10.0}, {"c", 0.5, -5.0, 5.0}}, 12,
      rec.evaluator(), o);
  EXPECT_EQ(r.stop, ga::LeastSquaresResult::Stop::max_evaluations);
  EXPECT_FALSE(r.converged());
  std::set<std::vector<double>> seen;
  int total = 0;
  ASSERT_GE(rec.batches.size(), 2u);
  EXPECT_EQ(rec.batches[0].points.size(), 1u);  // the start
  EXPECT_EQ(rec.batches[1].points.size(), 3u);  // its Jacobian
  for (const ga::ResidualBatch& b : rec.batches) {
    EXPECT_EQ(b.points.size(), b.purpose == ga::ResidualBatch::Purpose::jacobian ? 3u : 1u);
    for (const auto& p : b.points) EXPECT_TRUE(seen.insert(p).second);
    total += static_cast<int>(b.points.size());
  }
  EXPECT_EQ(total, r.evaluations);
  EXPECT_LE(r.evaluations, 12);
  // The best point is no worse than any trial evaluated after the last Jacobian (the budget may
  // end between a better trial and its Jacobian).
  auto chi2 = [](const std::vector<double>& p) {
    double c = 0.0;
    for (double v : decay_residuals(p)) c += v * v;
    return c;
  };
  for (auto b = rec.batches.rbegin(); b != rec.batches.rend(); ++b) {
    if (b->purpose == ga::ResidualBatch::Purpose::jacobian) break;
    EXPECT_LE(r.chi_square, chi2(b->points[0]));
  }
  // Replayed, the same points in the same order: the driver is deterministic.
  Recorder again{decay_residuals, {}};
  (void)ga::bounded_least_squares(
      {{"A", 3.0, 0.5, 20.0}, {"lambda", 0.6, 0.1, 10.0}, {"c", 0.5, -5.0, 5.0}}, 12,
      again.evaluator(), o);
  ASSERT_EQ(again.batches.size(), rec.batches.size());
  for (std::size_t i = 0; i < rec.batches.size(); ++i)
    EXPECT_EQ(again.batches[i].points, rec.batches[i].points);
}

TEST(LeastSquares, RefusesBadInputAndPassesTheEvaluatorsErrorOn) {
  Recorder rec{decay_residuals, {}};
  EXPECT_THROW(ga::bounded_least_squares({{"A", 3.0, 5.0, 1.0}}, 12, rec.evaluator()),
               std::invalid_argument);
  EXPECT_THROW(ga::bounded_least_squares({{"A", 0.5, 0.5, 20.0}}, 12, rec.evaluator()),
               std::invalid_argument);  // the start on a bound
  EXPECT_THROW(ga::bounded_least_squares({{"a", 1, 0, 2}, {"b", 1, 0, 2}}, 1, rec.evaluator()),
               std::invalid_argument);  // fewer residuals than parameters
  ga::LeastSquaresOptions o;
  o.fd_step = 0.0;
  EXPECT_THROW(ga::bounded_least_squares({{"A", 3.0, 0.5, 20.0}}, 12, rec.evaluator(), o),
               std::invalid_argument);
  const ga::BatchEvaluator failing =
      [](const ga::ResidualBatch&) -> std::vector<std::vector<double>> {
    throw std::runtime_error("run failed");
  };
  EXPECT_THROW(ga::bounded_least_squares({{"A", 3.0, 0.5, 20.0}}, 12, failing), std::runtime_error);
}

// A budget below the start and its Jacobian (`grainwave calibrate --max-evaluations 1`): the
// start alone, said so, its uncertainty unknown (infinite).
TEST(LeastSquares, ABudgetOfOneEvaluatesTheStartAlone) {
  Recorder rec{decay_residuals, {}};
  ga::LeastSquaresOptions o;
  o.max_evaluations = 1;
  const ga::LeastSquaresResult r = ga::bounded_least_squares(
      {{"A", 3.0, 0.5, 20.0}, {"lambda", 0.6, 0.1, 10.0}, {"c", 0.5, -5.0, 5.0}}, 12,
      rec.evaluator(), o);
  EXPECT_EQ(r.stop, ga::LeastSquaresResult::Stop::max_evaluations);
  EXPECT_EQ(r.evaluations, 1);
  ASSERT_EQ(rec.batches.size(), 1u);
  EXPECT_EQ(r.parameters, rec.batches[0].points[0]);
  EXPECT_NEAR(r.parameters[0], 3.0, 1e-12);
  EXPECT_EQ(r.residuals, decay_residuals(r.parameters));
  EXPECT_TRUE(std::isinf(r.uncertainty[0]));
  EXPECT_TRUE(r.jacobian.empty());
}

// Parameters of unlike sizes — a modulus in Pa beside a dimensionless exponent, Jacobian columns
// ~1e-9 and ~1 — still give the covariance (the rank test works in units of each range): the
// line y = a x^b at a = 2 GPa, b = 0.5 with 2 % noise, against the same fit in GPa.
TEST(LeastSquares, CovarianceOfParametersOfUnlikeSizes) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.02);
  std::vector<double> x, y;
  for (int i = 1; i <= 8; ++i) {
    x.push_back(i);
    y.push_back(2.0 * std::sqrt(double(i)) * (1.0 + noise(rng)));  // in GPa
  }
  auto fit = [&](double unit) {
    Recorder rec{[&, unit](const std::vector<double>& p) {
                   std::vector<double> r;
                   for (std::size_t i = 0; i < x.size(); ++i)
                     r.push_back((p[0] / unit * std::pow(x[i], p[1]) - y[i]) / 0.04);
                   return r;
                 },
                 {}};
    ga::LeastSquaresOptions o;
    o.xtol = 1e-10;
    o.ftol = 0.0;
    o.max_evaluations = 300;
    return ga::bounded_least_squares(
        {{"a", 1.0 * unit, 0.1 * unit, 10.0 * unit}, {"b", 0.3, 0.0, 2.0}}, x.size(),
        rec.evaluator(), o);
  };
  const ga::LeastSquaresResult pa = fit(1e9), gpa = fit(1.0);
  ASSERT_TRUE(std::isfinite(pa.uncertainty[0]));
  ASSERT_TRUE(std::isfinite(pa.uncertainty[1]));
  EXPECT_NEAR(pa.parameters[0] / 1e9, gpa.parameters[0], 1e-6);
  EXPECT_NEAR(pa.uncertainty[0] / 1e9, gpa.uncertainty[0], 1e-3 * gpa.uncertainty[0]);
  EXPECT_NEAR(pa.uncertainty[1], gpa.uncertainty[1], 1e-3 * gpa.uncertainty[1]);
}
