// Suites: validated before anything runs (unknown keys, kinds, quantities, tolerances), run in
// parallel with their checks evaluated, and resumable.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/verification/suite_test_support.hpp"
#include "verification/suite.hpp"

namespace gv = grainwave::verification;
namespace fs = std::filesystem;

namespace {

const char* kSuite = R"(suite: tiny
description: two contact-loop cases
cases:
  - name: a
    kind: contact-loops
    steps_per_segment: 200
    checks:
      - id: a.normal
        category: software
        quantity: max_normal_force_error
        at_most: 0.05
        detail: coarse steps, loose bound
  - name: b
    kind: contact-loops
    steps_per_segment: 50
    law_parameters:
      s_t: 4 MPa
    checks:
      - id: b.normal
        category: software
        quantity: max_normal_force_error
        at_most: 1e-9
        detail: impossible at 50 steps, must fail
)";

using grainwave::verification::testing::error_of;
using grainwave::verification::testing::replace;

}  // namespace

TEST(Suite, EmbeddedSuitesParse) {
  const auto names = gv::embedded_suite_names();
  ASSERT_FALSE(names.empty());
  for (const auto& n : names) EXPECT_NO_THROW(gv::load_embedded_suite(n)) << n;
  EXPECT_THROW(gv::load_embedded_suite("no-such-suite"), std::invalid_argument);
}

// `measured:` (scripts/record-timings): a wall time with its unit, the run's threads and where.
TEST(Suite, AMeasuredRunIsReadWithItsUnits) {
  const std::string line =
      "measured: {wall_time: 2.5 min, threads: 2, cpu: \"AMD EPYC\", commit: \"e362e2f6d45d\", "
      "date: \"2026-12-25\"}\n";
  const gv::Suite suite = gv::parse_suite(gv::ConfigSection::load_string(
      replace(kSuite, "description:", line + "description:"), "s.yaml"));
  ASSERT_TRUE(suite.measured);
  EXPECT_EQ(suite.measured->wall_seconds, 150.0);
  EXPECT_EQ(suite.measured->threads, 2);
  EXPECT_EQ(suite.measured->cpu, "AMD EPYC");
  EXPECT_EQ(suite.measured->date, "2026-12-25");
  EXPECT_FALSE(gv::parse_suite(gv::ConfigSection::load_string(kSuite, "s.yaml")).measured);
  const std::string bare = replace(line, "2.5 min", "150");
  EXPECT_NE(error_of(replace(kSuite, "description:", bare + "description:"))
                .find("key 'measured.wall_time': '150' needs a unit"),
            std::string::npos)
      << error_of(replace(kSuite, "description:", bare + "description:"));
  const std::string typo = replace(line, "threads:", "thread:");
  EXPECT_NE(error_of(replace(kSuite, "description:", typo + "description:")).find("measured."),
            std::string::npos);
}

TEST(Suite, MistakesAreRefusedBeforeAnythingRuns) {
  EXPECT_NE(error_of(replace(kSuite, "    steps_per_segment: 200", "    step_per_segment: 200"))
                .find("s.yaml:6: key 'cases.0.step_per_segment': unknown key"),
            std::string::npos);
  EXPECT_NE(
      error_of(replace(kSuite, "kind: contact-loops", "kind: contact-loop"))
          .find(
              "unknown value 'contact-loop'; did you mean 'contact-loops'? allowed: contact-loops"),
      std::string::npos);
  EXPECT_NE(error_of(replace(kSuite, "quantity: max_normal_force_error", "quantity: speed"))
                .find("key 'cases.0.checks.0.quantity': unknown value 'speed'"),
            std::string::npos);
  EXPECT_NE(
      error_of(replace(kSuite, "s_t: 4 MPa", "s_t: 4 mm")).find("key 'cases.1.law_parameters.s_t'"),
      std::string::npos);
  EXPECT_NE(error_of(replace(kSuite, "s_t: 4 MPa", "s_tt: 4 MPa")).find("unknown key"),
            std::string::npos);
  EXPECT_NE(error_of(replace(kSuite, "        at_most: 0.05",
                             "        at_most: 0.05\n        at_least: 0"))
                .find("exactly one of equals, at_least, at_most"),
            std::string::npos);
  EXPECT_NE(error_of(replace(kSuite, "  - name: b", "  - name: a")).find("duplicate case name"),
            std::string::npos);
  // Two checks of one id (issue 25: such a suite ran): refused with both lines.
  EXPECT_NE(error_of(replace(kSuite, "id: b.normal", "id: a.normal"))
                .find("duplicate check id 'a.normal' (first at line 8)"),
            std::string::npos)
      << error_of(replace(kSuite, "id: b.normal", "id: a.normal"));
  // Case names are folder names inside the results folder: nothing that writes beside, over or
  // outside it.
  for (const std::string bad : {"\"\"", ".", "..", "../../x", "report", "specimens", "a b", "-x"}) {
    const std::string e = error_of(replace(kSuite, "  - name: b", "  - name: " + bad));
    EXPECT_NE(e.find("key 'cases.1.name'"), std::string::npos) << bad << ": " << e;
  }
}

