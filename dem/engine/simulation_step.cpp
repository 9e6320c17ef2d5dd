// Simulation's step (dem/engine/simulation.hpp): the phases of do_step, the threads' split of the
// particle chunks, and the time step.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "dem/engine/simulation.hpp"
#include "dem/engine/simulation_kernels.hpp"
#include "dem/simd/batch_kernels.hpp"

namespace grainwave::dem {

// Compiled in the generated contact_pass_<Law>.cpp, one per pair law of the law table.
GRAINWAVE_PAIR_LAWS(GRAINWAVE_CONTACT_PASS_PAIR_LAW, extern)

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

std::string format_failure(const char* what, std::int64_t step, double time) {
  std::ostringstream os;
  os.precision(10);
  os << what << " at step " << step << ", t = " << time << " s";
  return os.str();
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

// Calls f(k, j) for every pair slot k of particle i, with j the other particle's index: the
// slots i owns, then those where it is j (incoming, in slot order).
template <class F>
void for_each_pair_slot(const State& st, const std::vector<std::int32_t>& pair_owner, int i, F f) {
  for (int k = st.pair_start[i]; k < st.pair_start[i + 1]; ++k) f(k, st.pair_j[k]);
  for (int q = st.incoming_start[i]; q < st.incoming_start[i + 1]; ++q) {
    const int k = st.incoming_slot[q];
    f(k, pair_owner[k]);
  }
}

int sign(double v) {
  return (v > 0.0) - (v < 0.0);
}

// Particles [first, last): adds the j-side loads of their incoming slots (in incoming order) to
// force and torque and, when integrating, advances them by the leapfrog with Cundall's local
// damping; the scalar twin of particle_step_batch (dem/simd/batch_particle_step.cpp).
void particle_step_scalar(const ParticleStepArrays& a, int first, int last, bool integrate,
                          bool energy, ChunkMotion& cm) {
  // The arrays as 3-vectors again (they were taken from std::vector<Vec3>).
  Vec3* const position = reinterpret_cast<Vec3*>(a.position);
  Vec3* const velocity = reinterpret_cast<Vec3*>(a.velocity);
  Vec3* const spin = reinterpret_cast<Vec3*>(a.spin);
  Vec3* const force = reinterpret_cast<Vec3*>(a.force);
  Vec3* const torque = reinterpret_cast<Vec3*>(a.torque);
  const Vec3* const reference_position = reinterpret_cast<const Vec3*>(a.reference_position);
  const Vec3* const group_velocity = reinterpret_cast<const Vec3*>(a.group_velocity);
  const Eigen::Map<const Vec3> low(a.low), high(a.high);
  const double dt = a.dt, alpha = a.local_damping;
  // Sums in locals: through cm every store to the particle arrays would reload them.
  double ke = 0.0, dw = 0.0, max_disp2 = 0.0;
  int bad = cm.bad, escaped = cm.escaped;
  for (int p = first; p < last; ++p) {
    Vec3 f = force[p];
    Vec3 t = torque[p];
    for (int q = a.incoming_start[p]; q < a.incoming_start[p + 1]; ++q) {
      f += Vec3::Map(a.load_j + 6 * static_cast<std::ptrdiff_t>(q));
      t += Vec3::Map(a.load_j + 6 * static_cast<std::ptrdiff_t>(q) + 3);
    }
    force[p] = f;
    torque[p] = t;
    if (!integrate) continue;
    const double inv_m = a.inverse_mass[p];
    const double inv_i = a.inverse_inertia[p];
    const Vec3 v_old = velocity[p];
    const Vec3 w_old = spin[p];
    Vec3 v_new, w_new;
    Vec3 fd = Vec3::Zero(), td = Vec3::Zero();
    if (alpha > 0.0) {
      // Cundall: −α |F_k| sign(v_k), v_k the on-step estimate v_{n−½} + a Δt/2.
      const Vec3 v_on = v_old + 0.5 * dt * inv_m * f;
      const Vec3 w_on = w_old + 0.5 * dt * inv_i * t;
      for (int k = 0; k < 3; ++k) {
        fd[k] = -alpha * std::abs(f[k]) * sign(v_on[k]);
        td[k] = -alpha * std::abs(t[k]) * sign(w_on[k]);
      }
    }
    if (a.group_of[p] != 0)
      v_new = group_velocity[a.group_of[p] - 1];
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
        const auto law = prepared_for_step<L>(pl.params, st.controls.freeze_plasticity);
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
          const ContactResponse resp = L::compute(kin, law, h);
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
// The step: a list of phases (do_step), each below it in the order it runs.

void Simulation::step() {
  do_step(true);
}

void Simulation::run(std::int64_t steps) {
  for (std::int64_t s = 0; s < steps; ++s) do_step(true);
}

void Simulation::evaluate_forces() {
  do_step(false);
}

// What one step does, fixed before its parallel region.
struct Simulation::StepPlan {
  bool integrate;          // false: forces only (evaluate_forces)
  bool energy;             // the energy budget is booked
  bool stiffness_step;     // the pass records contact stiffnesses: critical Δt, scaled masses
  bool scaling;            // density scaling sizes the masses
  bool auto_dt;            // no fixed Δt
  bool particles_batched;  // gather and integration through the AVX-512 kernel
  std::pair<double, double> wall_onset;  // the wall law's stiffnesses at first touch
  int n;
  int chunks;
  double dt;      // of this step
  double alpha;   // local damping
  double safety;  // critical-step safety factor
};

void Simulation::do_step(bool integrate) {
  const StepPlan plan = plan_step(integrate);
  run_force_and_motion(plan);  // 1. contact pass, 3. critical step, 4. gather and integrate
  const ChunkMotion motion = sum_chunk_motion(plan.n);
  record_pass_cracks();
  sum_wall_loads();  // 2. plate resultants and, when integrating, servo velocities
  if (integrate) drive_servos();
  int stiffest = -1;  // the particle whose step collapsed, if one did
  const double next_dt = plan.stiffness_step ? next_timestep(plan, stiffest) : state_.dt;
  if (!integrate) return;
  const double max_wall = move_walls(plan);  // 5. plates move; bookkeeping
  if (plan.energy) book_energy(plan.chunks);
  const double failed_time = state_.time;
  const std::int64_t failed_step = state_.step;
  advance_clock(next_dt, motion.max_disp2, max_wall);
  // 6. Failures, reported with the step and time they happened at.
  if (motion.bad < plan.n) throw_non_finite(motion.bad, failed_step, failed_time);
  if (motion.escaped < plan.n) throw_escaped(motion.escaped, failed_step, failed_time);
  if (stiffest >= 0) throw_timestep_collapse(stiffest, next_dt, failed_step, failed_time);
}

Simulation::StepPlan Simulation::plan_step(bool integrate) {
  State& st = state_;
  Controls& ctl = st.controls;
  const bool rebuilt = st.rebuild_needed;
  if (rebuilt) rebuild_neighbours();
  if (ctl.fixed_timestep > 0.0)
    st.dt = ctl.fixed_timestep;
  else if (ctl.density_scaling && ctl.scaled_timestep > 0.0)
    st.dt = ctl.scaled_timestep;
  estimate_timestep_now();
  StepPlan plan{};
  plan.integrate = integrate;
  plan.auto_dt = !(ctl.fixed_timestep > 0.0);
  // A rebuild may give a body its first slot of a wall with an onset stiffness: it is sized for
  // it now, before it can reach the wall (a body without a slot was a skin away at the rebuild,
  // and the next rebuild comes before it can cross that).
  plan.wall_onset = model_.size_for_wall_onset ? wall_onset_stiffness(model_.wall_law)
                                               : std::pair<double, double>{0.0, 0.0};
  const bool new_wall_slots = rebuilt && plan.wall_onset.first > 0.0;
  plan.stiffness_step = integrate && (plan.auto_dt || ctl.density_scaling) &&
                        (st.step % std::max(1, ctl.timestep_interval) == 0 ||
                         (ctl.density_scaling && !st.masses_scaled) || new_wall_slots);
  plan.n = static_cast<int>(st.id.size());
  plan.chunks = (plan.n + kChunk - 1) / kChunk;
  // Per-chunk partial sums (reused: no allocation in the step loop).
  chunk_sums_.assign(plan.chunks, ChunkSums{});
  if (chunk_cracks_.size() < static_cast<std::size_t>(plan.chunks))
    chunk_cracks_.resize(plan.chunks);
  chunk_motion_.assign(plan.chunks, ChunkMotion{0.0, 0.0, 0.0, plan.n, plan.n});
  plan.energy = ctl.track_energy && integrate;
  if (st.masses_scaled && !ctl.density_scaling) {
    // Back to the true masses at the bodies' velocities: booked like every mass change.
    if (plan.energy) st.energy.mass_scaling -= kinetic_energy();
    apply_true_masses();
    if (plan.energy) st.energy.mass_scaling += kinetic_energy();
    st.masses_scaled = false;
  }
  plan.safety = ctl.timestep_safety;
  plan.scaling = ctl.density_scaling && ctl.scaled_timestep > 0.0;
  if (plan.stiffness_step) {
    particle_critical_dt_.resize(plan.n);
    // Allocates only on the first such step after the controls switched to an automatic Δt.
    if (pair_kn_.size() != st.pair_j.size() || wall_kt_.size() != st.wall_of.size())
      PassSupport::size_stiffness_scratch(*this);
  }
  plan.dt = st.dt;
  plan.alpha = ctl.local_damping;
  plan.particles_batched = integrate && particle_kernel_vectorized();
  return plan;
}

// The raw arrays of the gather and integration (through `state_` every access would re-read the
// vectors' data pointers, which the loop's stores might, for the compiler, have changed).
ParticleStepArrays Simulation::particle_step_arrays(const StepPlan& plan) {
  State& st = state_;
  group_velocity_.resize(st.groups.size());
  for (std::size_t g = 0; g < st.groups.size(); ++g) group_velocity_[g] = st.groups[g].velocity;
  auto raw = [](auto* vec3s) { return reinterpret_cast<double*>(vec3s); };
  ParticleStepArrays a{raw(st.position.data()),
                       raw(st.velocity.data()),
                       raw(st.spin.data()),
                       raw(st.force.data()),
                       raw(st.torque.data()),
                       reinterpret_cast<const double*>(st.reference_position.data()),
                       pair_load_j_.data(),
                       st.incoming_start.data(),
                       st.inverse_mass.data(),
                       st.inverse_inertia.data(),
                       st.group_of.data(),
                       reinterpret_cast<const double*>(group_velocity_.data()),
                       plan.dt,
                       plan.alpha,
                       {},
                       {}};
  // Escape bounds of the integration: the present walls, ±∞ where there is none.
  for (int a3 = 0; a3 < 3; ++a3) {
    a.low[a3] = model_.wall_present[2 * a3] ? st.wall_position[2 * a3]
                                            : -std::numeric_limits<double>::infinity();
    a.high[a3] = model_.wall_present[2 * a3 + 1] ? st.wall_position[2 * a3 + 1]
                                                 : std::numeric_limits<double>::infinity();
  }
  return a;
}

// 1., 3., 4. in one parallel region per step: each region costs a fork and a join (a wake-up
// and a barrier of every thread), and at 4 500 particles a step takes well under a millisecond,
// so two or three regions per step ate most of the second thread's gain. The loops inside go
// over the same fixed chunks and particles whichever thread takes them, so results do not
// change. Crack log, wall resultants and servo (2.) run after the region: the integration reads
// none of them.
void Simulation::run_force_and_motion(const StepPlan& plan) {
  const ParticleStepArrays arrays = particle_step_arrays(plan);
  const int threads = team_governor_.team(PassSupport::thread_count(*this, plan.chunks));
  use_thread_split(threads, plan.chunks);
  const double region_start = wall_seconds();
#pragma omp parallel num_threads(threads)
  {
    // Each thread's busy time (its contact pass and its integration, not the waits) is what
    // balance_threads evens out.
    const double pass_start = wall_seconds();
    contact_pass(plan);  // each thread its block of chunks
    const auto thread = static_cast<std::size_t>(thread_and_team().first);
    const bool timed = thread < thread_busy_seconds_.size();
    if (timed) thread_busy_seconds_[thread] = wall_seconds() - pass_start;
#pragma omp barrier
    if (plan.stiffness_step) size_particles_for_step(plan);
    const double integration_start = wall_seconds();
    integrate_thread_block(plan, arrays);
    if (timed) thread_busy_seconds_[thread] += wall_seconds() - integration_start;
  }
  team_governor_.record(wall_seconds() - region_start, !plan.stiffness_step);
  if (threads > 1) balance_threads();
}

// 1. Contact forces of the calling thread's block, by the run's pair and wall laws.
void Simulation::contact_pass(const StepPlan& plan) {
  std::visit(
      [&](const auto& pl, const auto& wl, auto& ph, auto& wh) {
        using PL = typename std::decay_t<decltype(pl)>::Law;
        using WL = typename std::decay_t<decltype(wl)>::Law;
        using PHA = std::decay_t<decltype(ph)>;
        using WHA = std::decay_t<decltype(wh)>;
        if constexpr (std::is_same_v<typename PHA::Law, PL> &&
                      std::is_same_v<typename WHA::Law, WL>) {
          using K = Kernels<PL, WL>;
          auto& sums = chunk_sums_;
          if (plan.energy) {
            if (plan.stiffness_step)
              K::template contact_pass<true, true>(*this, pl.params, wl.params, ph.history,
                                                   wh.history, sums);
            else
              K::template contact_pass<true, false>(*this, pl.params, wl.params, ph.history,
                                                    wh.history, sums);
          } else {
            if (plan.stiffness_step)
              K::template contact_pass<false, true>(*this, pl.params, wl.params, ph.history,
                                                    wh.history, sums);
            else
              K::template contact_pass<false, false>(*this, pl.params, wl.params, ph.history,
                                                     wh.history, sums);
          }
        }
      },
      model_.pair_law, model_.wall_law, state_.pair_history, state_.wall_history);
}

// 3. Critical time step from the stiffnesses of this force evaluation (docs/theory.md §6.3,
// §7.1); under density scaling every body first gets the mass that makes its own critical step
// scaled_timestep / safety. Called by every thread of the region.
void Simulation::size_particles_for_step(const StepPlan& plan) {
  State& st = state_;
  if (plan.scaling) {
#pragma omp single
    {
      if (plan.energy) st.energy.mass_scaling -= kinetic_energy();  // at the old masses
      apply_true_masses();
      st.masses_scaled = true;
    }
  }
#pragma omp for schedule(static)
  for (int i = 0; i < plan.n; ++i) particle_critical_dt_[i] = critical_step_of(i, plan);
  if (plan.scaling && plan.energy) {
#pragma omp single
    st.energy.mass_scaling += kinetic_energy();  // at the new ones, the same velocities
  }
}

// Particle i's critical step from its contacts' translational and rotational stiffnesses.
double Simulation::critical_step_of(int i, const StepPlan& plan) {
  State& st = state_;
  Vec3 kt = Vec3::Zero(), kr = Vec3::Zero();
  auto add = [&](const Vec3& nrm, double kn, double ks, double kb) {
    const double l = st.radius[i];
    for (int a = 0; a < 3; ++a) {
      const double n2 = nrm[a] * nrm[a];
      kt[a] += kn * n2 + ks * (1.0 - n2);
      kr[a] += (ks * l * l + kb) * (1.0 - n2);
    }
  };
  for_each_pair_slot(st, pair_owner_, i, [&](int k, int j) {
    if (pair_kn_[k] > 0.0 || pair_kt_[k] > 0.0)
      add((st.position[j] - st.position[i]).normalized(), pair_kn_[k], pair_kt_[k], pair_kb_[k]);
  });
  for (int k = st.wall_start[i]; k < st.wall_start[i + 1]; ++k) {
    Vec3 nrm = Vec3::Zero();
    nrm[st.wall_of[k] >> 1] = 1.0;
    if (wall_kn_[k] > 0.0)
      add(nrm, wall_kn_[k], wall_kt_[k], 0.0);
    else if (plan.wall_onset.first > 0.0)  // near the wall: sized as if it touched
      add(nrm, plan.wall_onset.first, plan.wall_onset.second, 0.0);
  }
  const double kt_max = kt.maxCoeff(), kr_max = kr.maxCoeff();
  if (plan.scaling) {
    const double target = st.controls.scaled_timestep / plan.safety;
    const double m = std::max(st.mass[i], 0.5 * kt_max * target * target);
    const double inertia = std::max(1.0 / st.inverse_inertia[i], 0.5 * kr_max * target * target);
    st.mass[i] = m;
    st.inverse_mass[i] = 1.0 / m;
    st.inverse_inertia[i] = 1.0 / inertia;
  }
  double dt_i = std::numeric_limits<double>::infinity();
  if (kt_max > 0.0) dt_i = std::sqrt(2.0 * st.mass[i] / kt_max);
  if (kr_max > 0.0) dt_i = std::min(dt_i, std::sqrt(2.0 / (st.inverse_inertia[i] * kr_max)));
  return dt_i;
}

// 4. Gather (fixed order) and integrate: each thread the particles whose contacts it computed,
// results in chunk_motion_[c].
void Simulation::integrate_thread_block(const StepPlan& plan, const ParticleStepArrays& arrays) {
  const auto [c_first, c_last] = thread_block();
  for (int c = c_first; c < c_last; ++c) {
    ChunkMotion& cm = chunk_motion_[c];
    const int first = c * kChunk, last = std::min(plan.n, (c + 1) * kChunk);
    if (plan.particles_batched) {
      if (plan.energy)
        particle_step_batch<true>(arrays, first, last, cm);
      else
        particle_step_batch<false>(arrays, first, last, cm);
    } else {
      particle_step_scalar(arrays, first, last, plan.integrate, plan.energy, cm);
    }
  }
}

ChunkMotion Simulation::sum_chunk_motion(int n) const {
  ChunkMotion total{0.0, 0.0, 0.0, n, n};
  for (const ChunkMotion& cm : chunk_motion_) {
    total.max_disp2 = std::max(total.max_disp2, cm.max_disp2);
    total.bad = std::min(total.bad, cm.bad);
    total.escaped = std::min(total.escaped, cm.escaped);
  }
  return total;
}

// Bond failures of this pass, in chunk order (so the log does not depend on the thread count).
void Simulation::record_pass_cracks() {
  for (std::vector<Crack>& found : chunk_cracks_) {
    for (const Crack& crack : found) state_.cracks.record(crack);
    found.clear();
  }
}

// 2. Wall resultants, stiffnesses and contact counts (fixed order).
void Simulation::sum_wall_loads() {
  State& st = state_;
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
}

// Servo plates' velocities from their stress errors.
void Simulation::drive_servos() {
  State& st = state_;
  const Box wb = wall_box();
  for (int w = 0; w < kWallCount; ++w) {
    WallControl& wc = st.wall_control[w];
    if (wc.mode != WallMode::servo) continue;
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
}

// The next step's Δt from this stiffness step (automatic Δt without density scaling); sets
// `stiffest` to the limiting particle when the step fell below its floor.
double Simulation::next_timestep(const StepPlan& plan, int& stiffest) {
  State& st = state_;
  double dt_min = std::numeric_limits<double>::infinity();
  for (int i = 0; i < plan.n; ++i) dt_min = std::min(dt_min, particle_critical_dt_[i]);
  if (!plan.auto_dt || plan.scaling || !std::isfinite(dt_min)) return st.dt;
  const double next_dt = plan.safety * dt_min;
  if (st.first_auto_dt == 0.0) st.first_auto_dt = next_dt;
  const Controls& ctl = st.controls;
  const double floor = ctl.min_timestep > 0.0 ? ctl.min_timestep : 1e-4 * st.first_auto_dt;
  if (next_dt < floor)
    for (int i = 0; i < plan.n; ++i)
      if (particle_critical_dt_[i] == dt_min) {
        stiffest = i;
        break;
      }
  return next_dt;
}

// 5. The plates move by their velocities (with their work on the particles); returns the largest
// plate displacement since the last rebuild.
double Simulation::move_walls(const StepPlan& plan) {
  State& st = state_;
  double max_wall = 0.0;
  for (int w = 0; w < kWallCount; ++w) {
    const double vw = st.wall_control[w].velocity;
    // Work of the wall on the particles: force on the particles is −wall_force.
    if (plan.energy) st.energy.boundary_work -= st.wall_force[w][w >> 1] * vw * plan.dt;
    st.wall_position[w] += vw * plan.dt;
    max_wall = std::max(max_wall, std::abs(st.wall_position[w] - st.wall_reference_position[w]));
  }
  return max_wall;
}

// The pass's and the integration's energy sums, in chunk order.
void Simulation::book_energy(int chunks) {
  double ke = 0, dw = 0, el = 0, fr = 0, vi = 0, pl = 0, bf = 0;
  for (int c = 0; c < chunks; ++c) {
    ke += chunk_motion_[c].kinetic;
    dw += chunk_motion_[c].damping;
    el += chunk_sums_[c].elastic;
    fr += chunk_sums_[c].friction;
    vi += chunk_sums_[c].viscous;
    pl += chunk_sums_[c].plastic;
    bf += chunk_sums_[c].bond_failure;
  }
  EnergyBudget& e = state_.energy;
  e.kinetic = ke;
  e.elastic = el;
  e.damping += dw;
  e.friction += fr;
  e.viscous += vi;
  e.plastic += pl;
  e.bond_failure += bf;
}

// Time and step advance; a neighbour rebuild is due once a particle (or a plate and a particle
// together) may have moved half a skin.
void Simulation::advance_clock(double next_dt, double max_disp2, double max_wall) {
  State& st = state_;
  st.time += st.dt;
  ++st.step;
  st.dt = next_dt;
  const double max_disp = std::sqrt(max_disp2);
  if (2.0 * max_disp > model_.skin || max_disp + max_wall > model_.skin) st.rebuild_needed = true;
}

// ------------------------------------------------------------------------------------------------
// Failures of a step, each naming the particle and, where it has one, the contact to blame.

void Simulation::throw_non_finite(int bad, std::int64_t step, double time) const {
  const State& st = state_;
  // Name a contact with a non-finite force if there is one.
  std::int32_t other = SimulationFailure::kNoPartner;
  for_each_pair_slot(st, pair_owner_, bad, [&](int k, int j) {
    if (!pair_force_on_j(k).allFinite()) other = st.id[j];
  });
  for (int k = st.wall_start[bad]; k < st.wall_start[bad + 1]; ++k)
    if (!wall_force_on_wall_[k].allFinite()) other = -1 - st.wall_of[k];
  std::string msg = format_failure("non-finite position/velocity", step, time);
  msg += ": particle id ";
  msg += std::to_string(st.id[bad]);
  if (other >= 0)
    msg += ", contact with particle id " + std::to_string(other);
  else if (other != SimulationFailure::kNoPartner)
    msg += ", contact with wall " + std::to_string(-1 - other);
  throw SimulationFailure(SimulationFailure::Kind::non_finite, step, time, st.id[bad], other, msg);
}

void Simulation::throw_escaped(int escaped, std::int64_t step, double time) const {
  const State& st = state_;
  std::ostringstream os;
  os.precision(10);
  os << format_failure("particle escaped through a wall", step, time) << ": particle id "
     << st.id[escaped] << " at (" << st.position[escaped].transpose() << ") m, walls x ["
     << st.wall_position[0] << ", " << st.wall_position[1] << "] y [" << st.wall_position[2] << ", "
     << st.wall_position[3] << "] z [" << st.wall_position[4] << ", " << st.wall_position[5] << "]";
  throw SimulationFailure(SimulationFailure::Kind::escaped, step, time, st.id[escaped],
                          SimulationFailure::kNoPartner, os.str());
}

void Simulation::throw_timestep_collapse(int stiffest, double next_dt, std::int64_t step,
                                         double time) const {
  const State& st = state_;
  // The stiffest contact of the limiting particle.
  double k_max = -1.0;
  std::int32_t other = SimulationFailure::kNoPartner;
  for_each_pair_slot(st, pair_owner_, stiffest, [&](int k, int j) {
    if (pair_kn_[k] > k_max) k_max = pair_kn_[k], other = st.id[j];
  });
  std::ostringstream os;
  os.precision(6);
  os << format_failure("time step collapse", step, time) << ": critical step " << next_dt
     << " s (first " << st.first_auto_dt << " s) limited by particle id " << st.id[stiffest];
  if (other >= 0)
    os << ", stiffest contact with particle id " << other << " (k_n = " << k_max << " N/m)";
  throw SimulationFailure(SimulationFailure::Kind::timestep_collapse, step, time, st.id[stiffest],
                          other, os.str());
}

}  // namespace grainwave::dem
