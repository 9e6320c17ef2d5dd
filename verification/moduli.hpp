#pragma once
// The measured moduli of Li & Fjær (2012), §5: static tangent moduli from a recorded
// stress–strain curve (eqs 14, 17, 18, 21, 22) and dynamic moduli from wave velocities
// (eqs 15, 19, 20, 23) and their link P (eq 24). Compression positive for stress and strain.
//
// A static tangent modulus is the slope of the record at a point. A two-point difference of a
// DEM record is noise, so the slope is a local least-squares polynomial fit over a stated window
// of the abscissa (a strain or a stress), centred on the point and one-sided at the ends.
#include <cstddef>
#include <span>
#include <string>

namespace grainwave::verification {

// ---- dynamic moduli from velocities (density rho in kg/m³, velocities in m/s, moduli in Pa)

double bulk_modulus_dynamic(double rho, double vp, double vs);   // eq (15)
double shear_modulus_dynamic(double rho, double vs);             // G = ρ V_s²
double young_modulus_dynamic(double rho, double vp, double vs);  // eq (19)
double poisson_ratio_dynamic(double vp, double vs);              // eq (20)
double oedometric_modulus_dynamic(double rho, double vp);        // eq (23), H = ρ V_p²
// eq (24): non-elastic compliance P = (K_dyn − K_stat) / (3 K_dyn K_stat), in 1/Pa.
double nonelastic_compliance(double k_static, double k_dynamic);

// ---- local slope of a record

struct LocalSlope {
  double slope = 0.0;           // dy/dx at x0
  double standard_error = 0.0;  // of the slope, from the fit residuals (0 if exactly determined)
  std::size_t points = 0;       // samples inside the window
  double x_from = 0.0, x_to = 0.0;  // the window actually used
};

// Fits y(x) by a polynomial of `degree` (1 or 2) over samples with |x − x0| ≤ half_window and
// returns the slope at x0. The record may be in any order of x (x need not be monotonic), but
// only the samples listed in [first, last) are used, so a caller restricts the fit to one branch
// (for example the pre-peak part, or the loading part before a reversal). Throws
// std::invalid_argument when the window holds fewer than degree + 2 samples or x does not vary.
LocalSlope local_slope(std::span<const double> x, std::span<const double> y, double x0,
                       double half_window, int degree = 2, std::size_t first = 0,
                       std::size_t last = static_cast<std::size_t>(-1));

// ---- the static tangent moduli of the paper, each the local slope of the named pair

// eq (14): K_static = Δσ_m / Δε_v, slope of σ_m against ε_v.
LocalSlope bulk_modulus_static(std::span<const double> eps_v, std::span<const double> sigma_m,
                               double eps_v0, double half_window);
// eq (17): E_static = Δσ_z / Δε_z (triaxial); eq (22) H_static is the same slope on a
// uniaxial-strain path.
LocalSlope axial_modulus_static(std::span<const double> eps_z, std::span<const double> sigma_z,
                                double eps_z0, double half_window);
// eq (18): ν_static = −Δε_h / Δε_z (ε_h lateral, expansion negative).
LocalSlope poisson_ratio_static(std::span<const double> eps_z, std::span<const double> eps_h,
                                double eps_z0, double half_window);
// eq (21): ν_static on a uniaxial-strain path = Δσ_h / (Δσ_h + Δσ_v), from the slope
// s = dσ_h/dσ_v as s / (1 + s); the window is in axial stress.
double poisson_ratio_uniaxial_strain(std::span<const double> sigma_v,
                                     std::span<const double> sigma_h, double sigma_v0,
                                     double half_window);

// ---- triaxial test summary (paper §3, Figs 8–9)

struct TriaxialSummary {
  double peak_axial_stress = 0.0;  // max σ_z (Pa)
  double peak_axial_strain = 0.0;  // ε_z at the peak
  std::size_t peak_index = 0;
  double e50 = 0.0;      // slope of σ_z vs ε_z at 50 % of the peak differential stress
  double nu50 = 0.0;     // slope of −ε_h vs ε_z at the same point
  double eps_z50 = 0.0;  // where they were taken
};

// From a monotonic triaxial record (σ_z, ε_z, ε_h) with confining stress σ_h: the peak, and E_50,
// ν_50 at the first pre-peak point where σ_z − σ_h reaches half the peak differential stress.
TriaxialSummary summarize_triaxial(std::span<const double> eps_z, std::span<const double> eps_h,
                                   std::span<const double> sigma_z, double sigma_h,
                                   double half_window);

}  // namespace grainwave::verification
