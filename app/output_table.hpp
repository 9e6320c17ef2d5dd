#pragma once
// One table of results, three renderings with the same column names and SI values, so a column
// read from the text, the CSV or the JSON of a command is the same quantity:
//   text  aligned columns for reading (pandas: sep=r"\s+", comment="#"), "-" for no value;
//   csv   comma-separated (pandas: read_csv), empty for no value;
//   json  {"schema_version", "command", "inputs", "rows": [{column: value}], ...}, null for none.
// Column names carry their SI unit as a suffix (sigma_z_Pa, Vp_m_s); fractions have none.
#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>
#include <string>
#include <variant>
#include <vector>

namespace grainwave::cli {

// The version of every JSON document a command prints; raised when a field changes meaning.
inline constexpr int kJsonSchemaVersion = 2;

enum class OutputFormat { text, csv, json };

// Adds --json and --csv to `sub` (one at most) and returns where the choice lands.
void add_format_flags(CLI::App& sub, OutputFormat& format);

class OutputTable {
 public:
  // NaN or "" is "no value"; a bool is true/false in text and CSV, a JSON boolean in JSON.
  using Cell = std::variant<double, long long, bool, std::string>;
  explicit OutputTable(std::vector<std::string> columns);
  void add_row(std::vector<Cell> row);  // one cell per column
  const std::vector<std::string>& columns() const { return columns_; }
  // The same rows with only `names`, in that order (std::out_of_range for an unknown name).
  OutputTable select(const std::vector<std::string>& names) const;

  std::string text() const;
  std::string csv() const;
  nlohmann::json rows_json() const;

 private:
  std::vector<std::string> columns_;
  std::vector<std::vector<Cell>> rows_;
};

// The JSON document's head: schema_version, the command and its inputs (name -> SI value).
nlohmann::json json_document(const std::string& command, nlohmann::json inputs);

}  // namespace grainwave::cli
