// Neighbour search of the Simulation (dem/engine/simulation.hpp): linked cells, a Verlet list with
// a skin, histories carried over by pair key. rebuild_neighbours runs the phases below in order.
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "dem/engine/simulation.hpp"
#include "dem/engine/simulation_kernels.hpp"

namespace grainwave::dem {

namespace {

using OldContact = PassSupport::OldContact;

// A cell grid over the particles' bounding box (particles may sit outside absent walls).
struct CellGrid {
  Vec3 lo;
  std::array<int, 3> dims;
  double cell_size;
  std::int64_t total;

  std::array<int, 3> cell_of(const Vec3& x) const {
    std::array<int, 3> c;
    for (int a = 0; a < 3; ++a)
      c[a] = static_cast<int>(
          std::clamp(std::floor((x[a] - lo[a]) / cell_size), 0.0, double(dims[a] - 1)));
    return c;
  }
  std::int64_t linear(const std::array<int, 3>& c) const {
    return (static_cast<std::int64_t>(c[2]) * dims[1] + c[1]) * dims[0] + c[0];
  }
};

CellGrid make_cell_grid(const std::vector<Vec3>& position, double cell) {
  CellGrid g;
  g.lo = position[0];
  Vec3 hi = position[0];
  for (const Vec3& x : position) {
    g.lo = g.lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  // Cells per axis, counted in doubles (a cloud spread over 1e100 m must not overflow an int).
  g.cell_size = cell;
  auto count_cells = [&] {
    g.total = 1;
    for (int a = 0; a < 3; ++a) {
      const double cells = std::floor((hi[a] - g.lo[a]) / g.cell_size) + 1.0;
      g.dims[a] = static_cast<int>(std::clamp(cells, 1.0, double(1 << 20)));
      g.total *= g.dims[a];
    }
  };
  count_cells();
  // A sparse, spread-out cloud would make a huge grid; coarsen (still correct, just slower).
  const auto n = static_cast<std::int64_t>(position.size());
  while (g.total > 8 * n + 64) {
    g.cell_size *= 2.0;
    count_cells();
  }
  return g;
}

// Storage order = cell order (stable), for locality.
void sort_by_cell(State& st, std::vector<std::int64_t>& cell_index) {
  const int n = static_cast<int>(st.id.size());
  std::vector<std::int32_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return cell_index[a] < cell_index[b]; });
  auto permute = [&](auto& v) {
    auto copy = v;
    for (int i = 0; i < n; ++i) v[i] = copy[order[i]];
  };
  permute(st.id);
  permute(st.position);
  permute(st.velocity);
  permute(st.spin);
  permute(st.force);
  permute(st.torque);
  permute(st.radius);
  permute(st.mass);
  permute(st.inverse_mass);
  permute(st.inverse_inertia);
  permute(st.group_of);
  permute(cell_index);
  for (int i = 0; i < n; ++i) st.index_of[st.id[i]] = i;
}

// Slots in CSR form by particle index: start (N+1) and the partner of each slot.
struct Slots {
  std::vector<std::int32_t> start;
  std::vector<std::int32_t> partner;  // particle index (pairs) or wall (walls)
};

template <class V>
void release(V& v) {
  V().swap(v);
}

// Candidate pairs j > i with gap < skin, plus the persisting contacts out of range.
Slots candidate_pairs(const State& st, const CellGrid& grid,
                      const std::vector<std::int64_t>& cell_index,
                      const std::vector<OldContact>& old_pairs, double skin) {
  const int n = static_cast<int>(st.id.size());
  // Linked cells: particles of each cell, in index order.
  std::vector<std::int32_t> cell_start(grid.total + 1, 0), cell_particles(n);
  for (int i = 0; i < n; ++i) ++cell_start[cell_index[i] + 1];
  for (std::int64_t c = 0; c < grid.total; ++c) cell_start[c + 1] += cell_start[c];
  {
    std::vector<std::int32_t> fill(cell_start.begin(), cell_start.end() - 1);
    for (int i = 0; i < n; ++i) cell_particles[fill[cell_index[i]]++] = i;
  }
  std::vector<std::vector<std::int32_t>> extra(n);
  for (const auto& c : old_pairs)
    if (c.keep) {
      const int a = st.index_of[c.id_a], b = st.index_of[c.id_b];
      extra[std::min(a, b)].push_back(std::max(a, b));
    }
  Slots s;
  s.start.assign(n + 1, 0);
  s.partner.reserve(static_cast<std::size_t>(n) * 8);
  std::vector<std::int32_t> list;
  for (int i = 0; i < n; ++i) {
    list.clear();
    const auto ci = grid.cell_of(st.position[i]);
    const Vec3 xi = st.position[i];
    const double ri = st.radius[i];
    for (int dz = -1; dz <= 1; ++dz) {
      const int cz = ci[2] + dz;
      if (cz < 0 || cz >= grid.dims[2]) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        const int cy = ci[1] + dy;
        if (cy < 0 || cy >= grid.dims[1]) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          const int cx = ci[0] + dx;
          if (cx < 0 || cx >= grid.dims[0]) continue;
          const std::int64_t c = grid.linear({cx, cy, cz});
          for (int q = cell_start[c]; q < cell_start[c + 1]; ++q) {
            const int j = cell_particles[q];
            if (j <= i) continue;
            const double reach = ri + st.radius[j] + skin;
            if ((st.position[j] - xi).squaredNorm() < reach * reach) list.push_back(j);
          }
        }
      }
    }
    list.insert(list.end(), extra[i].begin(), extra[i].end());
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    s.partner.insert(s.partner.end(), list.begin(), list.end());
    s.start[i + 1] = static_cast<std::int32_t>(s.partner.size());
  }
  // Peak memory (the benchmark's bytes per particle is a peak RSS): the rebuild holds old and
  // new contact arrays at once, so the slot list keeps its size, not the 8-per-particle guess
  // it was reserved with (the temporaries above go on return).
  s.partner.shrink_to_fit();
  return s;
}

