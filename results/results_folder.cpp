#include "results/results_folder.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "common/atomic_file.hpp"

namespace grainwave::results {
namespace {

constexpr const char* kind_name(Check::Kind k) {
  switch (k) {
    case Check::Kind::relative:
      return "relative";
    case Check::Kind::absolute:
      return "absolute";
    case Check::Kind::at_least:
      return "at_least";
    case Check::Kind::at_most:
      return "at_most";
  }
  return "relative";
}

Check::Kind kind_from(const std::string& s) {
  if (s == "relative") return Check::Kind::relative;
  if (s == "absolute") return Check::Kind::absolute;
  if (s == "at_least") return Check::Kind::at_least;
  if (s == "at_most") return Check::Kind::at_most;
  throw std::runtime_error("check kind '" + s +
                           "' unknown; allowed: relative, absolute, at_least, at_most");
}

}  // namespace

std::string read_text_file(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::exists(file, ec) && !std::filesystem::is_regular_file(file, ec))
    throw std::runtime_error(file.string() + ": not a regular file (a folder or a device)");
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool Check::pass() const {
  if (!ensemble) return value_passes(measured);
  for (double v : ensemble->values)
    if (!std::isfinite(v)) return false;  // a member that measured nothing fails the ensemble
  if (ensemble->rule == Ensemble::Rule::interval)
    return value_passes(ensemble->low) && value_passes(ensemble->high);
  return value_passes(measured);
}

bool Check::value_passes(double value) const {
  if (!std::isfinite(value)) return false;
  switch (kind) {
    case Kind::relative:
      return std::abs(value - expected) <= tolerance * std::abs(expected);
    case Kind::absolute:
      return std::abs(value - expected) <= tolerance;
    case Kind::at_least:
      return value >= expected - tolerance;
    case Kind::at_most:
      return value <= expected + tolerance;
  }
  return false;
}

std::string Check::expectation() const {
  switch (kind) {
    case Kind::relative:
      return fmt::format("{:.6g} ± {:.3g} %", expected, 100.0 * tolerance);
    case Kind::absolute:
      return fmt::format("{:.6g} ± {:.3g}", expected, tolerance);
    case Kind::at_least:
      return fmt::format("≥ {:.6g}", expected - tolerance);
    case Kind::at_most:
      return fmt::format("≤ {:.6g}", expected + tolerance);
  }
  return "";
}

namespace {

nlohmann::json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

nlohmann::json ensemble_json(const Check& c) {
  if (!c.ensemble) return nullptr;
  const Check::Ensemble& e = *c.ensemble;
  nlohmann::json values = nlohmann::json::array();
  for (double v : e.values) values.push_back(finite_or_null(v));
  return {{"rule", e.rule == Check::Ensemble::Rule::interval ? "interval" : "mean"},
          {"n", e.values.size()},
          {"sd", finite_or_null(e.sd)},
          {"ci95", {finite_or_null(e.low), finite_or_null(e.high)}},
          {"values", values},
          {"members", e.members}};
}

double number_or_nan(const nlohmann::json& j) {
  return j.is_null() ? std::numeric_limits<double>::quiet_NaN() : j.get<double>();
}

std::shared_ptr<const Check::Ensemble> ensemble_from_json(const nlohmann::json& j) {
  if (!j.contains("ensemble") || j.at("ensemble").is_null()) return nullptr;
  const nlohmann::json& e = j.at("ensemble");
  Check::Ensemble out;
  const std::string rule = e.at("rule").get<std::string>();
  if (rule != "mean" && rule != "interval")
    throw std::runtime_error("ensemble rule '" + rule + "' (allowed: mean, interval)");
  out.rule = rule == "interval" ? Check::Ensemble::Rule::interval : Check::Ensemble::Rule::mean;
  for (const auto& v : e.at("values")) out.values.push_back(number_or_nan(v));
  out.members = e.at("members").get<std::vector<std::string>>();
  if (out.members.size() != out.values.size())
    throw std::runtime_error("ensemble: " + std::to_string(out.values.size()) + " values for " +
                             std::to_string(out.members.size()) + " members");
  out.sd = number_or_nan(e.at("sd"));
  if (!e.at("ci95").is_array() || e.at("ci95").size() != 2)
    throw std::runtime_error("ensemble ci95: expected two numbers");
  out.low = number_or_nan(e.at("ci95")[0]);
  out.high = number_or_nan(e.at("ci95")[1]);
  return std::make_shared<const Check::Ensemble>(std::move(out));
}

}  // namespace

std::string Check::ensemble_summary() const {
  if (!ensemble) return "";
  return fmt::format("mean of {}, sd {:.3g}, 95 % [{:.6g}, {:.6g}]", ensemble->values.size(),
                     ensemble->sd, ensemble->low, ensemble->high);
}

nlohmann::json to_json(const Check& c) {
  // NaN is not JSON: a measurement that failed to come out is written as null.
  nlohmann::json measured = std::isfinite(c.measured) ? nlohmann::json(c.measured) : nullptr;
  return {{"id", c.id},
          {"case", c.case_name},
          {"quantity", c.quantity},
          {"measured", measured},
          {"expected", c.expected},
          {"kind", kind_name(c.kind)},
          {"tolerance", c.tolerance},
          {"pass", c.pass()},
          {"expectation", c.expectation()},
          {"detail", c.detail},
          {"gating", c.gating},
          {"category", c.category},
          {"paragraph", c.paragraph},
          {"reading", c.reading},
          {"deviation", c.deviation_reason.empty()
                            ? nlohmann::json(nullptr)
                            : nlohmann::json{{"reason", c.deviation_reason},
                                             {"evidence", c.deviation_evidence}}},
          {"ensemble", ensemble_json(c)}};
}

Check check_from_json(const nlohmann::json& j) {
  try {
    Check c;
    c.id = j.at("id").get<std::string>();
    c.case_name = j.at("case").get<std::string>();
    c.quantity = j.at("quantity").get<std::string>();
    c.measured = j.at("measured").is_null() ? std::numeric_limits<double>::quiet_NaN()
                                            : j.at("measured").get<double>();
    c.expected = j.at("expected").get<double>();
    c.kind = kind_from(j.at("kind").get<std::string>());
    c.tolerance = j.at("tolerance").get<double>();
    c.detail = j.value("detail", "");
    c.gating = j.value("gating", true);
    c.category = j.value("category", "software");
    c.paragraph = j.value("paragraph", "");
    c.reading = j.value("reading", "");
    if (j.contains("deviation") && !j.at("deviation").is_null()) {
      c.deviation_reason = j.at("deviation").at("reason").get<std::string>();
      c.deviation_evidence = j.at("deviation").at("evidence").get<std::string>();
    }
    c.ensemble = ensemble_from_json(j);
    return c;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("malformed check entry: ") + e.what());
  }
}

