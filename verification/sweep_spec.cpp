#include "verification/sweep_spec.hpp"

#include <yaml-cpp/yaml.h>

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "results/results_folder.hpp"

namespace grainwave::verification {

namespace {

// The spec's values of one key, with their lines: a grid axis, or one key of a set.
struct KeyValues {
  std::string key;
  int line = 0;  // of the key
  std::vector<SweepOverride> values;
};

// The parsed spec before its runs are read.
struct SpecParts {
  SweepBase base;
  std::vector<std::vector<SweepOverride>> sets;  // each a list of overrides
  std::vector<KeyValues> grid;
  std::vector<SweepOverride> seeds;  // specimen.seed overrides, one per seed
};

std::vector<std::string> split_key(const std::string& key) {
  std::vector<std::string> parts;
  std::stringstream in(key);
  for (std::string part; std::getline(in, part, '.');) parts.push_back(part);
  if (!key.empty() && key.back() == '.') parts.emplace_back();
  return parts;
}

}  // namespace

// A key's form: sections and keys joined by '.', each a case-file name or a list index.
std::string sweep_key_problem(const std::string& key) {
  const auto parts = split_key(key);
  const bool named = !parts.empty() && std::all_of(parts.begin(), parts.end(), [](auto& p) {
    return !p.empty() && std::all_of(p.begin(), p.end(), [](char ch) {
      return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
    });
  });
  if (!named)
    return "not a case-file key: write its sections and key joined by '.', e.g. law.s_c, "
           "specimen.seed, path.segments.1.until_strain";
  if (key == "name") return "the run's name is its folder (run-0001, ...): not a sweep key";
  return {};
}

namespace {

// One value of a grid list or a set: a scalar, as the case file would take it.
SweepOverride scalar_value(const YAML::Node& node, const std::string& key, const std::string& file,
                           int key_line) {
  const int line = node.Mark().is_null() ? key_line : node.Mark().line + 1;
  if (!node.IsScalar())
    throw ConfigError(file, line, key,
                      "a value is one scalar as the case file takes it (e.g. 200 MPa, 0.45, "
                      "true, hertz-mindlin), not a list or map");
  return {key, node.Scalar(), line};
}

std::vector<KeyValues> read_grid(const ConfigSection& root, const YAML::Node& raw) {
  std::vector<KeyValues> grid;
  if (!root.has("grid")) return grid;
  root.document("grid", "section: case-file key -> list of values");
  const ConfigSection g = root.section("grid");
  for (const std::string& key : g.keys()) {
    (void)g.has(key);
    if (const std::string problem = sweep_key_problem(key); !problem.empty()) g.fail(key, problem);
    const YAML::Node values = raw["grid"][key];
    KeyValues axis{key, g.line(key), {}};
    if (values.IsSequence()) {
      for (const YAML::Node& v : values)
        axis.values.push_back(scalar_value(v, g.path(key), root.file(), axis.line));
    } else if (values.IsScalar()) {
      axis.values.push_back(scalar_value(values, g.path(key), root.file(), axis.line));
    }
    if (axis.values.empty()) g.fail(key, "give a list of values, e.g. [100 MPa, 200 MPa]");
    for (SweepOverride& o : axis.values) o.key = key;
    grid.push_back(std::move(axis));
  }
  if (grid.empty()) root.fail("grid", "give at least one key with its values, or leave grid out");
  return grid;
}

std::vector<std::vector<SweepOverride>> read_sets(const ConfigSection& root) {
  std::vector<std::vector<SweepOverride>> sets;
  if (!root.has("sets")) return sets;
  root.document("sets", "list of sections: case-file key -> value");
  for (const ConfigSection& s : root.sections("sets")) {
    std::vector<SweepOverride> set;
    for (const std::string& key : s.keys()) {
      if (const std::string problem = sweep_key_problem(key); !problem.empty())
        s.fail(key, problem);
      set.push_back({key, s.text(key), s.line(key)});
    }
    if (set.empty()) s.fail("", "a set needs at least one key: value");
    sets.push_back(std::move(set));
  }
  if (sets.empty()) root.fail("sets", "give at least one set, or leave sets out");
  return sets;
}

long whole_number(const YAML::Node& node, const std::string& file, const std::string& key, long lo,
                  long hi) {
  const std::string text = node.IsScalar() ? node.Scalar() : "";
  long v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || v < lo || v > hi)
    throw ConfigError(file, node.Mark().line + 1, key,
                      fmt::format("'{}': a seed is a whole number in [{}, {}]", text, lo, hi));
  return v;
}

// `seeds: N` (the base seed s to s + N - 1, as a suite's seeds) or `seeds: [1, 7, 12]`.
std::vector<SweepOverride> read_seeds(const ConfigSection& root, const YAML::Node& raw,
                                      std::uint64_t base_seed) {
  std::vector<SweepOverride> seeds;
  if (!root.has("seeds")) return seeds;
  const int line = root.line("seeds");
  std::set<long> seen;
  if (raw["seeds"].IsSequence()) {
    root.document("seeds", "a count of seeds, or a list of seeds");
    for (const YAML::Node& item : raw["seeds"]) {
      const long seed = whole_number(item, root.file(), "seeds", 0, 1L << 62);
      if (!seen.insert(seed).second)
        throw ConfigError(root.file(), item.Mark().line + 1, "seeds",
                          fmt::format("seed {} is given twice", seed));
      seeds.push_back({"specimen.seed", std::to_string(seed), item.Mark().line + 1});
    }
    if (seeds.empty()) root.fail("seeds", "give a count of seeds or a list such as [1, 2]");
    return seeds;
  }
  const long count = root.integer("seeds", 1, 1, 1000);
  for (long k = 0; k < count; ++k)
    seeds.push_back({"specimen.seed", std::to_string(base_seed + std::uint64_t(k)), line});
  return seeds;
}

// A key given by two of grid, sets and seeds would be set twice in a run.
void refuse_keys_given_twice(const ConfigSection& root, const SpecParts& parts) {
  std::set<std::string> in_sets;
  for (const auto& set : parts.sets)
    for (const SweepOverride& o : set) in_sets.insert(o.key);
  for (const KeyValues& axis : parts.grid) {
    if (in_sets.count(axis.key))
      throw ConfigError(root.file(), axis.line, "grid." + axis.key,
                        "also given in sets: give each key in grid or in sets, not both");
    if (axis.key == "specimen.seed" && !parts.seeds.empty())
      throw ConfigError(root.file(), axis.line, "grid." + axis.key,
                        "the seeds are given by `seeds`: give them there or here, not both");
  }
  if (in_sets.count("specimen.seed") && !parts.seeds.empty())
    root.fail("seeds", "sets give specimen.seed too: give the seeds there or here, not both");
}

// A sweep of more runs than this is a typo (a grid of ten keys), not a plan: refused before
// its runs are made (each holds its case file and the case read from it).
constexpr double kMaxRuns = 100'000;

void refuse_too_many_runs(const ConfigSection& root, const SpecParts& parts) {
  double runs = std::max<std::size_t>(parts.sets.size(), 1);
  for (const KeyValues& axis : parts.grid) runs *= static_cast<double>(axis.values.size());
  runs *= static_cast<double>(std::max<std::size_t>(parts.seeds.size(), 1));
  if (runs > kMaxRuns)
    root.fail(parts.grid.empty() ? "sets" : "grid",
              fmt::format("{:.0f} runs: a sweep has at most {:.0f}", runs, kMaxRuns));
}

}  // namespace

