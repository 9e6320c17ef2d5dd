#pragma once
// The report's opening: the run's verdict in one line, every failed gating check linked to its
// case's section, and the declared deviations counted (their own section follows).
#include <string>
#include <vector>

#include "reports/document.hpp"
#include "verification/results.hpp"

namespace grainwave::reports {

Section verdict_section(const std::vector<verification::Check>& checks,
                        const std::vector<std::string>& unfinished_cases);

// "Case <name>": the title of a case's section, the target of the verdict's links.
std::string case_section_title(const std::string& case_name);

}  // namespace grainwave::reports
