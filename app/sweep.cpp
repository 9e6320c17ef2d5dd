// `grainwave sweep SPEC.yaml [--out DIR] [--resume] [--jobs N] [--threads N] [--check] [--quiet]`:
// one case file run once per parameter set (verification/sweep_spec.hpp), every run in its own
// folder, sweep.csv with a row per run, and the report of the sweep's figures.
#include <unistd.h>

#include <fmt/core.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "app/command.hpp"
#include "app/command_input.hpp"
#include "reports/sweep_report.hpp"
#include "verification/config.hpp"
#include "verification/folder_lock.hpp"
#include "verification/sweep.hpp"

namespace grainwave::cli {
namespace {

namespace gv = grainwave::verification;

// The plan: each run with its overrides (--check prints it and stops).
void print_plan(const gv::SweepSpec& spec) {
  for (const gv::SweepRun& run : spec.runs) {
    std::string overrides;
    for (const gv::SweepOverride& o : run.overrides)
      overrides += (overrides.empty() ? "" : ", ") + o.key + " = " + o.value;
    fmt::print("  {}  {}\n", run.name, overrides.empty() ? "(the base case)" : overrides);
  }
}

// The sweep's report beside its results; a report that cannot be made costs no result.
void print_sweep_report(const std::filesystem::path& out) {
  try {
    const grainwave::reports::SweepReportSummary r =
        grainwave::reports::render_sweep_report(out / "sweep.csv", out / "report");
    fmt::print("sweep: report {} ({} figures)\n", r.html.string(), r.figures);
  } catch (const std::exception& e) {
    fmt::print(stderr, "sweep: no report: {}\n", e.what());
  }
}

const Registration kSweep{
    "sweep",
    "run a case file once per parameter set (a grid, explicit sets, seeds): a folder per run, "
    "sweep.csv and a report",
    [](CLI::App& sub) -> Action {
      struct Options {
        std::string file, out, cache;
        int threads = 0, jobs = 0;
        bool resume = false, check = false, quiet = false;
      };
      auto o = std::make_shared<Options>();
      sub.add_option("SPEC", o->file, "sweep spec (.yaml; verification/sweep_spec.hpp)")
          ->required();
      sub.add_option("--out", o->out, "results folder (default results/<sweep name>)");
      sub.add_option("--jobs", o->jobs,
                     "runs at once (default: one per core); the cores are shared among them")
          ->check(CLI::Range(1, 1024));
      sub.add_option("--threads", o->threads, "cores in all (default: all cores)")
          ->check(thread_count());
      sub.add_option("--cache", o->cache, "specimen cache folder (default OUT/specimens)");
      sub.add_flag("--resume", o->resume,
                   "keep the runs an earlier sweep completed, run the others (continuing from "
                   "their last stage checkpoint)");
      sub.add_flag("--check", o->check, "validate the spec and every run, print the runs, stop");
      sub.add_flag("--quiet", o->quiet, "no per-stage progress lines");
      return [o]() -> int {
        const gv::SweepSpec spec = read_input(o->file, gv::load_sweep_spec);
        fmt::print("sweep: {} ({} run{}) of {}\n", spec.name, spec.runs.size(),
                   spec.runs.size() == 1 ? "" : "s",
                   spec.case_file.empty() ? "an inline case" : spec.case_file);
        if (o->check) {
          print_plan(spec);
          return 0;
        }
        std::fflush(stdout);  // before the runs' progress on stderr
        gv::SweepOptions options;
        options.out = o->out.empty() ? std::filesystem::path("results") / spec.name
                                     : std::filesystem::path(o->out);
        options.cache = o->cache;
        options.threads = o->threads;
        options.jobs = o->jobs;
        options.resume = o->resume;
        options.terminal = ::isatty(::fileno(stderr)) != 0;
        options.quiet = o->quiet;
        options.command_line = invoked_command_line();
        std::optional<gv::FolderLock> lock;
        lock_results_folder(lock, options.out);
        const gv::SweepResult result = gv::run_sweep(spec, options);
        int resumed = 0;
        for (const gv::SweepRunResult& r : result.runs) resumed += r.resumed;
        fmt::print(
            "sweep: {} of {} runs completed ({} taken from an earlier run), {} at once "
            "on {} thread{} each -> {}\n",
            result.runs.size() - result.failed(), result.runs.size(), resumed, result.jobs,
            result.threads_per_run, result.threads_per_run == 1 ? "" : "s",
            (options.out / "sweep.csv").string());
        for (const gv::SweepRunResult& r : result.runs)
          if (r.status != gv::SweepRunResult::Status::completed)
            fmt::print("  {} failed: {}\n", r.name, r.error);
        print_sweep_report(options.out);
        return result.failed() == 0 ? 0 : 1;
      };
    }};

}  // namespace
}  // namespace grainwave::cli
