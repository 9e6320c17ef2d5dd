#pragma once
// Runs a sweep (verification/sweep_spec.hpp): every run one case, by the runner of `grainwave
// run` (verification/case_runner.hpp), into its own folder, several at once on the machine's
// cores the way `grainwave verify` shares them among cases (each run's results are bitwise the
// same whatever the split: the engine's are for any thread count).
//
//   OUT/runs.csv          the plan, written before anything runs: run, then each swept key's
//                         value as the spec gives it (the base case's where a set leaves it out)
//   OUT/<run>/run.yaml    the run's case file (the base with its overrides; `grainwave run` of it
//                         repeats the run), and the case's results beside it (stages.csv,
//                         summary.json, ...; verification/case_runner.hpp); with `control:
//                         elastic`, its elastic-control/ and ratios.csv as `grainwave run` makes
//                         them (verification/elastic_control.hpp)
//   OUT/sweep.csv         one row per run, rewritten as each run ends (sweep_csv below)
//   OUT/sweep.json        what ran: the spec, the command line, version, cores, per-run status
//   OUT/specimens/        the specimen cache (each specimen generated once, with every core)
//
// With resume, a run whose folder holds a complete result — summary.json without a failure,
// written atomically as the case's last act, beside the same run.yaml — is taken as it is; the
// others run again, continuing from their last stage checkpoint where one is theirs.
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "verification/sweep_spec.hpp"

namespace grainwave::verification {

struct SweepOptions {
  std::filesystem::path out;
  std::filesystem::path cache;  // specimen cache; empty: OUT/specimens
  int threads = 0;              // cores in all; 0: those this process may use
  int jobs = 0;                 // runs at once; 0: as many as cores allow (one core each at least)
  bool resume = false;
  bool terminal = false;  // progress as one updating line
  bool quiet = false;     // no per-stage progress (the runs' ends and failures still)
  std::string command_line{};
};

struct SweepRunResult {
  std::string name;
  enum class Status { pending, completed, failed } status = Status::pending;
  bool resumed = false;  // taken from an earlier run's folder
  std::string error;     // why it failed
  double seconds = 0.0;
  nlohmann::json summary;  // the case's summary.json (null when there is none)
};

struct SweepResult {
  std::vector<SweepRunResult> runs;
  int threads_per_run = 1, jobs = 1;
  int failed() const;
};

SweepResult run_sweep(const SweepSpec& spec, const SweepOptions& options);

// What run_sweep_runs tells as it goes; each is called one call at a time.
struct SweepRunHooks {
  std::function<void(std::size_t, const SweepRunResult&)> taken;  // a resumed run, before any runs
  std::function<void()> before_runs;                              // after those
  std::function<void(std::size_t, const SweepRunResult&)> ended;  // a run that ran
};
// The runs, each into options.out / run.name (a name may hold '/', a folder below), several at
// once as run_sweep runs them, the specimens they need generated first into the cache; with
// options.resume a run whose folder holds its complete result (completed_run_summary) is taken,
// not run. What run_sweep and `grainwave calibrate` (verification/calibrate.hpp) run a batch by;
// writes nothing beside the runs' folders.
SweepResult run_sweep_runs(const std::vector<SweepRun>& runs, const SweepOptions& options,
                           const SweepRunHooks& hooks = {});

// The summary quantities of sweep.csv: column name (with its unit) and how to read it from a
// case's summary.json. The peak, E50 and ν50 are the last deviatoric segment's.
struct SweepQuantity {
  std::string column;
  std::function<std::string(const nlohmann::json& summary)> read;  // "" when not there
};
const std::vector<SweepQuantity>& sweep_quantities();

// OUT/sweep.csv's text. Columns: `run`; for each swept key its value as given (`law.s_c`) and,
// where the key is a number, in SI (`law.s_c_Pa`, `_1` for a plain number); `status` (pending,
// completed, failed); `resumed`; `error`; `folder`; then sweep_quantities(), for completed runs
// only (a failed run's summary.json ends where it failed: its folder keeps it). The report
// (reports/sweep_report.hpp) reads the swept keys as the columns between `run` and `status`.
std::string sweep_csv(const SweepSpec& spec, const std::vector<SweepRunResult>& runs);

// A run folder's complete result for this run: its summary.json (without a failure, beside the
// same run.yaml, and with ratios.csv where the case runs its elastic control), or null.
nlohmann::json completed_run_summary(const std::filesystem::path& run_dir, const SweepRun& run);

}  // namespace grainwave::verification
