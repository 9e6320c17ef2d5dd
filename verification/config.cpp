#include "verification/config.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace grainwave::verification {
namespace {

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string join(const std::vector<std::string>& items) {
  std::string s;
  for (std::size_t i = 0; i < items.size(); ++i) s += (i ? ", " : "") + items[i];
  return s;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  auto lower = [](char c) {
    return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  };
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min(
          {row[j] + 1, row[j - 1] + 1, diagonal + (lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string closest_of(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = (word.size() <= 5 ? 1 : 2) + 1;  // at_strain/at_stress are 3 apart
  for (const std::string& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_distance && c != word) best = c, best_distance = d;
  }
  return best;
}

ConfigError::ConfigError(const std::string& file, int line, const std::string& key,
                         const std::string& what)
    : std::runtime_error(file + ":" + std::to_string(line) + ": " +
                         (key.empty() ? "" : "key '" + key + "': ") + what),
      file_(file),
      line_(line),
      key_(key),
      reason_(what) {}

bool Bounds::contains(double v) const {
  const bool above = lo_open ? v > lo : v >= lo;
  const bool below = hi_open ? v < hi : v <= hi;
  return above && below;
}

std::string Bounds::describe_if_bounded(Dimension d) const {
  return std::isfinite(lo) || std::isfinite(hi) ? describe_in(d) : "";
}

std::string Bounds::describe() const {
  return describe_in(Dimension::dimensionless);
}

std::string Bounds::describe_in(Dimension d) const {
  const auto number = [d](double v) {
    return d == Dimension::dimensionless ? format_number(v) : format_quantity(v, d);
  };
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi) {
    return std::string("in ") + (lo_open ? "(" : "[") + number(lo) + ", " + number(hi) +
           (hi_open ? ")" : "]");
  }
  if (has_lo) return (lo_open ? "> " : ">= ") + number(lo);
  if (has_hi) return (hi_open ? "< " : "<= ") + number(hi);
  return "any number";
}

void KeyRecorder::note(KeyUse use) {
  if (seen_.insert(use.path).second) uses_.push_back(std::move(use));
}

namespace {

// "path.segments.0.x" -> "path.segments[].x": one entry for all items of a list.
std::string generic_path(const std::string& path) {
  std::string out;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t dot = std::min(path.find('.', start), path.size());
    const std::string part = path.substr(start, dot - start);
    const bool index = !part.empty() && part.find_first_not_of("0123456789") == std::string::npos;
    out += index ? "[]" : (out.empty() ? "" : ".") + part;
    start = dot + 1;
  }
  return out;
}

std::string quantity_kind(Dimension d) {
  if (d == Dimension::dimensionless) return "number";
  return std::string(dimension_name(d)) + " (" + unit_symbols(d) + ")";
}

std::string with_unit(double v, Dimension d) {
  if (std::isnan(v)) return "";  // optional, not set by default
  return std::isfinite(v) ? format_quantity(v, d) : format_number(v);
}

}  // namespace

void ConfigSection::document(std::string_view key, std::string value, std::string bounds,
                             std::string fallback) const {
  if (!recorder_) return;
  const std::string where = generic_path(path(key));
  const bool required = fallback.empty() && !recorder_->probed(where);
  recorder_->note({where, std::move(value), std::move(bounds), std::move(fallback), required});
}

ConfigSection ConfigSection::child(YAML::Node node, std::string prefix) const {
  ConfigSection c(std::move(node), file_, std::move(prefix));
  c.recorder_ = recorder_;
  return c;
}

ConfigSection::ConfigSection(YAML::Node node, std::shared_ptr<const std::string> file,
                             std::string prefix)
    : node_(std::move(node)),
      file_(std::move(file)),
      prefix_(std::move(prefix)),
      asked_(std::make_shared<std::set<std::string>>()) {}

namespace {

// A key given twice in one map: yaml-cpp keeps both and a lookup finds the first, so the second
// would be silently ignored. Refused with both lines, at any depth (lists included).
void reject_duplicate_keys(const YAML::Node& node, const std::string& file,
                           const std::string& prefix, int depth) {
  if (depth > 64) throw ConfigError(file, node.Mark().line + 1, prefix, "nested too deeply");
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      reject_duplicate_keys(node[i], file, prefix + (prefix.empty() ? "" : ".") + std::to_string(i),
                            depth + 1);
    return;
  }
  if (!node.IsMap()) return;
  std::map<std::string, int> first_line;
  for (const auto& entry : node) {
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "";
    const int line = entry.first.Mark().line + 1;
    const std::string path = prefix.empty() ? key : prefix + "." + key;
    const auto [it, fresh] = first_line.emplace(key, line);
    if (!fresh)
      throw ConfigError(file, line, path,
                        "given twice (lines " + std::to_string(it->second) + " and " +
                            std::to_string(line) + "); keep one");
    reject_duplicate_keys(entry.second, file, path, depth + 1);
  }
}

}  // namespace

ConfigSection ConfigSection::load_string(const std::string& text, const std::string& name) {
  auto file = std::make_shared<const std::string>(name);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(name, e.mark.line + 1, "", "YAML syntax error: " + e.msg);
  }
  if (!root.IsMap()) {
    throw ConfigError(name, 1, "", "expected a map of `key: value` entries at the top level");
  }
  reject_duplicate_keys(root, name, "", 0);
  return ConfigSection(root, file, "");
}

