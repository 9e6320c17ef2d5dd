// The `grainwave` executable: --version names the linked libraries; bad usage exits 2.
#include <gtest/gtest.h>

#include <string>

#include "tests/cli_support.hpp"

namespace {

using Result = grainwave::testing::CliResult;

Result run(const std::string& args) {
  return grainwave::testing::run_grainwave(args);
}

}  // namespace

TEST(Cli, VersionNamesLinkedLibraries) {
  const Result r = run("--version");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"grainwave 0.", "commit", "GCC", "Eigen 3.", "SUNDIALS 6.", "GSL 2.",
                           "FFTW 3.", "yaml-cpp", "CLI11", "fmt", "gnuplot"}) {
    EXPECT_NE(r.output.find(name), std::string::npos) << name << " missing in:\n" << r.output;
  }
}

TEST(Cli, HelpExitsZero) {
  const Result r = run("--help");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("Usage"), std::string::npos) << r.output;
}

TEST(Cli, UnknownSubcommandOrOptionExitsTwoWithUsage) {
  Result r = run("no-such-command");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = run("--no-such-option");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--no-such-option"), std::string::npos) << r.output;
}
