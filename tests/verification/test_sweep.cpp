// Sweeps (verification/sweep.hpp): every run's results the same whatever the runs' split of the
// cores, a resume that reruns exactly the runs without a complete result, a failing run recorded
// beside the others, sweep.csv and its report, and `grainwave sweep` refusing a bad spec with
// exit code 2 before anything runs.
#include <gtest/gtest.h>

#include <fmt/core.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "reports/sweep_report.hpp"
#include "tests/cli_support.hpp"
#include "verification/sweep.hpp"
#include "verification/sweep_spec.hpp"

namespace gv = grainwave::verification;
namespace fs = std::filesystem;

namespace {

// 200 elements, confined at 1 MPa and loaded to 0.3 % axial strain: a few seconds a run.
std::string spec_text(const std::string& parameters) {
  return "sweep: tiny\n"
         "case:\n"
         "  specimen: {count: 200, porosity: 0.46, seed: 5, genesis: {unbalanced_force_ratio: "
         "0.02}}\n"
         "  law: {name: li-fjaer}\n"
         "  path: {type: triaxial, stress: 1 MPa, stress_rate: 1000 MPa/s, strain_rate: 0.4 /s,\n"
         "         until_strain: 0.003}\n"
         "  stages: {every_strain: 0.001}\n"
         "  numerics: {strain_measure: plates}\n" +
         parameters;
}

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  return dir;
}

// One specimen cache for every test (a 200-element genesis takes ~10 s; a run under a second):
// entries are checked on load, so a stale one is regenerated, never used.
const fs::path kCache = fs::temp_directory_path() / "grainwave_sweep_test_specimens";

gv::SweepResult sweep(const gv::SweepSpec& spec, const fs::path& out, int jobs,
                      bool resume = false) {
  gv::SweepOptions options;
  options.out = out;
  options.cache = kCache;
  options.threads = 2;
  options.jobs = jobs;
  options.resume = resume;
  return gv::run_sweep(spec, options);
}

const gv::SweepSpec& two_runs() {
  static const gv::SweepSpec spec =
      gv::parse_sweep_spec(spec_text("grid:\n  law.C: [4.5 MPa, 9 MPa]\n"), "tiny.yaml");
  return spec;
}

}  // namespace

// The two runs side by side on one thread each, and one after the other on two threads each:
// the same stages and the same final engine state, bit for bit.
TEST(Sweep, JobsDoNotChangeAnyRunsResults) {
  const fs::path one = fresh_dir("grainwave_sweep_jobs1"), two = fresh_dir("grainwave_sweep_jobs2");
  const gv::SweepResult a = sweep(two_runs(), one, 1);
  const gv::SweepResult b = sweep(two_runs(), two, 2);
  EXPECT_EQ(a.jobs, 1);
  EXPECT_EQ(a.threads_per_run, 2);
  EXPECT_EQ(b.jobs, 2);
  EXPECT_EQ(b.threads_per_run, 1);
  ASSERT_EQ(a.failed(), 0) << a.runs[0].error << a.runs[1].error;
  ASSERT_EQ(b.failed(), 0) << b.runs[0].error << b.runs[1].error;
  for (const char* run : {"run-0001", "run-0002"}) {
    const std::string stages = read(one / run / "stages.csv");
    EXPECT_FALSE(stages.empty()) << run;
    EXPECT_EQ(stages, read(two / run / "stages.csv")) << run;
    EXPECT_EQ(read(one / run / "run.yaml"), read(two / run / "run.yaml")) << run;
  }
  for (std::size_t i = 0; i < 2; ++i)
    EXPECT_EQ(a.runs[i].summary.at("final_state_hash"), b.runs[i].summary.at("final_state_hash"));
  // The two cohesions make two different runs: the comparison above can fail.
  EXPECT_NE(a.runs[0].summary.at("final_state_hash"), a.runs[1].summary.at("final_state_hash"));
  fs::remove_all(one);
  fs::remove_all(two);
}

