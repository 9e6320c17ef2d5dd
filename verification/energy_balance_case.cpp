// Case kind `energy-balance` (cross-check 10, numerics): the engine's energy budget
// (dem::EnergyBudget) closes on a loaded specimen. Over a case's stress path the work done by the
// walls on the particles equals the change of kinetic and stored elastic energy plus what local
// damping, Coulomb slip, the contact dashpots, plastic displacements and bond failures took:
//
//   W_boundary + E_mass_scaling = Δ(E_kinetic + E_elastic) + D_damping + D_friction + D_viscous
//                                 + D_plastic + E_bond_failure
//
// (E_mass_scaling: the kinetic energy density scaling adds when it changes masses at the bodies'
// velocities, dem::EnergyBudget::mass_scaling; 0 without density scaling.)
//
// Every term is accumulated by the engine independently (elastic from the laws'
// elastic_energy(), the losses from the laws' and the integrator's own increments), so the
// balance is a test of all of them and of the leapfrog bookkeeping. Energies are counted from
// the end of the first step (one step with the walls at rest, the pack's initial elastic
// energy then known).
//
//   energy_balance_error       |W − Δ(K + U) − D| / |W| at the end of the path
//   energy_balance_error_max   the largest of the same at the stages with |W| >= 10 % of the
//                              final |W| (earlier stages: too little work for a relative figure)
//   boundary_work_J, kinetic_change_J, elastic_change_J, damping_J, friction_J, viscous_J,
//   plastic_J, bond_failure_J, mass_scaling_J
//   friction_fraction, viscous_fraction, damping_fraction, plastic_fraction,
//   bond_failure_fraction,
//   mass_scaling_fraction      each term over W (which terms the check exercised)
//   cracks                     bond failures over the path
//   stages, steps
//   and DIR/<case>/energy.csv: the budget at every stage (write_balances)
//
//   kind: energy-balance
//   case: {...a case file: specimen (generated), law, wall_law, path, stages, numerics...}
//
// Laws with stored elastic energy (elastic_energy(): hertz-mindlin, linear, li-fjaer) for pairs
// and walls; another would leave its stored energy out, so the kind refuses it. The Li–Fjær
// law's energies: dem/laws/li_fjaer_law.hpp (its incremental shear and bending springs, whose
// stiffness follows δ, are not exactly conservative: part of the residual).
#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>

#include "common/nan.hpp"
#include "dem/contact/law_registry.hpp"
#include "lab/stress_path.hpp"
#include "verification/case_file.hpp"
#include "verification/case_kinds.hpp"
#include "verification/case_runner.hpp"
#include "verification/stress_path_case.hpp"