void write_checks(const std::filesystem::path& file, const std::vector<Check>& checks) {
  nlohmann::json all = nlohmann::json::array();
  for (const Check& c : checks) all.push_back(to_json(c));
  const nlohmann::json doc{{"schema_version", kResultsSchemaVersion}, {"checks", all}};
  common::write_file_atomically(file, doc.dump(2) + "\n");
}

std::string summary_problem(const nlohmann::json& summary) {
  if (!summary.is_object()) return "expected a map at the top level";
  if (summary.contains("path") && !summary["path"].is_string()) return "path: expected a text";
  if (summary.contains("numerics")) {
    const nlohmann::json& n = summary["numerics"];
    if (!n.is_object()) return "numerics: expected a map";
    for (const char* key : {"gauge_elements", "gauge_margin_mm"})
      if (n.contains(key) && !n[key].is_number())
        return std::string("numerics.") + key + ": expected a number, got " + n[key].dump();
  }
  if (!summary.contains("segments")) return {};
  const nlohmann::json& segments = summary["segments"];
  if (!segments.is_array()) return "segments: expected a list";
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const std::string key = "segments[" + std::to_string(i) + "]";
    if (!segments[i].is_object()) return key + ": expected a map";
    if (!segments[i].contains("end_stress_MPa")) continue;
    const nlohmann::json& s = segments[i]["end_stress_MPa"];
    const bool ok = s.is_array() && s.size() == 3 &&
                    std::all_of(s.begin(), s.end(), [](const auto& x) { return x.is_number(); });
    if (!ok) return key + ".end_stress_MPa: expected 3 numbers, got " + s.dump();
  }
  return {};
}