std::string sweep_run_name(std::size_t index, std::size_t count) {
  const int width = std::max(4, static_cast<int>(std::to_string(count).size()));
  return fmt::format("run-{:0{}d}", index + 1, width);
}

namespace {

// Every run's overrides: sets × grid × seeds, sets outermost, the seeds innermost.
std::vector<std::vector<SweepOverride>> combine(const SpecParts& parts) {
  std::vector<std::vector<SweepOverride>> runs =
      parts.sets.empty() ? std::vector<std::vector<SweepOverride>>{{}} : parts.sets;
  auto cross = [&runs](const std::vector<SweepOverride>& values) {
    std::vector<std::vector<SweepOverride>> out;
    for (const auto& run : runs)
      for (const SweepOverride& v : values) {
        out.push_back(run);
        out.back().push_back(v);
      }
    runs = std::move(out);
  };
  for (const KeyValues& axis : parts.grid) cross(axis.values);
  if (!parts.seeds.empty()) cross(parts.seeds);
  return runs;
}

// Sets `key` (dotted) to `value` in the case's YAML, making the sections it needs.
void set_key(YAML::Node node, const std::vector<std::string>& parts, std::size_t at,
             const SweepOverride& o, const std::string& file) {
  const std::string& part = parts[at];
  const std::string here = [&] {
    std::string p;
    for (std::size_t i = 0; i <= at; ++i) p += (i ? "." : "") + parts[i];
    return p;
  }();
  if (node.IsSequence()) {
    std::size_t index = 0;
    const auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), index);
    if (ec != std::errc() || ptr != part.data() + part.size() || index >= node.size())
      throw ConfigError(file, o.line, o.key,
                        fmt::format("'{}' is a list of {} items in the case: give an index from "
                                    "0 to {}",
                                    here.substr(0, here.rfind('.')), node.size(), node.size() - 1));
    YAML::Node item = node[index];
    if (at + 1 == parts.size())
      throw ConfigError(file, o.line, o.key, "a list item is a section: name one of its keys");
    set_key(item, parts, at + 1, o, file);
    return;
  }
  if (!node.IsMap() && !node.IsNull())
    throw ConfigError(file, o.line, o.key,
                      "'" + here.substr(0, here.rfind('.')) +
                          "' holds a value in the case, not a section of keys");
  if (at + 1 == parts.size()) {
    node[part] = o.value;
    return;
  }
  if (!node[part]) node[part] = YAML::Node(YAML::NodeType::Map);
  set_key(node[part], parts, at + 1, o, file);
}

