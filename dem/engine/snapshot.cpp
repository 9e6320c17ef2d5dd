// Snapshots: the full State as bytes (file or memory), versioned and checksummed; state hash.
//
// File layout (little-endian, as written by this machine):
//   "GRAINWAVE-SNAPSHOT" | u32 format version | u64 model hash | u64 payload bytes |
//   payload | u64 checksum of the payload
// The payload is every State field in a fixed order (arrays as u64 count + raw elements) plus the
// last step's per-contact forces, so measurements right after a restore equal those before.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <type_traits>

#include "dem/contact/law_registry.hpp"
#include "dem/engine/byte_stream_vec3.hpp"
#include "dem/engine/simulation.hpp"

namespace grainwave::dem {

namespace {

constexpr char kMagic[] = "GRAINWAVE-SNAPSHOT";
constexpr std::size_t kMagicSize = sizeof(kMagic) - 1;
// 2: the crack log; 3: Hertz–Mindlin and linear histories without the unused moment (24 B less
// per contact slot), so a version-2 file of those laws would be misread: refused by version;
// 4: the plastic and bond-failure energy accumulators; 5: the mass-scaling energy; 6: the model
// hash takes the laws' parameters field by field (parameter_bytes), no longer by their bytes
// with a padding byte (a Li–Fjær model's hash changed; the payload did not); 7: the
// freeze_plasticity control (the probes no longer change the Model's pair law).
constexpr std::uint32_t kFormatVersion = 7;

// Arrays of Eigen vectors and law histories are copied by their bytes: they are plain doubles
// (Eigen::Vector3d is three doubles without padding), though not formally trivially copyable.
// 64-bit hash over 8-byte words (FNV-style multiply, then a final avalanche): fast enough to
// hash a whole state every few steps, and any changed bit changes the result.
std::uint64_t hash_bytes(const unsigned char* data, std::size_t size,
                         std::uint64_t h = 0x9e3779b97f4a7c15ull) {
  std::size_t i = 0;
  for (; i + 8 <= size; i += 8) {
    std::uint64_t word;
    std::memcpy(&word, data + i, 8);
    h = (h ^ word) * 0x100000001b3ull;
    h ^= h >> 29;
  }
  for (; i < size; ++i) h = (h ^ data[i]) * 0x100000001b3ull;
  h ^= size;
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdull;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ull;
  h ^= h >> 33;
  return h;
}

template <class T>
void hash_value(std::uint64_t& h, const T& v) {
  h = hash_bytes(reinterpret_cast<const unsigned char*>(&v), sizeof(T), h);
}

// A law's parameters field by field, in its parameter table's order: a real as its 8 bytes, a
// flag as one byte, a choice as its index (i32). The struct's padding never enters, so two
// parameter sets equal field by field give equal bytes. For the laws whose Params are plain
// doubles (linear, Hertz–Mindlin) these are the struct's bytes, so their model hashes are those
// of earlier builds.
template <class Law>
std::vector<unsigned char> parameter_bytes(const typename Law::Params& p) {
  using Info = ParameterInfo<typename Law::Params>;
  std::vector<unsigned char> out;
  common::ByteWriter w(out);
  for (const Info& info : Law::parameters()) {
    switch (info.kind) {
      case Info::Kind::real:
        w.put(p.*info.real);
        break;
      case Info::Kind::flag:
        w.put_bool(p.*info.flag);
        break;
      case Info::Kind::choice:
        w.put<std::int32_t>(info.get_choice(p));
        break;
    }
  }
  return out;
}

// A CSR start array over n rows and `count` entries: 0 first, non-decreasing, count last.
bool valid_starts(const std::vector<std::int32_t>& start, std::size_t count) {
  if (start.empty() || start.front() != 0 || static_cast<std::size_t>(start.back()) != count)
    return false;
  return std::is_sorted(start.begin(), start.end());
}

// Index arrays the engine follows without checking (a checksum re-sealed after an edit passes
// every size check): ids a permutation, contact lists well-formed, partners and walls in range.
std::string index_problem(const State& st) {
  const std::size_t n = st.id.size(), pairs = st.pair_j.size();
  for (std::size_t k = 0; k < n; ++k) {
    const auto id = st.id[k];
    if (id < 0 || static_cast<std::size_t>(id) >= n ||
        st.index_of[static_cast<std::size_t>(id)] != static_cast<std::int32_t>(k))
      return "particle ids and indices are not a permutation (index " + std::to_string(k) + ")";
  }
  if (!valid_starts(st.pair_start, pairs)) return "pair contact starts are not a CSR index";
  if (!valid_starts(st.incoming_start, pairs)) return "incoming contact starts are not a CSR index";
  if (!valid_starts(st.wall_start, st.wall_of.size()))
    return "wall contact starts are not a CSR index";
  for (std::size_t i = 0; i < n; ++i)
    for (auto k = st.pair_start[i]; k < st.pair_start[i + 1]; ++k) {
      const auto j = st.pair_j[static_cast<std::size_t>(k)];
      if (j < 0 || static_cast<std::size_t>(j) >= n || static_cast<std::size_t>(j) == i)
        return "pair slot " + std::to_string(k) + " has partner " + std::to_string(j);
    }
  std::vector<std::uint8_t> listed(pairs, 0);
  for (std::size_t j = 0; j < n; ++j)
    for (auto q = st.incoming_start[j]; q < st.incoming_start[j + 1]; ++q) {
      const auto k = st.incoming_slot[static_cast<std::size_t>(q)];
      if (k < 0 || static_cast<std::size_t>(k) >= pairs || listed[static_cast<std::size_t>(k)] ||
          st.pair_j[static_cast<std::size_t>(k)] != static_cast<std::int32_t>(j))
        return "incoming contact list entry " + std::to_string(q) + " is wrong";
      listed[static_cast<std::size_t>(k)] = 1;
    }
  for (std::uint8_t w : st.wall_of)
    if (w >= kWallCount) return "a wall contact names wall " + std::to_string(w);
  return {};
}

// Values the integrator divides by or steps with.
std::string numeric_problem(const State& st) {
  for (std::size_t i = 0; i < st.mass.size(); ++i)
    if (!(st.mass[i] > 0.0) || !std::isfinite(st.mass[i]) || !std::isfinite(st.inverse_mass[i]) ||
        !std::isfinite(st.inverse_inertia[i]) || !(st.radius[i] > 0.0) ||
        !std::isfinite(st.radius[i]))
      return "particle " + std::to_string(i) + " has a mass or radius that is not finite and > 0";
  for (std::size_t i = 0; i < st.position.size(); ++i)
    if (!st.position[i].allFinite() || !st.velocity[i].allFinite() || !st.spin[i].allFinite())
      return "particle " + std::to_string(i) + " has a position or velocity that is not finite";
  const Controls& c = st.controls;
  constexpr std::int64_t kCounterLimit = std::int64_t{1} << 62;  // steps a run can count
  if (st.step < 0 || st.step > kCounterLimit || st.rebuilds < 0 || st.rebuilds > kCounterLimit ||
      !std::isfinite(st.time))
    return "a step count or time out of range";
  if (c.timestep_interval < 1) return "timestep_interval below 1";
  for (double v : {st.dt, st.first_auto_dt, c.fixed_timestep, c.scaled_timestep, c.min_timestep})
    if (!(v >= 0.0) || !std::isfinite(v)) return "a time step that is not finite and >= 0";
  for (const WallControl& w : st.wall_control)
    if (static_cast<std::uint8_t>(w.mode) > static_cast<std::uint8_t>(WallMode::servo))
      return "a wall control mode out of range";
  for (std::uint16_t g : st.group_of)
    if (g > st.groups.size()) return "a particle in group " + std::to_string(g) + " of none";
  for (const GroupState& g : st.groups)
    for (auto id : g.ids)
      if (id < 0 || static_cast<std::size_t>(id) >= st.id.size())
        return "a group lists particle " + std::to_string(id);
  return {};
}

std::string structural_problem(const State& st) {
  if (std::string why = index_problem(st); !why.empty()) return why;
  return numeric_problem(st);
}

}  // namespace

std::uint64_t Model::hash() const {
  std::uint64_t h = hash_bytes(reinterpret_cast<const unsigned char*>(radius.data()),
                               radius.size() * sizeof(double));
  h = hash_bytes(reinterpret_cast<const unsigned char*>(density.data()),
                 density.size() * sizeof(double), h);
  hash_value(h, box.lo);
  hash_value(h, box.hi);
  for (bool b : wall_present) hash_value(h, static_cast<std::uint8_t>(b));
  hash_value(h, skin);
  hash_value(h, static_cast<std::uint8_t>(size_for_wall_onset));
  auto hash_law = [&](const auto& law) {
    std::visit(
        [&](const auto& c) {
          using L = typename std::decay_t<decltype(c)>::Law;
          const std::string_view name = L::kName;
          h = hash_bytes(reinterpret_cast<const unsigned char*>(name.data()), name.size(), h);
          const std::vector<unsigned char> params = parameter_bytes<L>(c.params);
          h = hash_bytes(params.data(), params.size(), h);
        },
        law);
  };
  hash_law(pair_law);
  hash_law(wall_law);
  return h;
}

void Simulation::serialize(std::vector<unsigned char>& out) const {
  const State& st = state_;
  common::ByteWriter w(out);
  w.put_vector(st.id);
  w.put_vector(st.index_of);
  w.put_vector(st.position);
  w.put_vector(st.velocity);
  w.put_vector(st.spin);
  w.put_vector(st.force);
  w.put_vector(st.torque);
  w.put_vector(st.reference_position);
  w.put_vector(st.radius);
  w.put_vector(st.mass);
  w.put_vector(st.inverse_mass);
  w.put_vector(st.inverse_inertia);
  w.put_vector(st.group_of);
  w.put_vector(st.pair_start);
  w.put_vector(st.pair_j);
  w.put_vector(st.pair_active);
  w.put_vector(st.pair_overlap);
  std::visit(
      [&](const auto& a) {
        using L = typename std::decay_t<decltype(a)>::Law;
        // Histories are plain fixed-size data (Vec3s and scalars): stored by their bytes.
        static_assert(std::is_standard_layout_v<typename L::History>);
        w.put_string(L::kName);
        w.put_vector(a.history);
      },
      st.pair_history);
  w.put_vector(st.incoming_start);
  w.put_vector(st.incoming_slot);
  w.put_vector(st.wall_start);
  w.put_vector(st.wall_of);
  w.put_vector(st.wall_active);
  w.put_vector(st.wall_overlap);
  std::visit(
      [&](const auto& a) {
        using L = typename std::decay_t<decltype(a)>::Law;
        w.put_string(L::kName);
        w.put_vector(a.history);
      },
      st.wall_history);
  for (int k = 0; k < kWallCount; ++k) {
    w.put(st.wall_position[k]);
    w.put(st.wall_reference_position[k]);
    const WallControl& c = st.wall_control[k];
    w.put(static_cast<std::uint8_t>(c.mode));
    w.put(c.velocity);
    w.put(c.target_stress);
    w.put(c.relaxation);
    w.put(c.max_velocity);
    w.put(st.wall_force[k]);
    w.put(st.wall_stiffness[k]);
    w.put(st.wall_contacts[k]);
  }
  w.put(st.strain_reference.lo);
  w.put(st.strain_reference.hi);
  w.put(st.time);
  w.put(st.dt);
  w.put(st.first_auto_dt);
  w.put(st.step);
  w.put(st.rebuilds);
  w.put(static_cast<std::uint8_t>(st.rebuild_needed));
  w.put(static_cast<std::uint8_t>(st.masses_scaled));
  const Controls& c = st.controls;
  w.put(c.local_damping);
  w.put(c.fixed_timestep);
  w.put(c.timestep_safety);
  w.put(c.timestep_interval);
  w.put(c.min_timestep);
  w.put(static_cast<std::uint8_t>(c.density_scaling));
  w.put(c.scaled_timestep);
  w.put(static_cast<std::uint8_t>(c.track_energy));
  w.put(static_cast<std::uint8_t>(c.freeze_plasticity));
  const EnergyBudget& e = st.energy;
  w.put(e.kinetic);
  w.put(e.elastic);
  w.put(e.damping);
  w.put(e.friction);
  w.put(e.viscous);
  w.put(e.plastic);
  w.put(e.bond_failure);
  w.put(e.boundary_work);
  w.put(e.mass_scaling);
  w.put<std::uint64_t>(st.groups.size());
  for (const GroupState& g : st.groups) {
    w.put_vector(g.ids);
    w.put(static_cast<std::uint8_t>(g.prescribed));
    w.put(g.velocity);
  }
  // The crack log, field by field (a Crack has padding bytes, which must not reach the hash).
  w.put<std::uint64_t>(st.cracks.size());
  for (const Crack& k : st.cracks.cracks()) {
    w.put(k.time);
    w.put(k.step);
    w.put(static_cast<std::uint8_t>(k.mode));
    w.put(k.position);
    w.put(k.normal);
    w.put(k.particle_i);
    w.put(k.particle_j);
    w.put(k.radius);
    w.put(k.normal_stress);
    w.put(k.shear_stress);
  }
  // Last step's contact forces (measurements), in slot order.
  std::vector<Vec3> force_j(st.pair_j.size()), torque_j(force_j.size());
  for (std::size_t k = 0; k < force_j.size(); ++k) {
    force_j[k] = pair_force_on_j(k);
    torque_j[k] = pair_torque_on_j(k);
  }
  w.put_vector(force_j);
  w.put_vector(torque_j);
  w.put_vector(wall_force_on_wall_);
  w.put_vector(wall_kn_);
}

namespace {

// A law's histories, after the name it was written with (which must be this model's law).
template <class HistoryVariant>
void read_histories(common::ByteReader& r, HistoryVariant& histories, const char* role) {
  std::visit(
      [&](auto& a) {
        using L = typename std::decay_t<decltype(a)>::Law;
        const std::string name = r.get_string();
        if (name != L::kName)
          throw SnapshotError(std::string("snapshot was written with ") + role + " law '" + name +
                              "', this model uses '" + L::kName + "'");
        r.get_vector(a.history);
      },
      histories);
}

// Particles and the pair contacts, in serialize()'s order.
void read_particles_and_pairs(common::ByteReader& r, State& st) {
  r.get_vector(st.id);
  r.get_vector(st.index_of);
  r.get_vector(st.position);
  r.get_vector(st.velocity);
  r.get_vector(st.spin);
  r.get_vector(st.force);
  r.get_vector(st.torque);
  r.get_vector(st.reference_position);
  r.get_vector(st.radius);
  r.get_vector(st.mass);
  r.get_vector(st.inverse_mass);
  r.get_vector(st.inverse_inertia);
  r.get_vector(st.group_of);
  r.get_vector(st.pair_start);
  r.get_vector(st.pair_j);
  r.get_vector(st.pair_active);
  r.get_vector(st.pair_overlap);
}

// The walls and their controls, the strain reference, time, controls and the energy budget.
void read_walls_clock_and_energy(common::ByteReader& r, State& st) {
  for (int k = 0; k < kWallCount; ++k) {
    st.wall_position[k] = r.get<double>();
    st.wall_reference_position[k] = r.get<double>();
    WallControl& c = st.wall_control[k];
    c.mode = static_cast<WallMode>(r.get<std::uint8_t>());
    c.velocity = r.get<double>();
    c.target_stress = r.get<double>();
    c.relaxation = r.get<double>();
    c.max_velocity = r.get<double>();
    st.wall_force[k] = r.get<Vec3>();
    st.wall_stiffness[k] = r.get<double>();
    st.wall_contacts[k] = r.get<int>();
  }
  st.strain_reference.lo = r.get<Vec3>();
  st.strain_reference.hi = r.get<Vec3>();
  st.time = r.get<double>();
  st.dt = r.get<double>();
  st.first_auto_dt = r.get<double>();
  st.step = r.get<std::int64_t>();
  st.rebuilds = r.get<std::int64_t>();
  st.rebuild_needed = r.get<std::uint8_t>() != 0;
  st.masses_scaled = r.get<std::uint8_t>() != 0;
  Controls& c = st.controls;
  c.local_damping = r.get<double>();
  c.fixed_timestep = r.get<double>();
  c.timestep_safety = r.get<double>();
  c.timestep_interval = r.get<int>();
  c.min_timestep = r.get<double>();
  c.density_scaling = r.get<std::uint8_t>() != 0;
  c.scaled_timestep = r.get<double>();
  c.track_energy = r.get<std::uint8_t>() != 0;
  c.freeze_plasticity = r.get<std::uint8_t>() != 0;
  EnergyBudget& e = st.energy;
  e.kinetic = r.get<double>();
  e.elastic = r.get<double>();
  e.damping = r.get<double>();
  e.friction = r.get<double>();
  e.viscous = r.get<double>();
  e.plastic = r.get<double>();
  e.bond_failure = r.get<double>();
  e.boundary_work = r.get<double>();
  e.mass_scaling = r.get<double>();
}

// The particle groups and the crack log.
void read_groups_and_cracks(common::ByteReader& r, State& st) {
  const auto groups = r.get<std::uint64_t>();
  if (groups > r.remaining()) throw SnapshotError("snapshot is truncated or corrupt (group count)");
  st.groups.resize(groups);
  for (GroupState& g : st.groups) {
    r.get_vector(g.ids);
    g.prescribed = r.get<std::uint8_t>() != 0;
    g.velocity = r.get<Vec3>();
  }
  const auto cracks = r.get<std::uint64_t>();
  if (cracks > r.remaining()) throw SnapshotError("snapshot is truncated or corrupt (crack count)");
  for (std::uint64_t c = 0; c < cracks; ++c) {
    Crack k;
    k.time = r.get<double>();
    k.step = r.get<std::int64_t>();
    const auto mode = r.get<std::uint8_t>();
    if (mode > static_cast<std::uint8_t>(BondFailure::shear))
      throw SnapshotError("snapshot is truncated or corrupt (crack mode)");
    k.mode = static_cast<BondFailure>(mode);
    k.position = r.get<Vec3>();
    k.normal = r.get<Vec3>();
    k.particle_i = r.get<std::uint64_t>();
    k.particle_j = r.get<std::uint64_t>();
    k.radius = r.get<double>();
    k.normal_stress = r.get<double>();
    k.shear_stress = r.get<double>();
    st.cracks.record(k);
  }
}

// Every array has the size the model and the contact lists say.
bool sizes_match(const State& st, std::size_t n, std::size_t force_j, std::size_t torque_j,
                 std::size_t wall_force, std::size_t wall_kn) {
  const std::size_t pairs = st.pair_j.size(), walls = st.wall_of.size();
  return st.id.size() == n && st.index_of.size() == n && st.position.size() == n &&
         st.velocity.size() == n && st.spin.size() == n && st.force.size() == n &&
         st.torque.size() == n && st.reference_position.size() == n && st.radius.size() == n &&
         st.mass.size() == n && st.inverse_mass.size() == n && st.inverse_inertia.size() == n &&
         st.group_of.size() == n && st.pair_start.size() == n + 1 &&
         st.incoming_start.size() == n + 1 && st.wall_start.size() == n + 1 &&
         st.pair_active.size() == pairs && st.pair_overlap.size() == pairs &&
         st.incoming_slot.size() == pairs && st.wall_active.size() == walls &&
         st.wall_overlap.size() == walls && force_j == pairs && torque_j == pairs &&
         wall_force == walls && wall_kn == walls &&
         std::visit([&](const auto& a) { return a.history.size() == pairs; }, st.pair_history) &&
         std::visit([&](const auto& a) { return a.history.size() == walls; }, st.wall_history);
}

}  // namespace

void Simulation::deserialize(const unsigned char* data, std::size_t size) {
  common::ByteReader r(data, size);
  State st;
  read_particles_and_pairs(r, st);
  st.pair_history = state_.pair_history;  // the model's law
  read_histories(r, st.pair_history, "pair");
  r.get_vector(st.incoming_start);
  r.get_vector(st.incoming_slot);
  r.get_vector(st.wall_start);
  r.get_vector(st.wall_of);
  r.get_vector(st.wall_active);
  r.get_vector(st.wall_overlap);
  st.wall_history = state_.wall_history;
  read_histories(r, st.wall_history, "wall");
  read_walls_clock_and_energy(r, st);
  read_groups_and_cracks(r, st);
  std::vector<Vec3> force_j, torque_j, wall_force;
  std::vector<double> wall_kn;
  r.get_vector(force_j);
  r.get_vector(torque_j);
  r.get_vector(wall_force);
  r.get_vector(wall_kn);
  if (r.remaining() != 0) throw SnapshotError("snapshot has trailing data (corrupt)");
  if (!sizes_match(st, model_.size(), force_j.size(), torque_j.size(), wall_force.size(),
                   wall_kn.size()))
    throw SnapshotError("snapshot does not match this model (array sizes differ)");
  if (const std::string why = structural_problem(st); !why.empty())
    throw SnapshotError("snapshot is corrupt: " + why);
  const std::size_t pairs = st.pair_j.size(), walls = st.wall_of.size();
  state_ = std::move(st);
  wall_force_on_wall_ = std::move(wall_force);
  wall_kn_ = std::move(wall_kn);
  pair_kn_.assign(pairs, 0.0);
  pair_kt_.assign(pairs, 0.0);
  pair_kb_.assign(pairs, 0.0);
  wall_kt_.assign(walls, 0.0);
  index_slot_owners();
  pair_load_j_.resize(6 * pairs);
  for (std::size_t k = 0; k < pairs; ++k) {
    double* load = pair_load_j_.data() + 6 * static_cast<std::size_t>(incoming_position_[k]);
    Vec3::Map(load) = force_j[k];
    Vec3::Map(load + 3) = torque_j[k];
  }
}

std::uint64_t Simulation::state_hash() const {
  std::vector<unsigned char> bytes;
  serialize(bytes);
  return hash_bytes(bytes.data(), bytes.size());
}

Snapshot Simulation::snapshot() const {
  std::vector<unsigned char> payload;
  serialize(payload);
  return seal_snapshot(payload, model_.hash());
}

Snapshot seal_snapshot(const std::vector<unsigned char>& payload, std::uint64_t model_hash) {
  const std::uint64_t payload_size = payload.size();
  const std::uint64_t checksum = hash_bytes(payload.data(), payload.size());
  Snapshot s;
  s.bytes.resize(kMagicSize + sizeof kFormatVersion + 3 * sizeof(std::uint64_t) + payload.size());
  unsigned char* p = s.bytes.data();
  auto append = [&p](const void* src, std::size_t n) {
    if (n > 0) std::memcpy(p, src, n);
    p += n;
  };
  append(kMagic, kMagicSize);
  append(&kFormatVersion, sizeof kFormatVersion);
  append(&model_hash, sizeof model_hash);
  append(&payload_size, sizeof payload_size);
  append(payload.data(), payload.size());
  append(&checksum, sizeof checksum);
  return s;
}

namespace {

struct Payload {
  const unsigned char* data = nullptr;
  std::size_t size = 0;
  std::uint64_t model_hash = 0;
};

// The payload of a snapshot whose magic, version, size and checksum hold; SnapshotError else.
Payload checked_payload(const Snapshot& snapshot) {
  const auto& b = snapshot.bytes;
  const std::size_t header = kMagicSize + sizeof(std::uint32_t) + 2 * sizeof(std::uint64_t);
  if (b.size() < kMagicSize || std::memcmp(b.data(), kMagic, kMagicSize) != 0)
    throw SnapshotError("not a grainwave snapshot (bad magic bytes)");
  if (b.size() < header + sizeof(std::uint64_t))
    throw SnapshotError("snapshot is truncated (shorter than its header)");
  common::ByteReader r(b.data() + kMagicSize, header - kMagicSize);
  const auto version = r.get<std::uint32_t>();
  const auto model_hash = r.get<std::uint64_t>();
  const auto payload = r.get<std::uint64_t>();
  if (version != kFormatVersion)
    throw SnapshotError(
        "snapshot format version " + std::to_string(version) + "; this build reads version " +
        std::to_string(kFormatVersion) +
        (version < kFormatVersion
             ? " only (an older build wrote it: snapshots are not converted, make it again)"
             : " only (a newer build wrote it)"));
  if (payload != b.size() - header - sizeof(std::uint64_t))
    throw SnapshotError("snapshot is truncated or has extra bytes (payload " +
                        std::to_string(payload) + " bytes, file holds " +
                        std::to_string(b.size() - header - sizeof(std::uint64_t)) + ")");
  std::uint64_t checksum;
  std::memcpy(&checksum, b.data() + header + payload, sizeof checksum);
  if (checksum != hash_bytes(b.data() + header, payload))
    throw SnapshotError("snapshot checksum mismatch: the data is corrupt");
  return {b.data() + header, static_cast<std::size_t>(payload), model_hash};
}

// Skips a law's history array (name, then count + elements) without knowing the model.
template <class Variant>
void skip_history(common::ByteReader& r) {
  const std::string name = r.get_string();
  Variant law;
  try {
    law = law_by_name<Variant>(name);
  } catch (const std::invalid_argument& e) {
    throw SnapshotError(std::string("snapshot of an unknown law: ") + e.what());
  }
  const std::size_t element = std::visit(
      [](const auto& c) { return sizeof(typename std::decay_t<decltype(c)>::Law::History); }, law);
  r.skip(r.get_size(element) * element);
}

}  // namespace

std::vector<unsigned char> snapshot_payload(const Snapshot& snapshot) {
  const Payload p = checked_payload(snapshot);
  return {p.data, p.data + p.size};
}

void Simulation::restore(const Snapshot& snapshot) {
  const Payload p = checked_payload(snapshot);
  if (p.model_hash != model_.hash())
    throw SnapshotError(
        "snapshot belongs to another model (model hash differs: particles, box, "
        "walls, laws or skin changed)");
  deserialize(p.data, p.size);
}

SnapshotSpheres read_snapshot_spheres(const Snapshot& snapshot) {
  const Payload p = checked_payload(snapshot);
  common::ByteReader r(p.data, p.size);
  const auto id = r.get_vector<std::int32_t>();
  r.get_vector<std::int32_t>();  // index_of
  const auto position = r.get_vector<Vec3>();
  const auto velocity = r.get_vector<Vec3>();
  const auto spin = r.get_vector<Vec3>();
  r.get_vector<Vec3>();  // force
  r.get_vector<Vec3>();  // torque
  r.get_vector<Vec3>();  // reference_position
  const auto radius = r.get_vector<double>();
  const auto mass = r.get_vector<double>();
  const std::size_t n = id.size();
  if (position.size() != n || velocity.size() != n || spin.size() != n || radius.size() != n ||
      mass.size() != n)
    throw SnapshotError("snapshot is corrupt (particle arrays of different sizes)");
  SnapshotSpheres out;
  out.position.resize(n);
  out.velocity.resize(n);
  out.spin.resize(n);
  out.radius.resize(n);
  out.mass.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(id[k]);
    if (id[k] < 0 || i >= n) throw SnapshotError("snapshot is corrupt (particle id)");
    out.position[i] = position[k];
    out.velocity[i] = velocity[k];
    out.spin[i] = spin[k];
    out.radius[i] = radius[k];
    out.mass[i] = mass[k];
  }
  for (int k = 0; k < 2; ++k) r.get_vector<double>();  // inverse mass and inertia
  r.get_vector<std::uint16_t>();                       // group_of
  // Contact storage, skipped: pair_start, pair_j, pair_active, pair_overlap, pair histories,
  // incoming_start, incoming_slot, wall_start, wall_of, wall_active, wall_overlap, wall histories.
  for (int k = 0; k < 2; ++k) r.get_vector<std::int32_t>();
  r.get_vector<std::uint8_t>();
  r.get_vector<double>();
  skip_history<PairLaw>(r);
  for (int k = 0; k < 3; ++k) r.get_vector<std::int32_t>();
  for (int k = 0; k < 2; ++k) r.get_vector<std::uint8_t>();
  r.get_vector<double>();
  skip_history<WallLaw>(r);
  for (int k = 0; k < kWallCount; ++k) {
    const double at = r.get<double>();
    (k % 2 == 0 ? out.box.lo : out.box.hi)[k / 2] = at;
    r.skip(sizeof(double) + 1 + 4 * sizeof(double) + sizeof(Vec3) + sizeof(double) + sizeof(int));
  }
  r.skip(2 * sizeof(Vec3));  // strain reference
  out.time = r.get<double>();
  r.skip(2 * sizeof(double));  // dt, first automatic dt
  out.step = r.get<std::int64_t>();
  r.skip(sizeof(std::int64_t) + 1);  // rebuilds, rebuild_needed
  out.masses_scaled = r.get<std::uint8_t>() != 0;
  return out;
}

void Simulation::save_snapshot(const std::filesystem::path& file) const {
  const Snapshot s = snapshot();
  const std::filesystem::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw SnapshotError("cannot write snapshot " + tmp.string());
    out.write(reinterpret_cast<const char*>(s.bytes.data()),
              static_cast<std::streamsize>(s.bytes.size()));
    if (!out) throw SnapshotError("writing snapshot " + tmp.string() + " failed");
  }
  std::filesystem::rename(tmp, file);
}

namespace {

Snapshot read_snapshot_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw SnapshotError("cannot open snapshot " + file.string());
  Snapshot s;
  s.bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return s;
}

}  // namespace

void Simulation::load_snapshot(const std::filesystem::path& file) {
  const Snapshot s = read_snapshot_file(file);
  try {
    restore(s);
  } catch (const SnapshotError& e) {
    throw SnapshotError("snapshot " + file.string() + ": " + e.what());
  }
}

SnapshotSpheres read_snapshot_spheres(const std::filesystem::path& file) {
  const Snapshot s = read_snapshot_file(file);
  try {
    return read_snapshot_spheres(s);
  } catch (const SnapshotError& e) {
    throw SnapshotError("snapshot " + file.string() + ": " + e.what());
  }
}

}  // namespace grainwave::dem
