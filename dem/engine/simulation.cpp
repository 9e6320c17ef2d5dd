#include "dem/engine/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <sstream>

#include "dem/engine/simulation_kernels.hpp"
#include "dem/simd/batch_kernels.hpp"

namespace grainwave::dem {

namespace {

double sphere_mass(double radius, double density) {
  return density * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
}

}  // namespace

// ------------------------------------------------------------------------------------------------
// Model

void Model::validate() const {
  if (radius.empty()) throw std::invalid_argument("Model: no particles");
  if (density.size() != radius.size())
    throw std::invalid_argument("Model: density has " + std::to_string(density.size()) +
                                " entries for " + std::to_string(radius.size()) + " radii");
  if (radius.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max() / 8))
    throw std::invalid_argument("Model: too many particles");
  for (std::size_t i = 0; i < radius.size(); ++i) {
    if (!(radius[i] > 0.0) || !std::isfinite(radius[i]))
      throw std::invalid_argument("Model: radius of particle " + std::to_string(i) +
                                  " must be > 0, got " + std::to_string(radius[i]));
    if (!(density[i] > 0.0) || !std::isfinite(density[i]))
      throw std::invalid_argument("Model: density of particle " + std::to_string(i) +
                                  " must be > 0, got " + std::to_string(density[i]));
  }
  for (int a = 0; a < 3; ++a)
    if (!(box.hi[a] > box.lo[a]))
      throw std::invalid_argument("Model: box must have hi > lo on every axis (axis " +
                                  std::to_string(a) + ")");
  if (!(skin > 0.0)) throw std::invalid_argument("Model: skin must be > 0");
}

// ------------------------------------------------------------------------------------------------
// Construction

Simulation::Simulation(Model model, const std::vector<Vec3>& positions) : model_(std::move(model)) {
  model_.validate();
  kernel_isa_ = kernel_isa_from_environment();
  const std::size_t n = model_.size();
  if (positions.size() != n)
    throw std::invalid_argument("Simulation: " + std::to_string(positions.size()) +
                                " positions for " + std::to_string(n) + " particles");
  State& st = state_;
  st.id.resize(n);
  st.index_of.resize(n);
  std::iota(st.id.begin(), st.id.end(), 0);
  std::iota(st.index_of.begin(), st.index_of.end(), 0);
  st.position = positions;
  for (std::size_t i = 0; i < n; ++i)
    if (!positions[i].allFinite())
      throw std::invalid_argument("Simulation: position of particle " + std::to_string(i) +
                                  " is not finite");
  st.velocity.assign(n, Vec3::Zero());
  st.spin.assign(n, Vec3::Zero());
  st.force.assign(n, Vec3::Zero());
  st.torque.assign(n, Vec3::Zero());
  st.reference_position = positions;
  st.radius = model_.radius;
  st.mass.resize(n);
  st.inverse_mass.resize(n);
  st.inverse_inertia.resize(n);
  st.group_of.assign(n, 0);
  apply_true_masses();
  st.pair_start.assign(n + 1, 0);
  st.incoming_start.assign(n + 1, 0);
  st.wall_start.assign(n + 1, 0);
  // History storage of the chosen laws.
  std::visit(
      [&](const auto& pl) {
        using L = typename std::decay_t<decltype(pl)>::Law;
        st.pair_history = HistoryArray<L>{};
      },
      model_.pair_law);
  std::visit(
      [&](const auto& wl) {
        using L = typename std::decay_t<decltype(wl)>::Law;
        st.wall_history = HistoryArray<L>{};
      },
      model_.wall_law);
  for (int w = 0; w < kWallCount; ++w)
    st.wall_position[w] = (w & 1) ? model_.box.hi[w >> 1] : model_.box.lo[w >> 1];
  st.wall_reference_position = st.wall_position;
  st.strain_reference = model_.box;
  st.rebuild_needed = true;
}

void Simulation::apply_true_masses() {
  State& st = state_;
  for (std::size_t i = 0; i < st.id.size(); ++i) {
    const double r = st.radius[i];
    const double m = sphere_mass(r, model_.density[st.id[i]]);
    st.mass[i] = m;
    st.inverse_mass[i] = 1.0 / m;
    st.inverse_inertia[i] = 1.0 / (0.4 * m * r * r);
  }
}

