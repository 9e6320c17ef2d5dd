#pragma once
// Verification suites: a YAML file of cases, each of a registered kind, each with the checks
// (quantity, expectation, tolerance) that its measurements must pass. Suites ship inside the
// executable (verification/suites/*.yaml, embedded at build time) and can be dumped for editing.
//
//   suite: contact-laws
//   description: ...
//   cases:
//     - name: fig6-loops
//       kind: contact-loops          # a registered CaseKind
//       ...kind-specific keys...
//       checks:
//         - id: contact.normal-error
//           category: software                 # paper (+ paragraph: "[74]"), calibration,
//                                              # software, diagnostic (check_category.hpp)
//           quantity: max_normal_force_error   # a measurement the kind reports
//           at_most: 2e-3                      # or: equals + relative|absolute, at_least
//           ensemble: mean                     # with seeds > 1: mean | interval must pass
//           detail: one sentence saying what it means
//   seeds: 1                                 # specimens per generated-specimen case
//   readings: [{name, detail, set}]          # every case and comparison once per reading
//                                            # (verification/readings.hpp)
//   comparisons: [...]                       # checks across cases (cross_case_checks.hpp)
//
// Everything is validated before anything runs (unknown keys, bad units, impossible values,
// unknown kinds or quantities), so a mistake costs no computation.
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "results/results_folder.hpp"
#include "verification/check_category.hpp"
#include "verification/config.hpp"
#include "verification/cross_case_checks.hpp"

namespace grainwave::verification {

// What a running case may tell the user (one updating line on a terminal, plain lines else).
class Progress {
 public:
  explicit Progress(bool terminal);
  void update(const std::string& case_name, const std::string& message);
  void line(const std::string& text);  // a permanent line
  void finish();