TEST(Suite, RunsCasesEvaluatesChecksAndResumes) {
  const gv::Suite suite = gv::parse_suite(gv::ConfigSection::load_string(kSuite, "s.yaml"));
  const fs::path out = fs::path(::testing::TempDir()) / "suite_run";
  fs::remove_all(out);
  gv::SuiteOptions options{out, 2, false, false};
  const gv::SuiteResult r = gv::run_suite(suite, options);
  ASSERT_EQ(r.checks.size(), 2u);
  EXPECT_TRUE(r.checks[0].pass());
  EXPECT_FALSE(r.checks[1].pass());  // shown, not hidden
  EXPECT_FALSE(r.all_passed());
  EXPECT_TRUE(fs::exists(out / "manifest.json"));
  EXPECT_TRUE(fs::exists(out / "checks.json"));
  EXPECT_TRUE(fs::exists(out / "a" / "loop1.csv"));

  options.resume = true;
  const gv::SuiteResult again = gv::run_suite(suite, options);
  EXPECT_TRUE(again.cases[0].resumed);
  EXPECT_TRUE(again.cases[1].resumed);
  EXPECT_EQ(again.checks[0].measured, r.checks[0].measured);  // bitwise
}

// Every check says what it tests (issue 20): a category from the list, and for an observation
// of the paper the paragraph.
TEST(Suite, EveryCheckNamesItsCategoryAndAPaperCheckItsParagraph) {
  std::string e =
      error_of(replace(kSuite,
                       "        category: software\n        quantity: "
                       "max_normal_force_error\n        at_most: 0.05",
                       "        quantity: max_normal_force_error\n        at_most: 0.05"));
  EXPECT_NE(e.find("key 'cases.0.checks.0.category': missing"), std::string::npos) << e;
  e = error_of(replace(kSuite,
                       "category: software\n        quantity: max_normal_force_error\n"
                       "        at_most: 0.05",
                       "category: lab\n        quantity: max_normal_force_error\n"
                       "        at_most: 0.05"));
  EXPECT_NE(e.find("allowed: paper, calibration, software, diagnostic"), std::string::npos) << e;
  e = error_of(replace(kSuite, "id: a.normal\n        category: software",
                       "id: a.normal\n        category: paper"));
  EXPECT_NE(e.find("key 'cases.0.checks.0.paragraph': missing"), std::string::npos) << e;
  e = error_of(replace(kSuite, "id: a.normal\n        category: software",
                       "id: a.normal\n        category: paper\n        paragraph: 74"));
  EXPECT_NE(e.find("the paper's paragraph(s) the check tests"), std::string::npos) << e;
}

// A diagnostic is reported with its value and decides nothing: b.normal cannot pass, and as a
// diagnostic the run passes.
TEST(Suite, ADiagnosticIsReportedAndDoesNotDecideTheRun) {
  const std::string text = replace(kSuite, "id: b.normal\n        category: software",
                                   "id: b.normal\n        category: diagnostic");
  const gv::Suite suite = gv::parse_suite(gv::ConfigSection::load_string(text, "s.yaml"));
  const fs::path out = fs::path(::testing::TempDir()) / "suite_diagnostic";
  fs::remove_all(out);
  const gv::SuiteResult r = gv::run_suite(suite, gv::SuiteOptions{out, 2, false, false});
  ASSERT_EQ(r.checks.size(), 2u);
  EXPECT_FALSE(r.checks[1].pass());
  EXPECT_FALSE(r.checks[1].gating);
  EXPECT_EQ(r.checks[1].category, "diagnostic");
  EXPECT_TRUE(r.all_passed());
  const std::vector<grainwave::results::Check> back =
      grainwave::results::read_checks(out / "checks.json");
  EXPECT_EQ(back[1].category, "diagnostic");
  EXPECT_FALSE(back[1].gating);
}

// A declared deviation (check_category.hpp): only a paper check, with reason and evidence; its
// failure does not fail the run, and it keeps its measured value and verdict.
TEST(Suite, ADeclaredDeviationIsAPaperCheckWithReasonAndEvidence) {
  const std::string paper_b = "id: b.normal\n        category: paper\n        paragraph: \"[36]\"";
  const std::string declared = paper_b +
                               "\n        expected: deviation\n        reason: the law's limit"
                               "\n        evidence: the control runs";
  const std::string text = replace(kSuite, "id: b.normal\n        category: software", declared);
  const gv::Suite suite = gv::parse_suite(gv::ConfigSection::load_string(text, "s.yaml"));
  const fs::path out = fs::path(::testing::TempDir()) / "suite_deviation";
  fs::remove_all(out);
  const gv::SuiteResult r = gv::run_suite(suite, gv::SuiteOptions{out, 2, false, false});
  ASSERT_EQ(r.checks.size(), 2u);
  EXPECT_FALSE(r.checks[1].pass());
  EXPECT_EQ(r.checks[1].deviation_reason, "the law's limit");
  EXPECT_FALSE(r.checks[1].decides());
  EXPECT_TRUE(r.all_passed());
  EXPECT_EQ(grainwave::results::read_checks(out / "checks.json")[1].deviation_evidence,
            "the control runs");

  // Not on a software check; not without evidence.
  std::string e = error_of(replace(kSuite, "id: b.normal\n        category: software",
                                   "id: b.normal\n        category: software\n        expected: "
                                   "deviation\n        reason: r\n        evidence: e"));
  EXPECT_NE(e.find("only a paper check can be a declared deviation"), std::string::npos) << e;
  e = error_of(replace(kSuite, "id: b.normal\n        category: software",
                       paper_b + "\n        expected: deviation\n        reason: r"));
  EXPECT_NE(e.find("key 'cases.1.checks.0.evidence': missing"), std::string::npos) << e;
}
