// grainwave._core: the C++ libraries bound for Python. The package grainwave (python/grainwave/)
// wraps it with keyword defaults, tables and DataFrames; users import that, not this.
#include "python/src/bindings.hpp"
#include "verification/build_info.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "grainwave's C++ libraries (use the grainwave package, which wraps them)";
  m.attr("__version__") = GRAINWAVE_VERSION;
  m.def("git_commit", &grainwave::verification::git_commit,
        "The commit the module was built from, as `grainwave --version` prints it.");
  grainwave::python::bind_errors(m);
  grainwave::python::bind_units(m);
  grainwave::python::bind_pickers(m);
  grainwave::python::bind_effective_medium(m);
  grainwave::python::bind_fjaer(m);
  grainwave::python::bind_cases(m);
  grainwave::python::bind_results(m);
}
