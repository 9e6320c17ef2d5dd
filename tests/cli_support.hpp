#pragma once
// Runs a shell command, or the `grainwave` executable (GRAINWAVE_EXE, a compile definition of
// the CLI tests) with arguments, and returns its exit code and output.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace grainwave::testing {

struct CliResult {
  int exit_code;
  std::string output;
};

// Runs `command` through the shell; stderr is merged into `output` unless merge_stderr is false
// (then discarded).
inline CliResult run_shell(const std::string& command, bool merge_stderr = true) {
  const std::string full = command + (merge_stderr ? " 2>&1" : " 2>/dev/null");
  FILE* pipe = popen(full.c_str(), "r");
  if (!pipe) return {-1, ""};
  std::string out;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), static_cast<int>(buffer.size()), pipe)) out += buffer.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

#ifdef GRAINWAVE_EXE
// `prefix` goes before the executable (e.g. "taskset -c 0").
inline CliResult run_grainwave(const std::string& args, bool merge_stderr = true,
                               const std::string& prefix = "") {
  return run_shell(prefix + (prefix.empty() ? "" : " ") + "'" + GRAINWAVE_EXE + "' " + args,
                   merge_stderr);
}
#endif

}  // namespace grainwave::testing