void Simulation::set_kernel_isa(KernelIsa isa) {
  if (!kernel_isa_supported(isa))
    throw std::invalid_argument(std::string("kernels '") + kernel_isa_name(isa) +
                                "': this CPU does not run them");
  kernel_isa_ = isa;
}

bool Simulation::plasticity_can_freeze() const {
  return std::visit(
      [](const auto& law) {
        return LawWithPlasticityFreeze<typename std::decay_t<decltype(law)>::Law>;
      },
      model_.pair_law);
}

bool Simulation::particle_kernel_vectorized() const {
  return kernel_isa_ == KernelIsa::avx512;
}

bool Simulation::pair_kernel_vectorized() const {
  if (kernel_isa_ == KernelIsa::scalar) return false;
  return std::visit(
      [](const auto& law) { return kLanePairs<typename std::decay_t<decltype(law)>::Law>; },
      model_.pair_law);
}

bool Simulation::wall_kernel_vectorized() const {
  return kernel_isa_ != KernelIsa::scalar &&
         std::visit(
             [](const auto& law) { return kLaneWalls<typename std::decay_t<decltype(law)>::Law>; },
             model_.wall_law);
}

void Simulation::index_slot_owners() {
  const State& st = state_;
  auto index = [](const std::vector<std::int32_t>& start, std::size_t slots,
                  std::vector<std::int32_t>& owner) {
    owner.resize(slots);
    for (std::size_t i = 0; i + 1 < start.size(); ++i)
      std::fill(owner.begin() + start[i], owner.begin() + start[i + 1],
                static_cast<std::int32_t>(i));
  };
  index(st.pair_start, st.pair_j.size(), pair_owner_);
  index(st.wall_start, st.wall_of.size(), wall_owner_);
  incoming_position_.resize(st.incoming_slot.size());
  for (std::size_t q = 0; q < st.incoming_slot.size(); ++q)
    incoming_position_[st.incoming_slot[q]] = static_cast<std::int32_t>(q);
}

// ------------------------------------------------------------------------------------------------
// Particles, groups, walls

void Simulation::set_position(int id, const Vec3& x) {
  state_.position[state_.index_of[id]] = x;
  state_.rebuild_needed = true;
}

int Simulation::define_group(std::vector<std::int32_t> ids) {
  for (std::int32_t id : ids)
    if (id < 0 || id >= static_cast<std::int32_t>(size()))
      throw std::invalid_argument("define_group: particle id " + std::to_string(id) +
                                  " out of range");
  if (state_.groups.size() >= 65535) throw std::invalid_argument("define_group: too many groups");
  state_.groups.push_back({std::move(ids), false, Vec3::Zero()});
  return static_cast<int>(state_.groups.size()) - 1;
}

void Simulation::prescribe_velocity(int group, const Vec3& v) {
  GroupState& g = state_.groups.at(group);
  g.prescribed = true;
  g.velocity = v;
  for (std::int32_t id : g.ids)
    state_.group_of[state_.index_of[id]] = static_cast<std::uint16_t>(group + 1);
}

void Simulation::release_group(int group) {
  GroupState& g = state_.groups.at(group);
  g.prescribed = false;
  for (std::int32_t id : g.ids) {
    auto& slot = state_.group_of[state_.index_of[id]];
    if (slot == group + 1) slot = 0;
  }
}

Vec3 Simulation::mean_velocity(int group) const {
  const GroupState& g = state_.groups.at(group);
  Vec3 sum = Vec3::Zero();
  for (std::int32_t id : g.ids) sum += state_.velocity[state_.index_of[id]];
  return g.ids.empty() ? sum : Vec3(sum / double(g.ids.size()));
}

void Simulation::set_wall_velocity(Wall w, double velocity) {
  WallControl& wc = state_.wall_control[static_cast<int>(w)];
  wc.mode = WallMode::velocity;
  wc.velocity = velocity;
}

void Simulation::set_wall_servo(Wall w, double target_stress, double relaxation,
                                double max_velocity) {
  if (!(relaxation > 0.0) || !(max_velocity > 0.0))
    throw std::invalid_argument("set_wall_servo: relaxation and max_velocity must be > 0");
  WallControl& wc = state_.wall_control[static_cast<int>(w)];
  wc.mode = WallMode::servo;
  wc.target_stress = target_stress;
  wc.relaxation = relaxation;
  wc.max_velocity = max_velocity;
}

