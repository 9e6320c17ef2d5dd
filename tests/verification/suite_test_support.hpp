#pragma once
// Suite-file tests: the validation message of a suite text, and one-place text edits of it.
#include <string>

#include "verification/config.hpp"
#include "verification/suite.hpp"

namespace grainwave::verification::testing {

// The ConfigError message parse_suite gives for `text` (read as "s.yaml"); empty if it parses.
inline std::string error_of(const std::string& text) {
  try {
    parse_suite(ConfigSection::load_string(text, "s.yaml"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// `s` with the first occurrence of `from` replaced by `to`.
inline std::string replace(std::string s, const std::string& from, const std::string& to) {
  s.replace(s.find(from), from.size(), to);
  return s;
}

}  // namespace grainwave::verification::testing
