// Figures render through gnuplot with their data and script beside them; reports render to a
// self-contained HTML page and to Markdown.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/program.hpp"
#include "reports/dependencies.hpp"
#include "reports/document.hpp"
#include "reports/figure.hpp"
#include "tests/file_support.hpp"

namespace gr = grainwave::reports;
namespace fs = std::filesystem;

namespace {

using grainwave::testing::read_text;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

gr::Figure velocity_figure() {
  gr::Figure f;
  f.name = "velocities";
  f.title = "Velocities vs stress (Fig 18)";
  f.x_label = "mean stress (MPa)";
  f.y_label = "velocity (m/s)";
  f.series.push_back(
      {"Vp DEM", {1, 5, 10, 15}, {1400, 1950, 2300, 2540}, "linespoints", false, {}});
  f.series.push_back({"Vs, it's EMT", {1, 15}, {930, 1610}, "lines", false, {}});
  return f;
}

}  // namespace

TEST(Figure, WritesCsvScriptAndSvg) {
  const fs::path dir = fresh_dir("fig");
  const gr::RenderedFigure r = gr::render_figure(velocity_figure(), dir);
  const std::string csv = read_text(r.csv);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "Vp DEM x,Vp DEM y,Vs_ it's EMT x,Vs_ it's EMT y");
  EXPECT_NE(csv.find("\n1,1400,1,930\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n10,2300,,\n"), std::string::npos) << csv;  // shorter series is blank
  EXPECT_NE(read_text(r.script).find("'Vs, it''s EMT'"), std::string::npos);
  const std::string svg = read_text(r.svg);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("Vp DEM"), std::string::npos);
  // The script re-renders by hand from its own folder.
  fs::remove(r.svg);
  ASSERT_EQ(grainwave::common::run_program({gr::gnuplot_path(), "velocities.gp"}, dir).status, 0);
  EXPECT_TRUE(fs::exists(r.svg));
}

TEST(Figure, RefusesMismatchedSeries) {
  gr::Figure f = velocity_figure();
  f.series[0].y.pop_back();
  EXPECT_THROW(gr::render_figure(f, fresh_dir("bad")), std::invalid_argument);
}

TEST(Report, HtmlIsSelfContainedAndMarkdownLinksFigures) {
  const fs::path dir = fresh_dir("report");
  const gr::RenderedFigure fig = gr::render_figure(velocity_figure(), dir / "figures");
  gr::Document doc;
  doc.title = "grainwave report";
  doc.subtitle = "grainwave 0.1.0, suite quick";
  gr::Table checks{"Checks", {"id", "measured", "expected", "pass"}, {}, {}};
  checks.rows = {{"lattice-vp", "2739.1", "2739 ± 1 %", "pass"},
                 {"a|b", "1", "<2>", "FAIL"},
                 {"quick.k_gap_growth", "0.987", "Vp_m_s@first-peak", "pass"}};
  checks.row_classes = {"pass", "fail", "pass"};
  doc.sections.push_back({"Summary", {gr::Paragraph{"K < 5 & G > 1"}, checks}});
  doc.sections.push_back({"Velocities", {gr::FigureBlock{fig.svg, "Velocities vs stress"}}});
  gr::write_report(doc, dir);

  const std::string html = read_text(dir / "index.html");
  EXPECT_NE(html.find("<svg"), std::string::npos);   // figure inlined
  EXPECT_EQ(html.find("<?xml"), std::string::npos);  // prolog dropped
  EXPECT_NE(html.find("K &lt; 5 &amp; G &gt; 1"), std::string::npos);
  EXPECT_NE(html.find("<tr class=\"fail\"><td>a|b</td>"), std::string::npos);
  // A long identifier may wrap at its separators (no table wider than the page); a number not.
  EXPECT_NE(html.find("<td>quick.<wbr>k_<wbr>gap_<wbr>growth</td><td>0.987</td><td>Vp_<wbr>m_"
                      "<wbr>s@<wbr>first-peak</td>"),
            std::string::npos)
      << html;
  const std::string md = read_text(dir / "report.md");
  EXPECT_NE(md.find("| a\\|b | 1 | <2> | FAIL |"), std::string::npos) << md;
  EXPECT_NE(md.find("](figures/velocities.svg)"), std::string::npos) << md;
}