bool id_less(const OldContact& p, const OldContact& q) {
  return p.id_a < q.id_a || (p.id_a == q.id_a && p.id_b < q.id_b);
}

// For each new pair slot the old slot of the same pair (−1: a new pair) and whether its sides
// swapped: both lists sorted by key, one merge. Sorts old_pairs.
void match_pair_slots(const State& st, const Slots& pairs, std::vector<OldContact>& old_pairs,
                      std::vector<std::int32_t>& from, std::vector<std::uint8_t>& swap) {
  const int n = static_cast<int>(st.id.size());
  from.assign(pairs.partner.size(), -1);
  swap.assign(pairs.partner.size(), 0);
  struct Key {
    std::int32_t a, b, slot;
    bool i_is_a;
  };
  std::vector<Key> keys;
  keys.reserve(pairs.partner.size());
  for (int i = 0; i < n; ++i)
    for (int k = pairs.start[i]; k < pairs.start[i + 1]; ++k) {
      const std::int32_t a = st.id[i], b = st.id[pairs.partner[k]];
      keys.push_back({std::min(a, b), std::max(a, b), k, a < b});
    }
  std::sort(keys.begin(), keys.end(),
            [](const Key& p, const Key& q) { return p.a < q.a || (p.a == q.a && p.b < q.b); });
  std::sort(old_pairs.begin(), old_pairs.end(), id_less);
  std::size_t o = 0;
  for (const Key& key : keys) {
    while (o < old_pairs.size() &&
           (old_pairs[o].id_a < key.a || (old_pairs[o].id_a == key.a && old_pairs[o].id_b < key.b)))
      ++o;
    if (o < old_pairs.size() && old_pairs[o].id_a == key.a && old_pairs[o].id_b == key.b) {
      from[key.slot] = old_pairs[o].slot;
      swap[key.slot] = old_pairs[o].i_is_a != key.i_is_a;
    }
  }
}

