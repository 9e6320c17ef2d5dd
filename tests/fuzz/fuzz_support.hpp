#pragma once
// Shared by the fuzz targets (tests/fuzz/README.md): each target defines LLVMFuzzerTestOneInput;
// under the fuzz preset libFuzzer drives it, in every other build regression_main.cpp runs it
// on each stored input. A target catches only the errors its reader documents: anything else
// (another exception, a crash, a sanitizer report) is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace grainwave::fuzz {

inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// The input as a file (readers that take a path): one per process, rewritten for every input.
inline std::filesystem::path as_file(const std::uint8_t* data, std::size_t size,
                                     const std::string& name) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("grainwave-fuzz-" + std::to_string(::getpid()) + "-" + name);
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace grainwave::fuzz