namespace grainwave::verification {

namespace {

template <class Variant>
bool has_elastic_energy(const Variant& law) {
  return std::visit(
      [](const auto& choice) {
        using L = typename std::decay_t<decltype(choice)>::Law;
        return dem::LawWithElasticEnergy<L>;
      },
      law);
}

// "(allowed: a, b)": the laws of Variant that store elastic energy.
template <class Variant>
std::string laws_with_elastic_energy() {
  const auto names =
      dem::law_names<Variant>([]<class L>() { return dem::LawWithElasticEnergy<L>; });
  return fmt::format("(allowed: {})", fmt::join(names, ", "));
}

struct Balance {
  double work = 0, kinetic = 0, elastic = 0, damping = 0, friction = 0, viscous = 0, plastic = 0,
         bond_failure = 0, mass_scaling = 0;
  double error() const {
    const double residual =
        work + mass_scaling -
        (kinetic + elastic + damping + friction + viscous + plastic + bond_failure);
    return work != 0.0 ? std::abs(residual) / std::abs(work) : kNaN;
  }
};

Balance balance_since(const dem::EnergyBudget& start, const dem::EnergyBudget& now) {
  return {now.boundary_work - start.boundary_work,
          now.kinetic - start.kinetic,
          now.elastic - start.elastic,
          now.damping - start.damping,
          now.friction - start.friction,
          now.viscous - start.viscous,
          now.plastic - start.plastic,
          now.bond_failure - start.bond_failure,
          now.mass_scaling - start.mass_scaling};
}

// DIR/<case>/energy.csv: every term of the budget at every stage (J, from the path's start) and
// the balance error, so that a failing stage can be read off.
void write_balances(const std::vector<Balance>& stages, const std::vector<double>& cracks,
                    const std::filesystem::path& file) {
  results::StageTable t({"stage", "boundary_work_J", "kinetic_change_J", "elastic_change_J",
                         "damping_J", "friction_J", "viscous_J", "plastic_J", "bond_failure_J",
                         "mass_scaling_J", "balance_error", "cracks"});
  for (std::size_t i = 0; i < stages.size(); ++i) {
    const Balance& b = stages[i];
    t.add_row({double(i), b.work, b.kinetic, b.elastic, b.damping, b.friction, b.viscous, b.plastic,
               b.bond_failure, b.mass_scaling, b.error(), cracks[i]});
  }
  t.write(file);
}

}  // namespace

CaseKind energy_balance_case_kind() {
  CaseKind kind;
  kind.name = "energy-balance";
  kind.summary =
      "energy budget closes: boundary work = Δ(kinetic + elastic) + damping + friction + viscous "
      "+ plastic + bond-failure losses over a stress path";
  kind.quantities = {"energy_balance_error",
                     "energy_balance_error_max",
                     "boundary_work_J",
                     "kinetic_change_J",
                     "elastic_change_J",
                     "damping_J",
                     "friction_J",
                     "viscous_J",
                     "plastic_J",
                     "bond_failure_J",
                     "mass_scaling_J",
                     "friction_fraction",
                     "viscous_fraction",
                     "damping_fraction",
                     "plastic_fraction",
                     "bond_failure_fraction",
                     "mass_scaling_fraction",
                     "cracks",
                     "stages",
                     "steps"};
  kind.expected_seconds = 10.0;
  kind.warms_up = true;
  kind.note = [](const std::string& quantity, const Measurements& m) -> std::string {
    if (quantity != "energy_balance_error" && quantity != "energy_balance_error_max") return {};
    auto at = [&](const char* key) { return m.count(key) ? m.at(key) : kNaN; };
    return fmt::format(
        "W = {:.4g} J; ΔK = {:.3g} J, ΔU = {:.4g} J, damping {:.4g} J, friction {:.4g} J, "
        "viscous {:.4g} J, plastic {:.4g} J, bond failures {:.4g} J; density scaling's mass "
        "changes {:.3g} J",
        at("boundary_work_J"), at("kinetic_change_J"), at("elastic_change_J"), at("damping_J"),
        at("friction_J"), at("viscous_J"), at("plastic_J"), at("bond_failure_J"),
        at("mass_scaling_J"));
  };
  kind.prepare = [](const ConfigSection& c) -> CaseRun {
    const CaseSpec spec = read_case(c.section("case"), CaseUse::suite);
    if (spec.source != CaseSpec::Source::generate)
      c.fail("case", "energy-balance needs a generated specimen (specimen.source: generate)");
    const ConfigSection case_section = c.section("case");
    if (!has_elastic_energy(spec.pair_law))
      case_section.fail("law", "energy-balance needs a pair law with stored elastic energy " +
                                   laws_with_elastic_energy<dem::PairLaw>());
    if (!has_elastic_energy(spec.wall_law))
      case_section.fail("wall_law", "energy-balance needs a wall law with stored elastic energy " +
                                        laws_with_elastic_energy<dem::WallLaw>());
    return [spec](const CaseContext& ctx) -> Measurements {
      const lab::Specimen specimen = suite_specimen(spec, ctx);
      if (ctx.warm_up) return {};
      dem::Simulation sim = case_simulation(specimen, spec, ctx.threads);
      sim.controls().track_energy = true;
      sim.step();  // walls at rest: the initial elastic energy is evaluated, no work done
      const dem::EnergyBudget start = sim.energy();
      lab::StressPath path(spec.segments, spec.stages, spec.path_controls);
      std::vector<Balance> stages;
      std::vector<double> cracks;
      path.run(sim, [&](dem::Simulation& s, const lab::StageEvent& ev) {
        stages.push_back(balance_since(start, s.energy()));
        cracks.push_back(double(s.crack_log().size()));
        ctx.report(fmt::format("stage {}: balance error {:.2e}", ev.stage, stages.back().error()));
      });
      const Balance end = balance_since(start, sim.energy());
      write_balances(stages, cracks, ctx.out_dir / "energy.csv");
      double worst = end.error();
      for (const Balance& b : stages)
        if (std::abs(b.work) >= 0.1 * std::abs(end.work) && !(b.error() <= worst))
          worst = b.error();
      auto fraction = [&](double loss) { return end.work != 0.0 ? loss / end.work : kNaN; };
      return Measurements{{"energy_balance_error", end.error()},
                          {"energy_balance_error_max", worst},
                          {"boundary_work_J", end.work},
                          {"kinetic_change_J", end.kinetic},
                          {"elastic_change_J", end.elastic},
                          {"damping_J", end.damping},
                          {"friction_J", end.friction},
                          {"viscous_J", end.viscous},
                          {"plastic_J", end.plastic},
                          {"bond_failure_J", end.bond_failure},
                          {"mass_scaling_J", end.mass_scaling},
                          {"friction_fraction", fraction(end.friction)},
                          {"viscous_fraction", fraction(end.viscous)},
                          {"damping_fraction", fraction(end.damping)},
                          {"plastic_fraction", fraction(end.plastic)},
                          {"bond_failure_fraction", fraction(end.bond_failure)},
                          {"mass_scaling_fraction", fraction(end.mass_scaling)},
                          {"cracks", double(sim.crack_log().size())},
                          {"stages", double(stages.size())},
                          {"steps", double(sim.step_count())}};
    };
  };
  return kind;
}

}  // namespace grainwave::verification
