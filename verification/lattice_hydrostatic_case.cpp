// Case kind `lattice-hydrostatic`: hydrostatic compression of an FCC lattice with the paper's
// Li–Fjær law (bonded at zero force or unbonded) or Hertz–Mindlin, every site moved affinely
// (docs/theory.md §7.4 (g)). All 12 contacts of an interior site are alike, so the pressure, the
// static (loading) and dynamic (unloading) bulk moduli are exact:
//   P = 2√2 F/d²,  K = (1/3) dP/dε = (2√2/3)(k d0/d² + 2F d0/d³),  d = d0 (1 − ε)
// with k = k_n on unloading and (1 − f_p(F)) k_n on loading (analytic/lattice.hpp); docs/theory.md
// writes K_dyn = √2 k_n/(3R), K_stat = (1 − f_p) K_dyn, which drops the geometric terms.
//
//   kind: lattice-hydrostatic
//   law: li-fjaer-bonded          # li-fjaer-unbonded, hertz-mindlin
//   pressure: 15 MPa              # final hydrostatic stress
//   load_steps: 4000              # strain increments, about, to reach it
//   radius: 0.5 mm
//   cells: 3                      # FCC cells per axis
//   law_parameters: {...}         # Li–Fjær laws; or youngs_modulus, poisson_ratio (Hertz)
#include <fmt/core.h>

#include <cmath>
#include <limits>

#include "analytic/lattice.hpp"
#include "results/results_folder.hpp"
#include "results/stage_columns.hpp"
#include "verification/case_kinds.hpp"
#include "verification/lattice_case_support.hpp"