// An imported specimen's file relative to the base case's folder, as an explicit path: the
// run's case file lives elsewhere (OUT/<run>/run.yaml).
void anchor_import_file(YAML::Node root, const std::string& base_folder) {
  YAML::Node specimen = root["specimen"];
  if (!specimen || !specimen.IsMap()) return;
  const YAML::Node source = specimen["source"], file = specimen["file"];
  if (!source || !source.IsScalar() || source.Scalar() != "import") return;
  if (!file || !file.IsScalar()) return;
  const std::filesystem::path path = file.Scalar();
  if (path.is_relative())
    specimen["file"] = std::filesystem::absolute(std::filesystem::path(base_folder) / path)
                           .lexically_normal()
                           .string();
}

std::string describe_overrides(const SweepRun& run) {
  std::string text;
  for (const SweepOverride& o : run.overrides)
    text += (text.empty() ? "" : ", ") + o.key + " = " + o.value;
  return run.name + ": " + (text.empty() ? "the base case" : text);
}

// The override an error of the run's case is about: the key itself or a section on its way.
const SweepOverride* override_of(const SweepRun& run, const std::string& error_key) {
  for (const SweepOverride& o : run.overrides)
    if (o.key == error_key || o.key.starts_with(error_key + ".") ||
        error_key.starts_with(o.key + "."))
      return &o;
  return nullptr;
}

}  // namespace

SweepBase read_sweep_base(const ConfigSection& root, std::string_view key) {
  namespace fs = std::filesystem;
  SweepBase base;
  root.document(key, "a case file (relative to the spec) or an inline case section");
  if (root.is_section(key)) {
    const ConfigSection inline_case = root.section(key);
    base.spec = read_case(inline_case, CaseUse::suite);
    base.text = inline_case.dump();
    base.folder = fs::path(root.file()).parent_path().string();
    return base;
  }
  fs::path file = root.text(key);
  if (file.is_relative()) file = fs::path(root.file()).parent_path() / file;
  base.file = file.lexically_normal().string();
  std::error_code ec;
  if (!fs::is_regular_file(base.file, ec))
    root.fail(key, "'" + root.text(key) + "': no such case file (" + base.file + ")");
  base.spec = read_case(ConfigSection::load_file(base.file), CaseUse::suite);
  base.text = results::read_text_file(base.file);
  base.folder = fs::path(base.file).parent_path().string();
  return base;
}

SweepRun make_sweep_run(const SweepBase& base, std::string name,
                        std::vector<SweepOverride> overrides, const std::string& spec_file,
                        const std::shared_ptr<KeyRecorder>& recorder,
                        const std::string& case_name) {
  SweepRun run;
  run.name = std::move(name);
  run.overrides = std::move(overrides);
  YAML::Node root = YAML::Load(base.text);
  for (const SweepOverride& o : run.overrides) set_key(root, split_key(o.key), 0, o, spec_file);
  root["name"] = case_name.empty() ? run.name : case_name;
  anchor_import_file(root, base.folder);
  run.case_yaml = YAML::Dump(root) + "\n";
  const std::string origin = spec_file + " (" + run.name + ")";
  try {
    ConfigSection section = ConfigSection::load_string(run.case_yaml, origin);
    if (recorder) section.record_keys_to(recorder);
    run.spec = read_case(section, CaseUse::suite);
  } catch (const ConfigError& e) {
    if (e.file() != origin) throw;
    const SweepOverride* o = override_of(run, e.key());
    const int line = o ? o->line : (run.overrides.empty() ? 1 : run.overrides.front().line);
    throw ConfigError(spec_file, line, e.key(), e.reason() + " (" + describe_overrides(run) + ")");
  }
  return run;
}

