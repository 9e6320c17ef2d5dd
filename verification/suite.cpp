#include "verification/suite.hpp"

#include <sched.h>
#include <yaml-cpp/yaml.h>

#include <fmt/core.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <thread>

#include "common/atomic_file.hpp"
#include "common/hash.hpp"
#include "dem/engine/kernel_choice.hpp"
#include "verification/build_info.hpp"
#include "verification/case_file.hpp"
#include "verification/case_kinds.hpp"
#include "verification/case_runner.hpp"
#include "verification/readings.hpp"

namespace grainwave::verification {

// Generated at build time from verification/suites/*.yaml (cmake/EmbedSuites.cmake).
const std::vector<std::pair<std::string, std::string>>& embedded_suite_table();

namespace {

// The CPU's model name (Linux /proc/cpuinfo), "" where there is none.
std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (!line.starts_with("model name")) continue;
    const std::size_t colon = line.find(':');
    return colon == std::string::npos ? "" : line.substr(line.find_first_not_of(' ', colon + 1));
  }
  return "";
}

std::string hex(std::uint64_t v) {
  return fmt::format("{:016x}", v);
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

CheckSpec parse_check(const ConfigSection& c, const CaseKind& kind) {
  CheckSpec s;
  s.id = c.text("id");
  s.category = read_check_category(c);
  s.quantity = c.choice("quantity", kind.quantities);
  s.detail = c.text("detail");
  const bool eq = c.has("equals"), lo = c.has("at_least"), hi = c.has("at_most");
  if (int(eq) + int(lo) + int(hi) != 1) {
    c.fail("", "check '" + s.id + "' needs exactly one of equals, at_least, at_most");
  }
  const Bounds nonneg = Bounds::non_negative();
  if (eq) {
    s.expected = c.quantity("equals", Dimension::dimensionless);
    const bool rel = c.has("relative"), abs = c.has("absolute");
    if (rel == abs) c.fail("equals", "give exactly one tolerance: relative or absolute");
    s.kind = rel ? results::Check::Kind::relative : results::Check::Kind::absolute;
    s.tolerance = c.quantity(rel ? "relative" : "absolute", Dimension::dimensionless, nonneg);
  } else {
    s.kind = lo ? results::Check::Kind::at_least : results::Check::Kind::at_most;
    s.expected = c.quantity(lo ? "at_least" : "at_most", Dimension::dimensionless);
    s.tolerance = 0.0;
  }
  s.ensemble_rule = c.choice("ensemble", {"mean", "interval"}, "mean") == "interval"
                        ? results::Check::Ensemble::Rule::interval
                        : results::Check::Ensemble::Rule::mean;
  c.reject_unknown_keys();
  return s;
}

const CaseKind& kind_named(const std::string& name) {
  return *std::find_if(case_kinds().begin(), case_kinds().end(),
                       [&](const CaseKind& k) { return k.name == name; });
}

// One case of a suite. `check_lines` (every check id of the suite so far, with its line) refuses
// an id given twice.
SuiteCase parse_case(const ConfigSection& c, const std::vector<std::string>& kind_names,
                     std::map<std::string, int>* check_lines) {
  SuiteCase sc;
  sc.name = c.text("name");
  if (const std::string problem = case_name_problem(sc.name); !problem.empty())
    c.fail("name", problem);
  sc.kind = c.choice("kind", kind_names);
  sc.seed = static_cast<std::uint64_t>(c.integer("seed", 1, 0, std::numeric_limits<long>::max()));
  const CaseKind& kind = kind_named(sc.kind);
  for (const ConfigSection& check : c.sections("checks")) {
    sc.checks.push_back(parse_check(check, kind));
    if (!check_lines) continue;
    const auto [at, fresh] = check_lines->emplace(sc.checks.back().id, check.line("id"));
    if (!fresh)
      check.fail("id", "duplicate check id '" + at->first + "' (first at line " +
                           std::to_string(at->second) + ")");
  }
  sc.run = kind.prepare(c);
  sc.expected_seconds = kind.expected_seconds;
  sc.warms_up = kind.warms_up;
  sc.note = kind.note;
  c.reject_unknown_keys();
  sc.config_text = c.dump();
  return sc;
}

std::vector<std::string> sorted_kind_names() {
  std::vector<std::string> names;
  for (const CaseKind& k : case_kinds()) names.push_back(k.name);
  std::sort(names.begin(), names.end());
  return names;
}

// The generated specimen of a case's YAML (at the case level or in its `case` section): a handle
// into the tree, so that setting its seed sets the case's. None for exact cases and imports.
std::optional<YAML::Node> generated_specimen(const YAML::Node& c) {
  const YAML::Node case_section = c["case"];  // const lookups: no key is added
  for (const YAML::Node& holder : {c, case_section}) {
    if (!holder || !holder.IsMap()) continue;  // `!`: a missing key's node is invalid
    const YAML::Node specimen = holder["specimen"];
    if (!specimen || !specimen.IsMap()) continue;
    const YAML::Node source = specimen["source"];
    if (source && source.IsScalar() && source.Scalar() == "import") return std::nullopt;
    return specimen;
  }
  return std::nullopt;
}

}  // namespace