Box Simulation::wall_box() const {
  Box b;
  for (int a = 0; a < 3; ++a) {
    b.lo[a] = state_.wall_position[2 * a];
    b.hi[a] = state_.wall_position[2 * a + 1];
  }
  return b;
}

double Simulation::wall_stress(Wall w) const {
  const int wi = static_cast<int>(w);
  const int a = wi >> 1;
  const Box b = wall_box();
  const double area =
      (b.hi[(a + 1) % 3] - b.lo[(a + 1) % 3]) * (b.hi[(a + 2) % 3] - b.lo[(a + 2) % 3]);
  const double fn = (wi & 1) ? state_.wall_force[wi][a] : -state_.wall_force[wi][a];
  return fn / area;
}

Vec3 Simulation::wall_stresses() const {
  Vec3 s;
  for (int a = 0; a < 3; ++a)
    s[a] =
        0.5 * (wall_stress(static_cast<Wall>(2 * a)) + wall_stress(static_cast<Wall>(2 * a + 1)));
  return s;
}

Vec3 Simulation::wall_strain() const {
  const Box b = wall_box();
  const Box& r = state_.strain_reference;
  Vec3 e;
  for (int a = 0; a < 3; ++a) {
    const double l0 = r.hi[a] - r.lo[a];
    e[a] = (l0 - (b.hi[a] - b.lo[a])) / l0;
  }
  return e;
}

void Simulation::reset_strain_reference() {
  state_.strain_reference = wall_box();
}

int Simulation::bond_touching_pairs(double gap_tolerance) {
  if (!(gap_tolerance >= 0.0) || !(gap_tolerance < model_.skin))
    throw std::invalid_argument("bond_touching_pairs: gap tolerance must be in [0, skin)");
  if (state_.rebuild_needed) rebuild_neighbours();
  return std::visit(
      [&](auto& ph) {
        using PL = typename std::decay_t<decltype(ph)>::Law;
        return Kernels<PL, LinearLaw>::bond_pass(*this, ph.history, gap_tolerance);
      },
      state_.pair_history);
}

// ------------------------------------------------------------------------------------------------
// Measurements

std::vector<ContactInfo> Simulation::contacts() const {
  const State& st = state_;
  std::vector<ContactInfo> out;
  const int n = static_cast<int>(st.id.size());
  for (int i = 0; i < n; ++i) {
    for (int k = st.pair_start[i]; k < st.pair_start[i + 1]; ++k) {
      if (!st.pair_active[k]) continue;
      const int j = st.pair_j[k];
      const Vec3 d = st.position[j] - st.position[i];
      const double dist = d.norm();
      ContactInfo c;
      c.id_i = st.id[i];
      c.id_j = st.id[j];
      c.normal = d / dist;
      c.overlap = st.radius[i] + st.radius[j] - dist;
      c.point = st.position[i] + (st.radius[i] - 0.5 * c.overlap) * c.normal;
      c.force_on_j = pair_force_on_j(k);
      c.normal_force = c.force_on_j.dot(c.normal);
      c.shear_force = c.force_on_j - c.normal_force * c.normal;
      out.push_back(c);
    }
    for (int k = st.wall_start[i]; k < st.wall_start[i + 1]; ++k) {
      if (!st.wall_active[k]) continue;
      const int w = st.wall_of[k];
      const int a = w >> 1;
      ContactInfo c;
      c.id_i = st.id[i];
      c.id_j = -1 - w;
      c.normal = Vec3::Zero();
      c.normal[a] = (w & 1) ? 1.0 : -1.0;
      const double gap = (w & 1) ? st.wall_position[w] - st.position[i][a]
                                 : st.position[i][a] - st.wall_position[w];
      c.overlap = st.radius[i] - gap;
      c.point = st.position[i] + gap * c.normal;
      c.force_on_j = wall_force_on_wall_[k];
      c.normal_force = c.force_on_j.dot(c.normal);
      c.shear_force = c.force_on_j - c.normal_force * c.normal;
      out.push_back(c);
    }
  }
  return out;
}

