// External programs start without a shell: the argument vector reaches the program verbatim,
// and figures render into folders whose names would be commands to a shell.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "common/program.hpp"
#include "reports/dependencies.hpp"
#include "reports/figure.hpp"

namespace gr = grainwave::reports;
namespace gc = grainwave::common;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const fs::path& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / "program" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

gr::Figure small_figure(const std::string& name) {
  gr::Figure f;
  f.name = name;
  f.title = "A figure in a hostile folder";
  f.x_label = "strain (1)";
  f.y_label = "stress (MPa)";
  f.series.push_back({"series a", {1, 2}, {3, 4}, "lines", false, {}});
  return f;
}

}  // namespace

TEST(RunProgram, PassesArgumentsVerbatim) {
  const std::string hostile = "a'b \"c\" $(touch x) `y` ; z\nw é";
  const gc::ProgramOutput out = gc::run_program({"/bin/echo", hostile});
  EXPECT_EQ(out.status, 0);
  EXPECT_EQ(out.text, hostile + "\n");
}

TEST(RunProgram, RunsInTheGivenFolderAndReportsExitCodes) {
  const fs::path dir = fresh_dir("cwd $x 'q'");
  const gc::ProgramOutput pwd = gc::run_program({"/bin/pwd"}, dir);
  EXPECT_EQ(pwd.status, 0);
  EXPECT_EQ(fs::path(pwd.text.substr(0, pwd.text.size() - 1)), fs::canonical(dir));
  EXPECT_EQ(gc::run_program({"/bin/false"}).status, 1);
}

TEST(RunProgram, AProgramThatCannotStartSaysSo) {
  const gc::ProgramOutput out = gc::run_program({"/nonexistent/gnuplot", "x"});
  EXPECT_EQ(out.status, -1);
  EXPECT_NE(out.text.find("/nonexistent/gnuplot"), std::string::npos) << out.text;
  EXPECT_EQ(gc::run_program({"/bin/pwd"}, "/nonexistent/folder").status, -1);
}

// Each folder name below ran a command through the old `cd '…' && gnuplot '…'` line.
TEST(RunProgram, FiguresRenderInFoldersNamedLikeCommands) {
  const fs::path marker = fs::path(::testing::TempDir()) / "program" / "INJECTED";
  const std::string touch = "touch " + marker.string();
  const std::vector<std::string> names = {"v';" + touch + ";'",      "with space",
                                          "dollar $(" + touch + ")", "new\nline",
                                          "non-ASCII σ_z é",         "back`" + touch + "`tick"};
  for (const std::string& name : names) {
    fs::remove(marker);
    const fs::path dir = fresh_dir(fs::path("figs") / name);
    const gr::RenderedFigure r = gr::render_figure(small_figure("v'x $y"), dir);
    EXPECT_TRUE(fs::exists(r.svg)) << name;
    EXPECT_FALSE(fs::exists(marker)) << name;
  }
}
