// `grainwave report DIR` on a results folder written by hand: checks table, one section per
// case, the paper's figures for the columns that exist; bad folders are refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "reports/results_report.hpp"
#include "tests/file_support.hpp"
#include "verification/results.hpp"
#include "verification/stage_columns.hpp"

namespace fs = std::filesystem;
namespace gr = grainwave::reports;
namespace gv = grainwave::verification;
namespace col = grainwave::verification::columns;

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
  gv::write_checks(dir / "checks.json",
                   {{"hydro.kstat-lt-kdyn", "hydrostatic", "K_static/K_dynamic", 0.7, 1.0,
                     gv::Check::Kind::at_most, 0.0, "static below dynamic"},
                    {"hydro.r2", "hydrostatic", "R2 of 1/P", 0.90, 0.95, gv::Check::Kind::at_least,
                     0.0, "1/P linear in sigma_m"}});
  gv::StageTable t({col::kStage, col::kSigmaMean, col::kEpsV, col::kKStatic, col::kKDynamic,
                    col::kVp, col::kVs});
  for (int i = 0; i < 5; ++i) {
    const double s = 1.0 + 3.0 * i;
    t.add_row({double(i), s, 1e-4 * s, 2.0 + 0.2 * s, 3.0 + 0.25 * s, 1400 + 70 * s, 900 + 45 * s});
  }
  t.write(dir / "hydrostatic" / "stages.csv");

  const gr::ReportSummary r = gr::render_results_report(dir);
  EXPECT_EQ(r.cases, 1);
  EXPECT_EQ(r.checks, 2);
  EXPECT_EQ(r.failed_checks, 1);
  EXPECT_EQ(r.figures, 2);  // bulk moduli (Fig 11a) and velocities (Fig 18); nothing else exists
  const std::string html = read_text(r.html);
  EXPECT_NE(html.find("grainwave report: quick"), std::string::npos);
  EXPECT_NE(html.find("<tr class=\"fail\"><td>hydro.r2</td>"), std::string::npos);
  EXPECT_NE(html.find("P and S velocities vs mean stress (Fig 18)"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "report" / "figures" / "hydrostatic_velocities.gp"));
  EXPECT_TRUE(fs::exists(dir / "report" / "figures" / "hydrostatic_velocities.csv"));
  EXPECT_NE(
      read_text(r.markdown).find("| hydro.r2 | hydrostatic | R2 of 1/P | 0.9 | ≥ 0.95 | FAIL |"),
      std::string::npos)
      << read_text(r.markdown);
}

TEST(ResultsReport, RefusesFoldersThatAreNotResults) {
  EXPECT_THROW(gr::render_results_report(fresh("empty")), gr::ResultsFolderError);
  EXPECT_THROW(gr::render_results_report("/no/such/folder"), gr::ResultsFolderError);
  const fs::path bad = fresh("bad_checks");
  std::ofstream(bad / "checks.json") << "[{\"id\": 3}]";
  EXPECT_THROW(gr::render_results_report(bad), gr::ResultsFolderError);
}
