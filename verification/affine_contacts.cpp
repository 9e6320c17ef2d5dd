#include "verification/affine_contacts.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>

#include "dem/contact/law_registry.hpp"

namespace grainwave::verification {

namespace {

// Every active pair contact with its stiffnesses times weight(i, j) (storage indices; the affine
// sums are linear in them), those of weight 0 left out.
template <class Weight>
std::vector<analytic::AffineContact> contacts_where(const dem::Simulation& sim, Weight weight) {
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
              const double w = weight(i, j);
              if (!(w > 0.0)) continue;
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
              out.push_back({w * r.normal_stiffness,
                             w * r.shear_stiffness,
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
  return contacts_where(sim, [](int, int) { return 1.0; });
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

namespace {

// Fraction of the segment a → b inside the box [lo, hi] (clipping, Liang–Barsky).
double segment_fraction_inside(const dem::Vec3& a, const dem::Vec3& b, const dem::Vec3& lo,
                               const dem::Vec3& hi) {
  double t0 = 0.0, t1 = 1.0;
  for (int k = 0; k < 3; ++k) {
    const double d = b[k] - a[k];
    if (d == 0.0) {
      if (a[k] < lo[k] || a[k] > hi[k]) return 0.0;
      continue;
    }
    double ta = (lo[k] - a[k]) / d, tb = (hi[k] - a[k]) / d;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return std::max(0.0, t1 - t0);
}

// Fraction of a sphere's volume inside the box: per axis exact (the two spherical caps beyond
// the faces, V_cap = π c² (3r − c)/3 for a cap of height c), multiplied over the axes — exact
// unless the sphere straddles an edge of the box.
double sphere_fraction_inside(const dem::Vec3& x, double r, const dem::Vec3& lo,
                              const dem::Vec3& hi) {
  auto beyond = [r](double h) {  // h: centre's distance inside the face
    const double c = std::clamp(r - h, 0.0, 2.0 * r);
    return c * c * (3.0 * r - c) / (4.0 * r * r * r);
  };
  double f = 1.0;
  for (int k = 0; k < 3; ++k) f *= std::max(0.0, 1.0 - beyond(x[k] - lo[k]) - beyond(hi[k] - x[k]));
  return f;
}

}  // namespace

InteriorPacking measure_interior(const dem::Simulation& sim, double margin) {
  const dem::Box box = sim.wall_box();
  const dem::Vec3 lo = box.lo + dem::Vec3::Constant(margin),
                  hi = box.hi - dem::Vec3::Constant(margin);
  if (!((hi - lo).minCoeff() > 0.0))
    throw std::invalid_argument("measure_interior: a margin of " + std::to_string(margin) +
                                " m leaves no region inside the wall box");
  const dem::State& st = sim.state();
  InteriorPacking out;
  out.volume = (hi - lo).prod();
  const int n = static_cast<int>(st.id.size());
  std::vector<int> contacts_of(n, 0);
  for (int i = 0; i < n; ++i)
    for (int k = st.pair_start[i]; k < st.pair_start[i + 1]; ++k)
      if (st.pair_active[k]) {
        ++contacts_of[i];
        ++contacts_of[st.pair_j[k]];
      }
  // Each sphere counts with the fraction of its volume inside, each contact with the fraction
  // of its branch vector inside: estimators without the bias of counting centres, which the
  // layering of the packing near the walls makes large in a small region.
  double solid = 0.0, weight = 0.0, ends = 0.0;
  for (int i = 0; i < n; ++i) {
    const double f = sphere_fraction_inside(st.position[i], st.radius[i], lo, hi);
    if (!(f > 0.0)) continue;
    if (f == 1.0) ++out.particles;
    solid += f * 4.0 / 3.0 * std::numbers::pi * std::pow(st.radius[i], 3);
    weight += f;
    ends += f * contacts_of[i];
  }
  out.coordination = weight > 0.0 ? ends / weight : 0.0;
  out.porosity = 1.0 - solid / out.volume;
  const auto contacts = contacts_where(sim, [&](int i, int j) {
    return segment_fraction_inside(st.position[i], st.position[j], lo, hi);
  });
  out.affine = analytic::affine_estimate(contacts, out.volume);
  return out;
}

}  // namespace grainwave::verification
