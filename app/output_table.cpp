#include "app/output_table.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace grainwave::cli {
namespace {

bool has_value(const OutputTable::Cell& c) {
  if (const double* v = std::get_if<double>(&c)) return std::isfinite(*v);
  if (const std::string* t = std::get_if<std::string>(&c)) return !t->empty();
  return true;
}

std::string cell_text(const OutputTable::Cell& c, const char* none) {
  if (!has_value(c)) return none;
  if (const double* v = std::get_if<double>(&c)) return fmt::format("{:.6g}", *v);
  if (const long long* n = std::get_if<long long>(&c)) return std::to_string(*n);
  if (const bool* b = std::get_if<bool>(&c)) return *b ? "true" : "false";
  return std::get<std::string>(c);
}

// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char ch : text) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

}  // namespace

void add_format_flags(CLI::App& sub, OutputFormat& format) {
  CLI::Option* json = sub.add_flag_callback(
      "--json", [&format] { format = OutputFormat::json; },
      "print JSON: schema_version, the inputs and one object per row");
  CLI::Option* csv = sub.add_flag_callback(
      "--csv", [&format] { format = OutputFormat::csv; },
      "print CSV with the same columns as the text and the JSON (for pandas.read_csv)");
  json->excludes(csv);
}

OutputTable::OutputTable(std::vector<std::string> columns) : columns_(std::move(columns)) {}

void OutputTable::add_row(std::vector<Cell> row) {
  if (row.size() != columns_.size())
    throw std::logic_error("OutputTable: a row of " + std::to_string(row.size()) + " cells for " +
                           std::to_string(columns_.size()) + " columns");
  rows_.push_back(std::move(row));
}

OutputTable OutputTable::select(const std::vector<std::string>& names) const {
  std::vector<std::size_t> index;
  for (const std::string& name : names) {
    const auto at = std::find(columns_.begin(), columns_.end(), name);
    if (at == columns_.end()) throw std::out_of_range("OutputTable: no column '" + name + "'");
    index.push_back(static_cast<std::size_t>(at - columns_.begin()));
  }
  OutputTable out(names);
  for (const auto& row : rows_) {
    std::vector<Cell> cells;
    for (std::size_t i : index) cells.push_back(row[i]);
    out.rows_.push_back(std::move(cells));
  }
  return out;
}

std::string OutputTable::text() const {
  std::vector<std::size_t> width(columns_.size());
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    width[c] = columns_[c].size();
    for (const auto& row : rows_) width[c] = std::max(width[c], cell_text(row[c], "-").size());
  }
  auto line = [&](auto&& text_of) {
    std::string out;
    for (std::size_t c = 0; c < columns_.size(); ++c)
      out += fmt::format("{}{:>{}}", c ? " " : "", text_of(c), width[c]);
    return out + "\n";
  };
  std::string out = line([&](std::size_t c) { return columns_[c]; });
  for (const auto& row : rows_) out += line([&](std::size_t c) { return cell_text(row[c], "-"); });
  return out;
}

std::string OutputTable::csv() const {
  std::string out;
  for (std::size_t c = 0; c < columns_.size(); ++c) out += (c ? "," : "") + csv_field(columns_[c]);
  out += "\n";
  for (const auto& row : rows_) {
    for (std::size_t c = 0; c < columns_.size(); ++c)
      out += (c ? "," : "") + csv_field(cell_text(row[c], ""));
    out += "\n";
  }
  return out;
}

nlohmann::json OutputTable::rows_json() const {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : rows_) {
    nlohmann::json o = nlohmann::json::object();
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      const Cell& cell = row[c];
      if (!has_value(cell))
        o[columns_[c]] = nullptr;
      else if (const double* v = std::get_if<double>(&cell))
        o[columns_[c]] = *v;
      else if (const long long* n = std::get_if<long long>(&cell))
        o[columns_[c]] = *n;
      else if (const bool* b = std::get_if<bool>(&cell))
        o[columns_[c]] = *b;
      else
        o[columns_[c]] = std::get<std::string>(cell);
    }
    rows.push_back(std::move(o));
  }
  return rows;
}

nlohmann::json json_document(const std::string& command, nlohmann::json inputs) {
  return {{"schema_version", kJsonSchemaVersion}, {"command", command}, {"inputs", inputs}};
}

}  // namespace grainwave::cli
