#pragma once
// Files for tests: the whole content of a text file (what a writer produced), and an emptied
// folder of the system's temporary folder to write into.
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

// TMP/name, emptied (and created).
inline std::filesystem::path empty_temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace grainwave::testing