// ---- progress ------------------------------------------------------------------------------

Progress::Progress(bool terminal) : terminal_(terminal) {}

void Progress::update(const std::string& case_name, const std::string& message) {
  std::lock_guard lock(mutex_);
  if (!terminal_) {
    std::fprintf(stderr, "[%s] %s\n", case_name.c_str(), message.c_str());
    return;
  }
  status_[case_name] = message;
  std::string text;
  for (const auto& [name, m] : status_) text += (text.empty() ? "" : " | ") + name + ": " + m;
  if (text.size() > 200) text = text.substr(0, 197) + "...";
  std::fprintf(stderr, "\r\033[K%s", text.c_str());
  std::fflush(stderr);
}

void Progress::line(const std::string& text) {
  std::lock_guard lock(mutex_);
  if (terminal_) std::fprintf(stderr, "\r\033[K");
  std::fprintf(stderr, "%s\n", text.c_str());
}

void Progress::finish() {
  std::lock_guard lock(mutex_);
  if (terminal_) std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
}

// ---- kinds ---------------------------------------------------------------------------------

const std::vector<CaseKind>& case_kinds() {
  static const std::vector<CaseKind> kinds = all_case_kinds();
  return kinds;
}

// ---- parsing -------------------------------------------------------------------------------

Suite parse_suite(const ConfigSection& root) {
  Suite suite;
  suite.name = root.text("suite");
  suite.description = root.text("description", "");
  suite.source = root.file();
  suite.seeds = static_cast<int>(root.integer("seeds", 1, 1, 100));
  if (const auto m = root.optional_section("measured")) {
    suite.measured = MeasuredRun{m->quantity("wall_time", Dimension::time, Bounds::positive()),
                                 m->integer("threads", 1, 4096), m->text("cpu"), m->text("commit"),
                                 m->text("date")};
    m->reject_unknown_keys();
  }
  const std::vector<std::string> kind_names = sorted_kind_names();
  std::vector<std::string> seen;
  std::map<std::string, int> check_lines;  // every check id of the suite, with its line
  for (const ConfigSection& c : root.sections("cases")) {
    SuiteCase sc = parse_case(c, kind_names, &check_lines);
    if (std::find(seen.begin(), seen.end(), sc.name) != seen.end()) {
      c.fail("name", "duplicate case name '" + sc.name + "'");
    }
    seen.push_back(sc.name);
    suite.cases.push_back(std::move(sc));
  }
  std::map<std::string, std::string> kinds;
  for (const SuiteCase& sc : suite.cases) kinds[sc.name] = sc.kind;
  suite.comparisons = parse_comparisons(root, kinds);
  suite.readings = parse_readings(root);
  root.reject_unknown_keys();
  expand_readings(suite);
  return suite;
}

