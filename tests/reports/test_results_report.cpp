// `grainwave report DIR` on a results folder written by hand: checks table, one section per
// case, the paper's figures for the columns that exist; bad folders are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "reports/results_report.hpp"
#include "results/results_folder.hpp"
#include "results/stage_columns.hpp"
#include "tests/file_support.hpp"

namespace fs = std::filesystem;
namespace gr = grainwave::reports;
namespace col = grainwave::results::columns;

namespace {

using grainwave::testing::read_text;

fs::path fresh(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST(ResultsReport, RendersChecksCasesAndFigures) {
  const fs::path dir = fresh("results_ok");
  std::ofstream(dir / "manifest.json") << R"({"suite": "quick", "version": "0.1.0", "threads": 2})";
  grainwave::results::write_checks(
      dir / "checks.json",
      {{"hydro.kstat-lt-kdyn", "hydrostatic", "K_static/K_dynamic", 0.7, 1.0,
        grainwave::results::Check::Kind::at_most, 0.0, "static below dynamic"},
       {"hydro.r2", "hydrostatic", "R2 of 1/P", 0.90, 0.95,
        grainwave::results::Check::Kind::at_least, 0.0, "1/P linear in sigma_m"}});
  grainwave::results::StageTable t({col::kStage, col::kSigmaMean, col::kEpsV, col::kKStatic,
                                    col::kKDynamic, col::kVp, col::kVs});
  for (int i = 0; i < 5; ++i) {
    const double s = 1.0 + 3.0 * i;
    t.add_row({double(i), s, 1e-4 * s, 2.0 + 0.2 * s, 3.0 + 0.25 * s, 1400 + 70 * s, 900 + 45 * s});
  }
  t.write(dir / "hydrostatic" / "stages.csv");
  // A numeric picks.csv (a lattice case's) is a table like any other, not a verdict file.
  grainwave::results::StageTable picks({"picker", col::kVp, "Vp_exact_m_s"});
  picks.add_row({0.0, 2000.0, 2010.0});
  picks.add_row({1.0, 2005.0, 2010.0});
  picks.write(dir / "hydrostatic" / col::kPicksFile);

  const gr::ReportSummary r = gr::render_results_report(dir);
  EXPECT_EQ(r.cases, 1);
  EXPECT_EQ(r.checks, 2);
  EXPECT_EQ(r.failed_checks, 1);
  EXPECT_EQ(r.figures, 2);  // bulk moduli (Fig 11a) and velocities (Fig 18); nothing else exists
  const std::string html = read_text(r.html);
  EXPECT_NE(html.find("grainwave report: quick"), std::string::npos);
  EXPECT_NE(html.find("hydrostatic/picks.csv: 2 rows."), std::string::npos) << html;
  EXPECT_NE(html.find("<tr class=\"fail\"><td>hydro.<wbr>r2</td>"), std::string::npos);
  EXPECT_NE(html.find("P and S velocities vs mean stress (Fig 18)"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "report" / "figures" / "hydrostatic_velocities.gp"));
  EXPECT_TRUE(fs::exists(dir / "report" / "figures" / "hydrostatic_velocities.csv"));
  EXPECT_NE(read_text(r.markdown)
                .find("| hydro.r2 | software | hydrostatic | R2 of 1/P | 0.9 | ≥ 0.95 | FAIL |"),
            std::string::npos)
      << read_text(r.markdown);
}

// The figures beyond the stage table's: Fig 16's strain map from a strain-slice table, the picks
// of every method side by side, and the first and last probed stages' P traces.
TEST(ResultsReport, DrawsStrainSlicePickersAndTraces) {
  const fs::path dir = fresh("results_maps");
  const fs::path c = dir / "triaxial";
  grainwave::results::StageTable stages({col::kStage, col::kSigmaMean,
                                         col::velocity_by_picker(col::kVp, "first-peak"),
                                         col::velocity_by_picker(col::kVp, "threshold"),
                                         col::velocity_by_picker(col::kVs, "first-peak"),
                                         col::velocity_by_picker(col::kVs, "threshold")});
  for (int i = 0; i < 4; ++i)
    stages.add_row(
        {double(i), 5.0 + i, 2000.0 + 10 * i, 2050.0 + 10 * i, 1200.0 + 5 * i, 1250.0 + 5 * i});
  stages.write(c / "stages.csv");
  // A stress-path case's picks.csv has text columns: the report counts its verdicts.
  std::ofstream(c / col::kPicksFile)
      << "stage,pulse,picker,velocity_m_s,travel_time_s,quality,admissible,reason\n"
         "0,P_zz,first-peak,2000,1e-5,0.99,1,ok\n"
         "0,S_zx,first-peak,8149,2e-6,0,0,above_grain_speed+pickers_disagree\n"
         "0,S_zy,first-peak,,,0,0,no_pick\n";
  grainwave::results::StageTable slice({"x_m", "z_m", col::kEpsV, "count"});
  for (int ix = 0; ix < 4; ++ix)
    for (int iz = 0; iz < 6; ++iz)
      slice.add_row({0.5e-3 * ix, 0.5e-3 * iz, 1e-3 * (ix + iz), 20.0});
  slice.write(c / "strain_slice_1_triaxial.csv");
  for (const char* stage : {"stage002", "stage004", "stage003"}) {
    grainwave::results::StageTable trace(
        {"time_s", "source_m_s", "receiver_m_s", "transmitter_m_s"});
    for (int k = 0; k < 50; ++k)
      trace.add_row({1e-7 * (k + 0.5), k < 10 ? 0.01 * std::sin(0.6 * k) : 0.0,
                     k > 20 ? 1e-4 * std::sin(0.5 * (k - 20)) : 0.0,
                     k < 10 ? 0.01 * std::sin(0.6 * k) : 1e-3 * std::cos(2.0 * k)});
    const fs::path file = c / "traces" / (std::string(stage) + "_P_zz.csv");
    trace.write(file);
    // The probe's files lead with a "# key: value unit" header (verification::write_traces).
    if (std::string(stage) == "stage002") {
      const std::string body = read_text(file);
      std::ofstream(file) << "# grainwave probe trace\n# pulse: P_zz\n# distance: 0.01 m\n" << body;
    }
  }
  const gr::ReportSummary r = gr::render_results_report(dir);
  EXPECT_EQ(r.figures, 5);  // two picker figures, the map, two traces (not the middle stage)
  const fs::path figures = dir / "report" / "figures";
  for (const char* f :
       {"triaxial_pickers_P", "triaxial_pickers_S", "triaxial_strain_slice_1_triaxial",
        "triaxial_trace_stage002_P_zz", "triaxial_trace_stage004_P_zz"})
    EXPECT_TRUE(fs::exists(figures / (std::string(f) + ".svg"))) << f;
  EXPECT_FALSE(fs::exists(figures / "triaxial_trace_stage003_P_zz.svg"));
  const std::string map_csv = read_text(figures / "triaxial_strain_slice_1_triaxial.csv");
  EXPECT_EQ(map_csv.substr(0, map_csv.find('\n')), "eps_v x,eps_v y,eps_v colour");
  EXPECT_NE(map_csv.find("\n1.5,2.5,0.0080000000000000002\n"), std::string::npos) << map_csv;
  const std::string map_gp = read_text(figures / "triaxial_strain_slice_1_triaxial.gp");
  EXPECT_NE(map_gp.find("using 1:2:3 with points pt 5 ps 0.9 palette"), std::string::npos)
      << map_gp;
  const std::string pickers = read_text(figures / "triaxial_pickers_P.gp");
  EXPECT_NE(pickers.find("'first-peak'"), std::string::npos) << pickers;
  EXPECT_NE(pickers.find("'threshold'"), std::string::npos);
  const std::string trace_gp = read_text(figures / "triaxial_trace_stage002_P_zz.gp");
  EXPECT_NE(trace_gp.find("'receiver_m_s' axes x1y2"), std::string::npos) << trace_gp;
  EXPECT_NE(read_text(r.html).find("Local volumetric strain in the mid ZOX slice (Fig 16)"),
            std::string::npos);
  EXPECT_NE(read_text(r.html).find("triaxial/picks.csv: 3 picks, 2 inadmissible "
                                   "(above_grain_speed 1, no_pick 1, pickers_disagree 1)."),
            std::string::npos)
      << read_text(r.html);
}

TEST(ResultsReport, RefusesFoldersThatAreNotResults) {
  EXPECT_THROW(gr::render_results_report(fresh("empty")), gr::ResultsFolderError);
  EXPECT_THROW(gr::render_results_report("/no/such/folder"), gr::ResultsFolderError);
  const fs::path bad = fresh("bad_checks");
  std::ofstream(bad / "checks.json") << "[{\"id\": 3}]";
  EXPECT_THROW(gr::render_results_report(bad), gr::ResultsFolderError);
}

// A summary.json whose fields have the wrong shape is refused naming the file and the key (an
// empty or short end_stress_MPa was read out of bounds: SIGSEGV or garbage).
TEST(ResultsReport, RefusesMisshapenSummaries) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {R"({"path": "triaxial", "segments": [{"end_stress_MPa": []}]})",
       "segments[0].end_stress_MPa"},
      {R"({"path": "triaxial", "segments": [{}, {"end_stress_MPa": [1]}]})",
       "segments[1].end_stress_MPa"},
      {R"({"path": 3})", "path"},
      {R"({"segments": {"a": 1}})", "segments"},
      {R"({"numerics": {"gauge_elements": "many"}})", "numerics.gauge_elements"}};
  for (const auto& [summary, key] : cases) {
    const fs::path dir = fresh("results_misshapen");
    grainwave::results::write_checks(
        dir / "checks.json",
        {{"a.b", "tri", "q", 1.0, 1.0, grainwave::results::Check::Kind::at_most, 0.0, "a check"}});
    fs::create_directories(dir / "tri");
    std::ofstream(dir / "tri" / "case.json")
        << R"({"kind": "stress-path", "seed": 1, "status": "completed", "seconds": 1.0})";
    std::ofstream(dir / "tri" / "summary.json") << summary;
    try {
      gr::render_results_report(dir);
      ADD_FAILURE() << summary << ": expected ResultsFolderError";
    } catch (const gr::ResultsFolderError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("tri/summary.json: " + key), std::string::npos) << m;
    }
  }
}

