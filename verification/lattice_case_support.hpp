#pragma once
// What the lattice case kinds (lattice-hydrostatic, lattice-scaling) share: the contact law of a
// lattice of equal spheres read from the case, its exact pair response, the engine simulation of
// a wall-free lattice, and the log–log slope of a measured series.
#include <functional>
#include <string>
#include <vector>

#include "analytic/contact_laws.hpp"
#include "dem/contact/law_registry.hpp"
#include "lab/lattice.hpp"
#include "verification/config.hpp"

namespace grainwave::verification {

// li-fjaer-bonded, li-fjaer-unbonded: the paper's law (eqs 1–8), bonded at zero force or not;
// power-2: its unbonded state made elastic (p_a = p_b = 0): F = k_c δ², k_s = k_c δ / b_ub;
// hertz-mindlin: F = (4/3) E* sqrt(R*) δ^{3/2}, Mindlin no-slip k_t = 8 G* a.
struct LatticeLaw {
  std::string name;
  dem::PairLaw pair_law;
  bool bonded = false;
  // Exact pair response at elastic overlap δ, and its inverse (δ for a normal force F > 0).
  std::function<analytic::ContactResponse(double overlap)> response;
  std::function<double(double force)> overlap_for_force;
  // Fraction of a normal approach that becomes plastic on loading at force F (eqs 3, 7; 0 for
  // the elastic laws).
  std::function<double(double force)> plastic_fraction;
};

// Reads `law` (one of `allowed`) and its parameters: law_parameters (Li–Fjær table, the
// Li–Fjær laws and power-2) or youngs_modulus, poisson_ratio (hertz-mindlin). ConfigError on
// mistakes.
LatticeLaw read_lattice_law(const ConfigSection& c, const std::vector<std::string>& allowed,
                            double radius);

// Every site a sphere of `radius` (density ρ_s), pair law `law`, no walls.
dem::Simulation make_lattice_simulation(const lab::Lattice& lattice, double radius, double density,
                                        const dem::PairLaw& law);

// Least-squares slope of ln y against ln x (NaN with fewer than two positive points).
double log_log_slope(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace grainwave::verification