SuiteCase parse_suite_case(const std::string& yaml, const std::string& origin) {
  return parse_case(ConfigSection::load_string(yaml, origin), sorted_kind_names(), nullptr);
}

Suite expand_seed_ensembles(const Suite& suite, int seeds) {
  if (seeds <= 1) return suite;
  Suite out = suite;
  out.seeds = seeds;
  out.cases.clear();
  for (const SuiteCase& sc : suite.cases) {
    const YAML::Node base = YAML::Load(sc.config_text);
    const std::optional<YAML::Node> specimen = generated_specimen(base);
    if (!specimen) {
      out.cases.push_back(sc);
      continue;
    }
    const YAML::Node given = (*specimen)["seed"];
    const std::uint64_t first = given && given.IsScalar() ? given.as<std::uint64_t>() : 1;
    for (int k = 0; k < seeds; ++k) {
      YAML::Node member = YAML::Clone(base);
      const std::uint64_t seed = first + static_cast<std::uint64_t>(k);
      member["name"] = sc.name + ".seed" + std::to_string(seed);
      YAML::Node member_specimen = *generated_specimen(member);
      member_specimen["seed"] = seed;
      SuiteCase m = parse_suite_case(YAML::Dump(member), suite.source + " (" + sc.name + ", seed " +
                                                             std::to_string(seed) + ")");
      m.ensemble_of = sc.name;
      m.reading = sc.reading;
      out.cases.push_back(std::move(m));
    }
  }
  return out;
}

Suite load_suite_file(const std::filesystem::path& file) {
  return parse_suite(ConfigSection::load_file(file.string()));
}

std::vector<std::string> embedded_suite_names() {
  std::vector<std::string> names;
  for (const auto& [name, text] : embedded_suite_table()) names.push_back(name);
  return names;
}

const std::string& embedded_suite_text(const std::string& name) {
  for (const auto& [n, text] : embedded_suite_table()) {
    if (n == name) return text;
  }
  std::string all;
  for (const auto& n : embedded_suite_names()) all += (all.empty() ? "" : ", ") + n;
  throw std::invalid_argument("no suite named '" + name + "'; embedded suites: " + all);
}

Suite load_embedded_suite(const std::string& name) {
  return parse_suite(ConfigSection::load_string(embedded_suite_text(name), name + ".yaml"));
}

// ---- running -------------------------------------------------------------------------------

bool SuiteResult::all_passed() const {
  for (const auto& c : cases) {
    if (!c.completed && !c.skipped) return false;
  }
  for (const auto& c : checks) {
    if (c.decides() && !c.pass()) return false;
  }
  return true;
}

int available_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

