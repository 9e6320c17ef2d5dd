#pragma once
// The whole content of a text file, for tests that check what a writer produced.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace grainwave::testing {

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace grainwave::testing
