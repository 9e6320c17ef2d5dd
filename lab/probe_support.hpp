#pragma once
// Helpers shared by the non-destructive measurements of a stage (lab/probe.hpp,
// lab/elastic_stiffness.hpp): the plasticity control, a guard that puts the simulation back,
// held walls and the quasi-static settle. Not a public API of the engine.
#include <functional>

#include "dem/engine/simulation.hpp"

namespace grainwave::lab::detail {

// Sets the freeze_plasticity control (dem::Controls) if the pair law has plastic increments to
// freeze; returns whether it has.
bool set_freeze_plasticity(dem::Simulation& sim, bool on);

// Puts the simulation back where it was: its whole State, controls included.
class RestoreGuard {
 public:
  explicit RestoreGuard(dem::Simulation& sim) : sim_(sim), snapshot_(sim.snapshot()) {}
  RestoreGuard(const RestoreGuard&) = delete;
  RestoreGuard& operator=(const RestoreGuard&) = delete;
  ~RestoreGuard() { sim_.restore(snapshot_); }

 private:
  dem::Simulation& sim_;
  dem::Snapshot snapshot_;
};

// Every wall in velocity mode at rest.
void hold_walls(dem::Simulation& sim);

struct SettleOutcome {
  int steps = 0;
  double force_ratio = 0.0;
};

// Quasi-static relaxation with true masses and the automatic time step, until the unbalanced-force
// ratio is at most force_ratio (checked every 10 steps). With a `quiet` predicate, the relaxation
// goes on for up to quiet_steps steps past the first time the force ratio is met, until the
// predicate holds too (ending, as always, on a step that meets the force ratio).
SettleOutcome settle(dem::Simulation& sim, double damping, int min_steps, int max_steps,
                     double force_ratio, const std::function<bool()>& quiet = {},
                     int quiet_steps = 0);

}  // namespace grainwave::lab::detail
