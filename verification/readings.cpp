#include "verification/readings.hpp"

#include <yaml-cpp/yaml.h>

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <set>

#include "common/atomic_file.hpp"
#include "results/csv_text.hpp"

namespace grainwave::verification {
namespace {

std::string reading_name_problem(const std::string& name) {
  const bool safe =
      !name.empty() && name.size() <= 40 && std::all_of(name.begin(), name.end(), [](char ch) {
        return std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_';
      });
  return safe ? "" : "'" + name + "': a reading's name has 1 to 40 letters, digits, '-' or '_'";
}

// A map of `set` lands on a map of the case: merged when both name the same thing (or neither
// names one), replaced when it names another (another law: its keys would not fit).
bool same_choice(const YAML::Node& target, const YAML::Node& value) {
  const YAML::Node a = target["name"], b = value["name"];
  return !b || (a && a.IsScalar() && b.IsScalar() && a.Scalar() == b.Scalar());
}

void merge_into(YAML::Node target, const YAML::Node& set) {
  for (const auto& kv : set) {
    const std::string key = kv.first.as<std::string>();
    const YAML::Node value = kv.second;
    const YAML::Node existing = static_cast<const YAML::Node&>(target)[key];
    if (value.IsMap() && existing && existing.IsMap() && same_choice(existing, value))
      merge_into(target[key], value);
    else
      target[key] = YAML::Clone(value);
  }
}

// The case's YAML under a reading: renamed <case>.<reading>, its checks <id>@<reading> (so that
// every later copy of the YAML, e.g. a seed ensemble's member, keeps them), the reading's keys
// merged in.
std::string case_under_reading(const SuiteCase& sc, const Reading& r) {
  YAML::Node c = YAML::Load(sc.config_text);
  c["name"] = sc.name + "." + r.name;
  for (YAML::Node check : c["checks"]) check["id"] = check["id"].as<std::string>() + "@" + r.name;
  if (!r.set_yaml.empty()) {
    const YAML::Node set = YAML::Load(r.set_yaml);
    const YAML::Node holder = static_cast<const YAML::Node&>(c)["case"];
    if (holder && holder.IsMap())
      merge_into(c["case"], set);
    else
      merge_into(c, set);
  }
  return YAML::Dump(c);
}

// The case under the reading; a key the reading sets that the case refuses is reported at the
// reading's `set` line in the suite file (the merged YAML's own lines are nobody's).
SuiteCase case_with_reading(const Suite& suite, const SuiteCase& sc, const Reading& r) {
  const std::string merged = suite.source + " (" + sc.name + ", reading " + r.name + ")";
  try {
    return parse_suite_case(case_under_reading(sc, r), merged);
  } catch (const ConfigError& e) {
    if (e.file() != merged || r.set_line == 0) throw;
    throw ConfigError(suite.source, r.set_line, e.key(),
                      e.reason() + " (set by reading '" + r.name + "' on case '" + sc.name + "')");
  }
}

}  // namespace

std::vector<Reading> parse_readings(const ConfigSection& root) {
  std::vector<Reading> out;
  if (!root.has("readings")) return out;
  std::set<std::string> seen;
  for (const ConfigSection& c : root.sections("readings")) {
    Reading r;
    r.name = c.text("name");
    if (const std::string problem = reading_name_problem(r.name); !problem.empty())
      c.fail("name", problem);
    if (!seen.insert(r.name).second) c.fail("name", "duplicate reading '" + r.name + "'");
    r.detail = c.text("detail");
    if (c.has("set")) {
      if (!c.is_section("set"))
        c.fail("set", "a map of case keys, e.g. {law: {a_kbroken: 45000 1/m}}");
      r.set_yaml = c.section("set").dump();
      r.set_line = c.line("set");
    }
    c.reject_unknown_keys();
    out.push_back(std::move(r));
  }
  if (out.empty()) root.fail("readings", "give at least one reading, or leave the key out");
  return out;
}

void expand_readings(Suite& suite) {
  if (suite.readings.empty()) return;
  std::vector<SuiteCase> cases;
  std::vector<ComparisonSpec> comparisons;
  for (const Reading& r : suite.readings) {
    for (const SuiteCase& sc : suite.cases) {
      SuiteCase m = case_with_reading(suite, sc, r);
      m.reading = r.name;
      cases.push_back(std::move(m));
    }
    for (const ComparisonSpec& spec : suite.comparisons) {
      ComparisonSpec m = spec;
      m.id += "@" + r.name;
      m.reading = r.name;
      for (std::string& c : m.cases) c += "." + r.name;
      comparisons.push_back(std::move(m));
    }
  }
  suite.cases = std::move(cases);
  suite.comparisons = std::move(comparisons);
}

void write_readings_table(const std::filesystem::path& file,
                          const std::vector<results::Check>& checks,
                          const std::vector<Reading>& readings) {
  if (readings.empty()) return;
  const results::ReadingsTable table = results::readings_table(checks);
  std::string text = "check,category,paragraph,expected";
  for (const Reading& r : readings) text += "," + r.name + "," + r.name + "_verdict";
  text += "\n";
  for (const std::string& base : table.checks) {
    const results::Check* any = table.cell.at(base).begin()->second;
    text += fmt::format("{},{},{},{}", results::csv_cell(base), any->category,
                        results::csv_cell(any->paragraph), results::csv_cell(any->expectation()));
    for (const Reading& r : readings) {
      const results::Check* c = table.at(base, r.name);
      if (!c) {
        text += ",,";
        continue;
      }
      text += fmt::format(
          ",{},{}", std::isfinite(c->measured) ? fmt::format("{:.6g}", c->measured) : std::string(),
          c->pass() ? "pass" : "fail");
    }
    text += "\n";
  }
  common::write_file_atomically(file, text);
}

}  // namespace grainwave::verification