// Resume keeps the runs whose summary.json is there and reruns the one whose is gone, to the
// same bytes.
TEST(Sweep, ResumeRerunsExactlyTheRunsWithoutACompleteResult) {
  const fs::path out = fresh_dir("grainwave_sweep_resume");
  ASSERT_EQ(sweep(two_runs(), out, 2).failed(), 0);
  const std::string stages_2 = read(out / "run-0002" / "stages.csv");
  const auto kept_time = fs::last_write_time(out / "run-0001" / "stages.csv");
  fs::remove(out / "run-0002" / "summary.json");

  const gv::SweepResult r = sweep(two_runs(), out, 2, true);
  ASSERT_EQ(r.failed(), 0);
  EXPECT_TRUE(r.runs[0].resumed);
  EXPECT_FALSE(r.runs[1].resumed);
  EXPECT_EQ(r.jobs, 1);  // one run left: it gets both cores
  EXPECT_EQ(fs::last_write_time(out / "run-0001" / "stages.csv"), kept_time);
  EXPECT_TRUE(fs::exists(out / "run-0002" / "summary.json"));
  EXPECT_EQ(read(out / "run-0002" / "stages.csv"), stages_2);
  const std::string csv = read(out / "sweep.csv");
  EXPECT_NE(csv.find("run-0001,4.5 MPa,4500000,completed,true,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("run-0002,9 MPa,9000000,completed,false,"), std::string::npos) << csv;

  // A run whose case changed (its run.yaml differs) is not taken as done.
  std::ofstream(out / "run-0001" / "run.yaml", std::ios::app) << "# edited\n";
  const gv::SweepResult again = sweep(two_runs(), out, 2, true);
  EXPECT_FALSE(again.runs[0].resumed);
  EXPECT_TRUE(again.runs[1].resumed);
  fs::remove_all(out);
}

// A run that fails is a row with its error; the other runs and the report go on.
TEST(Sweep, FailingRunIsRecordedAndTheOthersComplete) {
  const fs::path out = fresh_dir("grainwave_sweep_failure");
  const gv::SweepSpec spec = gv::parse_sweep_spec(
      spec_text("sets:\n  - {numerics.max_steps_per_segment: 100}\n"
                "  - {numerics.max_steps_per_segment: 50000000}\nseeds: [5, 6]\n"),
      "tiny.yaml");
  const gv::SweepResult r = sweep(spec, out, 2);
  ASSERT_EQ(r.runs.size(), 4u);
  EXPECT_EQ(r.failed(), 2);
  EXPECT_EQ(r.runs[0].status, gv::SweepRunResult::Status::failed);
  EXPECT_FALSE(r.runs[0].error.empty());
  EXPECT_EQ(r.runs[3].status, gv::SweepRunResult::Status::completed) << r.runs[3].error;

  const grainwave::reports::SweepTable t = grainwave::reports::read_sweep_table(out / "sweep.csv");
  ASSERT_EQ(t.rows.size(), 4u);
  ASSERT_EQ(t.parameters.size(), 2u);
  EXPECT_EQ(t.parameters[0].key, "numerics.max_steps_per_segment");
  EXPECT_EQ(t.parameters[0].unit, "1");
  EXPECT_EQ(t.parameters[1].key, "specimen.seed");
  EXPECT_EQ(t.rows[0][t.column("status")], "failed");
  EXPECT_EQ(t.rows[0][t.column("error")], r.runs[0].error);
  EXPECT_EQ(t.rows[0][t.column("peak_differential_stress_MPa")], "");
  EXPECT_EQ(t.rows[2][t.column("status")], "completed");
  EXPECT_GT(std::stod(t.rows[2][t.column("peak_differential_stress_MPa")]), 0.0);
  EXPECT_EQ(t.rows[3][t.column("spheres")], "200");

  const auto report = grainwave::reports::render_sweep_report(out / "sweep.csv", out / "report");
  EXPECT_EQ(report.runs, 4);
  EXPECT_EQ(report.completed, 2);
  // Only the seed varies among the completed runs: the quantities against it, and the ensemble.
  EXPECT_GE(report.figures, 4);
  const std::string html = read(report.html);
  EXPECT_NE(html.find("Seed ensembles"), std::string::npos);
  EXPECT_NE(html.find("<svg"), std::string::npos);
  fs::remove_all(out);
}

// `control: elastic` runs the case's frozen-plasticity twin as `grainwave run` does, and a run
// is complete only with its ratios.
TEST(Sweep, ElasticControlRunsBesideTheCase) {
  const fs::path out = fresh_dir("grainwave_sweep_control");
  const gv::SweepSpec spec =
      gv::parse_sweep_spec(spec_text("sets:\n  - {control: elastic}\n"), "tiny.yaml");
  ASSERT_EQ(sweep(spec, out, 1).failed(), 0);
  EXPECT_TRUE(fs::exists(out / "run-0001" / "elastic-control" / "stages.csv"));
  EXPECT_TRUE(fs::exists(out / "run-0001" / "ratios.csv"));
  EXPECT_FALSE(gv::completed_run_summary(out / "run-0001", spec.runs[0]).is_null());
  fs::remove(out / "run-0001" / "ratios.csv");
  EXPECT_TRUE(gv::completed_run_summary(out / "run-0001", spec.runs[0]).is_null());
  fs::remove_all(out);
}

// The report from a sweep.csv alone: a figure per headline quantity and swept parameter, one
// series group per value of the other parameter, and over the seeds their mean, min and max.
TEST(Sweep, ReportPlotsEachParameterWithTheSeedSpread) {
  const fs::path out = fresh_dir("grainwave_sweep_report");
  fs::create_directories(out);
  std::string csv =
      "run,law.C,law.C_Pa,path.stress,path.stress_Pa,specimen.seed,specimen.seed_1,status,"
      "resumed,error,folder,peak_differential_stress_MPa,E50_GPa\n";
  int run = 0;
  for (int c : {4, 9})
    for (int stress : {2, 5})
      for (int seed : {1, 2}) {
        ++run;  // q = C + stress + seed (MPa): the seeds' mean is C + stress + 1.5
        csv += fmt::format(
            "run-{0:04d},{1} MPa,{1}000000,{2} MPa,{2}000000,{3},{3},completed,"
            "false,,run-{0:04d},{4},{5}\n",
            run, c, stress, seed, c + stress + seed, 0.5 * c);
      }
  csv +=
      "run-0009,9 MPa,9000000,5 MPa,5000000,3,3,failed,false,\"diverged, at step 7\","
      "run-0009,,\n";
  std::ofstream(out / "sweep.csv") << csv;
  const auto report = grainwave::reports::render_sweep_report(out / "sweep.csv", out / "report");
  EXPECT_EQ(report.runs, 9);
  EXPECT_EQ(report.completed, 8);
  EXPECT_EQ(report.figures, 4);  // 2 quantities x 2 parameters; the seed is the spread
  const std::string figure =
      read(out / "report" / "figures" / "peak_differential_stress_MPa_vs_law_C.csv");
  const std::string header = figure.substr(0, figure.find('\n'));
  for (const char* series :
       {"path.stress = 2 MPa: mean over seeds y", "path.stress = 5 MPa: min over seeds y",
        "path.stress = 5 MPa: max over seeds y"})
    EXPECT_NE(header.find(series), std::string::npos) << series << " in " << header;
  // Series in order: per group min, max, each run, mean; the mean of stress 2 at C = 4 and 9.
  EXPECT_NE(figure.find("\n4,7,4,8,4,7,4,7.5,"), std::string::npos) << figure;
  EXPECT_NE(figure.find("\n9,12,9,13,4,8,9,12.5,"), std::string::npos) << figure;
  const std::string md = read(report.markdown);
  EXPECT_NE(md.find("| law.C = 9 MPa, path.stress = 5 MPa | 2 | 15.5 [15, 16] | 4.5 [4.5, 4.5] |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("diverged, at step 7"), std::string::npos);
  fs::remove_all(out);
}

// `grainwave sweep`: a bad spec is refused with its file, line and key, exit code 2, and no
// folder made; --check prints the runs.
TEST(Sweep, CommandRefusesABadSpecBeforeAnythingRuns) {
  const fs::path dir = fresh_dir("grainwave_sweep_cli");
  fs::create_directories(dir);
  const fs::path spec = dir / "bad.yaml";
  std::ofstream(spec) << spec_text("grid:\n  law.C: [4.5 MPa, 9 GPa/s]\n");
  const auto r = grainwave::testing::run_grainwave("sweep '" + spec.string() + "' --out '" +
                                                   (dir / "out").string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(spec.string() + ":10: key 'law.C': "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(run-0002: law.C = 9 GPa/s)"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));

  std::ofstream(spec) << spec_text("grid:\n  law.C: [4.5 MPa, 9 MPa]\nseeds: [1, 2]\n");
  const auto check = grainwave::testing::run_grainwave("sweep '" + spec.string() + "' --check");
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_NE(check.output.find("run-0004  law.C = 9 MPa, specimen.seed = 2"), std::string::npos)
      << check.output;
  fs::remove_all(dir);
}
