#include "signal/trace_csv.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace grainwave::signal {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
  return s;
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = line.find(',', begin);
    fields.push_back(trim(line.substr(begin, comma - begin)));
    if (comma == std::string_view::npos) break;
    begin = comma + 1;
  }
  return fields;
}

bool parse_number(std::string_view text, double& value) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc{} && ptr == end;
}

std::string where(const std::string& path, std::size_t line) {
  return path + ":" + std::to_string(line) + ": ";
}

std::string column_list(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i) s += ", ";
    s += std::to_string(i + 1) + " '" + names[i] + "'";
  }
  return s;
}

bool is_key_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-' || c == '@' || c == '.';
}

// "# key: value [unit]" -> the entry; nullopt for any other comment.
std::optional<HeaderEntry> parse_header_entry(std::string_view comment, std::size_t line) {
  comment.remove_prefix(1);  // '#'
  comment = trim(comment);
  const std::size_t colon = comment.find(':');
  if (colon == 0 || colon == std::string_view::npos) return std::nullopt;
  const std::string_view key = trim(comment.substr(0, colon));
  if (key.empty()) return std::nullopt;
  for (char c : key)
    if (!is_key_char(c)) return std::nullopt;
  const std::string_view rest = trim(comment.substr(colon + 1));
  if (rest.empty()) return std::nullopt;
  const std::size_t space = rest.find_first_of(" \t");
  HeaderEntry e;
  e.key = key;
  e.value = rest.substr(0, space);
  e.unit = space == std::string_view::npos ? std::string_view() : trim(rest.substr(space));
  e.line = line;
  return e;
}

}  // namespace

const HeaderEntry* TraceTable::header_entry(std::string_view key) const {
  for (const HeaderEntry& e : header)
    if (e.key == key) return &e;
  return nullptr;
}

std::optional<double> TraceTable::header_number(std::string_view key, std::string_view unit) const {
  const HeaderEntry* e = header_entry(key);
  if (e == nullptr) return std::nullopt;
  double value = 0.0;
  if (!parse_number(e->value, value) || !std::isfinite(value))
    throw TraceFileError(where(path, e->line) + "header '" + e->key + "': '" + e->value +
                         "' is not a finite number");
  if (e->unit != unit)
    throw TraceFileError(where(path, e->line) + "header '" + e->key + "': unit '" + e->unit +
                         "', expected '" + std::string(unit) + "' (SI, as the probe writes it)");
  return value;
}

std::size_t TraceTable::column(std::string_view name_or_position, std::string_view role) const {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name_or_position) return i;
  }
  std::size_t position = 0;
  const char* end = name_or_position.data() + name_or_position.size();
  const auto [ptr, ec] = std::from_chars(name_or_position.data(), end, position);
  if (ec == std::errc{} && ptr == end && position >= 1 && position <= names.size()) {
    return position - 1;
  }
  throw TraceFileError(where(path, header_line) + "no " + std::string(role) + " column '" +
                       std::string(name_or_position) + "' in the header; columns are " +
                       column_list(names) + " (give a name or a position)");
}

