#include "reports/dependencies.hpp"

#include <string>

#include "common/program.hpp"

namespace grainwave::reports {
using common::ProgramOutput;
using common::run_program;

std::string gnuplot_path() {
  return GRAINWAVE_GNUPLOT;
}

std::string dependency_versions() {
  std::string out = common::run_program({gnuplot_path(), "--version"}).text;
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  if (out.rfind("gnuplot ", 0) != 0) return "gnuplot not runnable at " + gnuplot_path();
  return out;
}

}  // namespace grainwave::reports
