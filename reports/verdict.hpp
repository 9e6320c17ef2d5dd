#pragma once
// The report's opening: the run's verdict in one line, every failed gating check linked to its
// case's section, and the declared deviations counted (their own section follows).
#include <string>
#include <vector>

#include "reports/document.hpp"
#include "results/results_folder.hpp"

namespace grainwave::reports {

// `case_names`: the case sections the report has. A check of a seed ensemble names the
// ensemble ("triaxial-2MPa"), whose sections are its members ("triaxial-2MPa.seed1", ...): its
// link goes to the first member. A check whose case has no section is listed without a link.
Section verdict_section(const std::vector<results::Check>& checks,
                        const std::vector<std::string>& unfinished_cases,
                        const std::vector<std::string>& case_names);

// "Case <name>": the title of a case's section, the target of the verdict's links.
std::string case_section_title(const std::string& case_name);

}  // namespace grainwave::reports
