#pragma once
// The measurements of the `stress-path` case kind (verification/stress_path_case.cpp) from a
// finished run's stages.csv and summary.json: the quantities its suite checks name.
#include <nlohmann/json.hpp>

#include "verification/results.hpp"
#include "verification/suite.hpp"

namespace grainwave::verification {

// Quantities as documented at the top of stress_path_case.cpp; NaN where the path or the probes
// do not give them. `summary` is run_case()'s (segments, cracks_by_mode, specimen.bonds, probes,
// path_seconds).
// A probed stage's dynamic values are kept when its ν_dynamic (eq 20) is in [0, 0.5) (or not
// measured): outside it the picks give Vs > Vp/√2, no elastic wave.
bool admissible_dynamic(double nu_dynamic);

Measurements stress_path_measurements(const StageTable& stages, const nlohmann::json& summary);

}  // namespace grainwave::verification
