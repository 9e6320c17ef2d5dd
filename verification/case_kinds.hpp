#pragma once
// The kinds of case a suite can run. Each is defined in its own file; this list is the one
// place that names them all.
#include <vector>

#include "verification/suite.hpp"

namespace grainwave::verification {

// contact-loops: one Li–Fjær contact through load/unload/reload loops and failure, DEM law vs
// exact reference (verification/contact_law_check.hpp).
CaseKind contact_loops_case_kind();

inline std::vector<CaseKind> all_case_kinds() {
  return {contact_loops_case_kind()};
}

}  // namespace grainwave::verification
