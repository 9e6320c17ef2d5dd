// The effective-medium models of a dry sphere pack (analytic/effective_medium.hpp,
// docs/theory.md §3), as `grainwave emt` runs them: moduli, velocities and stress exponents at
// each pressure, SI columns.

#include <optional>
#include <string>
#include <vector>

#include "analytic/effective_medium.hpp"
#include "python/src/bindings.hpp"

namespace grainwave::python {

namespace {

using verification::Dimension;

// Sets the model's own parameters from `parameters` (name → quantity); a parameter the model
// does not take is an error, so that a misspelt or misplaced one is not silently ignored.
void set_model_parameters(analytic::EmtModel& model, const std::string& name,
                          const py::dict& parameters) {
  py::dict left = parameters.attr("copy")();
  auto take = [&](const char* key, Dimension d, double& field) {
    if (!left.contains(key)) return false;
    field = si_quantity(left[key], d, key);
    left.attr("pop")(key);
    return true;
  };
  if (auto* hm = std::get_if<analytic::HertzMindlin>(&model))
    take("shear_factor", Dimension::dimensionless, hm->shear_factor);
  if (auto* d = std::get_if<analytic::Digby>(&model)) {
    if (!take("bond_radius_ratio", Dimension::dimensionless, d->bond_radius_ratio))
      throw py::value_error("digby needs bond_radius_ratio (a/R, in [0, 1))");
  }
  if (auto* p = std::get_if<analytic::Power2Unbonded>(&model)) {
    take("a_k", Dimension::inverse_length, p->a_k);
    take("radius", Dimension::length, p->mean_radius);
    take("b_ub", Dimension::dimensionless, p->b_ub);
  }
  if (auto* p = std::get_if<analytic::Power2Bonded>(&model)) {
    take("a_k", Dimension::inverse_length, p->a_k);
    take("radius", Dimension::length, p->mean_radius);
    take("bond_modulus", Dimension::pressure, p->bond_modulus);
    take("b_b", Dimension::dimensionless, p->b_b);
  }
  if (left.empty()) return;
  std::string keys;
  for (const auto item : left) keys += (keys.empty() ? "" : ", ") + item.first.cast<std::string>();
  throw py::value_error("model " + name + " does not take " + keys);
}

analytic::EmtModel model_named(const std::string& name, const py::dict& parameters) {
  std::optional<analytic::EmtModel> model = analytic::emt_model_from_name(name);
  if (!model) {
    std::string names;
    for (const std::string& n : analytic::emt_model_names())
      names += (names.empty() ? "" : ", ") + n;
    throw py::value_error("unknown model '" + name + "'; allowed: " + names);
  }
  set_model_parameters(*model, name, parameters);
  return *model;
}

// Exactly one of the grain's Poisson ratio and bulk modulus, as in `grainwave emt`.
analytic::GrainProperties grain_properties(const py::object& shear, const py::object& poisson,
                                           const py::object& bulk, const py::object& density) {
  const double g = si_quantity(shear, Dimension::pressure, "grain_shear");
  const double rho = si_quantity(density, Dimension::density, "grain_density");
  if (poisson.is_none() == bulk.is_none())
    throw py::value_error("give exactly one of grain_poisson and grain_bulk");
  if (!bulk.is_none())
    return analytic::GrainProperties::from_bulk_and_shear(
        si_quantity(bulk, Dimension::pressure, "grain_bulk"), g, rho);
  return {g, si_quantity(poisson, Dimension::dimensionless, "grain_poisson"), rho};
}

// C constant, or C(P) = C + gain (P / reference)^exponent.
analytic::PackProperties pack_properties(const py::object& porosity, const py::object& coordination,
                                         const py::object& gain, const py::object& exponent,
                                         const py::object& reference) {
  const double phi = si_quantity(porosity, Dimension::dimensionless, "porosity");
  const double c0 = si_quantity(coordination, Dimension::dimensionless, "coordination");
  if (gain.is_none() != exponent.is_none())
    throw py::value_error("coordination_gain and coordination_exponent go together");
  if (gain.is_none()) return {phi, analytic::Coordination::constant(c0)};
  return {phi, analytic::Coordination::power_law(
                   c0, si_quantity(gain, Dimension::dimensionless, "coordination_gain"),
                   si_quantity(reference, Dimension::pressure, "coordination_reference"),
                   si_quantity(exponent, Dimension::dimensionless, "coordination_exponent"))};
}

py::dict moduli_table(const analytic::EmtModel& model, const analytic::GrainProperties& grain,
                      const analytic::PackProperties& pack, const std::vector<double>& pressures) {
  const std::vector<analytic::EffectiveModuli> rows =
      analytic::effective_moduli(model, grain, pack, pressures);
  std::vector<double> c, k, g, nu, e, rho, vp, vs, nk, ng, nvp, nvs;
  for (const analytic::EffectiveModuli& r : rows) {
    const analytic::StressExponents x = analytic::stress_exponents(model, grain, pack, r.pressure);
    c.push_back(r.coordination), k.push_back(r.bulk_modulus), g.push_back(r.shear_modulus);
    nu.push_back(r.poisson_ratio), e.push_back(r.youngs_modulus), rho.push_back(r.density);
    vp.push_back(r.vp), vs.push_back(r.vs);
    nk.push_back(x.bulk), ng.push_back(x.shear), nvp.push_back(x.vp), nvs.push_back(x.vs);
  }
  py::dict t;
  t["pressure_Pa"] = to_array(pressures), t["coordination"] = to_array(c);
  t["K_Pa"] = to_array(k), t["G_Pa"] = to_array(g), t["E_Pa"] = to_array(e);
  t["nu"] = to_array(nu), t["density_kg_m3"] = to_array(rho);
  t["Vp_m_s"] = to_array(vp), t["Vs_m_s"] = to_array(vs);
  t["exponent_K"] = to_array(nk), t["exponent_G"] = to_array(ng);
  t["exponent_Vp"] = to_array(nvp), t["exponent_Vs"] = to_array(nvs);
  return t;
}

}  // namespace

void bind_effective_medium(py::module_& m) {
  m.def("emt_model_names", &analytic::emt_model_names);
  m.def(
      "emt",
      [](const std::string& model, const py::object& pressure, const py::object& porosity,
         const py::object& coordination, const py::object& grain_shear,
         const py::object& grain_poisson, const py::object& grain_bulk,
         const py::object& grain_density, const py::object& coordination_gain,
         const py::object& coordination_exponent, const py::object& coordination_reference,
         const py::dict& parameters) {
        const std::vector<double> pressures =
            si_quantities(pressure, Dimension::pressure, "pressure");
        return moduli_table(model_named(model, parameters),
                            grain_properties(grain_shear, grain_poisson, grain_bulk, grain_density),
                            pack_properties(porosity, coordination, coordination_gain,
                                            coordination_exponent, coordination_reference),
                            pressures);
      },
      py::arg("model"), py::arg("pressure"), py::arg("porosity"), py::arg("coordination"),
      py::arg("grain_shear"), py::arg("grain_poisson"), py::arg("grain_bulk"),
      py::arg("grain_density"), py::arg("coordination_gain"), py::arg("coordination_exponent"),
      py::arg("coordination_reference"), py::arg("parameters"));
}

}  // namespace grainwave::python