// Wall candidates: particles within the skin of a present wall (ordered by particle, wall).
Slots wall_candidates(const State& st, const Model& model, double skin) {
  const int n = static_cast<int>(st.id.size());
  Slots s;
  s.start.assign(n + 1, 0);
  for (int i = 0; i < n; ++i) {
    for (int w = 0; w < kWallCount; ++w) {
      if (!model.wall_present[w]) continue;
      const int a = w >> 1;
      const double gap = ((w & 1) ? st.wall_position[w] - st.position[i][a]
                                  : st.position[i][a] - st.wall_position[w]) -
                         st.radius[i];
      if (gap < skin) s.partner.push_back(w);
    }
    s.start[i + 1] = static_cast<std::int32_t>(s.partner.size());
  }
  return s;
}

// For each new wall slot the old slot of the same (particle, wall), −1 if none. Old wall
// contacts by (id, wall); new slots visited in (index, wall) order, so look up by a sorted list
// (merge over ids in sorted order). Sorts old_walls.
std::vector<std::int32_t> match_wall_slots(const State& st, const Slots& walls,
                                           std::vector<OldContact>& old_walls) {
  const int n = static_cast<int>(st.id.size());
  std::vector<std::int32_t> from(walls.partner.size(), -1);
  std::sort(old_walls.begin(), old_walls.end(), id_less);
  std::size_t o = 0;
  for (int id = 0; id < n && o < old_walls.size(); ++id) {
    const int i = st.index_of[id];
    for (int k = walls.start[i]; k < walls.start[i + 1]; ++k) {
      while (o < old_walls.size() &&
             (old_walls[o].id_a < id ||
              (old_walls[o].id_a == id && old_walls[o].id_b < walls.partner[k])))
        ++o;
      if (o < old_walls.size() && old_walls[o].id_a == id && old_walls[o].id_b == walls.partner[k])
        from[k] = old_walls[o].slot;
    }
    while (o < old_walls.size() && old_walls[o].id_a == id) ++o;  // out of range: ends
  }
  return from;
}

// The contact flags and overlaps of the slots carried over (zero for new slots).
template <class Flag>
void carry_over(const std::vector<std::int32_t>& from, std::vector<Flag>& active,
                std::vector<double>& overlap) {
  std::vector<Flag> new_active(from.size(), 0);
  std::vector<double> new_overlap(from.size(), 0.0);
  for (std::size_t k = 0; k < from.size(); ++k)
    if (from[k] >= 0) {
      new_active[k] = active[from[k]];
      new_overlap[k] = overlap[from[k]];
    }
  active = std::move(new_active);
  overlap = std::move(new_overlap);
}

// Incoming lists: for each particle the slots where it is j, in slot order.
void index_incoming(State& st) {
  const int n = static_cast<int>(st.id.size());
  const std::size_t pairs = st.pair_j.size();
  st.incoming_start.assign(n + 1, 0);
  for (std::size_t k = 0; k < pairs; ++k) ++st.incoming_start[st.pair_j[k] + 1];
  for (int i = 0; i < n; ++i) st.incoming_start[i + 1] += st.incoming_start[i];
  st.incoming_slot.resize(pairs);
  std::vector<std::int32_t> fill(st.incoming_start.begin(), st.incoming_start.end() - 1);
  for (std::size_t k = 0; k < pairs; ++k)
    st.incoming_slot[fill[st.pair_j[k]]++] = static_cast<std::int32_t>(k);
}