nlohmann::json read_summary(const std::filesystem::path& file) {
  nlohmann::json summary;
  try {
    summary = nlohmann::json::parse(read_text_file(file));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
  if (const std::string problem = summary_problem(summary); !problem.empty())
    throw std::runtime_error(file.string() + ": " + problem);
  return summary;
}

std::vector<Check> read_checks(const std::filesystem::path& file) {
  nlohmann::json all;
  try {
    all = nlohmann::json::parse(read_text_file(file));
  } catch (const nlohmann::json::exception& e) {  // syntax, or a number beyond a double
    throw std::runtime_error(file.string() + ": not valid JSON: " + e.what());
  }
  // Since schema 2 the list is under "checks"; a bare list is a folder written before.
  if (all.is_object() && all.contains("checks")) all = nlohmann::json(all.at("checks"));
  if (!all.is_array())
    throw std::runtime_error(file.string() + ": expected {\"checks\": [...]} or a list of checks");
  std::vector<Check> out;
  for (std::size_t i = 0; i < all.size(); ++i) {
    try {
      out.push_back(check_from_json(all[i]));
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(file.string() + ": entry " + std::to_string(i) + ": " + e.what());
    }
  }
  return out;
}

StageTable::StageTable(std::vector<std::string> columns) : columns_(std::move(columns)) {
  for (const auto& c : columns_) {
    if (c.empty() || c.find_first_of(",\"\n") != std::string::npos) {
      throw std::invalid_argument("stage table: column name '" + c +
                                  "' is empty or has , \" or newline");
    }
  }
}

void StageTable::add_row(const std::vector<double>& values) {
  if (values.size() != columns_.size()) {
    throw std::invalid_argument("stage table: row of " + std::to_string(values.size()) +
                                " values for " + std::to_string(columns_.size()) + " columns");
  }
  rows_.push_back(values);
}

std::vector<double> StageTable::column_or_nan(const std::string& name) const {
  return has_column(name) ? column(name)
                          : std::vector<double>(rows(), std::numeric_limits<double>::quiet_NaN());
}

bool StageTable::has_column(const std::string& name) const {
  for (const auto& c : columns_) {
    if (c == name) return true;
  }
  return false;
}

std::vector<double> StageTable::column(const std::string& name) const {
  for (std::size_t k = 0; k < columns_.size(); ++k) {
    if (columns_[k] != name) continue;
    std::vector<double> out;
    out.reserve(rows_.size());
    for (const auto& r : rows_) out.push_back(r[k]);
    return out;
  }
  throw std::out_of_range("stage table has no column '" + name + "'");
}

std::string StageTable::to_csv() const {
  std::string s;
  for (std::size_t k = 0; k < columns_.size(); ++k) s.append(k ? "," : "").append(columns_[k]);
  s += "\n";
  for (const auto& r : rows_) {
    for (std::size_t k = 0; k < r.size(); ++k) {
      if (k) s += ",";
      if (std::isfinite(r[k])) s += fmt::format("{:.17g}", r[k]);  // blank = not measured
    }
    s += "\n";
  }
  return s;
}

StageTable StageTable::from_csv(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string line;
  // A line without its end: '\n' or "\r\n" (a table saved on Windows reads the same).
  auto next_line = [&] {
    if (!std::getline(in, line)) return false;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  };
  // Leading '#' lines are a header of metadata (the probe's trace files), not the table.
  std::size_t line_no = 1;
  bool have = next_line();
  while (have && !line.empty() && line.front() == '#') {
    have = next_line();
    ++line_no;
  }
  if (!have) throw std::runtime_error(source + ": empty stage table");
  std::vector<std::string> columns;
  {
    std::stringstream header(line);
    std::string name;
    while (std::getline(header, name, ',')) columns.push_back(name);
  }
  for (std::size_t k = 0; k < columns.size(); ++k)
    if (columns[k].empty() || columns[k].find('"') != std::string::npos)
      throw std::runtime_error(source + ":" + std::to_string(line_no) + ": column " +
                               std::to_string(k + 1) + " of the header has " +
                               (columns[k].empty() ? "no name" : "a quote in its name"));
  if (columns.empty())
    throw std::runtime_error(source + ":" + std::to_string(line_no) + ": no columns");
  StageTable t(columns);
  while (next_line()) {
    ++line_no;
    if (line.empty()) continue;
    std::vector<double> row;
    std::size_t start = 0;
    while (start <= line.size()) {
      const std::size_t end = std::min(line.find(',', start), line.size());
      const std::string cell = line.substr(start, end - start);
      double v = std::numeric_limits<double>::quiet_NaN();
      if (!cell.empty()) {
        auto [ptr, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
        if (ec != std::errc() || ptr != cell.data() + cell.size()) {
          throw std::runtime_error(source + ":" + std::to_string(line_no) + ": '" + cell +
                                   "' is not a number");
        }
      }
      row.push_back(v);
      start = end + 1;
    }
    if (row.size() != columns.size()) {
      throw std::runtime_error(source + ":" + std::to_string(line_no) + ": " +
                               std::to_string(row.size()) + " values for " +
                               std::to_string(columns.size()) + " columns");
    }
    t.add_row(row);
  }
  return t;
}

StageTable StageTable::read(const std::filesystem::path& file) {
  return from_csv(read_text_file(file), file.string());
}

void StageTable::write(const std::filesystem::path& file) const {
  common::write_file_atomically(file, to_csv());
}

}  // namespace grainwave::results
