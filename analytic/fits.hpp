#pragma once
// Least-squares fits used to compare the DEM with the reference models and with laboratory data
// (GSL). Standard errors are the usual scaled ones: the covariance is multiplied by the residual
// variance χ²/dof, so they do not depend on the weights' absolute size.
#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "analytic/fjaer_model.hpp"

namespace grainwave::analytic {

// y = intercept + slope x (ordinary least squares).
struct LinearFit {
  double intercept, slope;
  double intercept_error, slope_error;  // standard errors
  double covariance;                    // cov(intercept, slope)
  double r_squared;
  double residual_sd;  // sqrt(Σ r² / (n − 2))
  std::size_t n;
};
LinearFit fit_linear(std::span<const double> x, std::span<const double> y);

// V = prefactor · σ^exponent, from a straight-line fit of ln V against ln σ, with a two-sided
// Student-t confidence interval on the exponent.
struct PowerLawFit {
  double prefactor, exponent;
  double exponent_error;               // standard error
  double exponent_low, exponent_high;  // confidence interval
  double confidence;
  double r_squared;  // of the log-log fit
  std::size_t n;
};
PowerLawFit fit_power_law(std::span<const double> x, std::span<const double> y,
                          double confidence = 0.95);

// How far a curve is from straight: the largest distance of a point from the chord through the
// points of smallest and largest x, over the chord's rise (0 for a line; 0.147 for y = sqrt(x)
// on [1, 15]). NaN for fewer than 3 points or no rise.
double chord_departure(std::span<const double> x, std::span<const double> y);

// The mean of a sample with its standard deviation and the two-sided Student-t confidence
// interval of the mean (seed ensembles: each member an independent specimen). n < 2: sd and the
// interval are NaN.
struct SampleMean {
  int n = 0;
  double mean = 0.0, sd = 0.0, low = 0.0, high = 0.0;
};
SampleMean sample_mean(std::span<const double> values, double confidence = 0.95);

// Eq (24) solved for 1/P: 3 K_static K_dynamic / (K_dynamic − K_static). The hydrostatic
// 1/P–σ_m line is then fit_linear(σ_m, 1/P): intercept 1/P_0, slope P_1, R².
double inverse_p_from_moduli(double k_static, double k_dynamic);

// Mohr–Coulomb envelope from peak stresses: σ_1 = UCS + N_φ σ_3 (least squares), then
// N_φ = (1 + sin φ)/(1 − sin φ), c = UCS/(2 sqrt(N_φ)); errors by linear propagation.
struct MohrCoulombFit {
  double cohesion, friction_angle;  // Pa, radians
  double cohesion_error, friction_angle_error;
  double ucs, n_phi;
  double ucs_error, n_phi_error;
  double r_squared;
  std::size_t n;
};
MohrCoulombFit fit_mohr_coulomb(std::span<const double> sigma3,
                                std::span<const double> sigma1_peak);

// A static stress–strain record for the Fjær-model fit: a path and observations of the two
// responses that the leg does not control —
//   hydrostatic: (ε_z, ε_x),  triaxial: (σ_z, ε_x),  uniaxial strain: (σ_z, σ_x)
// — at given control values (σ_m or ε_z). NaN marks a missing response. noise_1, noise_2 are the
// measurement standard deviations used as weights.
struct FjaerRecord {
  struct Observation {
    int leg;
    double control;
    double response_1, response_2;
  };
  FjaerPath path;
  std::vector<Observation> observations;  // per leg in the leg's loading order
  double noise_1 = 1.0, noise_2 = 1.0;
};

// The record's path with an output at each of its observations (in the observations' order per
// leg); a leg without observations runs with one sample. What fit_fjaer runs the model on.
FjaerPath observation_path(const FjaerRecord& record);

// Fitted: 1/P_0, P_1, D, β_d (those marked free); the others stay at their initial values.
struct FjaerFit {
  FjaerParameters parameters;
  std::array<double, 4> values;  // 1/P_0 [Pa], P_1, D [√Pa], β_d
  std::array<double, 4> errors;  // standard errors (NaN for fixed parameters)
  double chi_squared;            // Σ weighted residual²
  int degrees_of_freedom;
  int iterations;
  bool converged;
  std::string status;
};
FjaerFit fit_fjaer(std::span<const FjaerRecord> records, const FjaerParameters& initial,
                   const DynamicModuli& dynamic,
                   std::array<bool, 4> free = {true, true, true, true},
                   FjaerSolverOptions options = {});

// The responses a record observes on one leg kind, from a model sample (see FjaerRecord).
std::array<double, 2> fjaer_responses(const FjaerSample& sample);

}  // namespace grainwave::analytic