 private:
  bool terminal_;
  std::mutex mutex_;
  std::map<std::string, std::string> status_;
};

struct CaseContext {
  std::filesystem::path out_dir;  // DIR/<case>/, created
  int threads = 1;
  std::uint64_t seed = 1;
  Progress* progress = nullptr;
  std::string case_name;
  // Set for the warm-up call of kinds that have one (CaseKind::warms_up): prepare what several
  // cases share (specimens) with all the suite's cores, measure nothing.
  bool warm_up = false;
  // --resume: a kind that writes stage checkpoints (run_case) continues from its checkpoint.
  bool resume = false;
  // The identity of the case's configuration (suite, the case's YAML, seed): a checkpoint written
  // under another is not used. Empty: the case writes no checkpoints.
  std::string config_key{};
  // Stop a checkpointing case once this stage's checkpoint is written (RunOptions::
  // stop_after_stage; −1: never).
  int stop_after_stage = -1;
  void report(const std::string& message) const {
    if (progress) progress->update(case_name, message);
  }
  // A message that stays on the terminal (above the updating status line).
  void note(const std::string& message) const {
    if (progress) progress->line("[" + case_name + "] " + message);
  }
};

// Thrown by a case that cannot run here for a reason outside it (a peer code not installed):
// the case is reported as skipped, with the message, and its checks are left out.
class CaseSkipped : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Measurements of one case: quantity name → value (NaN if it could not be measured).
using Measurements = std::map<std::string, double>;

// A prepared case: validated configuration, ready to run.
using CaseRun = std::function<Measurements(const CaseContext&)>;

struct CaseKind {
  std::string name;
  std::string summary;
  std::vector<std::string> quantities;  // what it measures (checks may only name these)
  // Reads and validates the kind-specific keys (call reject_unknown_keys() is done by the
  // suite after `checks`), returning the run. Throws ConfigError.
  std::function<CaseRun(const ConfigSection&)> prepare;
  double expected_seconds = 0.0;  // rough wall time on 2 cores, for `grainwave list`
  // The run understands CaseContext::warm_up: the suite calls it so, one case at a time with
  // every core, before the cases run in parallel (each on a share of the cores).
  bool warms_up = false;
  // Optional: the numbers behind a check of `quantity` (e.g. both exponents a difference is
  // made of), appended in brackets to the check's sentence.
  std::function<std::string(const std::string& quantity, const Measurements&)> note;
};

// Every case kind, as listed in verification/case_kinds.hpp (an explicit list: static
// self-registration would be dropped by the linker from a static library).
const std::vector<CaseKind>& case_kinds();

struct CheckSpec {
  std::string id, quantity, detail;
  results::Check::Kind kind = results::Check::Kind::relative;
  double expected = 0.0, tolerance = 0.0;
  // On a seed ensemble (`ensemble:` mean | interval): what must pass.
  results::Check::Ensemble::Rule ensemble_rule = results::Check::Ensemble::Rule::mean;
  CheckCategory category;
};

struct SuiteCase {
  std::string name, kind;
  std::uint64_t seed = 1;
  std::vector<CheckSpec> checks;
  CaseRun run;
  double expected_seconds = 0.0;
  bool warms_up = false;
  std::function<std::string(const std::string& quantity, const Measurements&)> note;
  std::string config_text;  // the case's YAML, for its hash (resume)
  // A member of a seed ensemble: the case it was made from ("" if none).
  std::string ensemble_of;
  // The reading it runs under (`readings:`, verification/readings.hpp; "" if none).
  std::string reading;
};

// An [I] reading of the paper (issue 20's interpretation study): a name, what it means, and the
// case keys it sets (`set:`, merged into every case's `case:` section; readings.hpp).
struct Reading {
  std::string name, detail;
  std::string set_yaml;  // the `set` map as YAML ("" for the reading that changes nothing)
  int set_line = 0;      // its line in the suite file, for errors in the keys it sets
};

// The suite's last measured run (`measured:` in the suite file), copied from that run's
// manifest.json by scripts/record-timings: what `grainwave list` and README's timing table say.
struct MeasuredRun {
  double wall_seconds = 0.0;  // the whole suite, from an empty results folder
  long threads = 0;
  std::string cpu, commit, date;  // the manifest's cpu_model, commit, started (its day)
};

struct Suite {
  std::string name, description, source;
  std::optional<MeasuredRun> measured;
  // Specimens per case with a generated specimen (`seeds:`, verify --seeds): see seed_ensembles.
  int seeds = 1;
  std::vector<SuiteCase> cases;
  std::vector<ComparisonSpec> comparisons;  // checks across cases (cross_case_checks.hpp)
  // The suite's readings; with any, `cases` and `comparisons` hold one copy per reading.
  std::vector<Reading> readings;
};

// Seed ensembles (issue 20): with seeds N > 1, every case with a generated specimen runs on N
// specimens, seeds s, s + 1, ..., s + N - 1 (s the case's own specimen seed), as member cases
// named <case>.seed<seed>; exact cases and imports run once. Each check of such a case, and
// each comparison across such cases (member k with member k), is then decided on the members
// together: one gating check with their mean, spread and 95 % interval (Check::Ensemble), the
// members' own checks listed beside it, not gating.
Suite expand_seed_ensembles(const Suite& suite, int seeds);
// Member checks (gating, from cases that are ensemble members) into ensemble checks.
std::vector<results::Check> decide_on_ensembles(const std::vector<results::Check>& checks,
                                                const Suite& expanded);
// The comparisons of an expanded suite: one per member index where a compared case is seeded.
std::vector<ComparisonSpec> ensemble_comparisons(const std::vector<ComparisonSpec>& comparisons,
                                                 const Suite& expanded);

// One case of a suite from its YAML (a copy made by a seed ensemble or a reading); `origin`
// names it in errors ("paper.yaml (triaxial-2MPa, seed 2)"). Throws ConfigError.
SuiteCase parse_suite_case(const std::string& yaml, const std::string& origin);

// Parses and validates a suite. Throws ConfigError naming file, line and key.
Suite parse_suite(const ConfigSection& root);
Suite load_suite_file(const std::filesystem::path& file);
// An embedded suite by name; throws std::invalid_argument listing the available names.
Suite load_embedded_suite(const std::string& name);
std::vector<std::string> embedded_suite_names();
const std::string& embedded_suite_text(const std::string& name);

struct SuiteOptions {
  std::filesystem::path out_dir;
  int threads = 0;  // total; 0 = hardware concurrency
  // Keep the cases an interrupted run completed (same configuration), and continue the others
  // from their last completed stage (case_runner.hpp's checkpoints).
  bool resume = false;
  bool terminal = false;  // progress as one updating line
  // Stop each case that writes stage checkpoints once this stage's is written (−1: never): the
  // case is reported as not completed, and a run with resume continues it. Splits a long suite
  // into sessions (a batch job's time limit).
  int stop_after_stage = -1;
  // > 0: the seed ensembles' size instead of the suite's `seeds`.
  int seeds = 0;
  std::string command_line{};  // recorded in manifest.json
};

struct CaseResult {
  std::string name;
  bool completed = false;
  bool resumed = false;  // taken from a previous run
  bool skipped = false;  // CaseSkipped: `error` says why; its checks are left out
  std::string error;     // why it did not complete
  double seconds = 0.0;
  Measurements measurements;
};

struct SuiteResult {
  std::vector<CaseResult> cases;
  std::vector<results::Check> checks;
  bool all_passed() const;
};

// Runs the cases (in parallel when cores allow), evaluates every check, writes
// DIR/manifest.json, DIR/checks.json and DIR/<case>/case.json. A case that fails numerically is
// reported and its checks fail; the others continue.
SuiteResult run_suite(const Suite& suite, const SuiteOptions& options);

}  // namespace grainwave::verification