// Cases that did not complete are named at the top and marked in their sections (issue 25: a
// half-written, failed case rendered as if it were complete).
TEST(ResultsReport, MarksCasesThatDidNotComplete) {
  const fs::path dir = fresh("results_unfinished");
  std::ofstream(dir / "manifest.json") << R"({"suite": "quick", "version": "0.1.0", "threads": 2})";
  grainwave::results::write_checks(dir / "checks.json", {});
  grainwave::results::StageTable t({col::kStage, col::kSigmaMean});
  t.add_row({0.0, 1.0});
  for (const char* name : {"done", "broken", "cut"}) t.write(dir / name / "stages.csv");
  std::ofstream(dir / "done" / "case.json") << R"({"kind": "stress-path", "status": "completed"})";
  std::ofstream(dir / "broken" / "case.json")
      << R"({"kind": "stress-path", "status": "failed", "error": "No space left on device"})";
  // "cut": a `grainwave run` folder without its summary.json (written last).
  const gr::ReportSummary r = gr::render_results_report(dir);
  const std::string html = read_text(r.html);
  EXPECT_NE(html.find("2 of 3 cases did not complete"), std::string::npos) << html;
  EXPECT_NE(html.find("broken (failed: No space left on device)"), std::string::npos) << html;
  EXPECT_NE(html.find("cut (incomplete: no summary.json: the run did not finish)"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("This case did not complete (failed: No space left on device)"),
            std::string::npos)
      << html;
  EXPECT_EQ(html.find("This case did not complete (completed"), std::string::npos) << html;
}

// Declared deviations open the report in their own box, diagnostics have theirs, and neither is
// counted among the checks; a deviation that passes is flagged.
TEST(ResultsReport, DeviationsOpenTheReportAndDiagnosticsStandApart) {
  const fs::path dir = fresh("results_deviations");
  std::ofstream(dir / "manifest.json") << R"({"suite": "paper"})";
  grainwave::results::Check ok{
      "a.ok", "a", "q", 1.0, 0.5, grainwave::results::Check::Kind::at_least, 0.0, "passes"};
  grainwave::results::Check dev{
      "a.dev", "a", "q", 0.2, 0.5, grainwave::results::Check::Kind::at_least, 0.0, "fails"};
  dev.category = "paper";
  dev.paragraph = "[72]";
  dev.deviation_reason = "the law has no lateral non-elastic strain";
  dev.deviation_evidence = "frozen-plasticity controls";
  grainwave::results::Check fixed = dev;
  fixed.id = "a.fixed";
  fixed.measured = 0.9;
  grainwave::results::Check diag{
      "a.diag", "a", "q", 0.1, 0.5, grainwave::results::Check::Kind::at_least, 0.0, "informative"};
  diag.category = "diagnostic";
  diag.gating = false;
  grainwave::results::write_checks(dir / "checks.json", {ok, dev, fixed, diag});
  const gr::ReportSummary r = gr::render_results_report(dir);
  EXPECT_EQ(r.checks, 1);
  EXPECT_EQ(r.failed_checks, 0);
  const std::string md = read_text(r.markdown);
  const auto deviations = md.find("## Declared deviations");
  ASSERT_NE(deviations, std::string::npos) << md;
  EXPECT_LT(deviations, md.find("## Summary"));
  EXPECT_NE(md.find("| a.dev | a | 0.2 | ≥ 0.5 | deviates | the law has no lateral"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| a.fixed | a | 0.9 | ≥ 0.5 | PASSES: remove the declaration"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("Diagnostics (reported, not gating)"), std::string::npos) << md;
  EXPECT_NE(md.find("| a.diag | a | q | 0.1 |"), std::string::npos) << md;
}

// A suite with readings (verification/readings.hpp): one table, a row per check and a column per
// reading, the ensemble's value standing for its members.
TEST(ResultsReport, InterpretationsTableHasACheckPerRowAndAReadingPerColumn) {
  const fs::path dir = fresh("results_interpretations");
  std::ofstream(dir / "manifest.json") << R"({"suite": "interpretations"})";
  auto check = [](const std::string& reading, double measured) {
    grainwave::results::Check c{"t.onset@" + reading,
                                "t." + reading,
                                "q",
                                measured,
                                1.0,
                                grainwave::results::Check::Kind::at_least,
                                0.0,
                                "d"};
    c.category = "paper";
    c.paragraph = "[74]";
    c.reading = reading;
    return c;
  };
  grainwave::results::Check member = check("akb-30", 0.2);
  member.gating = false;  // an ensemble's member: the ensemble check below stands for it
  grainwave::results::Check ensemble = check("akb-30", 1.4);
  ensemble.ensemble = std::make_shared<const grainwave::results::Check::Ensemble>();
  grainwave::results::write_checks(dir / "checks.json", {check("default", 0.5), member, ensemble});
  const gr::ReportSummary r = gr::render_results_report(dir);
  const std::string md = read_text(r.markdown);
  ASSERT_NE(md.find("## Interpretations"), std::string::npos) << md;
  EXPECT_NE(md.find("| check | tests | expected | default | akb-30 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| t.onset | paper [74] | ≥ 1 | 0.5 FAIL | 1.4 pass |"), std::string::npos)
      << md;
}

// The report opens on its verdict: the failed checks, each linked to its case's section (one
// anchor for HTML and Markdown), then the contents; cases follow the suite's order, not the
// alphabet (issue 24: the failures were rows 6 and 11 of a 47-row table, without links).
TEST(ResultsReport, OpensOnTheVerdictWithLinksAndContentsInTheSuitesOrder) {
  const fs::path dir = fresh("results_verdict");
  std::ofstream(dir / "manifest.json")
      << R"({"suite": "paper", "cases": [{"name": "zeta"}, {"name": "alpha.seed1"}]})";
  grainwave::results::Check ok{
      "z.ok", "zeta", "q", 1.0, 0.5, grainwave::results::Check::Kind::at_least, 0.0, "passes"};
  grainwave::results::Check bad{"a.bad", "alpha.seed1", "q",
                                0.2,     0.5,           grainwave::results::Check::Kind::at_least,
                                0.0,     "fails"};
  grainwave::results::write_checks(dir / "checks.json", {ok, bad});
  grainwave::results::StageTable t({col::kStage, col::kSigmaMean});
  t.add_row({0.0, 1.0});
  for (const char* name : {"alpha.seed1", "zeta"}) {
    t.write(dir / name / "stages.csv");
    std::ofstream(dir / name / "case.json") << R"({"kind": "stress-path", "status": "completed"})";
  }
  const gr::ReportSummary r = gr::render_results_report(dir);
  const std::string md = read_text(r.markdown);
  EXPECT_EQ(md.find("## "), md.find("## Verdict")) << md;
  EXPECT_NE(md.find("FAIL: 1 of 2 gating checks fail."), std::string::npos) << md;
  EXPECT_NE(md.find("| [a.bad](#case-alphaseed1) | alpha.seed1 | 0.2 |"), std::string::npos) << md;
  EXPECT_LT(md.find("## Verdict"), md.find("## Contents"));
  EXPECT_NE(md.find("- [Case zeta](#case-zeta)"), std::string::npos) << md;
  EXPECT_LT(md.find("## Case zeta"), md.find("## Case alpha.seed1")) << md;
  const std::string html = read_text(r.html);
  EXPECT_NE(html.find("<h2 id=\"case-alphaseed1\">Case alpha.seed1</h2>"), std::string::npos)
      << html;
  EXPECT_NE(html.find("<a href=\"#case-alphaseed1\">a.<wbr>bad</a>"), std::string::npos) << html;
  // All passing: the verdict says so in one line, with no table.
  grainwave::results::write_checks(dir / "checks.json", {ok});
  const std::string pass = read_text(gr::render_results_report(dir).markdown);
  EXPECT_NE(pass.find("PASS: all 1 gating checks pass."), std::string::npos) << pass;
  EXPECT_EQ(pass.find("Failed checks"), std::string::npos) << pass;
}

// A seed ensemble's check names the ensemble, whose sections are its members: the link goes to
// the first member (the interpretations report had 27 links to no section). A check of a case
// with no section is listed unlinked.
TEST(ResultsReport, EnsembleChecksLinkToTheirFirstMemberAndNoLinkPointsNowhere) {
  const fs::path dir = fresh("results_ensemble_links");
  grainwave::results::Check ensemble{
      "t.low", "tri.akb-30", "q", 0.2, 0.5, grainwave::results::Check::Kind::at_least, 0.0, "x"};
  grainwave::results::Check orphan{
      "o.low", "gone", "q", 0.2, 0.5, grainwave::results::Check::Kind::at_least, 0.0, "x"};
  grainwave::results::write_checks(dir / "checks.json", {ensemble, orphan});
  grainwave::results::StageTable t({col::kStage, col::kSigmaMean});
  t.add_row({0.0, 1.0});
  for (const char* name : {"tri.akb-30.seed1", "tri.akb-30.seed2"})
    t.write(dir / name / "stages.csv");
  const std::string md = read_text(gr::render_results_report(dir).markdown);
  EXPECT_NE(md.find("| [t.low](#case-triakb-30seed1) | tri.akb-30 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| o.low | gone |"), std::string::npos) << md;
}