int Simulation::contact_count() const {
  int c = 0;
  for (std::size_t k = 0; k < state_.pair_active.size(); ++k)
    if (state_.pair_active[k] && pair_force_on_j(k).squaredNorm() > 0.0) ++c;
  return c;
}

Eigen::Matrix3d Simulation::love_weber_stress(const std::vector<std::int32_t>& ids,
                                              double volume) const {
  const State& st = state_;
  std::vector<std::uint8_t> selected(st.id.size(), ids.empty() ? 1 : 0);
  for (std::int32_t id : ids) selected[st.index_of.at(id)] = 1;
  if (!(volume > 0.0)) {
    const Box b = wall_box();
    volume = (b.hi - b.lo).prod();
  }
  Eigen::Matrix3d s = Eigen::Matrix3d::Zero();
  for (const ContactInfo& c : contacts()) {
    const int i = st.index_of[c.id_i];
    // Force on i is −force_on_j; on j (a particle) +force_on_j.
    if (selected[i]) s -= (c.point - st.position[i]) * (-c.force_on_j).transpose();
    if (c.id_j >= 0) {
      const int j = st.index_of[c.id_j];
      if (selected[j]) s -= (c.point - st.position[j]) * c.force_on_j.transpose();
    }
  }
  return s / volume;
}

Coordination Simulation::coordination(int min_contacts) const {
  const State& st = state_;
  const int n = static_cast<int>(st.id.size());
  std::vector<int> count(n, 0);
  Coordination z;
  for (const ContactInfo& c : contacts()) {
    if (!(c.force_on_j.squaredNorm() > 0.0)) continue;  // not load-bearing
    ++count[st.index_of[c.id_i]];
    if (c.id_j >= 0) {
      ++count[st.index_of[c.id_j]];
      ++z.contacts;
    } else {
      ++z.wall_contacts;
    }
  }
  // Rattlers carry no load; removing one can make a neighbour a rattler: iterate.
  std::vector<std::uint8_t> rattler(n, 0);
  bool changed = true;
  const auto all = contacts();
  while (changed) {
    changed = false;
    for (int i = 0; i < n; ++i)
      if (!rattler[i] && count[i] < min_contacts) {
        rattler[i] = 1;
        changed = true;
      }
    if (!changed) break;
    std::fill(count.begin(), count.end(), 0);
    for (const ContactInfo& c : all) {
      if (!(c.force_on_j.squaredNorm() > 0.0)) continue;
      const int i = st.index_of[c.id_i];
      if (c.id_j >= 0) {
        const int j = st.index_of[c.id_j];
        if (rattler[i] || rattler[j]) continue;
        ++count[i];
        ++count[j];
      } else if (!rattler[i]) {
        ++count[i];
      }
    }
  }
  long total = 0;
  for (int i = 0; i < n; ++i)
    if (rattler[i])
      ++z.rattlers;
    else
      total += count[i];
  z.mean = 2.0 * z.contacts / n;
  z.mechanical = n > z.rattlers ? double(total) / (n - z.rattlers) : 0.0;
  return z;
}

double Simulation::kinetic_energy() const {
  const State& st = state_;
  double e = 0.0;
  for (std::size_t i = 0; i < st.id.size(); ++i)
    e += 0.5 * (st.mass[i] * st.velocity[i].squaredNorm() +
                st.spin[i].squaredNorm() / st.inverse_inertia[i]);
  return e;
}

double Simulation::unbalanced_force_ratio() const {
  const State& st = state_;
  double sum_unbalanced = 0.0;
  for (const Vec3& f : st.force) sum_unbalanced += f.norm();
  double sum_contact = 0.0;
  int c = 0;
  for (std::size_t k = 0; k < st.pair_active.size(); ++k)
    if (st.pair_active[k]) {
      sum_contact += pair_force_on_j(k).norm();
      ++c;
    }
  for (std::size_t k = 0; k < st.wall_active.size(); ++k)
    if (st.wall_active[k]) {
      sum_contact += wall_force_on_wall_[k].norm();
      ++c;
    }
  if (c == 0 || sum_contact == 0.0) return 0.0;
  return (sum_unbalanced / double(st.force.size())) / (sum_contact / c);
}

std::size_t Simulation::state_bytes() const {
  std::vector<unsigned char> bytes;
  serialize(bytes);
  return bytes.size();
}

}  // namespace grainwave::dem
