#pragma once
// Reading case files and suites (YAML) so that every mistake is reported before anything runs,
// naming the file, the line, the key, the value given and what is allowed.
//
// A parse function asks a ConfigSection for every key it understands (each with its dimension,
// bounds or allowed values, and a default where one exists), then calls reject_unknown_keys():
// whatever the file holds beyond what was asked is an error listing the keys that are allowed.
#include <yaml-cpp/yaml.h>

#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "verification/units.hpp"

namespace grainwave::verification {

// what() reads "FILE:LINE: key 'a.b': problem".
class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& file, int line, const std::string& key, const std::string& what);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }
  const std::string& reason() const { return reason_; }  // what() without file, line and key

 private:
  std::string file_;
  int line_;
  std::string key_;
  std::string reason_;
};

// The candidate `word` is most likely a typo of: the nearest by edit distance (ignoring case),
// at most 1 edit away for words of up to 5 letters and 2 for longer ones; "" when none is.
std::string closest_of(std::string_view word, const std::vector<std::string>& candidates);

// Closed or open numeric bounds, for messages like "must be > 0" or "must be in [0, 1)".
struct Bounds {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  static Bounds positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Bounds non_negative() { return {0.0, std::numeric_limits<double>::infinity()}; }
  static Bounds open_unit() { return {0.0, 1.0, true, true}; }
  bool contains(double v) const;
  std::string describe() const;  // "> 0", "in (0, 1)", ...
  // describe_in(d), or "" for any number.
  std::string describe_if_bounded(Dimension d = Dimension::dimensionless) const;
  std::string describe_in(Dimension d) const;  // with units: "in [1 um, 10 cm]"
};

// What a parse function asked a ConfigSection for, key by key: the case-file key reference is
// generated from these (verification/key_reference.hpp), so it says what the reader does.
struct KeyUse {
  std::string path;      // dotted, list items as "[]": "path.segments[].x.stress"
  std::string value;     // "pressure (Pa, kPa, MPa, GPa; ...)", "whole number", "one of a, b", ...
  std::string bounds;    // "in (0, 1e+09]" ("" where any value of the kind goes)
  std::string fallback;  // the default, in SI, with its unit ("" if none)
  bool required = false;
};

// Collects the KeyUses of one reading, the first ask of each key only.
class KeyRecorder {
 public:
  void note(KeyUse use);
  void probe(const std::string& path) { probed_.insert(path); }
  bool probed(const std::string& path) const { return probed_.count(path) != 0; }
  const std::vector<KeyUse>& uses() const { return uses_; }

 private:
  std::vector<KeyUse> uses_;
  std::set<std::string> seen_, probed_;
};

class ConfigSection {
 public:
  static ConfigSection load_file(const std::string& path);
  static ConfigSection load_string(const std::string& text, const std::string& name);

  bool has(std::string_view key) const;
  // The key is present and holds a section (a map), not a scalar or a list.
  bool is_section(std::string_view key) const;
  // Quantities with units ("10 MPa"); a bare dimensional number other than 0 is refused.
  double quantity(std::string_view key, Dimension dimension, Bounds bounds = {}) const;
  double quantity(std::string_view key, Dimension dimension, double fallback,
                  Bounds bounds = {}) const;
  std::vector<double> quantity_list(std::string_view key, Dimension dimension,
                                    Bounds bounds = {}) const;
  long integer(std::string_view key, long fallback, long lo, long hi) const;
  long integer(std::string_view key, long lo, long hi) const;
  bool flag(std::string_view key, bool fallback) const;
  std::string text(std::string_view key) const;
  std::string text(std::string_view key, std::string fallback) const;
  std::string choice(std::string_view key, const std::vector<std::string>& allowed) const;
  std::string choice(std::string_view key, const std::vector<std::string>& allowed,
                     std::string fallback) const;
  ConfigSection section(std::string_view key) const;
  std::optional<ConfigSection> optional_section(std::string_view key) const;
  std::vector<ConfigSection> sections(std::string_view key) const;  // a list of maps

  // Throws for the first key of this section that no call above asked for.
  void reject_unknown_keys() const;

  // From now on every ask of this section and of the sections it hands out is noted there.
  void record_keys_to(std::shared_ptr<KeyRecorder> recorder) { recorder_ = std::move(recorder); }
  // Notes what the key takes with the recorder, if any (required: no default and no has()
  // before it). Every reader calls it; parse functions call it themselves for keys they read as
  // text and interpret (rates, axis lists), before the text is read: the first note of a key wins.
  void document(std::string_view key, std::string value, std::string bounds = "",
                std::string fallback = "") const;

  // The section re-emitted as YAML (canonical form), e.g. to hash what a case was run with.
  std::string dump() const;
  // The keys present in the file, in file order (for sections keyed by user names).
  std::vector<std::string> keys() const;
  const std::string& file() const { return *file_; }
  int line() const;                              // 1-based line of this section
  int line(std::string_view key) const;          // 1-based line of a key (or of the section)
  std::string path(std::string_view key) const;  // dotted key path, e.g. "path.stages.0.rate"
  [[noreturn]] void fail(std::string_view key, const std::string& what) const;
  // A required key that is absent: a present key that is a likely typo of it ("stres" for
  // "stress") is reported as unknown, at its own line, with the suggestion.
  [[noreturn]] void fail_missing(std::string_view key, const std::string& what) const;

 private:
  ConfigSection(YAML::Node node, std::shared_ptr<const std::string> file, std::string prefix);
  YAML::Node scalar(std::string_view key) const;  // the key's node, which must be a scalar
  double quantity_value(std::string_view key, Dimension dimension, Bounds bounds) const;
  long integer_value(std::string_view key, long lo, long hi) const;
  std::string choice_value(std::string_view key, const std::vector<std::string>& allowed) const;
  ConfigSection child(YAML::Node node, std::string prefix) const;

  YAML::Node node_;
  std::shared_ptr<const std::string> file_;
  std::string prefix_;
  std::shared_ptr<std::set<std::string>> asked_;
  std::shared_ptr<KeyRecorder> recorder_;
};

}  // namespace grainwave::verification