namespace {

// What the case-file reader reads a key as (KeyUse::value), as a numeric column's unit.
SweptKey read_swept_key(const std::string& key, const KeyRecorder& recorder) {
  SweptKey k;
  k.key = key;
  std::string generic;
  for (const std::string& part : split_key(key)) {
    const bool index = part.find_first_not_of("0123456789") == std::string::npos;
    generic += index ? "[]" : (generic.empty() ? "" : ".") + part;
  }
  const auto use = std::find_if(recorder.uses().begin(), recorder.uses().end(),
                                [&](const KeyUse& u) { return u.path == generic; });
  if (use == recorder.uses().end()) return k;
  const std::string& what = use->value;
  if (what.starts_with("number") || what.starts_with("whole number")) {
    k.kind = SweptKey::Kind::quantity;
    k.si_unit = "1";
  } else if (what.starts_with("stress rate")) {
    k.kind = SweptKey::Kind::stress_rate;
    k.si_unit = "Pa/s";
  } else if (what.starts_with("strain rate")) {
    k.kind = SweptKey::Kind::strain_rate;
    k.si_unit = "1/s";
  }
  for (Dimension d :
       {Dimension::length, Dimension::pressure, Dimension::time, Dimension::frequency,
        Dimension::density, Dimension::velocity, Dimension::stiffness, Dimension::inverse_length,
        Dimension::inverse_force, Dimension::root_pressure})
    if (what.starts_with(std::string(dimension_name(d)) + " (")) {
      k.kind = SweptKey::Kind::quantity;
      k.dimension = d;
      k.si_unit = si_unit(d);
    }
  return k;
}

// The base case's own text for a key, "" where it has none (the reader's default).
std::string base_value(const std::string& base_text, const std::string& key) {
  YAML::Node node = YAML::Load(base_text);
  for (const std::string& part : split_key(key)) {
    if (node.IsSequence()) {
      std::size_t index = 0;
      const auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), index);
      if (ec != std::errc() || index >= node.size()) return {};
      node.reset(node[index]);
    } else if (node.IsMap() && node[part]) {
      node.reset(node[part]);
    } else {
      return {};
    }
  }
  return node.IsScalar() ? node.Scalar() : std::string();
}

}  // namespace

SweptKey swept_key(const std::string& key, const KeyRecorder& recorder,
                   const std::string& base_text) {
  SweptKey k = read_swept_key(key, recorder);
  k.base_value = base_value(base_text, key);
  return k;
}

double SweptKey::in_si(const std::string& value) const {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  try {
    if (kind == Kind::quantity) return parse_quantity(value, dimension);
    if (kind == Kind::none) return nan;
    const auto slash = value.rfind('/');
    if (slash == std::string::npos) return nan;
    std::string head = value.substr(0, slash);
    head.erase(head.find_last_not_of(" \t") + 1);
    const double amount = kind == Kind::stress_rate ? parse_quantity(head, Dimension::pressure)
                          : head.empty()            ? 1.0
                                         : parse_quantity(head, Dimension::dimensionless);
    return amount / parse_quantity("1 " + value.substr(slash + 1), Dimension::time);
  } catch (const UnitError&) {
    return nan;
  }
}

SweepSpec parse_sweep_spec(const std::string& text, const std::string& file) {
  const ConfigSection root = ConfigSection::load_string(text, file);
  const YAML::Node raw = YAML::Load(text);
  SweepSpec spec;
  spec.file = file;
  spec.name = root.text("sweep", std::filesystem::path(file).stem().string());
  if (root.has("sweep"))  // the default results folder is results/<name>
    if (const std::string problem = case_name_problem(spec.name); !problem.empty())
      root.fail("sweep", "the sweep's name names its results folder: " + problem);
  spec.description = root.text("description", "");
  SpecParts parts;
  parts.base = read_sweep_base(root, "case");
  spec.case_file = parts.base.file;
  parts.sets = read_sets(root);
  parts.grid = read_grid(root, raw);
  parts.seeds = read_seeds(root, raw, parts.base.spec.genesis.seed);
  root.reject_unknown_keys();
  if (parts.sets.empty() && parts.grid.empty() && parts.seeds.size() < 2)
    root.fail("",
              "a sweep needs parameters: give grid, sets or seeds (allowed keys: sweep, "
              "description, case, grid, sets, seeds)");
  refuse_keys_given_twice(root, parts);
  refuse_too_many_runs(root, parts);

  const auto combinations = combine(parts);
  auto recorder = std::make_shared<KeyRecorder>();
  std::vector<std::string> keys;
  for (std::size_t i = 0; i < combinations.size(); ++i) {
    for (const SweepOverride& o : combinations[i])
      if (std::find(keys.begin(), keys.end(), o.key) == keys.end()) keys.push_back(o.key);
    spec.runs.push_back(make_sweep_run(parts.base, sweep_run_name(i, combinations.size()),
                                       combinations[i], file, recorder));
  }
  for (const std::string& key : keys)
    spec.keys.push_back(swept_key(key, *recorder, parts.base.text));
  return spec;
}

SweepSpec load_sweep_spec(const std::string& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw ConfigError(file, 0, "", "cannot open the sweep spec (no such file)");
  return parse_sweep_spec(results::read_text_file(file), file);
}

}  // namespace grainwave::verification
