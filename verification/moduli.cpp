#include "verification/moduli.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace grainwave::verification {

double bulk_modulus_dynamic(double rho, double vp, double vs) {
  return rho * vp * vp - 4.0 / 3.0 * rho * vs * vs;
}

double shear_modulus_dynamic(double rho, double vs) {
  return rho * vs * vs;
}

double young_modulus_dynamic(double rho, double vp, double vs) {
  const double vp2 = vp * vp, vs2 = vs * vs;
  return rho * vs2 * (3.0 * vp2 - 4.0 * vs2) / (vp2 - vs2);
}

double poisson_ratio_dynamic(double vp, double vs) {
  const double vp2 = vp * vp, vs2 = vs * vs;
  return (vp2 - 2.0 * vs2) / (2.0 * (vp2 - vs2));
}

double oedometric_modulus_dynamic(double rho, double vp) {
  return rho * vp * vp;
}

double nonelastic_compliance(double k_static, double k_dynamic) {
  return (k_dynamic - k_static) / (3.0 * k_dynamic * k_static);
}

LocalSlope local_slope(std::span<const double> x, std::span<const double> y, double x0,
                       double half_window, int degree, std::size_t first, std::size_t last) {
  if (x.size() != y.size()) throw std::invalid_argument("local_slope: x and y differ in length");
  if (degree != 1 && degree != 2) throw std::invalid_argument("local_slope: degree must be 1 or 2");
  if (!(half_window > 0.0)) throw std::invalid_argument("local_slope: half window must be > 0");
  last = std::min(last, x.size());
  std::vector<std::size_t> in;
  for (std::size_t i = first; i < last; ++i) {
    if (std::abs(x[i] - x0) <= half_window) in.push_back(i);
  }
  const std::size_t n_coef = static_cast<std::size_t>(degree) + 1;
  if (in.size() < n_coef + 1) {
    throw std::invalid_argument("local_slope: window of half-width " + std::to_string(half_window) +
                                " around " + std::to_string(x0) + " holds " +
                                std::to_string(in.size()) + " samples; need at least " +
                                std::to_string(n_coef + 1));
  }
  // Centre and scale the abscissa so the normal equations stay well conditioned.
  Eigen::MatrixXd a(in.size(), n_coef);
  Eigen::VectorXd b(in.size());
  double lo = x[in.front()], hi = lo;
  for (std::size_t k = 0; k < in.size(); ++k) {
    const double t = (x[in[k]] - x0) / half_window;
    lo = std::min(lo, x[in[k]]);
    hi = std::max(hi, x[in[k]]);
    a(k, 0) = 1.0;
    a(k, 1) = t;
    if (degree == 2) a(k, 2) = t * t;
    b(k) = y[in[k]];
  }
  if (hi - lo <= 0.0) throw std::invalid_argument("local_slope: x does not vary in the window");
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  if (qr.rank() < static_cast<Eigen::Index>(n_coef)) {
    throw std::invalid_argument("local_slope: too few distinct x values in the window");
  }
  const Eigen::VectorXd c = qr.solve(b);
  LocalSlope s;
  s.slope = c(1) / half_window;
  s.points = in.size();
  s.x_from = lo;
  s.x_to = hi;
  const double dof = static_cast<double>(in.size() - n_coef);
  if (dof > 0) {
    const double sigma2 = (a * c - b).squaredNorm() / dof;
    const Eigen::MatrixXd cov = sigma2 * (a.transpose() * a).inverse();
    s.standard_error = std::sqrt(std::max(0.0, cov(1, 1))) / half_window;
  }
  return s;
}

LocalSlope bulk_modulus_static(std::span<const double> eps_v, std::span<const double> sigma_m,
                               double eps_v0, double half_window) {
  return local_slope(eps_v, sigma_m, eps_v0, half_window);
}

LocalSlope axial_modulus_static(std::span<const double> eps_z, std::span<const double> sigma_z,
                                double eps_z0, double half_window) {
  return local_slope(eps_z, sigma_z, eps_z0, half_window);
}

LocalSlope poisson_ratio_static(std::span<const double> eps_z, std::span<const double> eps_h,
                                double eps_z0, double half_window) {
  LocalSlope s = local_slope(eps_z, eps_h, eps_z0, half_window);
  s.slope = -s.slope;
  return s;
}

double poisson_ratio_uniaxial_strain(std::span<const double> sigma_v,
                                     std::span<const double> sigma_h, double sigma_v0,
                                     double half_window) {
  const double s = local_slope(sigma_v, sigma_h, sigma_v0, half_window).slope;
  return s / (1.0 + s);
}

TriaxialSummary summarize_triaxial(std::span<const double> eps_z, std::span<const double> eps_h,
                                   std::span<const double> sigma_z, double sigma_h,
                                   double half_window) {
  if (sigma_z.empty() || eps_z.size() != sigma_z.size() || eps_h.size() != sigma_z.size()) {
    throw std::invalid_argument("summarize_triaxial: empty record or columns of unequal length");
  }
  TriaxialSummary t;
  t.peak_index =
      static_cast<std::size_t>(std::max_element(sigma_z.begin(), sigma_z.end()) - sigma_z.begin());
  t.peak_axial_stress = sigma_z[t.peak_index];
  t.peak_axial_strain = eps_z[t.peak_index];
  const double half = 0.5 * (t.peak_axial_stress - sigma_h);
  std::size_t i50 = 0;
  while (i50 < t.peak_index && sigma_z[i50] - sigma_h < half) ++i50;
  // Interpolate the strain where the differential stress crosses half its peak.
  double e50 = eps_z[i50];
  if (i50 > 0) {
    const double d0 = sigma_z[i50 - 1] - sigma_h, d1 = sigma_z[i50] - sigma_h;
    if (d1 > d0) e50 = eps_z[i50 - 1] + (half - d0) / (d1 - d0) * (eps_z[i50] - eps_z[i50 - 1]);
  }
  t.eps_z50 = e50;
  // Only the pre-peak branch enters the fits, so a post-peak point never pulls the slope.
  t.e50 = local_slope(eps_z, sigma_z, e50, half_window, 2, 0, t.peak_index + 1).slope;
  t.nu50 = -local_slope(eps_z, eps_h, e50, half_window, 2, 0, t.peak_index + 1).slope;
  return t;
}

}  // namespace grainwave::verification
