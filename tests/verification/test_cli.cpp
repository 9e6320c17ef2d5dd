// The `grainwave` executable: --version names the linked libraries; bad usage exits 2.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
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
  // Also with --help after it, which CLI11 would answer with the top-level help and exit 0.
  r = run("sweep --help");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown command 'sweep' (allowed: emt,"), std::string::npos) << r.output;
}

TEST(Cli, ThreadCountThatIsNotOneIsRefusedInWords) {
  for (const char* bad : {"abc", "-3", "2.5", "100000"}) {
    for (const char* command : {"run no-such-case.yaml", "verify contact-laws"}) {
      const Result r = run(std::string(command) + " --threads " + bad);
      EXPECT_EQ(r.exit_code, 2) << r.output;
      EXPECT_NE(
          r.output.find("is not a thread count: give a whole number from 0 (all cores) to 1024"),
          std::string::npos)
          << r.output;
      EXPECT_EQ(r.output.find("1797693"), std::string::npos) << r.output;
    }
  }
}

// Idle OpenMP threads spin briefly, then sleep, by default (dem/thread_waiting.hpp: long
// spinning falls off a cliff on a busy machine); a user's own OMP_WAIT_POLICY or GOMP_SPINCOUNT
// wins, and the rest of the environment reaches the program unchanged.
TEST(Cli, ThreadsSpinBrieflyUnlessTheUserSaysOtherwise) {
  const std::string exe = std::string("'") + GRAINWAVE_EXE + "'";
  auto display = [&](const std::string& env) {
    const std::string command =
        "env -u OMP_WAIT_POLICY -u GOMP_SPINCOUNT OMP_DISPLAY_ENV=verbose " + env + " " + exe +
        " --version 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    std::string out;
    std::array<char, 4096> buffer{};
    while (pipe && fgets(buffer.data(), static_cast<int>(buffer.size()), pipe))
      out += buffer.data();
    if (pipe) pclose(pipe);
    return out;
  };
  const std::string by_default = display("");
  EXPECT_NE(by_default.find("GOMP_SPINCOUNT = '300'"), std::string::npos) << by_default;
  EXPECT_NE(by_default.find("grainwave "), std::string::npos) << by_default;
  const std::string active = display("OMP_WAIT_POLICY=active");
  EXPECT_NE(active.find("OMP_WAIT_POLICY = 'ACTIVE'"), std::string::npos) << active;
  EXPECT_EQ(active.find("GOMP_SPINCOUNT = '300'"), std::string::npos) << active;
  const std::string spin = display("GOMP_SPINCOUNT=1000");
  EXPECT_NE(spin.find("GOMP_SPINCOUNT = '1000'"), std::string::npos) << spin;
  // Kept: OMP_DISPLAY_ENV itself (the verbose table is there at all) and any other variable.
  EXPECT_NE(display("OMP_NUM_THREADS=1").find("OMP_NUM_THREADS = '1'"), std::string::npos);
}

// verify splits the cores it was given, not the machine's: under `taskset -c 0` one thread in all
// (issue 25: cases side by side with threads each must not oversubscribe).
TEST(Cli, VerifyUsesTheCoresOfItsAffinityMask) {
  const std::string dir = ::testing::TempDir() + "grainwave-test-affinity";
  std::system(("rm -rf '" + dir + "'").c_str());
  const Result r = grainwave::testing::run_grainwave("verify contact-laws --out '" + dir + "'",
                                                     true, "taskset -c 0");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream manifest(dir + "/manifest.json");
  const nlohmann::json m = nlohmann::json::parse(manifest);
  EXPECT_EQ(m.at("threads").get<int>(), 1);
}
