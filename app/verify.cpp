// `grainwave verify [SUITE] [--out DIR] [--threads N] [--resume]` and `grainwave list`.
#include <unistd.h>

#include <fmt/core.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "app/command.hpp"
#include "app/command_input.hpp"
#include "reports/results_report.hpp"
#include "verification/config.hpp"
#include "verification/folder_lock.hpp"
#include "verification/suite.hpp"

namespace grainwave::cli {
namespace {

namespace gv = grainwave::verification;

// An embedded suite by name, or a suite file by path.
gv::Suite load(const std::string& name_or_file) {
  try {
    if (name_or_file.find('/') != std::string::npos || name_or_file.ends_with(".yaml")) {
      return gv::load_suite_file(name_or_file);
    }
    return gv::load_embedded_suite(name_or_file);
  } catch (const gv::ConfigError& e) {
    throw UsageError(e.what());
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

// "0.2 s", "42 s", "4 min 5 s", "1 h 12 min": a wall time as a person says it.
std::string duration_text(double seconds) {
  if (seconds < 9.95) return fmt::format("{:.1f} s", seconds);
  const long s = std::lround(seconds);
  if (s < 90) return fmt::format("{} s", s);
  if (s < 3600)
    return s % 60 ? fmt::format("{} min {} s", s / 60, s % 60) : fmt::format("{} min", s / 60);
  return fmt::format("{} h {} min", s / 3600, (s % 3600) / 60);
}

// The suite's measured run if its file records one, else the sum of its cases' estimates.
std::string run_time(const gv::Suite& s) {
  if (s.measured)
    return fmt::format("measured {} with {} threads on {}, {}",
                       duration_text(s.measured->wall_seconds), s.measured->threads,
                       s.measured->cpu, s.measured->date);
  double seconds = 0.0;
  for (const auto& c : s.cases) seconds += c.expected_seconds;
  return fmt::format("estimated {} on 2 cores, not yet measured", duration_text(seconds));
}

// README's timing table: every embedded suite's measured run (scripts/record-timings).
std::string timing_table() {
  std::string md =
      "| suite | wall time, from an empty folder | threads | CPU | commit | measured |\n"
      "|---|---|---|---|---|---|\n";
  for (const std::string& name : gv::embedded_suite_names()) {
    const gv::Suite s = load(name);
    if (!s.measured) {
      md += fmt::format("| `{}` | {} | | | | |\n", s.name, run_time(s));
      continue;
    }
    const gv::MeasuredRun& m = *s.measured;
    md += fmt::format("| `{}` | {} | {} | {} | {} | {} |\n", s.name, duration_text(m.wall_seconds),
                      m.threads, m.cpu, m.commit, m.date);
  }
  return md;
}

const Registration kVerify{
    "verify",
    "run a verification suite (DEM beside the reference models), write results, checks.json and "
    "the report; exit 0 only if every check passes",
    [](CLI::App& sub) -> Action {
      struct Options {
        std::string suite = "quick";
        std::string out;
        int threads = 0;
        int seeds = 0;
        bool resume = false;
      };
      auto o = std::make_shared<Options>();
      sub.add_option("SUITE", o->suite,
                     "embedded suite name (see `grainwave list`) or a .yaml file")
          ->capture_default_str();
      sub.add_option("--out", o->out, "results folder (default runs/<suite>)");
      sub.add_option("--threads", o->threads, "total threads (default: all cores)")
          ->check(thread_count());
      sub.add_option("--seeds", o->seeds,
                     "run every case with a generated specimen on N specimens (seeds s to "
                     "s + N - 1) and decide its checks on the ensemble (default: the suite's "
                     "`seeds`, 1)")
          ->check(CLI::Range(1, 100));
      sub.add_flag("--resume", o->resume,
                   "keep the cases an interrupted run completed and continue the others from "
                   "their last completed stage");
      return [o]() -> int {
        const gv::Suite suite = load(o->suite);
        gv::SuiteOptions options;
        options.out_dir = o->out.empty() ? std::filesystem::path("runs") / suite.name
                                         : std::filesystem::path(o->out);
        options.threads = o->threads;
        options.resume = o->resume;
        options.seeds = o->seeds;
        options.command_line = invoked_command_line();
        options.terminal = ::isatty(::fileno(stderr)) != 0;
        std::optional<gv::FolderLock> lock;
        lock_results_folder(lock, options.out_dir);
        fmt::print("verify: suite {} ({} case{}) -> {}\n", suite.name, suite.cases.size(),
                   suite.cases.size() == 1 ? "" : "s", options.out_dir.string());
        const gv::SuiteResult result = gv::run_suite(suite, options);
        int failed = 0, gating = 0;
        std::vector<const grainwave::results::Check*> deviations;
        for (const grainwave::results::Check& c : result.checks) {
          // Members of seed ensembles and diagnostics: in checks.json and the report only.
          if (!c.gating) continue;
          if (!c.deviation_reason.empty()) {
            deviations.push_back(&c);
            continue;
          }
          const bool ok = c.pass();
          failed += !ok;
          ++gating;
          const std::string spread = c.ensemble ? " (" + c.ensemble_summary() + ")" : "";
          fmt::print("  {} {:<40} {:<22} measured {:<12.6g} expected {}{}\n", ok ? "pass" : "FAIL",
                     c.id, c.case_name, c.measured, c.expectation(), spread);
        }
        const auto report = grainwave::reports::render_results_report(options.out_dir);
        int now_passing = 0;
        for (const grainwave::results::Check* d : deviations) {
          now_passing += d->pass();
          fmt::print("  {} {:<40} {:<22} measured {:<12.6g} expected {} ({})\n",
                     d->pass() ? "PASSES, declared a deviation:" : "deviation", d->id, d->case_name,
                     d->measured, d->expectation(),
                     d->pass() ? "remove its declaration" : d->deviation_reason);
        }
        fmt::print(
            "verify: {} of {} checks passed{}; report {}\n", gating - failed, gating,
            deviations.empty()
                ? std::string()
                : fmt::format(", {} declared deviation{} ({} of them now pass)", deviations.size(),
                              deviations.size() == 1 ? "" : "s", now_passing),
            report.html.string());
        return result.all_passed() ? 0 : 1;
      };
    }};

const Registration kList{
    "list", "list the embedded suites and their cases, with expected run time",
    [](CLI::App& sub) -> Action {
      auto dump = std::make_shared<std::string>();
      auto timings = std::make_shared<bool>(false);
      sub.add_option("--dump", *dump, "print the YAML of suite NAME (to edit and run as a file)");
      sub.add_flag("--timings", *timings,
                   "print each suite's measured run as a Markdown table (README's timings)");
      return [dump, timings]() -> int {
        if (!dump->empty()) {
          try {
            std::cout << gv::embedded_suite_text(*dump);
          } catch (const std::invalid_argument& e) {
            throw UsageError(e.what());
          }
          return 0;
        }
        if (*timings) {
          std::cout << timing_table();
          return 0;
        }
        for (const std::string& name : gv::embedded_suite_names()) {
          const gv::Suite s = load(name);
          fmt::print("{}  ({} case{}, {})\n  {}\n", s.name, s.cases.size(),
                     s.cases.size() == 1 ? "" : "s", run_time(s), s.description);
          for (const auto& c : s.cases) {
            fmt::print("    {:<28} {:<18} {} checks\n", c.name, c.kind, c.checks.size());
          }
        }
        return 0;
      };
    }};

}  // namespace
}  // namespace grainwave::cli
