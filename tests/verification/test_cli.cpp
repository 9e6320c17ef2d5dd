// The `grainwave` executable: --version names the linked libraries; bad usage exits 2.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "results/column_dictionary.hpp"
#include "tests/cli_support.hpp"

namespace {

using Result = grainwave::testing::CliResult;

Result run(const std::string& args) {
  return grainwave::testing::run_grainwave(args);
}

// `grainwave run` of a 200-element Li–Fjær case along `path` (a YAML map), with `extra` case keys,
// in the emptied folder `dir` (results in dir/out, specimens in dir/cache), on one thread.
Result run_small_case(const std::string& dir, const std::string& path, const std::string& extra) {
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string file = dir + "/small.yaml";
  std::ofstream(file) << "name: small\nspecimen: {count: 200, porosity: 0.46, seed: 1, genesis: "
                         "{unbalanced_force_ratio: 0.02}}\nlaw: {name: li-fjaer}\npath: "
                      << path << "\nnumerics: {scaled_timestep: 1 us, strain_measure: plates}\n"
                      << extra;
  return run("run '" + file + "' --out '" + dir + "/out' --cache '" + dir +
             "/cache' --threads 1 --quiet");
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

// README's timing table is what the suite files record (scripts/record-timings, make docs).
TEST(Cli, ReadmeTimingsAreTheSuitesMeasuredRuns) {
  const Result r = run("list --timings");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(std::string(GRAINWAVE_SOURCE_DIR) + "/README.md");
  const std::string readme{std::istreambuf_iterator<char>(in), {}};
  const std::string begin = "<!-- timings -->\n", end = "<!-- /timings -->\n";
  const auto from = readme.find(begin), to = readme.find(end);
  ASSERT_TRUE(from != std::string::npos && to != std::string::npos) << "README: no timings block";
  EXPECT_EQ(readme.substr(from + begin.size(), to - from - begin.size()), r.output)
      << "README's timings are not the suites' measured runs: run `make docs` and commit it";
  EXPECT_NE(r.output.find("| `quick` |"), std::string::npos) << r.output;
}

TEST(Cli, ListSaysWhetherEachSuitesTimeWasMeasured) {
  const Result r = run("list");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::istringstream lines(r.output);
  int suites = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] == ' ') continue;
    ++suites;
    EXPECT_TRUE(line.find(", measured ") != std::string::npos ||
                line.find("not yet measured") != std::string::npos)
        << line;
  }
  EXPECT_GE(suites, 7);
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
  r = run("no-such-command --help");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown command 'no-such-command' (allowed: calibrate, columns, emt,"),
            std::string::npos)
      << r.output;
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

// Idle OpenMP threads spin briefly, then sleep, by default (dem/engine/thread_waiting.hpp: long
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

// Every law has a table (issue 24: `params hertz-mindlin` said there was none, though every
// example's platens use that law), and the JSON carries a schema version.
TEST(Cli, ParamsHasATableForEveryLaw) {
  for (const char* law : {"linear", "hertz-mindlin", "li-fjaer"}) {
    const Result r = run(std::string("params ") + law);
    EXPECT_EQ(r.exit_code, 0) << law << r.output;
    EXPECT_NE(r.output.find("friction"), std::string::npos) << law << r.output;
  }
  const Result hm = run("params hertz-mindlin");
  EXPECT_NE(hm.output.find("youngs_modulus"), std::string::npos) << hm.output;
  EXPECT_NE(hm.output.find("10 GPa"), std::string::npos) << hm.output;
  const Result all = run("params --json");
  ASSERT_EQ(all.exit_code, 0) << all.output;
  const nlohmann::json j = nlohmann::json::parse(all.output);
  EXPECT_EQ(j["schema_version"], 2);
  EXPECT_EQ(j["laws"].size(), 3u);
}

// `grainwave columns` prints the stages.csv column dictionary, and --out writes the same text.
TEST(Cli, ColumnsPrintsTheDictionaryOrWritesItToAFile) {
  const std::string md = grainwave::results::stage_columns_markdown();
  const Result r = grainwave::testing::run_grainwave("columns", false);  // stdout only
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.output, md);
  const std::string file = ::testing::TempDir() + "/cli-columns.md";
  const Result out = run("columns --out '" + file + "'");
  ASSERT_EQ(out.exit_code, 0) << out.output;
  EXPECT_NE(out.output.find(" entries -> "), std::string::npos) << out.output;
  std::ifstream in(file, std::ios::binary);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), md);
}

// A typo in a required key is an unknown key with a suggestion at its own line, not "'path.stress'
// missing" (issue 24); a typo in an optional key is named with the closest allowed one.
TEST(Cli, TyposInCaseFilesAreNamedWithTheClosestKey) {
  const std::string dir = ::testing::TempDir();
  const std::string typo = dir + "/typo.yaml";
  std::ofstream(typo) << "name: typo\nspecimen: {count: 200}\npath:\n  type: hydrostatic\n"
                         "  stres: 5 MPa\n  stress_rate: 100 MPa/s\n";
  Result r = run("run '" + typo + "' --out '" + dir + "/typo-out'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("typo.yaml:5: key 'path.stres': unknown key; did you mean 'stress'?"),
            std::string::npos)
      << r.output;
  const std::string optional = dir + "/optional.yaml";
  std::ofstream(optional) << "name: optional\nspecimen: {count: 200, porosty: 0.4}\npath: "
                             "{type: hydrostatic, stress: 5 MPa, stress_rate: 100 MPa/s}\n";
  r = run("run '" + optional + "' --out '" + dir + "/optional-out'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("'specimen.porosty': unknown key; did you mean 'porosity'?"),
            std::string::npos)
      << r.output;
  const std::string bare = dir + "/bare.yaml";
  std::ofstream(bare) << "name: bare\nspecimen: {count: 200}\npath: {type: hydrostatic, "
                         "stress: 5, stress_rate: 100 MPa/s}\n";
  r = run("run '" + bare + "' --out '" + dir + "/bare-out'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("bare.yaml:3: key 'path.stress': '5' needs a unit, e.g. '5 MPa'"),
            std::string::npos)
      << r.output;
}

// `grainwave run` writes its one-case report, and `grainwave report` renders a run's own folder
// (issue 24: it refused one, and run wrote no report).
TEST(Cli, RunWritesAOneCaseReportAndReportTakesARunFolder) {
  const std::string dir = ::testing::TempDir() + "/cli-run-report";
  const Result r =
      run_small_case(dir, "{type: hydrostatic, stress: 2 MPa, stress_rate: 1000 MPa/s}", "");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("run: report "), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir + "/out/report/index.html"));
  const Result again = run("report '" + dir + "/out/'");
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("(1 case,"), std::string::npos) << again.output;
}

// A triaxial segment stopped while q still rises has no peak, and `run` says so (issue 24: it
// printed "peak q 23.51 MPa" for a curve still rising).
TEST(Cli, RunSaysNoPeakWhenTheCurveStillRises) {
  const std::string dir = ::testing::TempDir() + "/cli-run-no-peak";
  const Result r = run_small_case(dir,
                                  "{type: triaxial, stress: 2 MPa, stress_rate: 1000 MPa/s, "
                                  "strain_rate: 0.4 /s, until_strain: 0.1 %}",
                                  "paraview: {every_stages: 0}\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("no peak reached (q "), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find(", peak q "), std::string::npos) << r.output;
}
