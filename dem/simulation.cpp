#include "dem/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <sstream>

#include "dem/batch_kernels.hpp"
#include "dem/simulation_kernels.hpp"

namespace grainwave::dem {

// Compiled in dem/contact_pass_<law>.cpp.
GRAINWAVE_CONTACT_PASS_PAIR_LAW(extern, LinearLaw)
GRAINWAVE_CONTACT_PASS_PAIR_LAW(extern, HertzMindlinLaw)
GRAINWAVE_CONTACT_PASS_PAIR_LAW(extern, LiFjaerLaw)

namespace {

double sphere_mass(double radius, double density) {
  return density * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
}

std::string format_failure(const char* what, std::int64_t step, double time) {
  std::ostringstream os;
  os.precision(10);
  os << what << " at step " << step << ", t = " << time << " s";
  return os.str();
}

int sign(double v) {
  return (v > 0.0) - (v < 0.0);
}

// The wall law's stiffnesses at first touch (its onset_stiffness hook; none: zero).
std::pair<double, double> wall_onset_stiffness(const WallLaw& law) {
  return std::visit(
      [](const auto& choice) -> std::pair<double, double> {
        using L = typename std::decay_t<decltype(choice)>::Law;
        if constexpr (requires { L::onset_stiffness(choice.params); })
          return L::onset_stiffness(choice.params);
        else
          return {0.0, 0.0};
      },
      law);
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
  vector_kernels_ = vector_kernels_from_environment();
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

// ------------------------------------------------------------------------------------------------
// Neighbour search: linked cells, Verlet list with skin, history carried over by pair key.

void Simulation::rebuild_neighbours() {
  State& st = state_;
  const int n = static_cast<int>(st.id.size());
  const double skin = model_.skin;
  double r_max = 0.0;
  for (double r : st.radius) r_max = std::max(r_max, r);
  const double cell = 2.0 * r_max + skin;

  // Cell grid over the particles' bounding box (particles may sit outside absent walls).
  Vec3 lo = st.position[0], hi = st.position[0];
  for (const Vec3& x : st.position) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  // Cells per axis, counted in doubles (a cloud spread over 1e100 m must not overflow an int).
  std::array<int, 3> dims;
  std::int64_t total = 1;
  double cell_size = cell;
  auto count_cells = [&] {
    total = 1;
    for (int a = 0; a < 3; ++a) {
      const double cells = std::floor((hi[a] - lo[a]) / cell_size) + 1.0;
      dims[a] = static_cast<int>(std::clamp(cells, 1.0, double(1 << 20)));
      total *= dims[a];
    }
  };
  count_cells();
  // A sparse, spread-out cloud would make a huge grid; coarsen (still correct, just slower).
  while (total > 8 * static_cast<std::int64_t>(n) + 64) {
    cell_size *= 2.0;
    count_cells();
  }
  auto cell_of = [&](const Vec3& x) {
    std::array<int, 3> c;
    for (int a = 0; a < 3; ++a)
      c[a] = static_cast<int>(
          std::clamp(std::floor((x[a] - lo[a]) / cell_size), 0.0, double(dims[a] - 1)));
    return c;
  };
  auto linear = [&](const std::array<int, 3>& c) {
    return (static_cast<std::int64_t>(c[2]) * dims[1] + c[1]) * dims[0] + c[0];
  };
  std::vector<std::int64_t> cell_index(n);
  for (int i = 0; i < n; ++i) cell_index[i] = linear(cell_of(st.position[i]));

  // Old contacts, keyed by ids (before any re-ordering).
  using OldContact = Kernels<LinearLaw, LinearLaw>::OldContact;
  std::vector<OldContact> old_pairs, old_walls;
  std::visit(
      [&](const auto& ph, const auto& wh) {
        using PL = typename std::decay_t<decltype(ph)>::Law;
        using WL = typename std::decay_t<decltype(wh)>::Law;
        std::vector<typename Kernels<PL, WL>::OldContact> a, b;
        Kernels<PL, WL>::collect_old_pairs(st, ph.history, a);
        Kernels<PL, WL>::collect_old_walls(st, wh.history, b);
        for (auto& c : a) old_pairs.push_back({c.id_a, c.id_b, c.slot, c.i_is_a, c.keep});
        for (auto& c : b) old_walls.push_back({c.id_a, c.id_b, c.slot, c.i_is_a, c.keep});
      },
      st.pair_history, st.wall_history);

  // Spatial sort for locality: storage order = cell order (stable). Every 10th rebuild.
  if (st.rebuilds % 10 == 0) {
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

  // Linked cells: particles of each cell, in index order.
  std::vector<std::int32_t> cell_start(total + 1, 0), cell_particles(n);
  for (int i = 0; i < n; ++i) ++cell_start[cell_index[i] + 1];
  for (std::int64_t c = 0; c < total; ++c) cell_start[c + 1] += cell_start[c];
  {
    std::vector<std::int32_t> fill(cell_start.begin(), cell_start.end() - 1);
    for (int i = 0; i < n; ++i) cell_particles[fill[cell_index[i]]++] = i;
  }

  // Candidate pairs j > i with gap < skin, plus the persisting contacts out of range.
  std::vector<std::int32_t> new_start(n + 1, 0);
  std::vector<std::int32_t> new_j;
  new_j.reserve(static_cast<std::size_t>(n) * 8);
  std::vector<std::vector<std::int32_t>> extra(n);
  for (const auto& c : old_pairs)
    if (c.keep) {
      const int a = st.index_of[c.id_a], b = st.index_of[c.id_b];
      extra[std::min(a, b)].push_back(std::max(a, b));
    }
  std::vector<std::int32_t> list;
  for (int i = 0; i < n; ++i) {
    list.clear();
    const auto ci = cell_of(st.position[i]);
    const Vec3 xi = st.position[i];
    const double ri = st.radius[i];
    for (int dz = -1; dz <= 1; ++dz) {
      const int cz = ci[2] + dz;
      if (cz < 0 || cz >= dims[2]) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        const int cy = ci[1] + dy;
        if (cy < 0 || cy >= dims[1]) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          const int cx = ci[0] + dx;
          if (cx < 0 || cx >= dims[0]) continue;
          const std::int64_t c = linear({cx, cy, cz});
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
    new_j.insert(new_j.end(), list.begin(), list.end());
    new_start[i + 1] = static_cast<std::int32_t>(new_j.size());
  }
  const std::size_t pairs = new_j.size();
  // Peak memory (the benchmark's bytes per particle is a peak RSS): the rebuild holds old and
  // new contact arrays at once, so every temporary goes as soon as it is used, and the slot
  // list keeps its size, not the 8-per-particle guess it was reserved with.
  auto release = [](auto& v) { std::decay_t<decltype(v)>().swap(v); };
  release(extra);
  release(cell_start);
  release(cell_particles);
  new_j.shrink_to_fit();

  // Match new slots to old contacts: both lists sorted by key, one merge.
  std::vector<std::int32_t> from(pairs, -1);
  std::vector<std::uint8_t> swap(pairs, 0);
  {
    struct Key {
      std::int32_t a, b, slot;
      bool i_is_a;
    };
    std::vector<Key> keys;
    keys.reserve(pairs);
    for (int i = 0; i < n; ++i)
      for (int k = new_start[i]; k < new_start[i + 1]; ++k) {
        const std::int32_t a = st.id[i], b = st.id[new_j[k]];
        keys.push_back({std::min(a, b), std::max(a, b), k, a < b});
      }
    auto less = [](const auto& p, const auto& q) { return p.a < q.a || (p.a == q.a && p.b < q.b); };
    std::sort(keys.begin(), keys.end(), less);
    std::sort(old_pairs.begin(), old_pairs.end(), [](const OldContact& p, const OldContact& q) {
      return p.id_a < q.id_a || (p.id_a == q.id_a && p.id_b < q.id_b);
    });
    std::size_t o = 0;
    for (const Key& key : keys) {
      while (o < old_pairs.size() && (old_pairs[o].id_a < key.a ||
                                      (old_pairs[o].id_a == key.a && old_pairs[o].id_b < key.b)))
        ++o;
      if (o < old_pairs.size() && old_pairs[o].id_a == key.a && old_pairs[o].id_b == key.b) {
        from[key.slot] = old_pairs[o].slot;
        swap[key.slot] = old_pairs[o].i_is_a != key.i_is_a;
      }
    }
  }
  release(old_pairs);
  std::vector<std::uint8_t> new_active(pairs, 0);
  std::vector<double> new_overlap(pairs, 0.0);
  for (std::size_t k = 0; k < pairs; ++k)
    if (from[k] >= 0) {
      new_active[k] = st.pair_active[from[k]];
      new_overlap[k] = st.pair_overlap[from[k]];
    }

  // Wall candidates: particles within the skin of a present wall (ordered by particle, wall).
  std::vector<std::int32_t> new_wall_start(n + 1, 0);
  std::vector<std::uint8_t> new_wall_of;
  for (int i = 0; i < n; ++i) {
    for (int w = 0; w < kWallCount; ++w) {
      if (!model_.wall_present[w]) continue;
      const int a = w >> 1;
      const double gap = ((w & 1) ? st.wall_position[w] - st.position[i][a]
                                  : st.position[i][a] - st.wall_position[w]) -
                         st.radius[i];
      if (gap < skin) new_wall_of.push_back(static_cast<std::uint8_t>(w));
    }
    new_wall_start[i + 1] = static_cast<std::int32_t>(new_wall_of.size());
  }
  const std::size_t wall_slots = new_wall_of.size();
  std::vector<std::int32_t> wall_from(wall_slots, -1);
  {
    // Old wall contacts by (id, wall); new slots visited in (index, wall) order, so look up by
    // a sorted list (merge over ids in sorted order).
    std::sort(old_walls.begin(), old_walls.end(), [](const OldContact& p, const OldContact& q) {
      return p.id_a < q.id_a || (p.id_a == q.id_a && p.id_b < q.id_b);
    });
    std::size_t o = 0;
    for (int id = 0; id < n && o < old_walls.size(); ++id) {
      const int i = st.index_of[id];
      for (int k = new_wall_start[i]; k < new_wall_start[i + 1]; ++k) {
        while (o < old_walls.size() &&
               (old_walls[o].id_a < id ||
                (old_walls[o].id_a == id && old_walls[o].id_b < new_wall_of[k])))
          ++o;
        if (o < old_walls.size() && old_walls[o].id_a == id && old_walls[o].id_b == new_wall_of[k])
          wall_from[k] = old_walls[o].slot;
      }
      while (o < old_walls.size() && old_walls[o].id_a == id) ++o;  // out of range: ends
    }
  }
  std::vector<std::uint8_t> new_wall_active(wall_slots, 0);
  std::vector<double> new_wall_overlap(wall_slots, 0.0);
  std::vector<std::uint8_t> no_swap(wall_slots, 0);
  for (std::size_t k = 0; k < wall_slots; ++k)
    if (wall_from[k] >= 0) {
      new_wall_active[k] = st.wall_active[wall_from[k]];
      new_wall_overlap[k] = st.wall_overlap[wall_from[k]];
    }
  release(old_walls);
  // The step scratch is rewritten by the next contact pass (and zeroed below): drop it before
  // the histories are remapped, so it never coexists with two copies of them.
  release(pair_load_j_);
  release(pair_kn_);
  release(pair_kt_);
  release(pair_kb_);

  std::visit(
      [&](auto& ph, auto& wh) {
        using PL = typename std::decay_t<decltype(ph)>::Law;
        using WL = typename std::decay_t<decltype(wh)>::Law;
        using K = Kernels<PL, WL>;
        ph.history = K::template remap<typename PL::History, PL>(ph.history, from, swap);
        wh.history = K::template remap<typename WL::History, WL>(wh.history, wall_from, no_swap);
      },
      st.pair_history, st.wall_history);

  st.pair_start = std::move(new_start);
  st.pair_j = std::move(new_j);
  st.pair_active = std::move(new_active);
  st.pair_overlap = std::move(new_overlap);
  st.wall_start = std::move(new_wall_start);
  st.wall_of = std::move(new_wall_of);
  st.wall_active = std::move(new_wall_active);
  st.wall_overlap = std::move(new_wall_overlap);

  // Incoming lists: for each particle the slots where it is j, in slot order.
  st.incoming_start.assign(n + 1, 0);
  for (std::size_t k = 0; k < pairs; ++k) ++st.incoming_start[st.pair_j[k] + 1];
  for (int i = 0; i < n; ++i) st.incoming_start[i + 1] += st.incoming_start[i];
  st.incoming_slot.resize(pairs);
  {
    std::vector<std::int32_t> fill(st.incoming_start.begin(), st.incoming_start.end() - 1);
    for (std::size_t k = 0; k < pairs; ++k)
      st.incoming_slot[fill[st.pair_j[k]]++] = static_cast<std::int32_t>(k);
  }

  // Scratch sized once per rebuild (never in the step loop).
  index_slot_owners();
  pair_load_j_.assign(6 * pairs, 0.0);
  wall_force_on_wall_.assign(wall_slots, Vec3::Zero());
  wall_kn_.assign(wall_slots, 0.0);
  Kernels<LinearLaw, LinearLaw>::size_stiffness_scratch(*this);

  st.reference_position = st.position;
  st.wall_reference_position = st.wall_position;
  st.rebuild_needed = false;
  ++st.rebuilds;
}

bool Simulation::kernels_available() const {
  return vector_kernels_ && batch_kernels_supported();
}

bool Simulation::pair_kernel_vectorized() const {
  if (!kernels_available()) return false;
  if (std::holds_alternative<LawChoice<HertzMindlinLaw>>(model_.pair_law)) return true;
  if (const auto* law = std::get_if<LawChoice<LiFjaerLaw>>(&model_.pair_law))
    return li_fjaer_batch_applies(LiFjaerLaw::prepare(law->params));
  return false;
}

bool Simulation::wall_kernel_vectorized() const {
  return kernels_available() && std::holds_alternative<LawChoice<HertzMindlinLaw>>(model_.wall_law);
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

namespace {

// The calling thread's number and its team's size (0 and 1 outside a parallel region).
std::pair<int, int> thread_and_team() {
#ifdef _OPENMP
  return {omp_get_thread_num(), omp_get_num_threads()};
#else
  return {0, 1};
#endif
}

// Wall-clock seconds, for the threads' busy times (balance_threads).
double wall_seconds() {
#ifdef _OPENMP
  return omp_get_wtime();
#else
  return 0.0;  // one thread: nothing to balance
#endif
}

// Thread t's block [first, last) of `count` items split evenly over `team` threads, in thread
// order, the first count % team threads one more (as libgomp's schedule(static)).
std::pair<int, int> even_block(int count, int t, int team) {
  const int first = t * (count / team) + std::min(t, count % team);
  return {first, first + count / team + (t < count % team ? 1 : 0)};
}

}  // namespace

std::pair<int, int> Simulation::thread_block() const {
  const auto [t, team] = thread_and_team();
  if (thread_split_.size() == static_cast<std::size_t>(team) + 1)
    return {thread_split_[t], thread_split_[t + 1]};
  // A team of another size than asked for (the OpenMP runtime may give fewer threads): even
  // blocks, which every thread of the team computes alike.
  return even_block(thread_split_.empty() ? 0 : thread_split_.back(), t, team);
}

void Simulation::use_thread_split(int threads, int chunks) {
  const auto fits = [&](const std::vector<int>& split) {
    return split.size() == static_cast<std::size_t>(threads) + 1 && split.back() == chunks;
  };
  if (fits(thread_split_)) return;
  // The team governor tries another team now and then: the split of the team it comes back to is
  // kept, with its balance.
  std::swap(thread_split_, parked_split_);
  if (!fits(thread_split_)) {
    thread_split_.assign(threads + 1, 0);  // even blocks to start with
    for (int t = 0; t < threads; ++t) thread_split_[t + 1] = even_block(chunks, t, threads).second;
  }
  thread_busy_seconds_.assign(threads, 0.0);
  thread_load_.assign(threads, 0.0);
  balance_hold_ = 1;
}

void Simulation::balance_threads() {
  // Averages over ~8 steps; after a move, 8 steps' wait and a fresh start of the averages, so
  // that one slow step (the host took a core away) does not move the split back and forth.
  const std::size_t team = thread_load_.size();
  if (balance_hold_ > 0) {
    if (--balance_hold_ == 0) thread_load_ = thread_busy_seconds_;
    return;
  }
  for (std::size_t t = 0; t < team; ++t)
    thread_load_[t] += 0.125 * (thread_busy_seconds_[t] - thread_load_[t]);
  bool moved = false;
  for (std::size_t b = 1; b < team; ++b) {
    const double left = thread_load_[b - 1], right = thread_load_[b];
    const int left_chunks = thread_split_[b] - thread_split_[b - 1];
    const int right_chunks = thread_split_[b + 1] - thread_split_[b];
    // A chunk moved changes the difference by about two chunks' time: move only if that brings it
    // closer to zero.
    const double chunk_seconds = (left + right) / (left_chunks + right_chunks);
    if (left - right > chunk_seconds && left_chunks > 1) {
      --thread_split_[b];
      moved = true;
    } else if (right - left > chunk_seconds && right_chunks > 1) {
      ++thread_split_[b];
      moved = true;
    }
  }
  if (moved) balance_hold_ = 8;
}

// ------------------------------------------------------------------------------------------------
// Time step

void Simulation::estimate_timestep_now() {
  // Stiffnesses need a force evaluation; do one without integrating on a copy-free path: the
  // next step's contact pass records them (want_stiffness_). Before any step, fall back to a
  // law-based estimate: every particle holding six contacts of the pair law at overlap 1e-3 r.
  State& st = state_;
  if (st.dt > 0.0) return;
  if (st.controls.fixed_timestep > 0.0) {
    st.dt = st.controls.fixed_timestep;
    return;
  }
  if (st.controls.density_scaling && st.controls.scaled_timestep > 0.0) {
    st.dt = st.controls.scaled_timestep;
    return;
  }
  double dt = std::numeric_limits<double>::infinity();
  std::visit(
      [&](const auto& pl) {
        using L = typename std::decay_t<decltype(pl)>::Law;
        for (std::size_t i = 0; i < st.id.size(); ++i) {
          typename L::History h{};
          ContactKinematics kin;
          kin.normal = Vec3::UnitX();
          kin.overlap = 1e-3 * st.radius[i];
          kin.overlap_increment = kin.overlap;
          kin.shear_increment = Vec3::Zero();
          kin.bend_increment = Vec3::Zero();
          kin.normal_velocity = 0.0;
          kin.shear_velocity = Vec3::Zero();
          kin.radius_i = kin.radius_j = st.radius[i];
          kin.effective_mass = 0.5 * st.mass[i];
          kin.dt = 1e-9;
          const ContactResponse resp = L::compute(kin, pl.params, h);
          const double k = 6.0 * std::max(resp.normal_stiffness, resp.shear_stiffness);
          if (k > 0.0) dt = std::min(dt, std::sqrt(2.0 * st.mass[i] / k));
        }
      },
      model_.pair_law);
  if (!std::isfinite(dt)) dt = 1e-6;
  st.dt = st.controls.timestep_safety * dt;
  if (st.first_auto_dt == 0.0) st.first_auto_dt = st.dt;
}

double Simulation::timestep() {
  estimate_timestep_now();
  return state_.dt;
}

// ------------------------------------------------------------------------------------------------
// The step

void Simulation::step() {
  do_step(true);
}

void Simulation::run(std::int64_t steps) {
  for (std::int64_t s = 0; s < steps; ++s) do_step(true);
}

void Simulation::evaluate_forces() {
  do_step(false);
}

void Simulation::do_step(bool integrate) {
  State& st = state_;
  Controls& ctl = st.controls;
  const bool rebuilt = st.rebuild_needed;
  if (rebuilt) rebuild_neighbours();
  // Time step of this step.
  if (ctl.fixed_timestep > 0.0)
    st.dt = ctl.fixed_timestep;
  else if (ctl.density_scaling && ctl.scaled_timestep > 0.0)
    st.dt = ctl.scaled_timestep;
  estimate_timestep_now();
  const bool auto_dt = !(ctl.fixed_timestep > 0.0);
  // A rebuild may give a body its first slot of a wall with an onset stiffness: it is sized for
  // it now, before it can reach the wall (a body without a slot was a skin away at the rebuild,
  // and the next rebuild comes before it can cross that).
  const std::pair<double, double> wall_onset = model_.size_for_wall_onset
                                                   ? wall_onset_stiffness(model_.wall_law)
                                                   : std::pair<double, double>{0.0, 0.0};
  const bool new_wall_slots = rebuilt && wall_onset.first > 0.0;
  const bool stiffness_step = integrate && (auto_dt || ctl.density_scaling) &&
                              (st.step % std::max(1, ctl.timestep_interval) == 0 ||
                               (ctl.density_scaling && !st.masses_scaled) || new_wall_slots);
  const int n = static_cast<int>(st.id.size());
  const int chunks = (n + kChunk - 1) / kChunk;
  // Per-chunk partial sums (reused: no allocation in the step loop).
  std::vector<ChunkSums>& sums = chunk_sums_;
  sums.assign(chunks, ChunkSums{});
  if (chunk_cracks_.size() < static_cast<std::size_t>(chunks)) chunk_cracks_.resize(chunks);
  const bool energy = ctl.track_energy && integrate;
  if (st.masses_scaled && !ctl.density_scaling) {
    // Back to the true masses at the bodies' velocities: booked like every mass change.
    if (energy) st.energy.mass_scaling -= kinetic_energy();
    apply_true_masses();
    if (energy) st.energy.mass_scaling += kinetic_energy();
    st.masses_scaled = false;
  }

  // 1., 3., 4. in one parallel region per step: each region costs a fork and a join (a wake-up
  // and a barrier of every thread), and at 4 500 particles a step takes well under a millisecond,
  // so two or three regions per step ate most of the second thread's gain. The loops inside go
  // over the same fixed chunks and particles whichever thread takes them, so results do not
  // change. Crack log, wall resultants and servo (2.) run after the region: the integration reads
  // none of them.
  double next_dt = st.dt;
  int stiffest = -1;
  double dt_min = std::numeric_limits<double>::infinity();
  const double safety = ctl.timestep_safety;
  const bool scaling = ctl.density_scaling && ctl.scaled_timestep > 0.0;

  if (stiffness_step) {
    particle_critical_dt_.resize(n);
    // Allocates only on the first such step after the controls switched to an automatic Δt.
    if (pair_kn_.size() != st.pair_j.size() || wall_kt_.size() != st.wall_of.size())
      Kernels<LinearLaw, LinearLaw>::size_stiffness_scratch(*this);
  }
  const double dt = st.dt;
  const double alpha = ctl.local_damping;
  std::vector<ChunkMotion>& motion = chunk_motion_;
  motion.assign(chunks, ChunkMotion{0.0, 0.0, 0.0, n, n});
  std::array<double, kWallCount> wall_pos = st.wall_position;
  std::array<bool, kWallCount> present = model_.wall_present;
  std::vector<Vec3>& group_velocity = group_velocity_;
  group_velocity.resize(st.groups.size());
  for (std::size_t g = 0; g < st.groups.size(); ++g) group_velocity[g] = st.groups[g].velocity;
  Vec3 low, high;  // escape bounds of the integration
  for (int a = 0; a < 3; ++a) {
    low[a] = present[2 * a] ? wall_pos[2 * a] : -std::numeric_limits<double>::infinity();
    high[a] = present[2 * a + 1] ? wall_pos[2 * a + 1] : std::numeric_limits<double>::infinity();
  }
  // Raw arrays for the gather and integration: through `st` every access re-reads the vectors'
  // data pointers, which the stores of the loop might (for the compiler) have changed.
  Vec3* const position = st.position.data();
  Vec3* const velocity = st.velocity.data();
  Vec3* const spin = st.spin.data();
  Vec3* const force = st.force.data();
  Vec3* const torque = st.torque.data();
  const Vec3* const reference_position = st.reference_position.data();
  const double* const load_j = pair_load_j_.data();
  const double* const inverse_mass = st.inverse_mass.data();
  const double* const inverse_inertia = st.inverse_inertia.data();
  const std::uint16_t* const group_of = st.group_of.data();
  const std::int32_t* const incoming_start = st.incoming_start.data();
  // The same step eight particles at a time where the CPU has AVX-512 (dem/batch_kernels.hpp).
  const bool particles_batched = integrate && kernels_available();
  ParticleStepArrays particle_arrays{};
  if (particles_batched) {
    auto raw = [](auto* vec3s) { return reinterpret_cast<double*>(vec3s); };
    particle_arrays = {raw(position),
                       raw(velocity),
                       raw(spin),
                       raw(force),
                       raw(torque),
                       reinterpret_cast<const double*>(reference_position),
                       load_j,
                       incoming_start,
                       inverse_mass,
                       inverse_inertia,
                       group_of,
                       reinterpret_cast<const double*>(group_velocity.data()),
                       dt,
                       alpha,
                       {low[0], low[1], low[2]},
                       {high[0], high[1], high[2]}};
  }
  const int threads =
      team_governor_.team(Kernels<LinearLaw, LinearLaw>::thread_count(*this, chunks));
  use_thread_split(threads, chunks);
  const double region_start = wall_seconds();
#pragma omp parallel num_threads(threads)
  {
    const double pass_start = wall_seconds();
    // 1. Contact forces, each thread its block. Its busy time (this pass and its integration, not
    // the waits) is what balance_threads evens out.
    std::visit(
        [&](const auto& pl, const auto& wl, auto& ph, auto& wh) {
          using PL = typename std::decay_t<decltype(pl)>::Law;
          using WL = typename std::decay_t<decltype(wl)>::Law;
          using PHA = std::decay_t<decltype(ph)>;
          using WHA = std::decay_t<decltype(wh)>;
          if constexpr (std::is_same_v<typename PHA::Law, PL> &&
                        std::is_same_v<typename WHA::Law, WL>) {
            using K = Kernels<PL, WL>;
            if (energy) {
              if (stiffness_step)
                K::template contact_pass<true, true>(*this, pl.params, wl.params, ph.history,
                                                     wh.history, sums);
              else
                K::template contact_pass<true, false>(*this, pl.params, wl.params, ph.history,
                                                      wh.history, sums);
            } else {
              if (stiffness_step)
                K::template contact_pass<false, true>(*this, pl.params, wl.params, ph.history,
                                                      wh.history, sums);
              else
                K::template contact_pass<false, false>(*this, pl.params, wl.params, ph.history,
                                                       wh.history, sums);
            }
          }
        },
        model_.pair_law, model_.wall_law, st.pair_history, st.wall_history);
    const auto thread = static_cast<std::size_t>(thread_and_team().first);
    const bool timed = thread < thread_busy_seconds_.size();
    if (timed) thread_busy_seconds_[thread] = wall_seconds() - pass_start;
#pragma omp barrier

    // 3. Critical time step from the stiffnesses of this force evaluation (docs/theory.md §6.3,
    // §7.1).
    if (stiffness_step) {
#pragma omp single
      {
        if (scaling) {
          if (energy) st.energy.mass_scaling -= kinetic_energy();  // at the old masses
          apply_true_masses();
          st.masses_scaled = true;
        }
      }
#pragma omp for schedule(static) reduction(min : dt_min)
      for (int i = 0; i < n; ++i) {
        Vec3 kt = Vec3::Zero(), kr = Vec3::Zero();
        auto add = [&](const Vec3& nrm, double kn, double ks, double kb) {
          const double l = st.radius[i];
          for (int a = 0; a < 3; ++a) {
            const double n2 = nrm[a] * nrm[a];
            kt[a] += kn * n2 + ks * (1.0 - n2);
            kr[a] += (ks * l * l + kb) * (1.0 - n2);
          }
        };
        for (int k = st.pair_start[i]; k < st.pair_start[i + 1]; ++k)
          if (pair_kn_[k] > 0.0 || pair_kt_[k] > 0.0)
            add((st.position[st.pair_j[k]] - st.position[i]).normalized(), pair_kn_[k], pair_kt_[k],
                pair_kb_[k]);
        for (int q = st.incoming_start[i]; q < st.incoming_start[i + 1]; ++q) {
          const int k = st.incoming_slot[q];
          if (pair_kn_[k] > 0.0 || pair_kt_[k] > 0.0) {
            const int owner = pair_owner_[k];
            add((st.position[owner] - st.position[i]).normalized(), pair_kn_[k], pair_kt_[k],
                pair_kb_[k]);
          }
        }
        for (int k = st.wall_start[i]; k < st.wall_start[i + 1]; ++k) {
          Vec3 nrm = Vec3::Zero();
          nrm[st.wall_of[k] >> 1] = 1.0;
          if (wall_kn_[k] > 0.0)
            add(nrm, wall_kn_[k], wall_kt_[k], 0.0);
          else if (wall_onset.first > 0.0)  // near the wall: sized as if it touched
            add(nrm, wall_onset.first, wall_onset.second, 0.0);
        }
        const double kt_max = kt.maxCoeff(), kr_max = kr.maxCoeff();
        if (scaling) {
          // Give the body the mass for which its own critical step is scaled_timestep / safety.
          const double target = ctl.scaled_timestep / safety;
          const double m = std::max(st.mass[i], 0.5 * kt_max * target * target);
          const double inertia =
              std::max(1.0 / st.inverse_inertia[i], 0.5 * kr_max * target * target);
          st.mass[i] = m;
          st.inverse_mass[i] = 1.0 / m;
          st.inverse_inertia[i] = 1.0 / inertia;
        }
        double dt_i = std::numeric_limits<double>::infinity();
        if (kt_max > 0.0) dt_i = std::sqrt(2.0 * st.mass[i] / kt_max);
        if (kr_max > 0.0) dt_i = std::min(dt_i, std::sqrt(2.0 / (st.inverse_inertia[i] * kr_max)));
        particle_critical_dt_[i] = dt_i;
        dt_min = std::min(dt_min, dt_i);
      }
      if (scaling && energy) {
#pragma omp single
        st.energy.mass_scaling += kinetic_energy();  // at the new ones, the same velocities
      }
    }
    // 4. Gather (fixed order) and integrate: each thread the particles whose contacts it
    // computed, results in motion[c].
    const double integration_start = wall_seconds();
    const auto [c_first, c_last] = thread_block();
    for (int c = c_first; c < c_last; ++c) {
      ChunkMotion& cm = motion[c];
      const int end = std::min(n, (c + 1) * kChunk);
      if (particles_batched) {
        if (energy)
          particle_step_batch<true>(particle_arrays, c * kChunk, end, cm);
        else
          particle_step_batch<false>(particle_arrays, c * kChunk, end, cm);
        continue;
      }
      // Sums in locals: through cm every store to the particle arrays would reload them.
      double ke = 0.0, dw = 0.0, max_disp2 = 0.0;
      int bad = n, escaped = n;
      for (int p = c * kChunk; p < end; ++p) {
        Vec3 f = force[p];
        Vec3 t = torque[p];
        for (int q = incoming_start[p]; q < incoming_start[p + 1]; ++q) {
          f += Vec3::Map(load_j + 6 * static_cast<std::ptrdiff_t>(q));
          t += Vec3::Map(load_j + 6 * static_cast<std::ptrdiff_t>(q) + 3);
        }
        force[p] = f;
        torque[p] = t;
        if (!integrate) continue;
        const double inv_m = inverse_mass[p];
        const double inv_i = inverse_inertia[p];
        const Vec3 v_old = velocity[p];
        const Vec3 w_old = spin[p];
        Vec3 v_new, w_new;
        Vec3 fd = Vec3::Zero(), td = Vec3::Zero();
        if (alpha > 0.0) {
          // Cundall: −α |F_k| sign(v_k), v_k the on-step estimate v_{n−½} + a Δt/2.
          const Vec3 v_on = v_old + 0.5 * dt * inv_m * f;
          const Vec3 w_on = w_old + 0.5 * dt * inv_i * t;
          for (int a = 0; a < 3; ++a) {
            fd[a] = -alpha * std::abs(f[a]) * sign(v_on[a]);
            td[a] = -alpha * std::abs(t[a]) * sign(w_on[a]);
          }
        }
        if (group_of[p] != 0)
          v_new = group_velocity[group_of[p] - 1];
        else
          v_new = v_old + dt * inv_m * (f + fd);
        w_new = w_old + dt * inv_i * (t + td);
        const Vec3 x_new = position[p] + dt * v_new;
        if (energy) {
          const Vec3 v_mid = 0.5 * (v_old + v_new);
          const Vec3 w_mid = 0.5 * (w_old + w_new);
          ke += 0.5 * (v_mid.squaredNorm() / inv_m + w_mid.squaredNorm() / inv_i);
          dw -= (fd.dot(v_mid) + td.dot(w_mid)) * dt;
        }
        velocity[p] = v_new;
        spin[p] = w_new;
        position[p] = x_new;
        if (!(x_new.allFinite() && v_new.allFinite() && w_new.allFinite())) bad = std::min(bad, p);
        // Through a wall <=> x < low or x > high on an axis (x − wall < 0 <=> x < wall exactly in
        // IEEE arithmetic), absent walls at ±∞: two vector compares instead of six branches.
        if ((x_new.array() < low.array()).any() || (x_new.array() > high.array()).any())
          escaped = std::min(escaped, p);
        max_disp2 = std::max(max_disp2, (x_new - reference_position[p]).squaredNorm());
      }
      cm = {ke, dw, max_disp2, bad, escaped};
    }
    if (timed) thread_busy_seconds_[thread] += wall_seconds() - integration_start;
  }

  team_governor_.record(wall_seconds() - region_start, !stiffness_step);
  if (threads > 1) balance_threads();
  double max_disp2 = 0.0;
  int bad = n, escaped = n;
  for (const ChunkMotion& cm : motion) {
    max_disp2 = std::max(max_disp2, cm.max_disp2);
    bad = std::min(bad, cm.bad);
    escaped = std::min(escaped, cm.escaped);
  }

  // Bond failures of this pass, in chunk order.
  for (std::vector<Crack>& found : chunk_cracks_) {
    for (const Crack& crack : found) st.cracks.record(crack);
    found.clear();
  }

  // 2. Wall resultants (fixed order), servo velocities.
  for (int w = 0; w < kWallCount; ++w) {
    st.wall_force[w].setZero();
    st.wall_stiffness[w] = 0.0;
    st.wall_contacts[w] = 0;
  }
  for (std::size_t k = 0; k < st.wall_of.size(); ++k) {
    const int w = st.wall_of[k];
    st.wall_force[w] += wall_force_on_wall_[k];
    if (st.wall_active[k]) {
      st.wall_stiffness[w] += wall_kn_[k];
      ++st.wall_contacts[w];
    }
  }
  const Box wb = wall_box();
  for (int w = 0; w < kWallCount; ++w) {
    WallControl& wc = st.wall_control[w];
    if (wc.mode != WallMode::servo || !integrate) continue;
    const int a = w >> 1;
    const double area =
        (wb.hi[(a + 1) % 3] - wb.lo[(a + 1) % 3]) * (wb.hi[(a + 2) % 3] - wb.lo[(a + 2) % 3]);
    const double error = wall_stress(static_cast<Wall>(w)) - wc.target_stress;
    // Outward speed G Δσ with G = α_s A / (Σ k_n Δt) (docs/theory.md §6.4); no contacts: full
    // speed. A dashpot on the wall contacts answers the wall speed within the same step, so each
    // contact counts with k_n + γ_n/Δt (otherwise the loop gain exceeds 1 and the wall chatters
    // at its velocity cap).
    double outward = st.wall_stiffness[w] > 0.0
                         ? wc.relaxation * area / (st.wall_stiffness[w] * st.dt) * error
                         : (error < 0.0 ? -wc.max_velocity : 0.0);
    outward = std::clamp(outward, -wc.max_velocity, wc.max_velocity);
    wc.velocity = (w & 1) ? outward : -outward;
  }

  if (stiffness_step) {
    if (auto_dt && !scaling && std::isfinite(dt_min)) {
      next_dt = safety * dt_min;
      if (st.first_auto_dt == 0.0) st.first_auto_dt = next_dt;
      const double floor = ctl.min_timestep > 0.0 ? ctl.min_timestep : 1e-4 * st.first_auto_dt;
      if (next_dt < floor) {
        for (int i = 0; i < n; ++i)
          if (particle_critical_dt_[i] == dt_min) {
            stiffest = i;
            break;
          }
      }
    }
  }

  if (!integrate) return;

  // 5. Walls move; bookkeeping.
  double max_wall = 0.0;
  for (int w = 0; w < kWallCount; ++w) {
    const double vw = st.wall_control[w].velocity;
    // Work of the wall on the particles: force on the particles is −wall_force.
    if (energy) st.energy.boundary_work -= st.wall_force[w][w >> 1] * vw * dt;
    st.wall_position[w] += vw * dt;
    max_wall = std::max(max_wall, std::abs(st.wall_position[w] - st.wall_reference_position[w]));
  }
  if (energy) {
    double ke = 0, dw = 0, el = 0, fr = 0, vi = 0, pl = 0, bf = 0;
    for (int c = 0; c < chunks; ++c) {
      ke += motion[c].kinetic;
      dw += motion[c].damping;
      el += sums[c].elastic;
      fr += sums[c].friction;
      vi += sums[c].viscous;
      pl += sums[c].plastic;
      bf += sums[c].bond_failure;
    }
    st.energy.kinetic = ke;
    st.energy.elastic = el;
    st.energy.damping += dw;
    st.energy.friction += fr;
    st.energy.viscous += vi;
    st.energy.plastic += pl;
    st.energy.bond_failure += bf;
  }
  const double failed_time = st.time;
  const std::int64_t failed_step = st.step;
  st.time += dt;
  ++st.step;
  st.dt = next_dt;
  const double max_disp = std::sqrt(max_disp2);
  if (2.0 * max_disp > model_.skin || max_disp + max_wall > model_.skin) st.rebuild_needed = true;

  // 6. Failures.
  if (bad < n) {
    // Name a contact with a non-finite force if there is one.
    std::int32_t other = SimulationFailure::kNoPartner;
    for (int k = st.pair_start[bad]; k < st.pair_start[bad + 1]; ++k)
      if (!pair_force_on_j(k).allFinite()) other = st.id[st.pair_j[k]];
    for (int q = st.incoming_start[bad]; q < st.incoming_start[bad + 1]; ++q) {
      const int k = st.incoming_slot[q];
      if (!pair_force_on_j(k).allFinite()) {
        const int owner =
            static_cast<int>(std::upper_bound(st.pair_start.begin(), st.pair_start.end(), k) -
                             st.pair_start.begin()) -
            1;
        other = st.id[owner];
      }
    }
    for (int k = st.wall_start[bad]; k < st.wall_start[bad + 1]; ++k)
      if (!wall_force_on_wall_[k].allFinite()) other = -1 - st.wall_of[k];
    std::string msg = format_failure("non-finite position/velocity", failed_step, failed_time) +
                      ": particle id " + std::to_string(st.id[bad]);
    if (other >= 0)
      msg += ", contact with particle id " + std::to_string(other);
    else if (other != SimulationFailure::kNoPartner)
      msg += ", contact with wall " + std::to_string(-1 - other);
    throw SimulationFailure(SimulationFailure::Kind::non_finite, failed_step, failed_time,
                            st.id[bad], other, msg);
  }
  if (escaped < n) {
    std::ostringstream os;
    os.precision(10);
    os << format_failure("particle escaped through a wall", failed_step, failed_time)
       << ": particle id " << st.id[escaped] << " at (" << st.position[escaped].transpose()
       << ") m, walls x [" << st.wall_position[0] << ", " << st.wall_position[1] << "] y ["
       << st.wall_position[2] << ", " << st.wall_position[3] << "] z [" << st.wall_position[4]
       << ", " << st.wall_position[5] << "]";
    throw SimulationFailure(SimulationFailure::Kind::escaped, failed_step, failed_time,
                            st.id[escaped], SimulationFailure::kNoPartner, os.str());
  }
  if (stiffest >= 0) {
    // The stiffest contact of the limiting particle.
    double k_max = -1.0;
    std::int32_t other = SimulationFailure::kNoPartner;
    for (int k = st.pair_start[stiffest]; k < st.pair_start[stiffest + 1]; ++k)
      if (pair_kn_[k] > k_max) k_max = pair_kn_[k], other = st.id[st.pair_j[k]];
    for (int q = st.incoming_start[stiffest]; q < st.incoming_start[stiffest + 1]; ++q) {
      const int k = st.incoming_slot[q];
      if (pair_kn_[k] > k_max) {
        k_max = pair_kn_[k];
        const int owner =
            static_cast<int>(std::upper_bound(st.pair_start.begin(), st.pair_start.end(), k) -
                             st.pair_start.begin()) -
            1;
        other = st.id[owner];
      }
    }
    std::ostringstream os;
    os.precision(6);
    os << format_failure("time step collapse", failed_step, failed_time) << ": critical step "
       << next_dt << " s (first " << st.first_auto_dt << " s) limited by particle id "
       << st.id[stiffest];
    if (other >= 0)
      os << ", stiffest contact with particle id " << other << " (k_n = " << k_max << " N/m)";
    throw SimulationFailure(SimulationFailure::Kind::timestep_collapse, failed_step, failed_time,
                            st.id[stiffest], other, os.str());
  }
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
