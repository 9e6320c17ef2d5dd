// `grainwave run CASE.yaml [--out DIR] [--threads N] [--cache DIR] [--resume]`: one case file
// (specimen + stress path + stages), results in DIR (stages.csv, record.csv, summary.json); a
// checkpoint after every stage, which --resume continues an interrupted run from.
#include <fmt/core.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>
#include <string>

#include "app/command.hpp"
#include "app/command_input.hpp"
#include "common/hash.hpp"
#include "dem/engine/simulation.hpp"
#include "reports/results_report.hpp"
#include "results/results_folder.hpp"
#include "verification/case_file.hpp"
#include "verification/case_runner.hpp"
#include "verification/config.hpp"
#include "verification/elastic_control.hpp"
#include "verification/folder_lock.hpp"

namespace grainwave::cli {

namespace {

// The one-case report beside the results; a report that cannot be made costs no result.
void print_one_case_report(const std::filesystem::path& out) {
  try {
    const grainwave::reports::ReportSummary r = grainwave::reports::render_results_report(out);
    fmt::print("run: report {} ({} figures)\n", r.html.string(), r.figures);
  } catch (const std::exception& e) {
    fmt::print(stderr, "run: no report: {}\n", e.what());
  }
}

namespace gv = grainwave::verification;

// The case's frozen-plasticity control in OUT/elastic-control/ and OUT/ratios.csv
// (verification/elastic_control.hpp); prints the mean ratios, raw and normalised.
int run_control(const gv::CaseSpec& spec, gv::RunOptions options) {
  const std::filesystem::path case_out = options.out;
  options.out = case_out / gv::kElasticControlFolder;
  options.config_key += "/elastic-control";
  fmt::print("run: elastic control (plasticity frozen) -> {}\n", options.out.string());
  try {
    gv::run_case(gv::elastic_control_spec(spec), options);
  } catch (const dem::SimulationFailure& e) {
    // Its stages up to the failure are written: the ratios end there.
    fmt::print(stderr, "run: the elastic control of case {} failed: {}\n", spec.name, e.what());
  } catch (const std::runtime_error& e) {
    fmt::print(stderr, "run: the elastic control of case {} failed: {}\n", spec.name, e.what());
    return 1;
  }
  const grainwave::results::StageTable stages =
      grainwave::results::StageTable::read(case_out / "stages.csv");
  const grainwave::results::StageTable ratios =
      gv::control_ratios(stages, grainwave::results::StageTable::read(options.out / "stages.csv"));
  ratios.write(case_out / "ratios.csv");
  const auto m = gv::control_ratio_measurements(ratios, stages);
  for (const char* pair : {"k", "e", "nu", "h", "nu_uniaxial"}) {
    const std::string at = std::string(pair) + "_ratio";
    if (!std::isfinite(m.at(at + "_normalised_mean"))) continue;
    fmt::print("run: {} static/dynamic mean {:.3f} raw, {:.3f} control, {:.3f} normalised\n", pair,
               m.at(at + "_mean"), m.at(at + "_control_mean"), m.at(at + "_normalised_mean"));
  }
  return 0;
}

const Registration kRun{
    "run", "run one case file: specimen (generated and cached, or imported), stress path, stages",
    [](CLI::App& sub) -> Action {
      struct Options {
        std::string file;
        std::string out;
        std::string cache = "runs/specimens";
        int threads = 0;
        bool quiet = false;
        bool resume = false;
        std::int64_t max_steps = 0;
      };
      auto o = std::make_shared<Options>();
      sub.add_option("CASE", o->file, "case file (.yaml)")->required();
      sub.add_option("--out", o->out, "results folder (default runs/<case name>)");
      sub.add_option("--threads", o->threads, "engine threads (default: all cores)")
          ->check(thread_count());
      sub.add_option("--cache", o->cache, "specimen cache folder")->capture_default_str();
      sub.add_flag("--quiet", o->quiet, "no progress lines");
      sub.add_flag("--resume", o->resume,
                   "continue an interrupted run of this case from its last completed stage");
      sub.add_option("--max-steps", o->max_steps,
                     "step budget of every segment (default: the case's "
                     "numerics.max_steps_per_segment, 50000000)")
          ->check(CLI::Range(std::int64_t{1}, std::int64_t{1'000'000'000'000}));
      return [o]() -> int {
        gv::CaseSpec spec = read_input(o->file, gv::read_case_file);
        if (o->max_steps > 0)
          for (auto& segment : spec.segments) segment.max_steps = o->max_steps;
        gv::RunOptions options;
        options.out = o->out.empty() ? std::filesystem::path("runs") / spec.name
                                     : std::filesystem::path(o->out);
        options.cache = o->cache;
        options.threads = o->threads;
        options.resume = o->resume;
        std::optional<gv::FolderLock> lock;
        lock_results_folder(lock, options.out);
        // The case file's text is the configuration a checkpoint must belong to (the specimen
        // and bonds are checked by the runner).
        {
          std::ifstream in(o->file, std::ios::binary);
          const std::string text{std::istreambuf_iterator<char>(in),
                                 std::istreambuf_iterator<char>()};
          options.config_key =
              fmt::format("case-file-{:016x}", common::fnv1a(common::kStoredHashBasis, text));
        }
        if (!o->quiet) options.log = [](const std::string& m) { fmt::print(stderr, "  {}\n", m); };
        options.announce = [](const std::string& m) { fmt::print(stderr, "run: {}\n", m); };
        fmt::print("run: case {} ({}) -> {}\n", spec.name, spec.path_type, options.out.string());
        nlohmann::json summary;
        try {
          summary = gv::run_case(spec, options);
        } catch (const gv::SphereFileError& e) {
          throw UsageError(e.what());
        } catch (const gv::ConfigError& e) {  // a key only the specimen can judge (exit 2)
          throw UsageError(e.what());
        } catch (const dem::SimulationFailure& e) {
          fmt::print(stderr, "run: case {} failed: {}\n", spec.name, e.what());
          return 1;
        } catch (const std::runtime_error& e) {
          fmt::print(stderr, "run: case {} failed: {}\n", spec.name, e.what());
          return 1;
        }
        const auto& sp = summary["specimen"];
        fmt::print(
            "run: specimen {} spheres, porosity {:.4f}, coordination {:.3f}, floaters {}, "
            "locked-in stress {:.4g} MPa, bonds {}{}\n",
            sp["count"].get<std::size_t>(), sp["porosity"].get<double>(),
            sp["coordination"].get<double>(), sp["floaters"].get<int>(),
            sp["locked_in_stress_MPa"].get<double>(), sp["bonds"].get<int>(),
            sp["from_cache"].get<bool>() ? " (cached)" : "");
        for (const auto& s : summary["segments"]) {
          std::string extra;
          if (s.contains("peak_differential_stress_MPa"))
            extra += fmt::format(
                fmt::runtime(s.value("peak_reached", true)
                                 ? ", peak q {:.4g} MPa at eps {:.4g}"
                                 : ", no peak reached (q {:.4g} MPa at the end, eps {:.4g})"),
                s["peak_differential_stress_MPa"].get<double>(),
                s["peak_axial_strain"].get<double>());
          if (s.contains("E50_GPa"))
            extra += fmt::format(", E50 {:.4g} GPa, nu50 {:.3f}", s["E50_GPa"].get<double>(),
                                 s["nu50"].get<double>());
          fmt::print("run: segment {}: {} steps, {:.1f} s, inertial number {:.2g}{}\n",
                     s["name"].get<std::string>(), s["steps"].get<long>(),
                     s["wall_seconds"].get<double>(), s["inertial_number"].get<double>(), extra);
        }
        fmt::print("run: {} cracks; path {:.1f} s, total {:.1f} s\n",
                   summary["cracks_total"].get<int>(), summary["path_seconds"].get<double>(),
                   summary["total_seconds"].get<double>());
        const int status =
            spec.control == gv::CaseSpec::Control::elastic ? run_control(spec, options) : 0;
        print_one_case_report(options.out);
        return status;
      };
    }};

}  // namespace

}  // namespace grainwave::cli
