#pragma once
// Results are written atomically (dem/atomic_file.hpp): one implementation for the engine's VTU
// files and the verification module's tables, records and reports.
#include "dem/atomic_file.hpp"

namespace grainwave::verification {

using dem::write_file_atomically;

}  // namespace grainwave::verification
