#include "verification/affine_contacts.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>

#include "dem/law_registry.hpp"

namespace grainwave::verification {

namespace {

// Every active pair contact as (i, j, contact) by storage index; `keep(i, j)` filters.
template <class Keep>
std::vector<analytic::AffineContact> contacts_where(const dem::Simulation& sim, Keep keep) {
  const dem::State& st = sim.state();
  std::vector<analytic::AffineContact> out;
  std::visit(
      [&](const auto& choice, const auto& histories) {
        using L = typename std::decay_t<decltype(choice)>::Law;
        using H = std::decay_t<decltype(histories)>;
        if constexpr (std::is_same_v<typename H::Law, L>) {
          const auto params = dem::prepared_params<L>(choice.params);
          const int n = static_cast<int>(st.id.size());
          for (int i = 0; i < n; ++i) {
            for (int k = st.pair_start[i]; k < st.pair_start[i + 1]; ++k) {
              if (!st.pair_active[k]) continue;
              const int j = st.pair_j[k];
              if (!keep(i, j)) continue;
              const dem::Vec3 d = st.position[j] - st.position[i];
              const double length = d.norm();
              dem::ContactKinematics kin;
              kin.normal = d / length;
              kin.overlap = st.radius[i] + st.radius[j] - length;
              kin.overlap_increment = 0.0;
              kin.shear_increment = dem::Vec3::Zero();
              kin.bend_increment = dem::Vec3::Zero();
              kin.normal_velocity = 0.0;
              kin.shear_velocity = dem::Vec3::Zero();
              kin.radius_i = st.radius[i];
              kin.radius_j = st.radius[j];
              kin.effective_mass = st.mass[i] * st.mass[j] / (st.mass[i] + st.mass[j]);
              kin.dt = st.dt > 0.0 ? st.dt : 1e-9;
              // A copy: the measurement leaves the contact as it is.
              typename L::History history = histories.history[k];
              const dem::ContactResponse r = L::compute(kin, params, history);
              out.push_back({r.normal_stiffness,
                             r.shear_stiffness,
                             length,
                             {kin.normal[0], kin.normal[1], kin.normal[2]}});
            }
          }
        }
      },
      sim.model().pair_law, st.pair_history);
  return out;
}

}  // namespace

std::vector<analytic::AffineContact> pair_contact_stiffnesses(const dem::Simulation& sim) {
  return contacts_where(sim, [](int, int) { return true; });
}

analytic::AffineEstimate contact_list_affine_estimate(const dem::Simulation& sim, double volume) {
  if (volume <= 0.0) {
    const dem::Box box = sim.wall_box();
    const dem::Vec3 size = box.hi - box.lo;
    volume = size.prod();
  }
  const std::vector<analytic::AffineContact> contacts = pair_contact_stiffnesses(sim);
  return analytic::affine_estimate(contacts, volume);
}

InteriorPacking measure_interior(const dem::Simulation& sim, double margin) {
  const dem::Box box = sim.wall_box();
  const dem::Vec3 lo = box.lo + dem::Vec3::Constant(margin),
                  hi = box.hi - dem::Vec3::Constant(margin);
  if (!((hi - lo).minCoeff() > 0.0))
    throw std::invalid_argument("measure_interior: a margin of " + std::to_string(margin) +
                                " m leaves no region inside the wall box");
  auto inside = [&](const dem::Vec3& x) {
    return (x.array() >= lo.array()).all() && (x.array() <= hi.array()).all();
  };
  const dem::State& st = sim.state();
  InteriorPacking out;
  out.volume = (hi - lo).prod();
  double solid = 0.0;
  long ends = 0;  // contact ends on interior spheres
  const int n = static_cast<int>(st.id.size());
  std::vector<int> contacts_of(n, 0);
  for (int i = 0; i < n; ++i)
    for (int k = st.pair_start[i]; k < st.pair_start[i + 1]; ++k)
      if (st.pair_active[k]) {
        ++contacts_of[i];
        ++contacts_of[st.pair_j[k]];
      }
  for (int i = 0; i < n; ++i) {
    if (!inside(st.position[i])) continue;
    ++out.particles;
    solid += 4.0 / 3.0 * std::numbers::pi * std::pow(st.radius[i], 3);
    ends += contacts_of[i];
  }
  out.coordination = out.particles > 0 ? double(ends) / out.particles : 0.0;
  out.porosity = 1.0 - solid / out.volume;
  const auto contacts = contacts_where(
      sim, [&](int i, int j) { return inside(0.5 * (st.position[i] + st.position[j])); });
  out.affine = analytic::affine_estimate(contacts, out.volume);
  return out;
}

}  // namespace grainwave::verification
