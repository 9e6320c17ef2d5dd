#include "verification/sweep.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "common/atomic_file.hpp"
#include "common/hash.hpp"
#include "dem/engine/simulation.hpp"
#include "results/csv_text.hpp"
#include "results/results_folder.hpp"
#include "verification/build_info.hpp"
#include "verification/case_runner.hpp"
#include "verification/elastic_control.hpp"
#include "verification/specimen_cache.hpp"
#include "verification/suite.hpp"

namespace grainwave::verification {

namespace {

// Cells appended one by one (GCC 12 at -O3 warns falsely on "literal" + std::string).
void append_csv_row(std::string& text, const std::vector<std::string>& cells) {
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i) text += ',';
    text += results::csv_cell(cells[i]);
  }
  text += '\n';
}

std::string number(double v) {
  return std::isfinite(v) ? fmt::format("{}", v) : std::string();
}

// A number, a flag or a text of the summary at `path` ("" when absent).
std::string json_cell(const nlohmann::json& j) {
  if (j.is_boolean()) return j.get<bool>() ? "true" : "false";
  if (j.is_number_integer()) return std::to_string(j.get<long long>());
  if (j.is_number()) return number(j.get<double>());
  if (j.is_string()) return j.get<std::string>();
  return {};
}

// The last segment with a peak (the triaxial or uniaxial-strain loading), or null.
const nlohmann::json* loading_segment(const nlohmann::json& summary) {
  if (!summary.is_object() || !summary.contains("segments")) return nullptr;
  const nlohmann::json& segments = summary["segments"];
  for (auto it = segments.rbegin(); it != segments.rend(); ++it)
    if (it->contains("peak_differential_stress_MPa")) return &*it;
  return nullptr;
}

SweepQuantity from_summary(std::string column, std::initializer_list<const char*> path) {
  std::vector<const char*> keys(path);
  return {std::move(column), [keys](const nlohmann::json& s) {
            const nlohmann::json* j = &s;
            for (const char* key : keys) {
              if (!j->is_object() || !j->contains(key)) return std::string();
              j = &(*j)[key];
            }
            return json_cell(*j);
          }};
}

SweepQuantity from_loading(std::string column, const char* key) {
  return {std::move(column), [key](const nlohmann::json& s) {
            const nlohmann::json* seg = loading_segment(s);
            return seg && seg->contains(key) ? json_cell((*seg)[key]) : std::string();
          }};
}

// The run's value of a swept key: its override, else the base case's text.
std::string value_of(const SweepRun& run, const SweptKey& key) {
  for (const SweepOverride& o : run.overrides)
    if (o.key == key.key) return o.value;
  return key.base_value;
}

const char* status_name(SweepRunResult::Status s) {
  switch (s) {
    case SweepRunResult::Status::completed:
      return "completed";
    case SweepRunResult::Status::failed:
      return "failed";
    default:
      return "pending";
  }
}

}  // namespace

int SweepResult::failed() const {
  return static_cast<int>(std::count_if(runs.begin(), runs.end(), [](const SweepRunResult& r) {
    return r.status != SweepRunResult::Status::completed;
  }));
}

const std::vector<SweepQuantity>& sweep_quantities() {
  static const std::vector<SweepQuantity> quantities{
      from_summary("spheres", {"specimen", "count"}),
      from_summary("porosity_genesis", {"specimen", "porosity"}),
      from_summary("coordination_genesis", {"specimen", "coordination"}),
      from_summary("bonds", {"specimen", "bonds"}),
      from_summary("bonds_at_end", {"bonds_at_end"}),
      from_summary("cracks_total", {"cracks_total"}),
      from_summary("cracks_tensile", {"cracks_by_mode", "tensile"}),
      from_summary("cracks_compressive", {"cracks_by_mode", "compressive"}),
      from_summary("cracks_shear", {"cracks_by_mode", "shear"}),
      from_loading("peak_differential_stress_MPa", "peak_differential_stress_MPa"),
      from_loading("peak_axial_stress_MPa", "peak_axial_stress_MPa"),
      from_loading("peak_axial_strain", "peak_axial_strain"),
      from_loading("peak_reached", "peak_reached"),
      from_loading("E50_GPa", "E50_GPa"),
      from_loading("nu50", "nu50"),
      from_summary("steps", {"steps"}),
      from_summary("final_state_hash", {"final_state_hash"}),
      from_summary("path_wall_s", {"path_seconds"}),
      from_summary("total_wall_s", {"total_seconds"}),
  };
  return quantities;
}

