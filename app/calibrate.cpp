// `grainwave calibrate SPEC.yaml [--out DIR] [--resume] [--jobs N] [--threads N] [--quiet]`:
// fits case-file parameters to target quantities of test cases by bounded least squares
// (verification/calibrate.hpp), every evaluation a batch of runs in OUT/eval-NNNN/, and writes
// calibrate.json, evaluations.csv and the report.
#include <unistd.h>

#include <fmt/core.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "app/command.hpp"
#include "app/command_input.hpp"
#include "reports/calibrate_report.hpp"
#include "verification/calibrate.hpp"
#include "verification/config.hpp"
#include "verification/folder_lock.hpp"

namespace grainwave::cli {
namespace {

namespace gv = grainwave::verification;

void print_plan(const gv::CalibrateSpec& spec) {
  for (const gv::CalibrateParameter& p : spec.parameters)
    fmt::print("  fit {}: start {}, in [{}, {}]\n", p.key.key, p.start_text, p.min_text,
               p.max_text);
  for (const gv::CalibrateTarget& t : spec.targets)
    fmt::print("  target {}: {} ± {}\n", t.label, t.value_text, t.sigma_text);
  fmt::print(
      "  optimiser: {}, at most {} evaluations of {} run{} each, difference step {} of "
      "each range\n",
      spec.method_name, spec.optimiser.max_evaluations, spec.tests.size(),
      spec.tests.size() == 1 ? "" : "s", spec.optimiser.fd_step);
}

// The misfit table, as the report has it, on stdout.
void print_summary(const gv::CalibrateSpec& spec, const gv::CalibrateResult& r) {
  const auto& f = r.fit;
  fmt::print("calibrate: {} after {} evaluations ({} iterations): {}\n",
             f.converged() ? "converged" : "stopped", r.evaluations.size(), f.iterations, f.reason);
  for (std::size_t j = 0; j < spec.parameters.size(); ++j)
    fmt::print("  {} = {:.6g} ± {:.3g} {}{}\n", spec.parameters[j].key.key, f.parameters[j],
               f.uncertainty[j], spec.parameters[j].key.si_unit,
               f.at_bound[j] ? "  (at a bound)" : "");
  for (std::size_t k = 0; k < spec.targets.size(); ++k) {
    const gv::CalibrateTarget& t = spec.targets[k];
    const double model = r.model.empty() ? NAN : r.model[k];
    fmt::print("  {}: model {:.5g}, target {:.5g} ± {:.3g} {}, residual {:+.2f} sigma\n", t.label,
               model, t.value, t.sigma, t.si_unit, (model - t.value) / t.sigma);
  }
  fmt::print("  chi-square {:.4g}, dof {}; uncertainties {}\n", f.chi_square, f.dof,
             f.covariance_scaled ? "scaled by the reduced chi-square" : "unscaled (dof 0)");
}

void print_report(const std::filesystem::path& out) {
  try {
    const auto r = grainwave::reports::render_calibrate_report(out, out / "report");
    fmt::print("calibrate: report {}\n", r.html.string());
  } catch (const std::exception& e) {
    fmt::print(stderr, "calibrate: no report: {}\n", e.what());
  }
}

const Registration kCalibrate{
    "calibrate",
    "fit case-file parameters to target quantities of test cases (bounded least squares, each "
    "evaluation a batch of runs): calibrate.json, evaluations.csv and a report",
    [](CLI::App& sub) -> Action {
      struct Options {
        std::string file, out, cache;
        int threads = 0, jobs = 0, max_evaluations = 0;
        bool resume = false, check = false, quiet = false;
      };
      auto o = std::make_shared<Options>();
      sub.add_option("SPEC", o->file, "calibration spec (.yaml; verification/calibrate_spec.hpp)")
          ->required();
      sub.add_option("--out", o->out, "results folder (default results/<calibration name>)");
      sub.add_option("--jobs", o->jobs,
                     "runs at once (default: one per core); the cores are shared among them")
          ->check(CLI::Range(1, 1024));
      sub.add_option("--threads", o->threads, "cores in all (default: all cores)")
          ->check(thread_count());
      sub.add_option("--cache", o->cache, "specimen cache folder (default OUT/specimens)");
      sub.add_option(
             "--max-evaluations", o->max_evaluations,
             "stop after this many evaluations (default: the spec's optimiser; 1: the start "
             "alone, to check that it runs and what an evaluation costs)")
          ->check(CLI::Range(1, 100000));
      sub.add_flag("--resume", o->resume,
                   "read the runs an earlier calibration completed (same case, same parameter "
                   "values) instead of running them: a stopped calibration continues");
      sub.add_flag("--check", o->check, "validate the spec and every test's case, print, stop");
      sub.add_flag("--quiet", o->quiet, "no per-stage progress lines");
      return [o]() -> int {
        const gv::CalibrateSpec spec = read_input(o->file, gv::load_calibrate_spec);
        fmt::print("calibrate: {} ({} parameter{}, {} target{} from {} test{})\n", spec.name,
                   spec.parameters.size(), spec.parameters.size() == 1 ? "" : "s",
                   spec.targets.size(), spec.targets.size() == 1 ? "" : "s", spec.tests.size(),
                   spec.tests.size() == 1 ? "" : "s");
        if (o->check) {
          print_plan(spec);
          return 0;
        }
        gv::CalibrateOptions options;
        options.runs.out = o->out.empty() ? std::filesystem::path("results") / spec.name
                                          : std::filesystem::path(o->out);
        options.runs.cache = o->cache;
        options.runs.threads = o->threads;
        options.runs.jobs = o->jobs;
        options.runs.resume = o->resume;
        options.runs.terminal = ::isatty(::fileno(stderr)) != 0;
        options.runs.quiet = o->quiet;
        options.runs.command_line = invoked_command_line();
        options.max_evaluations = o->max_evaluations;
        std::fflush(stdout);
        std::optional<gv::FolderLock> lock;
        lock_results_folder(lock, options.runs.out);
        gv::CalibrateResult result;
        try {
          result = gv::run_calibrate(spec, options);
        } catch (const gv::CalibrateFailure& e) {
          fmt::print(stderr, "calibrate: FAILED: {}\n", e.what());
          print_report(options.runs.out);
          return 1;
        }
        print_summary(spec, result);
        fmt::print("calibrate: {} runs run, {} taken from an earlier calibration, {:.0f} s -> {}\n",
                   result.runs_run, result.runs_taken, result.wall_seconds,
                   (options.runs.out / "calibrate.json").string());
        print_report(options.runs.out);
        return 0;
      };
    }};

}  // namespace
}  // namespace grainwave::cli