TraceTable read_trace_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw TraceFileError(path + ": cannot open the file");
  TraceTable table;
  table.path = path;
  std::string line;
  std::size_t number = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++number;
    const std::string_view text = trim(line);
    if (!text.empty() && text.front() == '#' && !have_header) {
      if (std::optional<HeaderEntry> e = parse_header_entry(text, number)) {
        if (table.header_entry(e->key))
          throw TraceFileError(where(path, number) + "header key '" + e->key +
                               "' appears twice (first on line " +
                               std::to_string(table.header_entry(e->key)->line) + ")");
        table.header.push_back(std::move(*e));
      }
      continue;
    }
    if (text.empty() || text.front() == '#') continue;
    const std::vector<std::string_view> fields = split(text);
    if (!have_header) {
      double ignored = 0.0;
      if (parse_number(fields.front(), ignored)) {
        throw TraceFileError(where(path, number) +
                             "the first row is numbers; a header row of column names is needed "
                             "(e.g. time_s,source,receiver)");
      }
      if (fields.size() < 2) {
        throw TraceFileError(where(path, number) +
                             "the header has one column; a time column and at least one signal "
                             "column are needed");
      }
      for (std::string_view f : fields) {
        if (f.empty())
          throw TraceFileError(where(path, number) + "empty column name in the header");
        for (const std::string& seen : table.names) {
          if (seen == f) {
            throw TraceFileError(where(path, number) + "column name '" + std::string(f) +
                                 "' appears twice in the header");
          }
        }
        table.names.emplace_back(f);
      }
      table.columns.resize(table.names.size());
      table.header_line = number;
      have_header = true;
      continue;
    }
    if (fields.size() != table.names.size()) {
      throw TraceFileError(where(path, number) + std::to_string(fields.size()) +
                           " fields, but the header has " + std::to_string(table.names.size()));
    }
    for (std::size_t c = 0; c < fields.size(); ++c) {
      double value = 0.0;
      if (!parse_number(fields[c], value) || !std::isfinite(value)) {
        throw TraceFileError(where(path, number) + "column '" + table.names[c] + "': '" +
                             std::string(fields[c]) + "' is not a finite number");
      }
      table.columns[c].push_back(value);
    }
    table.lines.push_back(number);
  }
  if (!have_header) throw TraceFileError(path + ": empty file; expected a header row and samples");
  if (table.rows() < kMinSamples) {
    const std::size_t at = table.rows() ? table.lines.back() : number;
    throw TraceFileError(where(path, at) + "only " + std::to_string(table.rows()) +
                         (table.rows() == 1 ? " sample" : " samples") +
                         "; a trace needs at least " + std::to_string(kMinSamples));
  }
  return table;
}

double time_column_scale(const TraceTable& table, std::size_t time_column) {
  const std::string& name = table.names.at(time_column);
  const std::size_t underscore = name.rfind('_');
  if (underscore == std::string::npos) return 1.0;
  const std::string_view suffix = std::string_view(name).substr(underscore + 1);
  static constexpr std::pair<std::string_view, double> kUnits[] = {
      {"s", 1.0}, {"ms", 1e-3}, {"us", 1e-6}, {"\u00b5s", 1e-6}, {"\u03bcs", 1e-6}, {"ns", 1e-9}};
  for (const auto& [symbol, seconds] : kUnits)
    if (suffix == symbol) return seconds;
  throw TraceFileError(where(table.path, table.header_line) + "time column '" + name +
                       "': unknown unit suffix '" + std::string(suffix) +
                       "'; allowed: _s, _ms, _us, _ns (e.g. time_us), or a name without '_' "
                       "for seconds");
}

TimeAxis uniform_time_axis(const TraceTable& table, std::size_t time_column) {
  const double scale = time_column_scale(table, time_column);
  const std::vector<double>& t = table.columns.at(time_column);
  const std::string& name = table.names[time_column];
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (!(t[i] > t[i - 1])) {
      std::ostringstream s;
      s << where(table.path, table.lines[i]) << "time column '" << name << "' is not increasing ("
        << t[i] << " after " << t[i - 1] << " on line " << table.lines[i - 1] << ")";
      throw TraceFileError(s.str());
    }
  }
  // Each step is checked against the first (a jump shows where it happens); dt is the mean.
  const double first = t[1] - t[0];
  for (std::size_t i = 1; i < t.size(); ++i) {
    const double step = t[i] - t[i - 1];
    if (std::abs(step - first) > 0.01 * first) {
      std::ostringstream s;
      s << where(table.path, table.lines[i]) << "time step " << step << " (from line "
        << table.lines[i - 1] << ") differs from the first step " << first
        << " by more than 1 %; traces must be uniformly sampled";
      throw TraceFileError(s.str());
    }
  }
  const double dt = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  return {t.front() * scale, dt * scale, scale};
}

}  // namespace grainwave::signal