std::string sweep_csv(const SweepSpec& spec, const std::vector<SweepRunResult>& runs) {
  std::vector<std::string> header{"run"};
  for (const SweptKey& k : spec.keys) {
    header.push_back(k.key);
    if (!k.si_unit.empty()) header.push_back(k.key + "_" + k.si_unit);
  }
  for (const char* c : {"status", "resumed", "error", "folder"}) header.emplace_back(c);
  for (const SweepQuantity& q : sweep_quantities()) header.push_back(q.column);
  std::string text;
  append_csv_row(text, header);
  for (std::size_t i = 0; i < spec.runs.size(); ++i) {
    const SweepRun& run = spec.runs[i];
    const SweepRunResult& r = runs[i];
    std::vector<std::string> row{run.name};
    for (const SweptKey& k : spec.keys) {
      const std::string value = value_of(run, k);
      row.push_back(value);
      if (!k.si_unit.empty()) row.push_back(value.empty() ? "" : number(k.in_si(value)));
    }
    row.insert(row.end(), {status_name(r.status), r.resumed ? "true" : "false", r.error, run.name});
    const bool measured = r.status == SweepRunResult::Status::completed;
    for (const SweepQuantity& q : sweep_quantities())
      row.push_back(measured ? q.read(r.summary) : "");
    append_csv_row(text, row);
  }
  return text;
}

nlohmann::json completed_run_summary(const std::filesystem::path& run_dir, const SweepRun& run) {
  try {
    std::ifstream yaml(run_dir / "run.yaml", std::ios::binary);
    const std::string text{std::istreambuf_iterator<char>(yaml), std::istreambuf_iterator<char>()};
    if (!yaml || text != run.case_yaml || !std::filesystem::exists(run_dir / "summary.json"))
      return nullptr;
    // With its elastic control, the run ends with ratios.csv.
    if (run.spec.control == CaseSpec::Control::elastic &&
        !std::filesystem::exists(run_dir / "ratios.csv"))
      return nullptr;
    nlohmann::json summary = results::read_summary(run_dir / "summary.json");
    if (!summary.is_object() || summary.contains("failure")) return nullptr;
    return summary;
  } catch (const std::exception&) {
    return nullptr;  // unreadable: the run runs again
  }
}

namespace {

// One writer of OUT/sweep.csv for the runs that end concurrently.
class SweepTable {
 public:
  SweepTable(const SweepSpec& spec, std::filesystem::path file, std::size_t runs)
      : spec_(spec), file_(std::move(file)), results_(runs) {}
  // The run's result, and the table rewritten with it (unless more are to come at once).
  void update(std::size_t i, SweepRunResult r, bool write = true) {
    std::lock_guard lock(mutex_);
    results_[i] = std::move(r);
    if (write) common::write_file_atomically(file_, sweep_csv(spec_, results_));
  }
  void write() {
    std::lock_guard lock(mutex_);
    common::write_file_atomically(file_, sweep_csv(spec_, results_));
  }

