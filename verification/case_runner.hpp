#pragma once
// Runs one case (verification/case_file.hpp): specimen (cached genesis or import), bonding, the
// stress path, and the measurements of every stage (Li & Fjær 2012 §5; docs/theory.md §1.6):
//
//   DIR/stages.csv    one row per stage: plate and Love–Weber stresses, strains, static tangent
//                     moduli (eqs 14, 17, 18, 21, 22) from local quadratic fits of the record over
//                     ± moduli_strain_window (± moduli_stress_window for eq 21) within the
//                     stage's segment, coordination, cracks by mode, ε_c,pz (eq 16), servo
//                     error; with probes: Vp, Vs, dynamic moduli (eqs 15, 19, 20, 23), P and 1/P
//                     (eq 24), Vp and Vs per picker, wave strains and probe diagnostics; every
//                     column in docs/stages-columns.md (results/column_dictionary.hpp)
//   DIR/record.csv    the stress–strain record the moduli are fitted on
//   DIR/traces/       the probes' source and receiver traces, one CSV per pulse and stage
//   DIR/cracks.vtu    every bond failure (eq 9) of the run
//   DIR/particles.pvd, DIR/contacts.pvd  ParaView time series (paraview: {every_stages}) of
//                     DIR/paraview/particles_<stage>.vtu (positions, radii, velocities, forces,
//                     intact / broken bonds and contacts per particle) and contacts_<stage>.vtu
//                     (one line per contact: normal and shear force, overlap, bond state);
//                     verification/paraview_output.hpp
//   DIR/strain_slice_<segment>_<name>.{vtu,csv}  Fig 16's local volumetric strain in the mid
//                     ZOX slice over each segment
//   DIR/final-state.snapshot  the engine's state at the end (grainwave export reads it)
//   DIR/summary.json  genesis statistics, bonds, cracks by mode, per-segment peak, E_50 / ν_50,
//                     inertial number, probe count and cost, ParaView stages, checkpoint count,
//                     size and cost, steps, the final engine state hash, wall times
//   DIR/checkpoint.bin  while the case runs (RunOptions::config_key set): the state after the
//                     last completed stage — engine snapshot, stress path, the stages' rows and
//                     probe results, the case's identity — replaced atomically after every stage,
//                     removed when the case completes, kept when it fails or is interrupted.
//                     With RunOptions::resume the case continues from the stage after it, and the
//                     results are bitwise those of an uninterrupted run (wall times aside).
// A case that starts afresh (no usable checkpoint) first removes what an earlier run wrote into
// DIR (only these files); summary.json lists every output with its size and checksum, and the
// checkpoint those written so far, so that a resume whose files are gone or changed starts over.
// Compression positive; stresses in MPa and moduli in GPa in the CSV files (column names carry
// the units), SI in summary.json unless the key names a unit.
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "dem/engine/simulation.hpp"
#include "verification/case_file.hpp"

namespace grainwave::verification {

inline constexpr const char* kFinalStateFile = "final-state.snapshot";

struct RunOptions {
  std::filesystem::path out;    // results folder of the case
  std::filesystem::path cache;  // specimen cache folder
  int threads = 0;              // OpenMP threads of the engine (0: default)
  std::function<void(const std::string&)> log;
  // Messages that must stay visible (resumed, checkpoint ignored and why); `log` if unset.
  std::function<void(const std::string&)> announce;
  // The identity of the case's configuration (e.g. a hash of its YAML text and seed). A
  // checkpoint is used only under the same key, the same specimen and bonds (the initial engine
  // state's hash) and the same build; otherwise the case starts afresh and says why. Empty: no
  // checkpoints are written or read.
  std::string config_key;
  // Continue from DIR/checkpoint.bin if it is this case's (needs config_key). An unreadable or
  // foreign checkpoint is reported (naming the file) and the case runs from its first stage.
  bool resume = false;
  // Stop by throwing CaseInterrupted once this stage's checkpoint is written (−1: run to the
  // end): a long case split into shorter runs (a batch job's time limit), continued with resume.
  int stop_after_stage = -1;
};

// The checkpoint file of a case's results folder.
std::filesystem::path checkpoint_file(const std::filesystem::path& out);

// A run stopped at RunOptions::stop_after_stage (its checkpoint written).
class CaseInterrupted : public std::runtime_error {
 public:
  CaseInterrupted(const std::string& what, int stage) : std::runtime_error(what), stage(stage) {}
  int stage;
};

// The specimen with the case's laws and numerics (damping, density scaling; energy not tracked):
// bonded (make_bonded_simulation) or, with specimen.bonds false, as an unbonded pack with the same
// walls and skin, the pairs left in the law's unbonded state (a Li–Fjær pack with p_a = p_b = 0 is
// the paper's power-2 law, eq 1). `bonds` (if given) receives the number of bonded pairs.
dem::Simulation case_simulation(const lab::Specimen& specimen, const CaseSpec& spec, int threads,
                                int* bonds = nullptr);

// Returns the summary (also written to DIR/summary.json). Throws on a failed run (the checkpoint
// of the last completed stage stays), CaseInterrupted at stop_after_stage, std::invalid_argument
// for resume without a config_key.
nlohmann::json run_case(const CaseSpec& spec, const RunOptions& options);

}  // namespace grainwave::verification
