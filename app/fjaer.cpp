// `grainwave fjaer`: Fjær's elastic / non-elastic model along a laboratory stress path
// (analytic/fjaer_model.hpp, docs/theory.md §4): stresses, strains, static and dynamic moduli, P,
// 1/P.
#include <fmt/core.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "analytic/fjaer_model.hpp"
#include "app/command.hpp"
#include "app/output_table.hpp"
#include "verification/units.hpp"

namespace grainwave::cli {
namespace {

using verification::Dimension;

struct FjaerArguments {
  std::string path;
  std::string initial_stress;
  std::vector<std::string> targets;
  int points = 50;
  bool stop_at_peak = false;
  std::string inv_p0 = "1 GPa", p1 = "2300", d = "350 sqrt(MPa)", beta_d = "1.5", nu_a = "0",
              kappa_u = "1";
  std::string sigma_ref = "mean";
  bool no_term_a = false, no_term_b = false;
  std::string e0 = "3 GPa", e1 = "2.2 GPa", e_exponent = "0.5", nu_d = "0.18";
  std::string dynamic_table;
  std::string solver = "cvode";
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

// Axial strain as a fraction or in percent ("1.5%").
double strain(const std::string& text) {
  return quantity("--to", text, Dimension::dimensionless);
}

// A table of dynamic moduli: the JSON `grainwave emt --json` prints, or a CSV with a header
// naming the stress, E and ν columns (or K and G, as `grainwave emt --csv` prints) with units.
analytic::DynamicModuli read_table(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw UsageError("--dynamic-table: cannot open '" + file + "'");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  std::vector<double> stress, e, nu;
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '{') {
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(text);
      for (const auto& row : j.at("rows")) {
        const double k = row.at("K_Pa").get<double>();
        const double g = row.at("G_Pa").get<double>();
        stress.push_back(row.at("pressure_Pa").get<double>());
        e.push_back(9.0 * k * g / (3.0 * k + g));
        nu.push_back((3.0 * k - 2.0 * g) / (2.0 * (3.0 * k + g)));
      }
    } catch (const nlohmann::json::exception& ex) {
      throw UsageError("--dynamic-table " + file +
                       ": expected the JSON of `grainwave emt --json` "
                       "({\"rows\": [{pressure_Pa, K_Pa, G_Pa, ...}]}): " +
                       ex.what());
    }
  } else {
    // CSV: header with one stress column (sigma_m_Pa, sigma_m_MPa, pressure_Pa, pressure_MPa),
    // one E column (E_dynamic_Pa, E_dynamic_GPa) and one nu column (nu_dynamic).
    std::istringstream lines(text);
    std::string line;
    std::getline(lines, line);
    std::vector<std::string> names;
    std::istringstream header(line);
    for (std::string cell; std::getline(header, cell, ',');) {
      while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.pop_back();
      while (!cell.empty() && cell.front() == ' ') cell.erase(cell.begin());
      names.push_back(cell);
    }
    int is = -1, ie = -1, inu = -1, ik = -1, ig = -1;
    double s_scale = 1.0, e_scale = 1.0;
    for (int i = 0; i < static_cast<int>(names.size()); ++i) {
      const std::string& n = names[static_cast<std::size_t>(i)];
      if (n == "sigma_m_Pa" || n == "pressure_Pa") is = i;
      if (n == "sigma_m_MPa" || n == "pressure_MPa") is = i, s_scale = 1e6;
      if (n == "E_dynamic_Pa") ie = i;
      if (n == "E_dynamic_GPa") ie = i, e_scale = 1e9;
      if (n == "nu_dynamic") inu = i;
      if (n == "K_Pa") ik = i;  // `grainwave emt --csv`
      if (n == "G_Pa") ig = i;
    }
    const bool from_k_g = (ie < 0 || inu < 0) && ik >= 0 && ig >= 0;
    if (is < 0 || ((ie < 0 || inu < 0) && !from_k_g)) {
      throw UsageError("--dynamic-table " + file +
                       ": the CSV header needs a stress column (sigma_m_Pa, sigma_m_MPa, "
                       "pressure_Pa or pressure_MPa), and E_dynamic_Pa or E_dynamic_GPa with "
                       "nu_dynamic, or K_Pa with G_Pa (`grainwave emt --csv`)");
    }
    int line_number = 1;
    while (std::getline(lines, line)) {
      ++line_number;
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      std::vector<std::string> cells;
      std::istringstream row(line);
      for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
      if (cells.size() != names.size())
        throw UsageError(fmt::format("--dynamic-table {} line {}: {} fields, the header has {}",
                                     file, line_number, cells.size(), names.size()));
      // The whole cell a plain number in the column's unit ("5 kPa" or "10abc" are not).
      auto cell = [&](int i, double scale) {
        std::string text = cells[static_cast<std::size_t>(i)];
        while (!text.empty() && (text.back() == '\r' || text.back() == ' ')) text.pop_back();
        std::size_t used = 0;
        double v = 0.0;
        try {
          v = std::stod(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used == 0 || used != text.size() || !std::isfinite(v))
          throw UsageError(fmt::format(
              "--dynamic-table {} line {}: column '{}' is '{}', not a plain number (its unit is "
              "the header's)",
              file, line_number, names[static_cast<std::size_t>(i)], text));
        return v * scale;
      };
      stress.push_back(cell(is, s_scale));
      if (from_k_g) {
        const double k = cell(ik, 1.0), g = cell(ig, 1.0);
        e.push_back(9.0 * k * g / (3.0 * k + g));
        nu.push_back((3.0 * k - 2.0 * g) / (2.0 * (3.0 * k + g)));
      } else {
        e.push_back(cell(ie, e_scale));
        nu.push_back(cell(inu, 1.0));
      }
    }
  }
  try {
    return analytic::DynamicModuli::table(stress, e, nu);
  } catch (const std::invalid_argument& ex) {
    throw UsageError("--dynamic-table " + file + ": " + ex.what());
  }
}

// --path is checked against the three names before this runs.
analytic::LegKind leg_kind(const std::string& name) {
  return analytic::leg_kind_from_name(name).value();
}

// Spellings before the options became kebab-case, refused with the new name.
constexpr std::pair<const char*, const char*> kRenamedOptions[] = {
    {"--inv-P0", "--inv-p0"}, {"--P1", "--p1"}, {"--D", "--d"},
    {"--E0", "--e0"},         {"--E1", "--e1"}, {"--E-exponent", "--e-exponent"}};

// Every sample, one row; the same columns in the CSV, the JSON and (a subset) the text.
OutputTable fjaer_table(const analytic::FjaerResult& result) {
  OutputTable table({"leg",         "event",        "sigma_z_Pa",   "sigma_x_Pa",  "sigma_m_Pa",
                     "eps_z",       "eps_x",        "eps_v",        "gamma",       "E_dynamic_Pa",
                     "nu_dynamic",  "K_dynamic_Pa", "H_dynamic_Pa", "K_static_Pa", "E_static_Pa",
                     "H_static_Pa", "nu_static",    "P_per_Pa",     "inv_P_Pa",    "q",
                     "chi_a",       "chi_b"});
  for (const auto& s : result.samples) {
    table.add_row({static_cast<long long>(s.leg),
                   std::string(analytic::event_name(s.event)),
                   s.sigma_z,
                   s.sigma_x,
                   s.sigma_m,
                   s.eps_z,
                   s.eps_x,
                   s.eps_v,
                   s.gamma,
                   s.e_dynamic,
                   s.nu_dynamic,
                   s.k_dynamic,
                   s.h_dynamic,
                   s.k_static,
                   s.e_static,
                   s.h_static,
                   s.nu_static,
                   s.p,
                   s.inv_p,
                   s.q,
                   s.chi_a,
                   s.chi_b});
  }
  return table;
}

nlohmann::json fjaer_peaks(const analytic::FjaerResult& result) {
  nlohmann::json peaks = nlohmann::json::array();
  for (const auto& p : result.peaks) {
    peaks.push_back({{"leg", p.leg},
                     {"sigma_z_Pa", p.sigma_z},
                     {"sigma_x_Pa", p.sigma_x},
                     {"eps_z", p.eps_z},
                     {"eps_x", p.eps_x}});
  }
  return peaks;
}

nlohmann::json fjaer_inputs(const FjaerArguments& a, const analytic::FjaerParameters& par,
                            double start) {
  return {{"path", a.path},         {"initial_stress_Pa", start},
          {"targets", a.targets},   {"inv_P0_Pa", par.inv_p0},
          {"P1", par.p1},           {"D_sqrt_Pa", par.d},
          {"beta_d", par.beta_d},   {"nu_a", par.nu_a},
          {"kappa_u", par.kappa_u}, {"sigma_ref", a.sigma_ref},
          {"term_a", par.term_a},   {"term_b", par.term_b}};
}

// The text: a header line, the path's own columns (the CSV's names, SI units), then the peaks.
void print_fjaer_text(const FjaerArguments& a, const analytic::FjaerParameters& par, double start,
                      analytic::LegKind kind, const OutputTable& table,
                      const analytic::FjaerResult& result,
                      const std::optional<analytic::TriaxialSummary>& summary) {
  std::cout << fmt::format(
      "# Fjaer model, {} path from {:g} MPa: 1/P0 = {:g} GPa, P1 = {:g}, D = {:g} sqrt(MPa), "
      "beta_d = {:g}{}{}; SI units below, strains as fractions\n",
      a.path, start / 1e6, par.inv_p0 / 1e9, par.p1, par.d / 1e3, par.beta_d,
      par.term_a ? "" : ", term (a) off", par.term_b ? "" : ", term (b) off");
  std::vector<std::string> shown;
  if (kind == analytic::LegKind::hydrostatic)
    shown = {"leg",         "event",    "sigma_m_Pa", "eps_v", "K_dynamic_Pa",
             "K_static_Pa", "P_per_Pa", "inv_P_Pa",   "chi_a"};
  else if (kind == analytic::LegKind::triaxial)
    shown = {"leg",         "event",    "eps_z",      "sigma_z_Pa", "eps_x", "E_dynamic_Pa",
             "E_static_Pa", "inv_P_Pa", "nu_dynamic", "nu_static",  "q"};
  else
    shown = {"leg",         "event",    "eps_z",      "sigma_z_Pa", "sigma_x_Pa", "H_dynamic_Pa",
             "H_static_Pa", "inv_P_Pa", "nu_dynamic", "nu_static",  "q"};
  std::cout << table.select(shown).text();
  for (const auto& p : result.peaks) {
    std::cout << fmt::format("# peak on leg {}: sigma_z = {:.6g} Pa at eps_z = {:.6g}\n", p.leg,
                             p.sigma_z, p.eps_z);
  }
  if (summary) {
    std::cout << fmt::format(
        "# E_50 = {:.6g} Pa, nu_50 = {:.4f} (tangents at half the peak differential stress)\n",
        summary->e50, summary->nu50);
  }
}

int run_fjaer(const FjaerArguments& a) {
  auto given = [&](const char* option) { return a.app->count(option) > 0; };
  const analytic::LegKind kind = leg_kind(a.path);
  const bool hydrostatic = kind == analytic::LegKind::hydrostatic;

  analytic::FjaerParameters par;
  par.inv_p0 = quantity("--inv-p0", a.inv_p0, Dimension::pressure);
  par.p1 = quantity("--p1", a.p1, Dimension::dimensionless);
  par.d = quantity("--d", a.d, Dimension::root_pressure);
  par.beta_d = quantity("--beta-d", a.beta_d, Dimension::dimensionless);
  par.nu_a = quantity("--nu-a", a.nu_a, Dimension::dimensionless);
  par.kappa_u = quantity("--kappa-u", a.kappa_u, Dimension::dimensionless);
  par.sigma_ref = a.sigma_ref == "axial" ? analytic::FjaerParameters::ReferenceStress::axial
                                         : analytic::FjaerParameters::ReferenceStress::mean;
  par.term_a = !a.no_term_a;
  par.term_b = !a.no_term_b;

  const bool formula_given =
      given("--e0") || given("--e1") || given("--e-exponent") || given("--nu-d");
  if (formula_given && given("--dynamic-table")) {
    throw UsageError(
        "give either the E_d formula (--e0, --e1, --e-exponent, --nu-d) or "
        "--dynamic-table, not both");
  }
  analytic::DynamicModuli dynamic =
      given("--dynamic-table")
          ? read_table(a.dynamic_table)
          : analytic::DynamicModuli::power_law(
                quantity("--e0", a.e0, Dimension::pressure),
                quantity("--e1", a.e1, Dimension::pressure), 1e6,
                quantity("--e-exponent", a.e_exponent, Dimension::dimensionless),
                quantity("--nu-d", a.nu_d, Dimension::dimensionless));

  const double start = quantity("--initial-stress", a.initial_stress, Dimension::pressure);
  if (start < 0.0) throw UsageError("--initial-stress must not be negative");
  if (a.points < 1) throw UsageError("--points must be at least 1");
  if (a.stop_at_peak && hydrostatic) {
    throw UsageError("--stop-at-peak applies to the strain-controlled paths only");
  }
  analytic::FjaerPath path{{start, std::nullopt}, {}};
  for (const std::string& t : a.targets) {
    const double target = hydrostatic ? quantity("--to", t, Dimension::pressure) : strain(t);
    if (hydrostatic && target < 0.0) throw UsageError("--to: stresses must not be negative");
    analytic::Leg leg{kind, target, a.points};
    leg.stop_at_peak = a.stop_at_peak;
    path.legs.push_back(leg);
  }
  analytic::FjaerSolverOptions options;
  if (a.solver == "rk4") options.method = analytic::FjaerSolverOptions::Method::rk4;

  analytic::FjaerResult result;
  std::optional<analytic::TriaxialSummary> summary;
  try {
    const analytic::FjaerModel model(par, dynamic);
    result = model.run(path, options);
    // E_50, ν_50 are defined for one monotonic triaxial loading from the start.
    if (kind == analytic::LegKind::triaxial && path.legs.size() == 1 && path.legs[0].target > 0 &&
        !result.peaks.empty()) {
      summary = analytic::triaxial_summary(model, start, path.legs[0].target, options);
    }
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  } catch (const std::domain_error& e) {
    throw UsageError(e.what());
  }

  const OutputTable table = fjaer_table(result);
  if (a.format == OutputFormat::json) {
    nlohmann::json out = json_document("fjaer", fjaer_inputs(a, par, start));
    out["rows"] = table.rows_json();
    out["peaks"] = fjaer_peaks(result);
    if (summary) out["summary"] = {{"E50_Pa", summary->e50}, {"nu50", summary->nu50}};
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  if (a.format == OutputFormat::csv) {
    std::cout << table.csv();
    return 0;
  }
  print_fjaer_text(a, par, start, kind, table, result, summary);
  return 0;
}

const Registration kFjaer{
    "fjaer",
    "Fjaer's elastic/non-elastic model along a hydrostatic, triaxial or uniaxial-strain path: "
    "stress, strain, static and dynamic moduli, P and 1/P",
    [](CLI::App& sub) -> Action {
      auto a = std::make_shared<FjaerArguments>();
      a->app = &sub;
      sub.add_option("--path", a->path,
                     "hydrostatic (stress-controlled), triaxial or "
                     "uniaxial-strain (axial-strain-controlled)")
          ->required()
          ->check(CLI::IsMember({"hydrostatic", "triaxial", "uniaxial-strain"}));
      sub.add_option("--initial-stress,--confining", a->initial_stress,
                     "hydrostatic stress at the start (strains zero there); the confining stress "
                     "of a triaxial test, e.g. \"5 MPa\"")
          ->required();
      sub.add_option("--to", a->targets,
                     "leg targets in order (repeat or comma-separate): stresses for hydrostatic "
                     "(\"15 MPa\"), axial strains otherwise (\"1%\" or 0.01); a reversal "
                     "unloads or reloads")
          ->required()
          ->delimiter(',');
      sub.add_option("--points", a->points, "output points per leg (default 50)")
          ->check(CLI::Range(2, 1'000'000));
      sub.add_flag("--stop-at-peak", a->stop_at_peak,
                   "end a strain-controlled loading leg at its first peak");
      sub.add_option("--inv-p0", a->inv_p0, "1/P_0, intercept of 1/P (default 1 GPa)");
      sub.add_option("--p1", a->p1, "P_1, slope of 1/P vs sigma_ref (default 2300)");
      sub.add_option("--d", a->d,
                     "D of term (b), a square root of pressure (default 350 sqrt(MPa))");
      sub.add_option("--beta-d", a->beta_d, "lateral/axial ratio of term (b) (default 1.5)");
      sub.add_option("--nu-a", a->nu_a, "Poisson-like ratio of term (a) (default 0)");
      sub.add_option("--kappa-u", a->kappa_u, "unloading pick-up rate of the memory (default 1)");
      sub.add_option("--sigma-ref", a->sigma_ref, "stress of 1/P(sigma): mean (default) or axial")
          ->check(CLI::IsMember({"mean", "axial"}));
      sub.add_flag("--no-term-a", a->no_term_a, "switch off the non-elastic term (a)");
      sub.add_flag("--no-term-b", a->no_term_b, "switch off the non-elastic term (b)");
      sub.add_option("--e0", a->e0,
                     "E_d = E0 + E1 (sigma_m / 1 MPa)^n: E0 (default 3 GPa, docs/theory.md 4.5)");
      sub.add_option("--e1", a->e1, "E1 (default 2.2 GPa)");
      sub.add_option("--e-exponent", a->e_exponent, "n (default 0.5)");
      sub.add_option("--nu-d", a->nu_d, "dynamic Poisson ratio (default 0.18)");
      sub.add_option("--dynamic-table", a->dynamic_table,
                     "E_d, nu_d vs sigma_m from a file instead: the output of `grainwave emt "
                     "--json`, or a CSV with columns sigma_m_MPa (or _Pa, pressure_MPa, "
                     "pressure_Pa), E_dynamic_GPa (or _Pa), nu_dynamic");
      sub.add_option("--solver", a->solver, "cvode (default) or rk4 (fixed step, cross-check)")
          ->check(CLI::IsMember({"cvode", "rk4"}));
      add_format_flags(sub, a->format);
      for (const auto& [old_name, new_name] : kRenamedOptions)
        renamed_option(sub, old_name, new_name);
      return [a]() { return run_fjaer(*a); };
    }};

}  // namespace
}  // namespace grainwave::cli