 private:
  const SweepSpec& spec_;
  std::filesystem::path file_;
  std::mutex mutex_;
  std::vector<SweepRunResult> results_;
};

void write_runs_csv(const SweepSpec& spec, const std::filesystem::path& file) {
  std::vector<std::string> header{"run"};
  for (const SweptKey& k : spec.keys) header.push_back(k.key);
  std::string text;
  append_csv_row(text, header);
  for (const SweepRun& run : spec.runs) {
    std::vector<std::string> row{run.name};
    for (const SweptKey& k : spec.keys) row.push_back(value_of(run, k));
    append_csv_row(text, row);
  }
  common::write_file_atomically(file, text);
}

// Each specimen the runs need, generated once with every core before the runs share them (the
// runs would otherwise each make it, at once). A failure is left for the run to report.
void warm_up_specimens(const std::vector<SweepRun>& runs, const std::vector<bool>& to_run,
                       const std::filesystem::path& cache, int cores, Progress& progress) {
  std::set<std::uint64_t> done;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const CaseSpec& c = runs[i].spec;
    if (!to_run[i] || c.source != CaseSpec::Source::generate) continue;
    if (!done.insert(c.specimen_hash).second) continue;
    if (load_cached_specimen(cache, c.specimen_hash, c.specimen_description)) continue;
    lab::GenesisParams g = c.genesis;
    g.threads = cores;
    g.progress = [&](const std::string& m) { progress.update(runs[i].name, m); };
    try {
      progress.update(runs[i].name, "specimen");
      cached_specimen(cache, c.specimen_hash, c.specimen_description, g, nullptr,
                      [&](const std::string& m) { progress.line(m); });
    } catch (const std::exception&) {
    }
  }
}

// control: elastic (verification/elastic_control.hpp), as `grainwave run` runs it: the case's
// frozen-plasticity twin in OUT/<run>/elastic-control/ and OUT/<run>/ratios.csv. A control that
// fails numerically still has its stages up to the failure, where the ratios end.
void run_elastic_control(const CaseSpec& spec, RunOptions options, Progress& progress) {
  const std::filesystem::path dir = options.out;
  options.out = dir / kElasticControlFolder;
  options.config_key += "/elastic-control";
  try {
    run_case(elastic_control_spec(spec), options);
  } catch (const dem::SimulationFailure& e) {
    progress.line(fmt::format("[{}] the elastic control failed ({}); its ratios end there",
                              spec.name, e.what()));
  }
  control_ratios(results::StageTable::read(dir / "stages.csv"),
                 results::StageTable::read(options.out / "stages.csv"))
      .write(dir / "ratios.csv");
}

struct RunContext {
  const std::vector<SweepRun>& runs;
  const SweepOptions& options;
  std::filesystem::path cache;
  int threads = 1;
  Progress& progress;
  const std::function<void(std::size_t, const SweepRunResult&)>& ended;
  std::mutex& mutex;  // of `ended`
};

// One run into OUT/<run>/: its run.yaml, then the case. A failure is recorded, not thrown.
void run_one(const RunContext& ctx, std::size_t i) {
  const SweepRun& run = ctx.runs[i];
  const std::filesystem::path dir = ctx.options.out / run.name;
  SweepRunResult r;
  r.name = run.name;
  const auto start = std::chrono::steady_clock::now();
  try {
    common::write_file_atomically(dir / "run.yaml", run.case_yaml);
    RunOptions options;
    options.out = dir;
    options.cache = ctx.cache;
    options.threads = ctx.threads;
    if (!ctx.options.quiet)
      options.log = [&](const std::string& m) { ctx.progress.update(run.name, m); };
    else
      options.log = [](const std::string&) {};
    options.announce = [&](const std::string& m) { ctx.progress.line("[" + run.name + "] " + m); };
    options.config_key =
        fmt::format("sweep-run-{:016x}", common::fnv1a(common::kStoredHashBasis, run.case_yaml));
    options.resume = ctx.options.resume;
    CaseSpec spec = run.spec;
    spec.file = (dir / "run.yaml").string();
    ctx.progress.update(run.name, "running");
    r.summary = run_case(spec, options);
    if (spec.control == CaseSpec::Control::elastic)
      run_elastic_control(spec, options, ctx.progress);
    r.status = SweepRunResult::Status::completed;
  } catch (const std::exception& e) {
    r.status = SweepRunResult::Status::failed;
    r.error = e.what();
    ctx.progress.line(fmt::format("[{}] FAILED: {}", run.name, r.error));
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (r.status == SweepRunResult::Status::completed)
    ctx.progress.line(fmt::format("[{}] done in {:.1f} s", run.name, r.seconds));
  std::lock_guard lock(ctx.mutex);
  ctx.ended(i, r);
}

void write_sweep_json(const SweepSpec& spec, const SweepOptions& options, const SweepResult& result,
                      int cores, double seconds) {
  nlohmann::json runs = nlohmann::json::array();
  for (const SweepRunResult& r : result.runs)
    runs.push_back({{"run", r.name},
                    {"status", status_name(r.status)},
                    {"resumed", r.resumed},
                    {"error", r.error},
                    {"seconds", r.seconds}});
  const nlohmann::json j{{"sweep", spec.name},
                         {"description", spec.description},
                         {"spec", spec.file},
                         {"case", spec.case_file},
                         {"version", GRAINWAVE_VERSION_STRING},
                         {"commit", git_commit()},
                         {"command_line", options.command_line},
                         {"cores", cores},
                         {"jobs", result.jobs},
                         {"threads_per_run", result.threads_per_run},
                         {"wall_seconds", seconds},
                         {"runs", runs}};
  common::write_file_atomically(options.out / "sweep.json", j.dump(2) + "\n");
}

}  // namespace

