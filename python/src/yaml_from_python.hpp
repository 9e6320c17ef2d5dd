#pragma once
// A case given as a Python dict, as the YAML text `grainwave run` would read: the same reader
// (verification/case_file.hpp) then judges it, so a dict and a file fail alike, naming the key.
#include <string>

#include "python/src/bindings.hpp"

namespace grainwave::python {

// Block-style YAML of a dict of dicts, lists and scalars (str, bool, int, float, None). Floats
// keep every digit (repr); TypeError naming the key for any other value.
std::string yaml_from_python(const py::handle& value);

}  // namespace grainwave::python
