// Case kind `lattice-scaling` (cross-check 3, lattice half): an FCC lattice of Hertz–Mindlin or
// power-2 contacts at hydrostatic stresses from 1 to 30 MPa; at each, the long-wave [100]
// velocities from the engine's own tangent stiffnesses — Vp = sqrt(C11/ρ), Vs = sqrt(C44/ρ),
// C11 and C44 from small affine uniaxial and shear strain increments of the Love–Weber stress —
// and K_dyn from a small hydrostatic one. Affine is exact on FCC (docs/theory.md §7.4 (f)), so the
// velocities follow F^{(n−1)/(2n)}, i.e. σ^{1/6} (Hertz, n = 3/2) and σ^{1/4} (n = 2), up to
// the finite-strain terms (density, geometry; O(ε) ≈ 1e-3 here). The log–log slope of V(σ) is
// fitted and compared with exactly 1/6 or 1/4; the exact column is docs/theory.md §7.4 (f) with
// the tangent k_n, k_t at the measured overlap and the current cube edge.
//
//   kind: lattice-scaling
//   law: hertz-mindlin            # or power-2 (the Li–Fjær unbonded state with p_a = p_b = 0)
//   stresses: [1 MPa, 2 MPa, 5 MPa, 10 MPa, 20 MPa, 30 MPa]
//   radius: 0.5 mm
//   density: 2650 kg/m3           # of the spheres
//   cells: 3
//   youngs_modulus: 70 GPa        # hertz-mindlin (and poisson_ratio); law_parameters: power-2
//
// Velocities are not picked from wave shots here: the shot on a stressed nonlinear block needs
// walls of the same law (lattice-waves does the linear block); the exponent is the point.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "analytic/lattice.hpp"
#include "results/results_folder.hpp"
#include "results/stage_columns.hpp"
#include "verification/case_kinds.hpp"
#include "verification/lattice_case_support.hpp"

namespace grainwave::verification {

namespace {

struct LatticeState {
  double pressure, vp, vs, k_dynamic;          // engine
  double vp_exact, vs_exact, k_dynamic_exact;  // docs/theory.md §7.4 (f), (g)
};

// A fresh lattice (no stored shear forces) at hydrostatic strain ε: these laws are elastic and
// path-independent along a hydrostatic path.
struct Probe {
  const lab::Lattice& lattice;
  const LatticeLaw& law;
  double radius, density;

  double pressure(double strain) const {
    dem::Simulation sim = make_lattice_simulation(lattice, radius, density, law.pair_law);
    lab::AffineLatticeLoading loading(sim, lattice, lattice.interior(lattice.cube_edge));
    return loading.pressure_at(strain);
  }

  LatticeState measure(double strain) const {
    dem::Simulation sim = make_lattice_simulation(lattice, radius, density, law.pair_law);
    lab::AffineLatticeLoading loading(sim, lattice, lattice.interior(lattice.cube_edge));
    const Eigen::Matrix3d base = strain * Eigen::Matrix3d::Identity();
    const Eigen::Matrix3d s0 = loading.stress_at(base);
    const double small = 1e-9;
    Eigen::Matrix3d uniaxial = base;
    uniaxial(0, 0) += small;
    const double c11 = (loading.stress_at(uniaxial)(0, 0) - s0(0, 0)) / small;
    Eigen::Matrix3d shear = base;
    shear(0, 1) = shear(1, 0) = 0.5 * small;
    const Eigen::Matrix3d s_shear = loading.stress_at(shear);
    const double c44 =
        (0.5 * (s_shear(0, 1) + s_shear(1, 0)) - 0.5 * (s0(0, 1) + s0(1, 0))) / small;
    // K = dP/dε_v for ε_v = 3 ε.
    const double k_dynamic =
        (loading.stress_at(base + small * Eigen::Matrix3d::Identity()).trace() - s0.trace()) /
        (9.0 * small);
    const double d0 = lattice.geometry.neighbour_distance, d = d0 * (1.0 - strain);
    const double mass = 4.0 / 3.0 * std::numbers::pi * radius * radius * radius * density;
    const double rho = analytic::fcc_density(mass, d);
    const auto contact = law.response(2.0 * radius - d);
    const analytic::Fcc100Waves waves{contact.normal_stiffness, contact.shear_stiffness, mass, d};
    return {s0.trace() / 3.0,
            std::sqrt(c11 / rho),
            std::sqrt(c44 / rho),
            k_dynamic,
            waves.longitudinal_velocity(),
            waves.transverse_velocity(),
            analytic::fcc_hydrostatic_bulk_modulus(contact.normal_stiffness, contact.normal_force,
                                                   d0, d)};
  }

