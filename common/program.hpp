#pragma once
// Running an external program (gnuplot, a peer DEM code) without a shell: the argument vector goes
// to posix_spawn as it is, so quotes, spaces, `$`, newlines or non-ASCII in a path are data, never
// commands (a results folder received from someone else names folders we do not choose).
#include <filesystem>
#include <string>
#include <vector>

namespace grainwave::common {

// The program's standard output and error (interleaved) and its exit status: the exit code, or
// −1 if it could not be started or was killed by a signal.
struct ProgramOutput {
  int status = -1;
  std::string text;
};

// Runs argv[0] (an absolute path, not looked up on PATH) with the arguments argv[1..] in
// working_dir (empty: the current one), waits for it and collects its output. stdin is
// /dev/null.
ProgramOutput run_program(const std::vector<std::string>& argv,
                          const std::filesystem::path& working_dir = {});

}  // namespace grainwave::common
