// Fjær's elastic / non-elastic model along a laboratory stress path (analytic/fjaer_model.hpp,
// docs/theory.md §4), as `grainwave fjaer` runs it: the samples and peaks as SI columns (the
// names of `grainwave fjaer --json`), E_50 and ν_50 for one triaxial loading.

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "analytic/fjaer_model.hpp"
#include "python/src/bindings.hpp"

namespace grainwave::python {

namespace {

using verification::Dimension;

analytic::LegKind leg_kind(const std::string& name) {
  if (const auto kind = analytic::leg_kind_from_name(name)) return *kind;
  throw py::value_error("unknown path '" + name +
                        "'; allowed: hydrostatic, triaxial, uniaxial-strain");
}

// An axial strain: a fraction, or a text in percent ("1.5%").
double strain(const py::handle& value) {
  if (!py::isinstance<py::str>(value)) return si_quantity(value, Dimension::dimensionless, "to");
  std::string text = value.cast<std::string>();
  while (!text.empty() && text.back() == ' ') text.pop_back();
  const bool percent = !text.empty() && text.back() == '%';
  if (percent) text.pop_back();
  return si_quantity(py::str(text), Dimension::dimensionless, "to") * (percent ? 0.01 : 1.0);
}

analytic::FjaerPath fjaer_path(analytic::LegKind kind, double start, const py::object& targets,
                               int points, bool stop_at_peak) {
  const bool hydrostatic = kind == analytic::LegKind::hydrostatic;
  if (stop_at_peak && hydrostatic)
    throw py::value_error("stop_at_peak applies to the strain-controlled paths only");
  py::list list = py::isinstance<py::str>(targets) || !py::isinstance<py::iterable>(targets)
                      ? py::list(py::make_tuple(targets))
                      : py::list(targets);
  analytic::FjaerPath path{{start, std::nullopt}, {}};
  for (const py::handle t : list) {
    analytic::Leg leg{kind, hydrostatic ? si_quantity(t, Dimension::pressure, "to") : strain(t),
                      points};
    leg.stop_at_peak = stop_at_peak;
    path.legs.push_back(leg);
  }
  return path;
}

py::dict sample_table(const analytic::FjaerResult& result) {
  std::vector<int> leg;
  std::vector<std::string> event;
  std::vector<std::vector<double>> c(22);
  for (const analytic::FjaerSample& s : result.samples) {
    leg.push_back(s.leg);
    event.push_back(analytic::event_name(s.event));
    const double row[] = {s.sigma_z,   s.sigma_x,   s.sigma_m,   s.eps_z,      s.eps_x,
                          s.eps_v,     s.gamma,     s.e_dynamic, s.nu_dynamic, s.k_dynamic,
                          s.g_dynamic, s.h_dynamic, s.k_static,  s.e_static,   s.h_static,
                          s.nu_static, s.p,         s.inv_p,     s.p_eq24,     s.q,
                          s.chi_a,     s.chi_b};
    for (std::size_t i = 0; i < c.size(); ++i) c[i].push_back(row[i]);
  }
  const char* names[] = {"sigma_z_Pa",  "sigma_x_Pa",   "sigma_m_Pa",    "eps_z",
                         "eps_x",       "eps_v",        "gamma",         "E_dynamic_Pa",
                         "nu_dynamic",  "K_dynamic_Pa", "G_dynamic_Pa",  "H_dynamic_Pa",
                         "K_static_Pa", "E_static_Pa",  "H_static_Pa",   "nu_static",
                         "P_per_Pa",    "inv_P_Pa",     "P_eq24_per_Pa", "q",
                         "chi_a",       "chi_b"};
  py::dict t;
  t["leg"] = py::array_t<int>(static_cast<py::ssize_t>(leg.size()), leg.data());
  t["event"] = event;
  for (std::size_t i = 0; i < c.size(); ++i) t[names[i]] = to_array(c[i]);
  return t;
}

py::dict peak_table(const analytic::FjaerResult& result) {
  std::vector<int> leg;
  std::vector<double> sz, sx, ez, ex;
  for (const analytic::FjaerPeak& p : result.peaks) {
    leg.push_back(p.leg);
    sz.push_back(p.sigma_z), sx.push_back(p.sigma_x), ez.push_back(p.eps_z), ex.push_back(p.eps_x);
  }
  py::dict t;
  t["leg"] = py::array_t<int>(static_cast<py::ssize_t>(leg.size()), leg.data());
  t["sigma_z_Pa"] = to_array(sz), t["sigma_x_Pa"] = to_array(sx);
  t["eps_z"] = to_array(ez), t["eps_x"] = to_array(ex);
  return t;
}

// E_d(σ_m), ν_d(σ_m): the power law, or a table when `table_stress` is given.
analytic::DynamicModuli dynamic_moduli(const py::dict& power_law, const py::object& table_stress,
                                       const py::object& table_e, const py::object& table_nu) {
  if (!table_stress.is_none())
    return analytic::DynamicModuli::table(from_array(table_stress, "dynamic stress"),
                                          from_array(table_e, "dynamic E"),
                                          from_array(table_nu, "dynamic nu"));
  auto q = [&](const char* key, Dimension d) { return si_quantity(power_law[key], d, key); };
  return analytic::DynamicModuli::power_law(
      q("E0", Dimension::pressure), q("E1", Dimension::pressure), q("sigma0", Dimension::pressure),
      q("E_exponent", Dimension::dimensionless), q("nu_d", Dimension::dimensionless));
}

analytic::FjaerParameters parameters(const py::dict& p) {
  auto q = [&](const char* key, Dimension d) { return si_quantity(p[key], d, key); };
  analytic::FjaerParameters par;
  par.inv_p0 = q("inv_P0", Dimension::pressure);
  par.p1 = q("P1", Dimension::dimensionless);
  par.d = q("D", Dimension::root_pressure);  // a float is SI: sqrt(Pa)
  par.beta_d = q("beta_d", Dimension::dimensionless);
  par.nu_a = q("nu_a", Dimension::dimensionless);
  par.kappa_u = q("kappa_u", Dimension::dimensionless);
  const std::string ref = p["sigma_ref"].cast<std::string>();
  if (ref != "mean" && ref != "axial")
    throw py::value_error("sigma_ref must be 'mean' or 'axial', got '" + ref + "'");
  par.sigma_ref = ref == "axial" ? analytic::FjaerParameters::ReferenceStress::axial
                                 : analytic::FjaerParameters::ReferenceStress::mean;
  par.term_a = p["term_a"].cast<bool>();
  par.term_b = p["term_b"].cast<bool>();
  return par;
}

py::dict run_fjaer(const std::string& path_name, const py::object& initial_stress,
                   const py::object& targets, int points, bool stop_at_peak,
                   const py::dict& model_parameters, const py::dict& power_law,
                   const py::object& table_stress, const py::object& table_e,
                   const py::object& table_nu, const std::string& solver) {
  const analytic::LegKind kind = leg_kind(path_name);
  const double start = si_quantity(initial_stress, Dimension::pressure, "initial_stress");
  if (points < 1) throw py::value_error("points must be at least 1");
  const analytic::FjaerPath path = fjaer_path(kind, start, targets, points, stop_at_peak);
  analytic::FjaerSolverOptions options;
  if (solver != "cvode" && solver != "rk4")
    throw py::value_error("solver must be 'cvode' or 'rk4', got '" + solver + "'");
  if (solver == "rk4") options.method = analytic::FjaerSolverOptions::Method::rk4;
  const analytic::FjaerModel model(parameters(model_parameters),
                                   dynamic_moduli(power_law, table_stress, table_e, table_nu));
  analytic::FjaerResult result;
  // A flag beside a value, not std::optional: GCC 12 -O3 warns of a maybe-uninitialized copy.
  bool summarised = false;
  analytic::TriaxialSummary summary{};
  {
    py::gil_scoped_release release;
    result = model.run(path, options);
    // E_50, ν_50 are defined for one monotonic triaxial loading from the start.
    if (kind == analytic::LegKind::triaxial && path.legs.size() == 1 && path.legs[0].target > 0 &&
        !result.peaks.empty()) {
      summary = analytic::triaxial_summary(model, start, path.legs[0].target, options);
      summarised = true;
    }
  }
  py::dict out;
  out["samples"] = sample_table(result);
  out["peaks"] = peak_table(result);
  out["summary"] =
      summarised
          ? py::object(py::dict(py::arg("E50_Pa") = summary.e50, py::arg("nu50") = summary.nu50))
          : py::object(py::none());
  return out;
}

}  // namespace

void bind_fjaer(py::module_& m) {
  m.def("fjaer", &run_fjaer, py::arg("path"), py::arg("initial_stress"), py::arg("to"),
        py::arg("points"), py::arg("stop_at_peak"), py::arg("parameters"), py::arg("power_law"),
        py::arg("table_stress"), py::arg("table_E"), py::arg("table_nu"), py::arg("solver"));
}

}  // namespace grainwave::python