// The current contacts, keyed by ids (before any re-ordering).
void collect_old_contacts(const State& st, std::vector<OldContact>& pairs,
                          std::vector<OldContact>& walls) {
  std::visit(
      [&](const auto& ph, const auto& wh) {
        using PL = typename std::decay_t<decltype(ph)>::Law;
        using WL = typename std::decay_t<decltype(wh)>::Law;
        std::vector<typename Kernels<PL, WL>::OldContact> a, b;
        Kernels<PL, WL>::collect_old_pairs(st, ph.history, a);
        Kernels<PL, WL>::collect_old_walls(st, wh.history, b);
        for (auto& c : a) pairs.push_back({c.id_a, c.id_b, c.slot, c.i_is_a, c.keep});
        for (auto& c : b) walls.push_back({c.id_a, c.id_b, c.slot, c.i_is_a, c.keep});
      },
      st.pair_history, st.wall_history);
}

// Histories moved to their new slots (swapped where the pair's sides did), new slots fresh.
void remap_histories(State& st, const std::vector<std::int32_t>& from,
                     const std::vector<std::uint8_t>& swap,
                     const std::vector<std::int32_t>& wall_from) {
  const std::vector<std::uint8_t> no_swap(wall_from.size(), 0);
  std::visit(
      [&](auto& ph, auto& wh) {
        using PL = typename std::decay_t<decltype(ph)>::Law;
        using WL = typename std::decay_t<decltype(wh)>::Law;
        using K = Kernels<PL, WL>;
        ph.history = K::template remap<typename PL::History, PL>(ph.history, from, swap);
        wh.history = K::template remap<typename WL::History, WL>(wh.history, wall_from, no_swap);
      },
      st.pair_history, st.wall_history);
}

}  // namespace

void Simulation::rebuild_neighbours() {
  State& st = state_;
  const int n = static_cast<int>(st.id.size());
  const double skin = model_.skin;
  double r_max = 0.0;
  for (double r : st.radius) r_max = std::max(r_max, r);
  const CellGrid grid = make_cell_grid(st.position, 2.0 * r_max + skin);
  std::vector<std::int64_t> cell_index(n);
  for (int i = 0; i < n; ++i) cell_index[i] = grid.linear(grid.cell_of(st.position[i]));

  std::vector<OldContact> old_pairs, old_walls;
  collect_old_contacts(st, old_pairs, old_walls);
  if (st.rebuilds % 10 == 0) sort_by_cell(st, cell_index);  // every 10th rebuild

  Slots pairs = candidate_pairs(st, grid, cell_index, old_pairs, skin);
  release(cell_index);
  std::vector<std::int32_t> from;
  std::vector<std::uint8_t> swap;
  match_pair_slots(st, pairs, old_pairs, from, swap);
  release(old_pairs);
  carry_over(from, st.pair_active, st.pair_overlap);

  Slots walls = wall_candidates(st, model_, skin);
  const std::vector<std::int32_t> wall_from = match_wall_slots(st, walls, old_walls);
  release(old_walls);
  carry_over(wall_from, st.wall_active, st.wall_overlap);
  // The step scratch is rewritten by the next contact pass (and zeroed below): drop it before
  // the histories are remapped, so it never coexists with two copies of them.
  release(pair_load_j_);
  release(pair_kn_);
  release(pair_kt_);
  release(pair_kb_);
  remap_histories(st, from, swap, wall_from);

  st.pair_start = std::move(pairs.start);
  st.pair_j = std::move(pairs.partner);
  st.wall_start = std::move(walls.start);
  st.wall_of.assign(walls.partner.begin(), walls.partner.end());
  index_incoming(st);

  // Scratch sized once per rebuild (never in the step loop).
  index_slot_owners();
  pair_load_j_.assign(6 * st.pair_j.size(), 0.0);
  wall_force_on_wall_.assign(st.wall_of.size(), Vec3::Zero());
  wall_kn_.assign(st.wall_of.size(), 0.0);
  PassSupport::size_stiffness_scratch(*this);

  st.reference_position = st.position;
  st.wall_reference_position = st.wall_position;
  st.rebuild_needed = false;
  ++st.rebuilds;
}

}  // namespace grainwave::dem
