#pragma once
// Helpers shared by the non-destructive measurements of a stage (lab/probe.hpp,
// lab/elastic_stiffness.hpp): the pair law's plasticity switch, a guard that puts the simulation
// back, held walls and the quasi-static settle. Not a public API of the engine.
#include <functional>

#include "dem/engine/simulation.hpp"

namespace grainwave::lab::detail {

// Sets freeze_plasticity on the pair law if it has the switch; returns whether it has.
bool set_freeze_plasticity(dem::Simulation& sim, bool on);

// Puts the simulation back where it was: the pair law first (the snapshot checks the model hash).
class RestoreGuard {
 public:
  explicit RestoreGuard(dem::Simulation& sim)
      : sim_(sim), law_(sim.model().pair_law), snapshot_(sim.snapshot()) {}
  RestoreGuard(const RestoreGuard&) = delete;
  RestoreGuard& operator=(const RestoreGuard&) = delete;
  ~RestoreGuard() {
    sim_.set_pair_law(law_);
    sim_.restore(snapshot_);
  }

 private:
  dem::Simulation& sim_;
  dem::PairLaw law_;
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
