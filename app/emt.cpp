// `grainwave emt`: effective-medium moduli and velocities of a dry sphere pack versus pressure
// (analytic/effective_medium.hpp, docs/theory.md §3), for given grain and pack properties.
#include <fmt/core.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analytic/effective_medium.hpp"
#include "app/command.hpp"
#include "app/output_table.hpp"
#include "verification/units.hpp"

namespace grainwave::cli {
namespace {

using verification::Dimension;

// Options are kept as text and parsed with their units once the model is known.
struct EmtArguments {
  std::string model;
  std::string porosity, coordination, coordination_gain, coordination_exponent;
  std::string pressure, pressure_to;
  int points = 0;
  bool log_spacing = false;
  std::string grain_bulk, grain_shear, grain_poisson;
  std::string grain_density = "2650 kg/m3";
  std::string shear_factor;
  std::string bond_radius_ratio;
  std::string a_k = "1.5e5 1/m", radius = "0.5 mm", b_ub = "5", bond_modulus = "4 GPa", b_b = "2";
  bool exponents = false;
  OutputFormat format = OutputFormat::text;
  CLI::App* app = nullptr;
};

double quantity(const std::string& option, const std::string& text, Dimension d) {
  try {
    return verification::parse_quantity(text, d);
  } catch (const verification::UnitError& e) {
    throw UsageError(option + ": " + e.what());
  }
}

bool given(const EmtArguments& a, const char* option) {
  return a.app->count(option) > 0;
}

// Model-specific options are errors with other models, so a typo in --model is not silent.
void reject_unused(const EmtArguments& a, const std::string& model,
                   std::initializer_list<const char*> options, const char* used_by) {
  for (const char* option : options) {
    if (given(a, option)) {
      throw UsageError(std::string(option) + " applies to " + used_by + ", not to --model " +
                       model);
    }
  }
}

analytic::EmtModel make_model(const EmtArguments& a) {
  const std::optional<analytic::EmtModel> named = analytic::emt_model_from_name(a.model);
  if (!named) throw UsageError("unknown --model '" + a.model + "'");
  analytic::EmtModel model = *named;
  const bool hertzian = a.model == "hertz-mindlin";
  const bool power2 = a.model == "power2" || a.model == "power2-bonded";
  if (!hertzian) reject_unused(a, a.model, {"--shear-factor"}, "hertz-mindlin");
  if (a.model != "digby") reject_unused(a, a.model, {"--bond-radius-ratio"}, "digby");
  if (!power2) reject_unused(a, a.model, {"--a-k", "--radius"}, "power2 and power2-bonded");
  if (a.model != "power2") reject_unused(a, a.model, {"--b-ub"}, "power2");
  if (a.model != "power2-bonded") {
    reject_unused(a, a.model, {"--bond-modulus", "--b-b"}, "power2-bonded");
  }
  if (auto* hm = std::get_if<analytic::HertzMindlin>(&model); hm && given(a, "--shear-factor")) {
    hm->shear_factor = quantity("--shear-factor", a.shear_factor, Dimension::dimensionless);
    if (!(hm->shear_factor >= 0.0 && hm->shear_factor <= 1.0)) {
      throw UsageError("--shear-factor must lie in [0, 1] (1 rough, 0 smooth)");
    }
  }
  if (auto* d = std::get_if<analytic::Digby>(&model)) {
    if (!given(a, "--bond-radius-ratio")) {
      throw UsageError(
          "--model digby needs --bond-radius-ratio a/R (radius of the initially bonded contact "
          "over the grain radius, in [0, 1); docs/theory.md gives no default)");
    }
    d->bond_radius_ratio =
        quantity("--bond-radius-ratio", a.bond_radius_ratio, Dimension::dimensionless);
    if (!(d->bond_radius_ratio >= 0.0 && d->bond_radius_ratio < 1.0)) {
      throw UsageError("--bond-radius-ratio must lie in [0, 1)");
    }
  }
  auto positive = [](const char* option, double v) {
    if (!(v > 0.0)) throw UsageError(std::string(option) + " must be positive");
    return v;
  };
  if (auto* p = std::get_if<analytic::Power2Unbonded>(&model)) {
    p->a_k = positive("--a-k", quantity("--a-k", a.a_k, Dimension::inverse_length));
    p->mean_radius = positive("--radius", quantity("--radius", a.radius, Dimension::length));
    p->b_ub = positive("--b-ub", quantity("--b-ub", a.b_ub, Dimension::dimensionless));
  }
  if (auto* p = std::get_if<analytic::Power2Bonded>(&model)) {
    p->a_k = positive("--a-k", quantity("--a-k", a.a_k, Dimension::inverse_length));
    p->mean_radius = positive("--radius", quantity("--radius", a.radius, Dimension::length));
    p->bond_modulus = quantity("--bond-modulus", a.bond_modulus, Dimension::pressure);
    if (p->bond_modulus < 0.0) throw UsageError("--bond-modulus must not be negative");
    p->b_b = positive("--b-b", quantity("--b-b", a.b_b, Dimension::dimensionless));
  }
  return model;
}

analytic::GrainProperties make_grain(const EmtArguments& a) {
  const double shear = quantity("--grain-shear", a.grain_shear, Dimension::pressure);
  const double density = quantity("--grain-density", a.grain_density, Dimension::density);
  if (!(shear > 0.0)) throw UsageError("--grain-shear must be positive");
  if (!(density > 0.0)) throw UsageError("--grain-density must be positive");
  const bool bulk = given(a, "--grain-bulk");
  const bool poisson = given(a, "--grain-poisson");
  if (bulk == poisson) {
    throw UsageError("give exactly one of --grain-bulk K0 and --grain-poisson NU");
  }
  double nu = 0.0;
  if (bulk) {
    const double k = quantity("--grain-bulk", a.grain_bulk, Dimension::pressure);
    if (!(k > 0.0)) throw UsageError("--grain-bulk must be positive");
    nu = analytic::GrainProperties::from_bulk_and_shear(k, shear, density).poisson_ratio;
  } else {
    nu = quantity("--grain-poisson", a.grain_poisson, Dimension::dimensionless);
  }
  if (!(nu > -1.0 && nu < 0.5)) {
    throw UsageError(fmt::format("grain Poisson ratio {:.4g} is outside (-1, 0.5){}", nu,
                                 bulk ? " (from --grain-bulk and --grain-shear)" : ""));
  }
  return {shear, nu, density};
}

analytic::PackProperties make_pack(const EmtArguments& a) {
  const double phi = quantity("--porosity", a.porosity, Dimension::dimensionless);
  if (!(phi > 0.0 && phi < 1.0))
    throw UsageError("--porosity must lie in (0, 1), got " + a.porosity);
  const double c0 = quantity("--coordination", a.coordination, Dimension::dimensionless);
  if (!(c0 > 0.0)) throw UsageError("--coordination must be positive");
  if (given(a, "--coordination-gain") != given(a, "--coordination-exponent")) {
    throw UsageError("--coordination-gain and --coordination-exponent go together");
  }
  if (!given(a, "--coordination-gain")) return {phi, analytic::Coordination::constant(c0)};
  const double c1 = quantity("--coordination-gain", a.coordination_gain, Dimension::dimensionless);
  const double m =
      quantity("--coordination-exponent", a.coordination_exponent, Dimension::dimensionless);
  return {phi, analytic::Coordination::power_law(c0, c1, 1e6, m)};
}

std::vector<double> pressures(const EmtArguments& a) {
  const double p0 = quantity("--pressure", a.pressure, Dimension::pressure);
  if (p0 < 0.0) throw UsageError("--pressure must not be negative, got " + a.pressure);
  if (!given(a, "--pressure-to")) {
    if (given(a, "--points") || a.log_spacing) {
      throw UsageError("--points and --log need --pressure-to");
    }
    return {p0};
  }
  const double p1 = quantity("--pressure-to", a.pressure_to, Dimension::pressure);
  if (p1 < 0.0) throw UsageError("--pressure-to must not be negative, got " + a.pressure_to);
  const int n = given(a, "--points") ? a.points : 11;
  if (n < 2) throw UsageError("--points must be at least 2");
  if (a.log_spacing && !(p0 > 0.0 && p1 > 0.0)) {
    throw UsageError("--log needs positive pressures");
  }
  std::vector<double> p;
  for (int i = 0; i < n; ++i) {
    const double w = static_cast<double>(i) / (n - 1);
    p.push_back(a.log_spacing ? p0 * std::pow(p1 / p0, w) : p0 + w * (p1 - p0));
  }
  return p;
}

// One row per pressure; the same columns in text, CSV and JSON.
OutputTable emt_table(const std::vector<analytic::EffectiveModuli>& rows,
                      const std::vector<analytic::StressExponents>* exponents) {
  std::vector<std::string> columns{"pressure_Pa", "coordination", "density_kg_m3", "K_Pa",
                                   "G_Pa",        "nu",           "Vp_m_s",        "Vs_m_s"};
  if (exponents) columns.insert(columns.end(), {"n_K", "n_G", "n_Vp", "n_Vs"});
  OutputTable table(columns);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    std::vector<OutputTable::Cell> row{r.pressure,      r.coordination,  r.density, r.bulk_modulus,
                                       r.shear_modulus, r.poisson_ratio, r.vp,      r.vs};
    if (exponents) {
      const auto& e = (*exponents)[i];
      row.insert(row.end(), {e.bulk, e.shear, e.vp, e.vs});
    }
    table.add_row(std::move(row));
  }
  return table;
}

// The inputs: grain and porosity as used (SI), every other given option as written, so a JSON
// result can be rerun from its own record.
nlohmann::json emt_inputs(const EmtArguments& a, const analytic::EmtModel& model,
                          const analytic::GrainProperties& grain,
                          const analytic::PackProperties& pack) {
  nlohmann::json in{{"model", analytic::emt_model_name(model)},
                    {"porosity", pack.porosity},
                    {"grain_shear_modulus_Pa", grain.shear_modulus},
                    {"grain_poisson_ratio", grain.poisson_ratio},
                    {"grain_density_kg_m3", grain.density}};
  for (const char* option :
       {"--coordination", "--coordination-gain", "--coordination-exponent", "--shear-factor",
        "--bond-radius-ratio", "--a-k", "--radius", "--b-ub", "--bond-modulus", "--b-b"}) {
    if (given(a, option)) in["options"][option] = a.app->get_option(option)->as<std::string>();
  }
  return in;
}

int run_emt(const EmtArguments& a) {
  const analytic::EmtModel model = make_model(a);
  const analytic::GrainProperties grain = make_grain(a);
  const analytic::PackProperties pack = make_pack(a);
  const std::vector<double> p = pressures(a);
  std::vector<analytic::EffectiveModuli> rows;
  std::vector<analytic::StressExponents> exps;
  try {
    rows = analytic::effective_moduli(model, grain, pack, p);
    for (double v : p) exps.push_back(analytic::stress_exponents(model, grain, pack, v));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }

  const OutputTable table = emt_table(rows, a.exponents ? &exps : nullptr);
  if (a.format == OutputFormat::json) {
    nlohmann::json out = json_document("emt", emt_inputs(a, model, grain, pack));
    out["rows"] = table.rows_json();
    std::cout << out.dump(2) << "\n";
  } else if (a.format == OutputFormat::csv) {
    std::cout << table.csv();
  } else {
    std::cout << fmt::format(
        "# {}: porosity {:g}, grain G = {:g} GPa, nu = {:.4g}, density {:g} kg/m3{}; pack "
        "density {:g} kg/m3; SI units below\n",
        analytic::emt_model_name(model), pack.porosity, grain.shear_modulus / 1e9,
        grain.poisson_ratio, grain.density, given(a, "--grain-density") ? "" : " (default)",
        rows.front().density);
    std::cout << table.text();
  }
  return 0;
}

const Registration kEmt{
    "emt",
    "effective-medium moduli and velocities of a dry sphere pack vs pressure (Hertz-Mindlin, "
    "Walton, Digby, the paper's power-2 law)",
    [](CLI::App& sub) -> Action {
      auto a = std::make_shared<EmtArguments>();
      a->app = &sub;
      const std::string pressure_units = verification::allowed_units(Dimension::pressure);
      std::string models;
      for (const std::string& m : analytic::emt_model_names())
        models += (models.empty() ? "" : ", ") + m;
      sub.add_option("--model", a->model, "contact model: " + models)
          ->required()
          ->check(CLI::IsMember(analytic::emt_model_names()));
      sub.add_option("--porosity", a->porosity, "porosity, in (0, 1)")->required();
      sub.add_option("--coordination", a->coordination, "coordination number C (contacts/grain)")
          ->required();
      sub.add_option("--coordination-gain", a->coordination_gain,
                     "C(P) = C + gain (P / 1 MPa)^exponent (with --coordination-exponent)");
      sub.add_option(
          "--coordination-exponent", a->coordination_exponent,
          "exponent of C(P); docs/theory.md 3.7: 1/4 for power-2, 1/3 for Hertz contacts");
      sub.add_option("--pressure", a->pressure,
                     "effective pressure, e.g. \"10 MPa\" (" + pressure_units + ")")
          ->required();
      sub.add_option("--pressure-to", a->pressure_to, "last pressure of a range");
      sub.add_option("--points", a->points, "number of pressures in the range (default 11)")
          ->check(CLI::Range(2, 1'000'000));
      sub.add_flag("--log", a->log_spacing, "space the range logarithmically");
      sub.add_option("--grain-shear", a->grain_shear, "grain shear modulus G0, e.g. \"41 GPa\"")
          ->required();
      sub.add_option("--grain-bulk", a->grain_bulk, "grain bulk modulus K0 (or --grain-poisson)");
      sub.add_option("--grain-poisson", a->grain_poisson, "grain Poisson ratio (or --grain-bulk)");
      sub.add_option("--grain-density", a->grain_density,
                     "grain density for the velocities (default 2650 kg/m3, quartz; the paper's "
                     "elements: 3310 kg/m3)");
      sub.add_option("--shear-factor", a->shear_factor,
                     "hertz-mindlin: reduced shear factor f, 1 rough (default) to 0 smooth");
      sub.add_option("--bond-radius-ratio", a->bond_radius_ratio,
                     "digby (required): bonded radius over grain radius a/R");
      sub.add_option("--a-k", a->a_k,
                     "power2, power2-bonded: a_k, an inverse length (default 1.5e5 1/m)");
      sub.add_option(
          "--radius", a->radius,
          "power2, power2-bonded: mean grain radius (default 0.5 mm; a_k carries 1/length)");
      sub.add_option("--b-ub", a->b_ub, "power2: normal/shear stiffness ratio b_ub (default 5)");
      sub.add_option("--bond-modulus", a->bond_modulus,
                     "power2-bonded: cement Young's modulus E_b (default 4 GPa)");
      sub.add_option("--b-b", a->b_b, "power2-bonded: bond stiffness ratio b_b (default 2)");
      sub.add_flag("--exponents", a->exponents,
                   "also the analytic stress exponents d ln X / d ln P of K, G, Vp, Vs");
      add_format_flags(sub, a->format);
      return [a]() { return run_emt(*a); };
    }};

}  // namespace
}  // namespace grainwave::cli
