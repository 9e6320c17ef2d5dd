#pragma once
// The figure renderer the reports use (gnuplot, found at configure time, queried at run time).
#include <string>

namespace grainwave::reports {
// Path of the gnuplot executable found when grainwave was configured.
std::string gnuplot_path();
// "gnuplot 5.4 patchlevel 4", or "gnuplot not runnable at PATH" if it cannot be run.
std::string dependency_versions();
}  // namespace grainwave::reports
