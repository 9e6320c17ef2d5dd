#include "reports/verdict.hpp"

#include <fmt/core.h>

#include <cmath>

namespace grainwave::reports {
namespace {

std::string value_text(double v) {
  return std::isfinite(v) ? fmt::format("{:.4g}", v) : "not measured";
}

// A cross-case check names its cases "a, b, c": its link goes to the first.
std::string first_case(const std::string& case_names) {
  return case_names.substr(0, case_names.find(','));
}

// The section a check's case links to: the case itself, else the first member of its seed
// ensemble (<case>.seed<k>), else none ("").
std::string linked_case(const std::string& case_name, const std::vector<std::string>& names) {
  const std::string name = first_case(case_name);
  for (const std::string& n : names)
    if (n == name) return n;
  std::string member = name;
  member.append(".seed");
  for (const std::string& n : names)
    if (n.rfind(member, 0) == 0) return n;
  return "";
}

}  // namespace

// (Appended piecewise: GCC 12 -O3 gives a false -Wrestrict on "literal" + std::string.)
std::string case_section_title(const std::string& case_name) {
  std::string title = "Case ";
  return title.append(case_name);
}

Section verdict_section(const std::vector<results::Check>& checks,
                        const std::vector<std::string>& unfinished_cases,
                        const std::vector<std::string>& case_names) {
  Table failed{"Failed checks", {"check", "case", "measured", "expected", "meaning"}, {}, {}, {}};
  int gating = 0, deviations = 0, deviations_passing = 0;
  for (const results::Check& c : checks) {
    if (!c.gating) continue;
    if (!c.deviation_reason.empty()) {
      ++deviations;
      deviations_passing += c.pass();
      continue;
    }
    ++gating;
    if (c.pass()) continue;
    failed.rows.push_back({c.id, c.case_name, value_text(c.measured), c.expectation(), c.detail});
    failed.row_classes.push_back("fail");
    const std::string target = linked_case(c.case_name, case_names);
    std::string link = "#";
    failed.row_links.push_back(
        target.empty() ? "" : link.append(section_anchor(case_section_title(target))));
  }
  const std::size_t n_failed = failed.rows.size();
  const bool pass = n_failed == 0 && deviations_passing == 0 && unfinished_cases.empty();
  std::string text = pass ? fmt::format("PASS: all {} gating checks pass", gating)
                          : fmt::format("FAIL: {} of {} gating checks fail", n_failed, gating);
  if (deviations > 0)
    text += fmt::format("; {} declared deviation{} (next section, with reasons)", deviations,
                        deviations == 1 ? "" : "s");
  if (deviations_passing > 0)
    text += fmt::format("; {} of them now pass{}: the declaration should go", deviations_passing,
                        deviations_passing == 1 ? "es" : "");
  if (!unfinished_cases.empty())
    text += fmt::format("; {} case{} did not complete", unfinished_cases.size(),
                        unfinished_cases.size() == 1 ? "" : "s");
  Section s{"Verdict", {Paragraph{text + "."}}};
  if (n_failed > 0) s.blocks.push_back(std::move(failed));
  return s;
}

}  // namespace grainwave::reports
