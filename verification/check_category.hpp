#pragma once
// What a check tests (issue 20), stated beside every check and comparison of a suite:
//   paper        an observation the paper states; `paragraph` names it ("[74]")
//   calibration  a band the law's parameters were tuned to hit: shows the calibration worked
//   software     an exact or numerical property of the code
//   diagnostic   a number reported beside the others, never deciding a run
// A paper check may be a declared deviation (`expected: deviation`, with `reason` and
// `evidence`): a failure a study has traced to a limit of the law as the paper writes it. It is
// shown in its own box at the top of the report, does not fail the run, and is flagged when it
// passes. Software checks cannot be declared: a numerical failure is never a deviation.
#include <string>
#include <vector>

#include "results/results_folder.hpp"
#include "verification/config.hpp"

namespace grainwave::verification {

inline const std::vector<std::string> kCheckCategories{"paper", "calibration", "software",
                                                       "diagnostic"};

struct CheckCategory {
  std::string category, paragraph;
  std::string deviation_reason, deviation_evidence;  // both set for a declared deviation
  bool gating() const { return category != "diagnostic"; }
  // Onto the check it describes: category, paragraph, gating and the deviation's texts.
  void apply_to(results::Check& c) const {
    c.category = category;
    c.paragraph = paragraph;
    c.gating = gating();
    c.deviation_reason = deviation_reason;
    c.deviation_evidence = deviation_evidence;
  }
};

// `category` (required) and `paragraph` (required for paper, a text such as "[74]").
inline CheckCategory read_check_category(const ConfigSection& c) {
  CheckCategory out;
  out.category = c.choice("category", kCheckCategories);
  if (out.category == "paper" || c.has("paragraph")) {
    out.paragraph = c.text("paragraph");
    if (out.paragraph.empty() || out.paragraph.front() != '[')
      c.fail("paragraph", "'" + out.paragraph +
                              "': the paper's paragraph(s) the check tests, e.g. \"[74]\" or "
                              "\"[71]-[73]\"");
  }
  if (c.has("expected")) {
    (void)c.choice("expected", {"deviation"});
    if (out.category != "paper")
      c.fail("expected",
             "only a paper check can be a declared deviation (a limit of the law as "
             "the paper writes it); this one is " +
                 out.category);
    out.deviation_reason = c.text("reason");
    out.deviation_evidence = c.text("evidence");
    if (out.deviation_reason.empty() || out.deviation_evidence.empty())
      c.fail(out.deviation_reason.empty() ? "reason" : "evidence",
             "a declared deviation needs its reason and the evidence for it");
  }
  return out;
}

}  // namespace grainwave::verification
