#pragma once
// The spec of `grainwave sweep` (YAML): one case file, run once per parameter set, every set a
// list of case-file keys in dotted form with values written as the case file takes them.
//
//   sweep: bond-strength                 # the sweep's name (default: the file's stem)
//   description: peak stress against the bond cohesion, two specimens per value
//   case: ../verification/cases/triaxial-5MPa-small.yaml   # relative to this file; or inline:
//   #   case: {specimen: {count: 200}, law: {name: li-fjaer}, path: {...}}
//   grid:                                # the cartesian product of these lists
//     law.C: [4.5 MPa, 9 MPa]
//     path.stress: [2 MPa, 5 MPa]
//   sets:                                # explicit parameter sets (each crossed with the grid)
//     - {law.s_t: 2.5 MPa, law.C: 4.5 MPa}
//   seeds: 2                             # specimens s, s+1 (s: the case's specimen.seed), or
//                                        # a list of seeds [1, 7, 12]
//
// A key names a case-file key through its sections ("law.s_c", "specimen.genesis.stress", a list
// item by its index: "path.segments.1.until_strain"); a value is one scalar ("200 MPa", "0.45",
// "true", "hertz-mindlin"). The runs are sets × grid × seeds: sets outermost, then the grid keys
// in file order (the last varying fastest), the seeds innermost; run k is named run-000k.
//
// Everything is validated before anything runs: the spec's own keys, and every run's case file
// with its overrides applied, read by the case-file reader itself (verification/case_file.hpp).
// A run's bad key or value is reported at the spec's line that gives it:
//   "spec.yaml:7: key 'law.s_c': value '-1 MPa' must be > 0 (run-0003: law.s_c = -1 MPa)".
// Suites (`grainwave verify`) are not sweep targets: only case files.
#include <string>
#include <vector>

#include "verification/case_file.hpp"
#include "verification/config.hpp"

namespace grainwave::verification {

// One case-file key set to one value, and where the spec says so.
struct SweepOverride {
  std::string key;    // dotted: "law.s_c"
  std::string value;  // as written: "200 MPa"
  int line = 0;       // of the value in the spec file
};

// A swept key's values as numbers: the dimension the case-file reader reads it in, the SI unit
// of the numeric column (`law.s_c_Pa`; "1" for a plain number), none for choices and flags.
struct SweptKey {
  std::string key;
  std::string base_value;  // the base case's own text for the key ("" where it has none)
  std::string si_unit;  // "Pa", "m", "Pa/s", "1/s", "1"; "" when the key's values are not numbers
  // The value in SI; NaN when not a number (si_unit empty) or not readable.
  double in_si(const std::string& value) const;
  Dimension dimension = Dimension::dimensionless;
  enum class Kind { none, quantity, stress_rate, strain_rate } kind = Kind::none;
};

struct SweepRun {
  std::string name;                      // run-0001, ...
  std::vector<SweepOverride> overrides;  // in the order of SweepSpec::keys
  std::string case_yaml;                 // the run's case file: the base with the overrides
  CaseSpec spec;                         // read from case_yaml (validated)
};

struct SweepSpec {
  std::string name, description;
  std::string file;            // the spec file
  std::string case_file;       // the base case file ("" for an inline case)
  std::vector<SweptKey> keys;  // every key a run overrides, in first-given order
  std::vector<SweepRun> runs;
};

// "run-0001": the run's name from its place (from 1); wider past 9999 runs.
std::string sweep_run_name(std::size_t index, std::size_t count);

// Parses the spec (`text`, named `file` in errors; a base case file relative to its folder) and
// reads every run's case; throws ConfigError naming file, line and key.
SweepSpec parse_sweep_spec(const std::string& text, const std::string& file);
SweepSpec load_sweep_spec(const std::string& file);

}  // namespace grainwave::verification
