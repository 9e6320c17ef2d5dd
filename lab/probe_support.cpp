#include "lab/probe_support.hpp"

namespace grainwave::lab::detail {

using dem::Controls;
using dem::kWallCount;
using dem::Simulation;
using dem::Wall;

bool set_freeze_plasticity(Simulation& sim, bool on) {
  if (!sim.plasticity_can_freeze()) return false;
  sim.controls().freeze_plasticity = on;
  return true;
}

void hold_walls(Simulation& sim) {
  for (int w = 0; w < kWallCount; ++w) sim.set_wall_velocity(static_cast<Wall>(w), 0.0);
}

SettleOutcome settle(Simulation& sim, double damping, int min_steps, int max_steps,
                     double force_ratio, const std::function<bool()>& quiet, int quiet_steps) {
  Controls& c = sim.controls();
  c.local_damping = damping;
  c.density_scaling = false;
  c.fixed_timestep = 0.0;
  c.timestep_interval = 10;  // the true-mass Δt is known right after the masses change
  SettleOutcome out;
  int force_met_at = -1;
  for (out.steps = 0; out.steps < max_steps;) {
    sim.run(10);
    out.steps += 10;
    out.force_ratio = sim.unbalanced_force_ratio();
    if (out.steps < min_steps || !(out.force_ratio <= force_ratio)) continue;
    if (force_met_at < 0) force_met_at = out.steps;
    if (!quiet) break;
    if (quiet() || out.steps - force_met_at >= quiet_steps) break;
  }
  return out;
}

}  // namespace grainwave::lab::detail
