#include "reports/dependencies.hpp"

#include <array>
#include <cstdio>
#include <string>

namespace grainwave::reports {

std::string gnuplot_path() {
  return GRAINWAVE_GNUPLOT;
}

CommandOutput run_command(const std::string& command) {
  CommandOutput out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return out;
  std::array<char, 256> buffer{};
  while (fgets(buffer.data(), static_cast<int>(buffer.size()), pipe)) out.text += buffer.data();
  out.status = pclose(pipe);
  return out;
}

std::string dependency_versions() {
  std::string out = run_command("'" + gnuplot_path() + "' --version 2>/dev/null").text;
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  if (out.rfind("gnuplot ", 0) != 0) return "gnuplot not runnable at " + gnuplot_path();
  return out;
}

}  // namespace grainwave::reports
