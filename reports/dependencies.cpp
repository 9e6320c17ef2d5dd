#include "reports/dependencies.hpp"

#include <array>
#include <cstdio>
#include <memory>
#include <string>

namespace grainwave::reports {

std::string gnuplot_path() {
  return GRAINWAVE_GNUPLOT;
}

std::string dependency_versions() {
  const std::string command = "'" + gnuplot_path() + "' --version 2>/dev/null";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  std::string out;
  if (pipe) {
    std::array<char, 256> buffer{};
    while (fgets(buffer.data(), static_cast<int>(buffer.size()), pipe.get())) out += buffer.data();
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  if (out.rfind("gnuplot ", 0) != 0) return "gnuplot not runnable at " + gnuplot_path();
  return out;
}

}  // namespace grainwave::reports
