#include "verification/lattice_case_support.hpp"

#include <cmath>
#include <limits>

#include "verification/law_parameters.hpp"

namespace grainwave::verification {

LatticeLaw read_lattice_law(const ConfigSection& c, const std::vector<std::string>& allowed,
                            double radius) {
  LatticeLaw law;
  law.name = c.choice("law", allowed);
  if (law.name == "hertz-mindlin") {
    // Defaults: the law's own (dem/laws/hertz_mindlin_law.hpp), as for a case file's law section.
    dem::HertzMindlinLaw::Params p;
    p.youngs_modulus =
        c.quantity("youngs_modulus", Dimension::pressure, p.youngs_modulus, Bounds::positive());
    p.poisson_ratio = c.quantity("poisson_ratio", Dimension::dimensionless, p.poisson_ratio,
                                 Bounds{-1.0, 0.5, true, true});
    p.friction_coefficient = 10.0;  // no slip in the small increments
    law.pair_law = dem::LawChoice<dem::HertzMindlinLaw>{p};
    const double shear_modulus = p.youngs_modulus / (2.0 * (1.0 + p.poisson_ratio));
    const auto pair = analytic::HertzPair::identical(shear_modulus, p.poisson_ratio, radius);
    law.response = [pair](double overlap) {
      return analytic::ContactResponse{analytic::hertz_normal_force(pair, overlap),
                                       analytic::hertz_normal_stiffness(pair, overlap),
                                       analytic::mindlin_tangential_stiffness(pair, overlap)};
    };
    law.overlap_for_force = [pair](double f) { return analytic::hertz_overlap_for_force(pair, f); };
    law.plastic_fraction = [](double) { return 0.0; };
    return law;
  }
  dem::LiFjaerLaw::Params p;
  if (auto section = c.optional_section("law_parameters")) {
    read_law_parameters(*section, dem::LiFjaerLaw::parameters(), p);
    if (law.name == "power-2" && (section->has("p_a") || section->has("p_b")))
      section->fail(section->has("p_a") ? "p_a" : "p_b",
                    "the power-2 law is elastic: p_a and p_b are 0 for it");
  }
  if (law.name == "power-2") p.p_a = p.p_b = 0.0;
  law.bonded = law.name == "li-fjaer-bonded";
  law.pair_law = dem::LawChoice<dem::LiFjaerLaw>{p};
  const auto prepared = dem::LiFjaerLaw::prepare(p);
  // Equal spheres: r_s² / (r_1 + r_2) = R / 2.
  const double k_c = prepared.grain_stiffness * radius / 2.0;
  const double k_b = prepared.bond_stiffness * radius / 2.0;
  if (law.bonded) {
    const analytic::Power2BondedContact contact{k_c, k_b, p.b_b, p.h_p};
    law.response = [contact](double overlap) { return contact.at(overlap); };
    law.overlap_for_force = [contact](double f) { return contact.overlap_for_force(f); };
    law.plastic_fraction = [f = p.p_b](double) { return f; };  // eq (7)
  } else {
    const analytic::Power2UnbondedContact contact{k_c, p.b_ub};
    law.response = [contact](double overlap) { return contact.at(overlap); };
    law.overlap_for_force = [contact](double f) { return contact.overlap_for_force(f); };
    law.plastic_fraction = [prepared](double f) {  // eq (3)
      return prepared.p_b + prepared.fraction_numerator / (prepared.p_c * f + 1.0);
    };
  }
  return law;
}

dem::Simulation make_lattice_simulation(const lab::Lattice& lattice, double radius, double density,
                                        const dem::PairLaw& law) {
  dem::Model m;
  m.radius.assign(lattice.sites.size(), radius);
  m.density.assign(lattice.sites.size(), density);
  m.box.lo = dem::Vec3::Constant(-1.0);
  m.box.hi = dem::Vec3::Constant(1.0);
  m.wall_present.fill(false);
  m.pair_law = law;
  m.skin = 0.05 * radius;
  return dem::Simulation(std::move(m), lattice.sites);
}

double log_log_slope(const std::vector<double>& x, const std::vector<double>& y) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
    if (!(x[i] > 0.0) || !(y[i] > 0.0)) continue;
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    n += 1;
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  if (n < 2) return std::numeric_limits<double>::quiet_NaN();
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace grainwave::verification