SweepResult run_sweep_runs(const std::vector<SweepRun>& runs, const SweepOptions& options,
                           const SweepRunHooks& hooks) {
  namespace fs = std::filesystem;
  const fs::path cache = options.cache.empty() ? options.out / "specimens" : options.cache;
  SweepResult result;
  result.runs.resize(runs.size());
  std::vector<bool> to_run(runs.size(), true);
  for (std::size_t i = 0; i < runs.size() && options.resume; ++i) {
    nlohmann::json summary = completed_run_summary(options.out / runs[i].name, runs[i]);
    if (summary.is_null()) continue;
    to_run[i] = false;
    result.runs[i] = {runs[i].name,      SweepRunResult::Status::completed, true, "", 0.0,
                      std::move(summary)};
    if (hooks.taken) hooks.taken(i, result.runs[i]);
  }
  if (hooks.before_runs) hooks.before_runs();
  const int pending = static_cast<int>(std::count(to_run.begin(), to_run.end(), true));
  const int cores = options.threads > 0 ? options.threads : available_cores();
  result.jobs = std::clamp(options.jobs > 0 ? options.jobs : cores, 1, std::max(1, pending));
  result.threads_per_run = std::max(1, cores / result.jobs);
  if (pending == 0) return result;
  Progress progress(options.terminal);
  warm_up_specimens(runs, to_run, cache, cores, progress);

  std::mutex mutex;
  const std::function<void(std::size_t, const SweepRunResult&)> ended =
      [&](std::size_t i, const SweepRunResult& r) {
        result.runs[i] = r;
        if (hooks.ended) hooks.ended(i, r);
      };
  const RunContext ctx{runs, options, cache, result.threads_per_run, progress, ended, mutex};
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < runs.size(); i = next++)
      if (to_run[i]) run_one(ctx, i);
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < result.jobs; ++w) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  progress.finish();
  return result;
}

SweepResult run_sweep(const SweepSpec& spec, const SweepOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  std::filesystem::create_directories(options.out);
  write_runs_csv(spec, options.out / "runs.csv");
  SweepTable table(spec, options.out / "sweep.csv", spec.runs.size());
  SweepRunHooks hooks;
  hooks.taken = [&](std::size_t i, const SweepRunResult& r) { table.update(i, r, false); };
  hooks.before_runs = [&] { table.write(); };  // every run pending or taken, before any runs
  hooks.ended = [&](std::size_t i, const SweepRunResult& r) { table.update(i, r); };
  SweepResult result = run_sweep_runs(spec.runs, options, hooks);
  const int cores = options.threads > 0 ? options.threads : available_cores();
  write_sweep_json(spec, options, result, cores,
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return result;
}

}  // namespace grainwave::verification