namespace {

// A case completed earlier with the same configuration hash (case.json): its measurements, and
// no second run. False when there is none or its record is unreadable (the case runs again).
bool resume_completed_case(const std::filesystem::path& record, const std::string& hash,
                           CaseResult& r) {
  if (!std::filesystem::exists(record)) return false;
  try {
    std::ifstream in(record);
    const auto j = nlohmann::json::parse(in);
    if (j.at("status") != "completed" || j.at("hash") != hash) return false;
    for (const auto& [k, v] : j.at("measurements").items())
      r.measurements[k] = v.is_null() ? std::numeric_limits<double>::quiet_NaN() : v.get<double>();
    r.completed = r.resumed = true;
    r.seconds = j.value("seconds", 0.0);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

// DIR/case.json: the case's status, measurements and cost.
void write_case_record(const std::filesystem::path& record, const SuiteCase& sc,
                       const CaseResult& r, const std::string& hash, bool interrupted,
                       int threads) {
  nlohmann::json m = nlohmann::json::object();
  for (const auto& [k, v] : r.measurements) m[k] = std::isfinite(v) ? nlohmann::json(v) : nullptr;
  const char* status = r.completed   ? "completed"
                       : r.skipped   ? "skipped"
                       : interrupted ? "interrupted"
                                     : "failed";
  common::write_file_atomically(record, nlohmann::json{{"case", sc.name},
                                                       {"kind", sc.kind},
                                                       {"seed", sc.seed},
                                                       {"hash", hash},
                                                       {"status", status},
                                                       {"error", r.error},
                                                       {"seconds", r.seconds},
                                                       {"threads", threads},
                                                       {"measurements", m}}
                                                .dump(2) +
                                            "\n");
}

// Runs one case of the suite into DIR/<case>/ (or takes its earlier result with resume).
void run_suite_case(const Suite& suite, const SuiteCase& sc, const SuiteOptions& options,
                    int threads, Progress& progress, CaseResult& r) {
  namespace fs = std::filesystem;
  r.name = sc.name;
  const fs::path dir = options.out_dir / sc.name;
  const fs::path record = dir / "case.json";
  const std::string hash =
      hex(common::fnv1a(common::kStoredHashBasis, suite.name + "|" + sc.config_text));
  if (options.resume && resume_completed_case(record, hash, r)) {
    progress.line(fmt::format("[{}] completed earlier, resumed", sc.name));
    return;
  }
  fs::create_directories(dir);
  CaseContext ctx{dir,
                  threads,
                  sc.seed,
                  &progress,
                  sc.name,
                  false,
                  options.resume,
                  fmt::format("{}-seed{}", hash, sc.seed),
                  options.stop_after_stage};
  const auto start = std::chrono::steady_clock::now();
  bool interrupted = false;
  try {
    progress.update(sc.name, "running");
    r.measurements = sc.run(ctx);
    r.completed = true;
  } catch (const CaseSkipped& e) {  // cannot run here (a peer not installed): no checks
    r.error = e.what();
    r.skipped = true;
    progress.line(fmt::format("[{}] {}", sc.name, r.error));
  } catch (const CaseInterrupted& e) {  // SuiteOptions::stop_after_stage: not a failure
    r.error = e.what();
    interrupted = true;
    progress.line(fmt::format("[{}] {}", sc.name, r.error));
  } catch (const std::exception& e) {
    r.error = e.what();
    progress.line(fmt::format("[{}] FAILED: {}", sc.name, r.error));
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_case_record(record, sc, r, hash, interrupted, threads);
  if (r.completed) progress.line(fmt::format("[{}] done in {:.1f} s", sc.name, r.seconds));
}

// The checks of every case, in suite order; a case that did not complete fails its checks
// (measured = NaN). Skipped cases have none.
std::vector<results::Check> case_checks(const Suite& suite,
                                        const std::vector<CaseResult>& results) {
  std::vector<results::Check> checks;
  for (std::size_t i = 0; i < suite.cases.size(); ++i) {
    const SuiteCase& sc = suite.cases[i];
    const CaseResult& r = results[i];
    if (r.skipped) continue;
    for (const CheckSpec& spec : sc.checks) {
      results::Check c;
      c.id = spec.id;
      c.case_name = sc.name;
      c.quantity = spec.quantity;
      const auto it = r.measurements.find(spec.quantity);
      c.measured = r.completed && it != r.measurements.end()
                       ? it->second
                       : std::numeric_limits<double>::quiet_NaN();
      c.expected = spec.expected;
      c.kind = spec.kind;
      c.tolerance = spec.tolerance;
      c.detail = r.completed ? spec.detail : spec.detail + " (case failed: " + r.error + ")";
      spec.category.apply_to(c);
      c.reading = sc.reading;
      if (r.completed && sc.note) {
        const std::string note = sc.note(spec.quantity, r.measurements);
        if (!note.empty()) c.detail += " [" + note + "]";
      }
      checks.push_back(c);
    }
  }
  return checks;
}

// DIR/manifest.json: what ran, where, with what, and how long each case took.
void write_manifest(const Suite& suite, const SuiteOptions& options, const SuiteResult& result,
                    int cores, const std::string& started, double total) {
  nlohmann::json cases = nlohmann::json::array();
  for (std::size_t i = 0; i < suite.cases.size(); ++i) {
    cases.push_back({{"name", suite.cases[i].name},
                     {"kind", suite.cases[i].kind},
                     {"seed", suite.cases[i].seed},
                     {"ensemble_of", suite.cases[i].ensemble_of},
                     {"completed", result.cases[i].completed},
                     {"skipped", result.cases[i].skipped ? result.cases[i].error : ""},
                     {"resumed", result.cases[i].resumed},
                     {"seconds", result.cases[i].seconds}});
  }
  common::write_file_atomically(options.out_dir / "manifest.json",
                                nlohmann::json{{"schema_version", results::kResultsSchemaVersion},
                                               {"suite", suite.name},
                                               {"description", suite.description},
                                               {"source", suite.source},
                                               {"version", GRAINWAVE_VERSION_STRING},
                                               {"commit", git_commit()},
                                               {"command_line", options.command_line},
                                               {"cpu_model", cpu_model()},
                                               {"threads", cores},
                                               {"seeds", suite.seeds},
                                               {"pair_kernels", dem::pair_kernels_in_use()},
                                               {"started", started},
                                               {"wall_seconds", total},
                                               {"cases", cases}}
                                        .dump(2) +
                                    "\n");
}

// Warm-up: shared inputs (a specimen several cases use) made once, with every core. A failure
// here is not reported: the case's own run meets it again and reports it.
void warm_up(const Suite& suite, const SuiteOptions& options, int cores, Progress& progress) {
  for (const SuiteCase& sc : suite.cases) {
    if (!sc.warms_up) continue;
    const std::filesystem::path dir = options.out_dir / sc.name;
    std::filesystem::create_directories(dir);
    CaseContext ctx{dir, cores, sc.seed, &progress, sc.name, true};
    try {
      progress.update(sc.name, "preparing");
      sc.run(ctx);
    } catch (const std::exception&) {
    }
  }
}

}  // namespace

SuiteResult run_suite(const Suite& base_suite, const SuiteOptions& options) {
  const Suite suite =
      expand_seed_ensembles(base_suite, options.seeds > 0 ? options.seeds : base_suite.seeds);
  const int cores = options.threads > 0 ? options.threads : available_cores();
  const int workers = std::clamp(int(suite.cases.size()), 1, cores);
  const int threads_per_case = std::max(1, cores / workers);
  std::filesystem::create_directories(options.out_dir);
  Progress progress(options.terminal);
  const auto suite_start = std::chrono::steady_clock::now();
  const std::string started = utc_now();

  SuiteResult result;
  result.cases.resize(suite.cases.size());
  warm_up(suite, options, cores, progress);
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < suite.cases.size(); i = next++)
      run_suite_case(suite, suite.cases[i], options, threads_per_case, progress, result.cases[i]);
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  progress.finish();

  result.checks = case_checks(suite, result.cases);
  std::map<std::string, std::string> failed;
  for (const CaseResult& r : result.cases)
    if (!r.completed) failed[r.name] = r.error;
  for (results::Check& c : evaluate_comparisons(ensemble_comparisons(suite.comparisons, suite),
                                                options.out_dir, failed))
    result.checks.push_back(std::move(c));
  if (suite.seeds > 1) result.checks = decide_on_ensembles(result.checks, suite);
  results::write_checks(options.out_dir / "checks.json", result.checks);
  write_readings_table(options.out_dir / "interpretations.csv", result.checks, suite.readings);
  const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - suite_start).count();
  write_manifest(suite, options, result, cores, started, total);
  return result;
}

}  // namespace grainwave::verification