namespace grainwave::verification {

namespace {

// Exact hydrostatic loading path of one contact: approach u = d0 ε, elastic overlap
// dδ/du = 1 − f_p(F(δ)), integrated by RK4 on the case's own strain increments.
double exact_elastic_overlap(const LatticeLaw& law, double delta, double du) {
  auto rate = [&](double d) {
    return 1.0 - law.plastic_fraction(d > 0.0 ? law.response(d).normal_force : 0.0);
  };
  const double k1 = rate(delta), k2 = rate(delta + 0.5 * du * k1), k3 = rate(delta + 0.5 * du * k2),
               k4 = rate(delta + du * k3);
  return delta + du * (k1 + 2 * k2 + 2 * k3 + k4) / 6.0;
}

}  // namespace

CaseKind lattice_hydrostatic_case_kind() {
  CaseKind kind;
  kind.name = "lattice-hydrostatic";
  kind.summary =
      "FCC lattice under hydrostatic load (Li–Fjær or Hertz–Mindlin): P, K_static, K_dynamic vs "
      "exact (docs/theory.md 7.4 g)";
  kind.quantities = {
      "pressure_relative_error",        "k_static_relative_error", "k_dynamic_relative_error",
      "k_dynamic_physics_md_deviation", "k_ratio_error",           "bond_failures"};
  kind.expected_seconds = 1.0;
  kind.prepare = [](const ConfigSection& c) -> CaseRun {
    const double radius = c.quantity("radius", Dimension::length, 0.5e-3, Bounds::positive());
    const double target = c.quantity("pressure", Dimension::pressure, Bounds::positive());
    const int steps = static_cast<int>(c.integer("load_steps", 4000, 10, 10'000'000));
    const int cells = static_cast<int>(c.integer("cells", 3, 3, 20));
    const LatticeLaw law =
        read_lattice_law(c, {"hertz-mindlin", "li-fjaer-bonded", "li-fjaer-unbonded"}, radius);
    return [=](const CaseContext& ctx) -> Measurements {
      const double d0 = 2.0 * radius;  // spheres exactly touching at ε = 0
      const lab::Lattice lattice =
          lab::make_lattice({lab::CubicLattice::face_centred_cubic, {cells, cells, cells}, d0});
      // The density plays no part: nothing is integrated, every site is placed.
      dem::Simulation sim = make_lattice_simulation(lattice, radius, 2650.0, law.pair_law);
      lab::AffineLatticeLoading loading(sim, lattice, lattice.interior(lattice.cube_edge));
      if (law.bonded) sim.bond_touching_pairs(1e-9 * radius);

      // Increments sized so that `steps` of them reach the target with the smallest plastic
      // fraction; the loading goes on until the pressure reaches it.
      const double f_target = target * d0 * d0 / (2.0 * std::sqrt(2.0));
      const double strain_estimate =
          law.overlap_for_force(f_target) / (d0 * (1.0 - law.plastic_fraction(f_target)));
      const double de = strain_estimate / steps;
      ctx.report(fmt::format("loading to {:.3g} MPa", 1e-6 * target));
      results::StageTable table({results::columns::kEpsV, "sigma_m_dem_MPa", "sigma_m_exact_MPa"});
      double pressure = 0.0, previous = 0.0, strain = 0.0, delta_exact = 0.0;
      int step = 0;
      while (pressure < target) {
        if (++step > 20 * steps)
          throw std::runtime_error("lattice-hydrostatic: the target pressure was not reached");
        previous = pressure;
        strain = step * de;
        pressure = loading.pressure_at(strain);
        delta_exact = exact_elastic_overlap(law, delta_exact, d0 * de);
        const double d = d0 * (1.0 - strain);
        const double p_exact =
            analytic::fcc_hydrostatic_pressure(law.response(delta_exact).normal_force, d);
        if (step % std::max(1, steps / 200) == 0)
          table.add_row({3.0 * strain, 1e-6 * pressure, 1e-6 * p_exact});
      }
      table.write(ctx.out_dir / "loading.csv");
      const double d = d0 * (1.0 - strain);
      const double p_exact =
          analytic::fcc_hydrostatic_pressure(law.response(delta_exact).normal_force, d);

      // Static: the secant of the last loading step; exact: the loading tangent at the force of
      // the step's middle (the engine's explicit eq (3) takes f_p at the previous step's force).
      const double k_static = (pressure - previous) / (3.0 * de);
      const double force = pressure * d * d / (2.0 * std::sqrt(2.0));  // the engine's F
      const double d_mid = d0 * (1.0 - (strain - 0.5 * de));
      const double force_previous =
          previous * std::pow(d0 * (1.0 - (strain - de)), 2) / (2.0 * std::sqrt(2.0));
      const double force_mid = 0.5 * (force + force_previous);
      const double k_n_mid = law.response(law.overlap_for_force(force_mid)).normal_stiffness;
      const double k_static_exact = analytic::fcc_hydrostatic_bulk_modulus(
          (1.0 - law.plastic_fraction(force_previous)) * k_n_mid, force_mid, d0, d_mid);
      // Dynamic: a small elastic unloading step.
      const double unload = 1e-9;
      const double k_dynamic = (pressure - loading.pressure_at(strain - unload)) / (3.0 * unload);
      const double k_n = law.response(law.overlap_for_force(force)).normal_stiffness;
      const double k_dynamic_exact = analytic::fcc_hydrostatic_bulk_modulus(k_n, force, d0, d);
      const double k_dynamic_physics = std::sqrt(2.0) * k_n / (3.0 * radius);
      const double ratio_exact = 1.0 - law.plastic_fraction(force);

      results::StageTable moduli({results::columns::kSigmaMean, results::columns::kKStatic,
                                  results::columns::kKDynamic, "K_static_exact_GPa",
                                  "K_dynamic_exact_GPa"});
      moduli.add_row({1e-6 * pressure, 1e-9 * k_static, 1e-9 * k_dynamic, 1e-9 * k_static_exact,
                      1e-9 * k_dynamic_exact});
      moduli.write(ctx.out_dir / "moduli.csv");
      return Measurements{
          {"pressure_relative_error", std::abs(pressure / p_exact - 1.0)},
          {"k_static_relative_error", std::abs(k_static / k_static_exact - 1.0)},
          {"k_dynamic_relative_error", std::abs(k_dynamic / k_dynamic_exact - 1.0)},
          {"k_dynamic_physics_md_deviation", std::abs(k_dynamic / k_dynamic_physics - 1.0)},
          {"k_ratio_error", std::abs(k_static / k_dynamic - ratio_exact)},
          {"bond_failures", double(sim.crack_log().size())}};
    };
  };
  return kind;
}

}  // namespace grainwave::verification
