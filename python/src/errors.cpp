// The C++ errors a user can cause, as Python exceptions with the same message: bad input
// (a case file's key, a unit, a sphere or trace file) is a ValueError subclass, a run that fails
// or a folder another run holds a RuntimeError subclass. std::invalid_argument and
// std::domain_error (the analytic models' refusals) are ValueError by pybind11's own rule.
#include "dem/engine/simulation.hpp"
#include "python/src/bindings.hpp"
#include "signal/trace_csv.hpp"
#include "verification/config.hpp"
#include "verification/folder_lock.hpp"
#include "verification/sphere_file.hpp"

namespace grainwave::python {

void bind_errors(py::module_& m) {
  py::register_exception<verification::ConfigError>(m, "ConfigError", PyExc_ValueError);
  py::register_exception<verification::UnitError>(m, "UnitError", PyExc_ValueError);
  py::register_exception<verification::SphereFileError>(m, "SphereFileError", PyExc_ValueError);
  py::register_exception<signal::TraceFileError>(m, "TraceFileError", PyExc_ValueError);
  py::register_exception<dem::SimulationFailure>(m, "SimulationFailure", PyExc_RuntimeError);
  py::register_exception<verification::FolderInUse>(m, "FolderInUse", PyExc_RuntimeError);
}

}  // namespace grainwave::python
