#pragma once
// Runs one case (verification/case_file.hpp): specimen (cached genesis or import), bonding, the
// stress path, and the measurements of every stage (Li & Fjær 2012 §5; physics.md §1.6):
//
//   DIR/stages.csv    one row per stage: plate and Love–Weber stresses, strains, static tangent
//                     moduli (eqs 14, 17, 18, 21, 22) from local quadratic fits of the record over
//                     ± moduli_strain_window (± moduli_stress_window for eq 21) within the
//                     stage's segment, coordination, cracks by mode, ε_c,pz (eq 16), servo
//                     error; with probes: Vp, Vs, dynamic moduli (eqs 15, 19, 20, 23), P and 1/P
//                     (eq 24), Vp and Vs per picker, wave strains and probe diagnostics
//   DIR/record.csv    the stress–strain record the moduli are fitted on
//   DIR/traces/       the probes' source and receiver traces, one CSV per pulse and stage
//   DIR/cracks.vtu    every bond failure (eq 9) of the run
//   DIR/strain_slice_<segment>_<name>.{vtu,csv}  Fig 16's local volumetric strain in the mid
//                     ZOX slice over each segment
//   DIR/summary.json  genesis statistics, bonds, cracks by mode, per-segment peak, E_50 / ν_50,
//                     inertial number, probe count and cost, steps and wall time
// Compression positive; stresses in MPa and moduli in GPa in the CSV files (column names carry
// the units), SI in summary.json unless the key names a unit.
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "verification/case_file.hpp"

namespace grainwave::verification {

struct RunOptions {
  std::filesystem::path out;    // results folder of the case
  std::filesystem::path cache;  // specimen cache folder
  int threads = 0;              // OpenMP threads of the engine (0: default)
  std::function<void(const std::string&)> log;
};

// Returns the summary (also written to DIR/summary.json). Throws on a failed run.
nlohmann::json run_case(const CaseSpec& spec, const RunOptions& options);

}  // namespace grainwave::verification