ConfigSection ConfigSection::load_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw ConfigError(path, 0, "", "not a regular file (a folder or a device): give a YAML file");
  std::ifstream in(path);
  if (!in) throw ConfigError(path, 0, "", "cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return load_string(buffer.str(), path);
}

bool ConfigSection::has(std::string_view key) const {
  asked_->insert(std::string(key));
  if (recorder_) recorder_->probe(generic_path(path(key)));
  return static_cast<bool>(node_[std::string(key)]);
}

bool ConfigSection::is_section(std::string_view key) const {
  return has(key) && node_[std::string(key)].IsMap();
}

int ConfigSection::line() const {
  const YAML::Mark m = node_.Mark();
  return m.is_null() ? 0 : m.line + 1;
}

int ConfigSection::line(std::string_view key) const {
  const YAML::Node n = node_[std::string(key)];
  if (!n) return line();
  // An empty value is marked where the next token starts, often a later line: the key's own
  // mark then.
  if (n.IsNull() && node_.IsMap())
    for (auto it = node_.begin(); it != node_.end(); ++it)
      if (it->first.IsScalar() && it->first.Scalar() == key && !it->first.Mark().is_null())
        return it->first.Mark().line + 1;
  const YAML::Mark m = n.Mark();
  return m.is_null() ? line() : m.line + 1;
}

std::string ConfigSection::path(std::string_view key) const {
  return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
}

void ConfigSection::fail(std::string_view key, const std::string& what) const {
  throw ConfigError(*file_, line(key), key.empty() ? prefix_ : path(key), what);
}

void ConfigSection::fail_missing(std::string_view key, const std::string& what) const {
  for (const auto& kv : node_) {
    const std::string k = kv.first.Scalar();
    if (asked_->count(k) || closest_of(k, {std::string(key)}).empty()) continue;
    throw ConfigError(*file_, kv.first.Mark().line + 1, path(k),
                      "unknown key; did you mean '" + std::string(key) + "'? (" + path(key) +
                          " is " + what + ")");
  }
  fail(key, what);
}

YAML::Node ConfigSection::scalar(std::string_view key) const {
  asked_->insert(std::string(key));
  const YAML::Node n = node_[std::string(key)];
  if (!n) fail_missing(key, "missing (required)");
  if (n.IsNull()) fail(key, "has no value");
  if (!n.IsScalar()) fail(key, "expected a single value, not a list or map");
  return n;
}

double ConfigSection::quantity(std::string_view key, Dimension d, Bounds bounds) const {
  document(key, quantity_kind(d), bounds.describe_if_bounded(d), "");
  return quantity_value(key, d, bounds);
}

double ConfigSection::quantity_value(std::string_view key, Dimension d, Bounds bounds) const {
  const std::string text = scalar(key).Scalar();
  double v = 0.0;
  try {
    v = parse_quantity(text, d);
  } catch (const UnitError& e) {
    fail(key, e.what());
  }
  if (!bounds.contains(v)) {
    fail(key, "value '" + text + "' must be " + bounds.describe_in(d));
  }
  return v;
}

double ConfigSection::quantity(std::string_view key, Dimension d, double fallback,
                               Bounds bounds) const {
  document(key, quantity_kind(d), bounds.describe_if_bounded(d), with_unit(fallback, d));
  if (!has(key)) return fallback;
  return quantity_value(key, d, bounds);
}

std::vector<double> ConfigSection::quantity_list(std::string_view key, Dimension d,
                                                 Bounds bounds) const {
  document(key, "list of " + quantity_kind(d), bounds.describe_if_bounded(d), "");
  asked_->insert(std::string(key));
  const YAML::Node n = node_[std::string(key)];
  if (!n) fail_missing(key, "missing (required)");
  if (!n.IsSequence()) fail(key, "expected a list such as [2 MPa, 5 MPa]");
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string text = n[i].Scalar();
    const std::string where = std::string(key) + "[" + std::to_string(i) + "]";
    double v = 0.0;
    try {
      v = parse_quantity(text, d);
    } catch (const UnitError& e) {
      throw ConfigError(*file_, n[i].Mark().line + 1, path(where), e.what());
    }
    if (!bounds.contains(v)) {
      throw ConfigError(*file_, n[i].Mark().line + 1, path(where),
                        "value '" + text + "' must be " + bounds.describe_in(d));
    }
    out.push_back(v);
  }
  return out;
}

