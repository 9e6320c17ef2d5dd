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
#include <memory>
#include <string>
#include <string_view>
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

// The parts of a sweep spec that calibrate (verification/calibrate_spec.hpp) shares.

// "" for a key of the right form (sections and keys joined by '.', list items by index), else
// what is wrong with it.
std::string sweep_key_problem(const std::string& key);

// A case that runs are made from: its YAML text, the folder its relative paths start in, its file
// ("" for an inline case), and the case read on its own (its own mistakes at its own lines).
struct SweepBase {
  std::string text, folder, file;
  CaseSpec spec;
};
// `key` of `root`: a case file relative to the spec file, or an inline case section.
SweepBase read_sweep_base(const ConfigSection& root, std::string_view key);

// The run `name` (its folder below the results folder; it may hold '/') of the base with
// `overrides` (dotted keys, each with the spec's line), its case read by the case-file reader,
// whose refusals are reported at the spec's line of the value that caused them. The case's own
// name is `case_name` ("": `name`). The recorder, if any, notes what the reader read each key as.
SweepRun make_sweep_run(const SweepBase& base, std::string name,
                        std::vector<SweepOverride> overrides, const std::string& spec_file,
                        const std::shared_ptr<KeyRecorder>& recorder = nullptr,
                        const std::string& case_name = "");

// A key's values as numbers (SweptKey), from what the reader read it as in runs recorded by
// `recorder`, and the base case's text for it.
SweptKey swept_key(const std::string& key, const KeyRecorder& recorder,
                   const std::string& base_text);

// "run-0001": the run's name from its place (from 1); wider past 9999 runs.
std::string sweep_run_name(std::size_t index, std::size_t count);

// Parses the spec (`text`, named `file` in errors; a base case file relative to its folder) and
// reads every run's case; throws ConfigError naming file, line and key.
SweepSpec parse_sweep_spec(const std::string& text, const std::string& file);
SweepSpec load_sweep_spec(const std::string& file);

}  // namespace grainwave::verification
