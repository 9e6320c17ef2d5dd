// `grainwave params [LAW] [--json]`: every contact law's parameter table (or one's) — name, SI
// unit, default, tag (P stated in the paper, I inferred in docs/theory.md) and meaning — printed
// from the law's single declaration of its parameters (e.g. GRAINWAVE_LI_FJAER_PARAMETERS).
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "app/command.hpp"
#include "app/output_table.hpp"
#include "dem/contact/law_registry.hpp"

namespace grainwave::cli {
namespace {

// One law's table, type-erased to text and JSON values for printing.
struct Row {
  std::string name, unit, value_text, tag, meaning;
  nlohmann::json value;
  std::vector<std::string> choices;
};

struct LawTable {
  std::string law;
  std::string title;
  std::vector<Row> rows;
};

// A real in SI, with an SI prefix for pascals ("41 GPa") so the value reads as in the paper.
std::string quantity_text(double value, const std::string& unit) {
  if (unit == "Pa") {
    for (const auto& [scale, symbol] : {std::pair{1e9, "GPa"}, {1e6, "MPa"}, {1e3, "kPa"}}) {
      if (std::abs(value) >= scale) return fmt::format("{:g} {}", value / scale, symbol);
    }
  }
  return unit == "-" ? fmt::format("{:g}", value) : fmt::format("{:g} {}", value, unit);
}

template <class Params>
std::vector<Row> rows_of(std::span<const dem::ParameterInfo<Params>> table) {
  using Kind = typename dem::ParameterInfo<Params>::Kind;
  const Params defaults{};
  std::vector<Row> rows;
  for (const auto& info : table) {
    Row row{info.name, info.unit, "", info.tag, info.meaning, nullptr, {}};
    switch (info.kind) {
      case Kind::real:
        row.value = defaults.*info.real;
        row.value_text = quantity_text(defaults.*info.real, info.unit);
        break;
      case Kind::flag:
        row.value = defaults.*info.flag;
        row.value_text = defaults.*info.flag ? "true" : "false";
        row.choices = {"false", "true"};
        break;
      case Kind::choice:
        row.choices.assign(info.choices.begin(), info.choices.end());
        row.value = row.choices.at(info.get_choice(defaults));
        row.value_text = row.value.template get<std::string>();
        break;
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

// Every law of the law table (dem/laws/laws.cmake), pair and wall laws once each, by name.
std::vector<LawTable> law_tables() {
  std::vector<LawTable> tables;
  auto add = [&]<class L>() {
    for (const LawTable& t : tables)
      if (t.law == L::kName) return;
    tables.push_back({L::kName, L::kSummary, rows_of<typename L::Params>(L::parameters())});
  };
  dem::for_each_law<dem::PairLaw>(add);
  dem::for_each_law<dem::WallLaw>(add);
  std::sort(tables.begin(), tables.end(),
            [](const LawTable& a, const LawTable& b) { return a.law < b.law; });
  return tables;
}

void print_text(const LawTable& t) {
  std::size_t name_width = 4, unit_width = 4, value_width = 7;
  for (const Row& r : t.rows) {
    name_width = std::max(name_width, r.name.size());
    unit_width = std::max(unit_width, r.unit.size());
    value_width = std::max(value_width, r.value_text.size());
  }
  std::cout << t.law << ": " << t.title << "\n\n";
  std::cout << fmt::format("{:<{}}  {:<{}}  {:<{}}  tag  meaning\n", "name", name_width, "unit",
                           unit_width, "default", value_width);
  for (const Row& r : t.rows) {
    std::string meaning = r.meaning;
    if (!r.choices.empty()) {
      std::string allowed;
      for (const std::string& c : r.choices) allowed += (allowed.empty() ? "" : " | ") + c;
      meaning += " [" + allowed + "]";
    }
    std::cout << fmt::format("{:<{}}  {:<{}}  {:<{}}  {:<3}  {}\n", r.name, name_width, r.unit,
                             unit_width, r.value_text, value_width, r.tag, meaning);
  }
  std::cout << "\nunits: SI (case files need a unit for each dimensional value, e.g. \"5 MPa\"); "
               "tags: P stated in the paper (Table 1), I inferred in docs/theory.md, S a standard "
               "law's parameter\n";
}

nlohmann::ordered_json to_json(const LawTable& t) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const Row& r : t.rows) {
    nlohmann::ordered_json row = {{"name", r.name},
                                  {"unit", r.unit},
                                  {"default", r.value},
                                  {"tag", r.tag},
                                  {"meaning", r.meaning}};
    if (!r.choices.empty()) row["allowed"] = r.choices;
    rows.push_back(std::move(row));
  }
  return {{"law", t.law}, {"title", t.title}, {"parameters", rows}};
}

struct ParamsArguments {
  std::string law;
  bool json = false;
};

int run_params(const ParamsArguments& args) {
  std::vector<LawTable> tables = law_tables();
  if (!args.law.empty()) {
    const auto it = std::find_if(tables.begin(), tables.end(),
                                 [&](const LawTable& t) { return t.law == args.law; });
    if (it == tables.end()) {
      std::string allowed;
      for (const LawTable& t : tables) allowed += (allowed.empty() ? "" : ", ") + t.law;
      throw UsageError("unknown law '" + args.law + "'; laws with a parameter table: " + allowed);
    }
    tables = {*it};
  }
  if (args.json) {
    nlohmann::ordered_json laws = nlohmann::ordered_json::array();
    for (const LawTable& t : tables) laws.push_back(to_json(t));
    const nlohmann::ordered_json out{{"schema_version", kJsonSchemaVersion},
                                     {"command", "params"},
                                     {"inputs", {{"law", args.law}}},
                                     {"laws", laws}};
    std::cout << out.dump(2) << "\n";
  } else {
    for (std::size_t i = 0; i < tables.size(); ++i) {
      if (i > 0) std::cout << "\n";
      print_text(tables[i]);
    }
  }
  return 0;
}

const Registration kParams{
    "params", "a contact law's parameter table (name, unit, default, tag, meaning)",
    [](CLI::App& sub) -> Action {
      auto args = std::make_shared<ParamsArguments>();
      sub.add_option("LAW", args->law, "law name (default: every law with a table)");
      sub.add_flag("--json", args->json, "machine-readable output");
      return [args]() { return run_params(*args); };
    }};

}  // namespace
}  // namespace grainwave::cli