namespace {

std::string integer_bounds(long lo, long hi) {
  return "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
}

}  // namespace

long ConfigSection::integer(std::string_view key, long lo, long hi) const {
  document(key, "whole number", integer_bounds(lo, hi), "");
  return integer_value(key, lo, hi);
}

long ConfigSection::integer_value(std::string_view key, long lo, long hi) const {
  const std::string text = scalar(key).Scalar();
  long v = 0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size()) {
    fail(key, "'" + text + "' is not a whole number");
  }
  if (v < lo || v > hi) {
    fail(key,
         "value " + text + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return v;
}

long ConfigSection::integer(std::string_view key, long fallback, long lo, long hi) const {
  document(key, "whole number", integer_bounds(lo, hi), std::to_string(fallback));
  if (!has(key)) return fallback;
  return integer_value(key, lo, hi);
}

bool ConfigSection::flag(std::string_view key, bool fallback) const {
  document(key, "flag (true, false)", "", fallback ? "true" : "false");
  if (!has(key)) return fallback;
  const std::string text = scalar(key).Scalar();
  if (text == "true" || text == "yes" || text == "on") return true;
  if (text == "false" || text == "no" || text == "off") return false;
  fail(key, "'" + text + "' is not a flag; allowed: true, false");
}

std::string ConfigSection::text(std::string_view key) const {
  document(key, "text", "", "");
  return scalar(key).Scalar();
}

std::string ConfigSection::text(std::string_view key, std::string fallback) const {
  document(key, "text", "", fallback.empty() ? "\"\"" : fallback);
  if (!has(key)) return fallback;
  return scalar(key).Scalar();
}

std::string ConfigSection::choice(std::string_view key,
                                  const std::vector<std::string>& allowed) const {
  document(key, "one of " + join(allowed), "", "");
  return choice_value(key, allowed);
}

std::string ConfigSection::choice_value(std::string_view key,
                                        const std::vector<std::string>& allowed) const {
  const std::string v = scalar(key).Scalar();
  for (const std::string& a : allowed) {
    if (a == v) return v;
  }
  const std::string guess = closest_of(v, allowed);
  fail(key, "unknown value '" + v + "'; " +
                (guess.empty() ? "" : "did you mean '" + guess + "'? ") +
                "allowed: " + join(allowed));
}

std::string ConfigSection::choice(std::string_view key, const std::vector<std::string>& allowed,
                                  std::string fallback) const {
  document(key, "one of " + join(allowed), "", fallback);
  if (!has(key)) return fallback;
  return choice_value(key, allowed);
}

ConfigSection ConfigSection::section(std::string_view key) const {
  document(key, "section", "", "");
  asked_->insert(std::string(key));
  const YAML::Node n = node_[std::string(key)];
  if (!n) fail_missing(key, "missing (required section)");
  if (!n.IsMap()) fail(key, "expected a section of `key: value` entries");
  return child(n, path(key));
}

std::optional<ConfigSection> ConfigSection::optional_section(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return section(key);
}

std::vector<ConfigSection> ConfigSection::sections(std::string_view key) const {
  document(key, "list of sections", "", "");
  asked_->insert(std::string(key));
  const YAML::Node n = node_[std::string(key)];
  if (!n) fail_missing(key, "missing (required list)");
  if (!n.IsSequence()) fail(key, "expected a list of sections (`- key: value`)");
  std::vector<ConfigSection> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsMap()) {
      throw ConfigError(*file_, n[i].Mark().line + 1, path(key) + "." + std::to_string(i),
                        "expected a section of `key: value` entries");
    }
    out.push_back(child(n[i], path(key) + "." + std::to_string(i)));
  }
  return out;
}

std::string ConfigSection::dump() const {
  return YAML::Dump(node_);
}

std::vector<std::string> ConfigSection::keys() const {
  std::vector<std::string> out;
  for (const auto& kv : node_) out.push_back(kv.first.Scalar());
  return out;
}

void ConfigSection::reject_unknown_keys() const {
  for (const auto& kv : node_) {
    const std::string k = kv.first.Scalar();
    if (!asked_->count(k)) {
      std::vector<std::string> allowed(asked_->begin(), asked_->end());
      const std::string guess = closest_of(k, allowed);
      throw ConfigError(*file_, kv.first.Mark().line + 1, path(k),
                        "unknown key; " + (guess.empty() ? "" : "did you mean '" + guess + "'? ") +
                            "allowed here: " + join(allowed));
    }
  }
}

}  // namespace grainwave::verification