  // The hydrostatic strain at which the pressure is `target` (bisection in ln ε).
  double strain_for(double target) const {
    double lo = 1e-12, hi = 1e-3;
    while (pressure(hi) < target) {
      lo = hi;
      hi *= 2.0;
      if (hi > 0.2)
        throw std::runtime_error("lattice-scaling: stress not reached below 20 % strain");
    }
    for (int i = 0; i < 60 && hi / lo > 1.0 + 1e-12; ++i) {
      const double mid = std::sqrt(lo * hi);
      (pressure(mid) < target ? lo : hi) = mid;
    }
    return std::sqrt(lo * hi);
  }
};

}  // namespace

CaseKind lattice_scaling_case_kind() {
  CaseKind kind;
  kind.name = "lattice-scaling";
  kind.summary =
      "FCC lattice (Hertz–Mindlin or power-2) from 1 to 30 MPa: log–log slope of Vp, Vs, K_dyn vs "
      "stress against exactly 1/6 or 1/4";
  kind.quantities = {"exponent_error",
                     "vs_exponent_error",
                     "k_exponent_error",
                     "vp_exponent",
                     "vs_exponent",
                     "k_exponent",
                     "max_velocity_relative_error",
                     "max_k_dynamic_relative_error"};
  kind.expected_seconds = 1.0;
  kind.prepare = [](const ConfigSection& c) -> CaseRun {
    const double radius = c.quantity("radius", Dimension::length, 0.5e-3, Bounds::positive());
    const double density = c.quantity("density", Dimension::density, 2650.0, Bounds::positive());
    const int cells = static_cast<int>(c.integer("cells", 3, 3, 20));
    const std::vector<double> stresses =
        c.quantity_list("stresses", Dimension::pressure, Bounds::positive());
    if (stresses.size() < 3) c.fail("stresses", "at least three stresses are needed for a fit");
    if (!std::is_sorted(stresses.begin(), stresses.end()) ||
        std::adjacent_find(stresses.begin(), stresses.end()) != stresses.end())
      c.fail("stresses", "must be strictly increasing");
    const LatticeLaw law = read_lattice_law(c, {"hertz-mindlin", "power-2"}, radius);
    // V ∝ σ^{(n−1)/(2n)}, K ∝ σ^{(n−1)/n}.
    const double exponent = law.name == "hertz-mindlin" ? 1.0 / 6.0 : 1.0 / 4.0;
    return [=](const CaseContext& ctx) -> Measurements {
      const lab::Lattice lattice = lab::make_lattice(
          {lab::CubicLattice::face_centred_cubic, {cells, cells, cells}, 2.0 * radius});
      const Probe probe{lattice, law, radius, density};
      results::StageTable table({results::columns::kSigmaMean, results::columns::kVp,
                                 results::columns::kVs, results::columns::kKDynamic, "Vp_exact_m_s",
                                 "Vs_exact_m_s", "K_dynamic_exact_GPa", "eps", "log10_sigma_m_MPa",
                                 "log10_Vp_m_s", "log10_Vp_exact_m_s", "log10_Vs_m_s",
                                 "log10_Vs_exact_m_s"});
      std::vector<double> p, vp, vs, k;
      double worst_velocity = 0.0, worst_k = 0.0;
      for (double target : stresses) {
        ctx.report(fmt::format("{:.3g} MPa", 1e-6 * target));
        const double strain = probe.strain_for(target);
        const LatticeState s = probe.measure(strain);
        table.add_row({1e-6 * s.pressure, s.vp, s.vs, 1e-9 * s.k_dynamic, s.vp_exact, s.vs_exact,
                       1e-9 * s.k_dynamic_exact, strain, std::log10(1e-6 * s.pressure),
                       std::log10(s.vp), std::log10(s.vp_exact), std::log10(s.vs),
                       std::log10(s.vs_exact)});
        p.push_back(s.pressure);
        vp.push_back(s.vp);
        vs.push_back(s.vs);
        k.push_back(s.k_dynamic);
        worst_velocity = std::max(
            {worst_velocity, std::abs(s.vp / s.vp_exact - 1.0), std::abs(s.vs / s.vs_exact - 1.0)});
        worst_k = std::max(worst_k, std::abs(s.k_dynamic / s.k_dynamic_exact - 1.0));
      }
      table.write(ctx.out_dir / "scaling.csv");
      const double vp_exponent = log_log_slope(p, vp), vs_exponent = log_log_slope(p, vs),
                   k_exponent = log_log_slope(p, k);
      return Measurements{{"exponent_error", std::abs(vp_exponent - exponent)},
                          {"vs_exponent_error", std::abs(vs_exponent - exponent)},
                          {"k_exponent_error", std::abs(k_exponent - 2.0 * exponent)},
                          {"vp_exponent", vp_exponent},
                          {"vs_exponent", vs_exponent},
                          {"k_exponent", k_exponent},
                          {"max_velocity_relative_error", worst_velocity},
                          {"max_k_dynamic_relative_error", worst_k}};
    };
  };
  return kind;
}

}  // namespace grainwave::verification
