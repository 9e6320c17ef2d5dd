// ParaView output of `grainwave run` (verification/paraview_output.hpp): a small hydrostatic case
// writes a particle and a contact-network VTU per stage, tied by particles.pvd and contacts.pvd;
// Debian's meshio (/usr/bin/python3, scripts/setup installs python3-meshio) reads every listed
// file and the empty cracks.vtu of a run in which no bond breaks. A run stopped and resumed
// writes the same files, its .pvd listing every stage once; every_stages: 0 writes none.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "results/results_folder.hpp"
#include "tests/cli_support.hpp"
#include "verification/case_file.hpp"
#include "verification/case_runner.hpp"
#include "verification/config.hpp"
#include "verification/paraview_output.hpp"

namespace gv = grainwave::verification;
namespace fs = std::filesystem;

namespace {

// 120 elements to 4 MPa, a stage every 0.5 MPa: seconds.
const char* kHydrostatic = R"(name: paraview-hydrostatic
specimen:
  count: 120
  porosity: 0.485
  seed: 11
  genesis: {friction: 0.5, tune_friction: true, unbalanced_force_ratio: 0.02, floater_iterations: 0}
path:
  type: hydrostatic
  stress: 4 MPa
  stress_rate: 400 MPa/s
stages:
  every_stress: 0.5 MPa
numerics:
  scaled_timestep: 1 us
  moduli_strain_window: 0.0004
  strain_measure: plates
)";

gv::CaseSpec spec_with(const std::string& extra = "") {
  return gv::read_case(
      gv::ConfigSection::load_string(std::string(kHydrostatic) + extra, "paraview.yaml"));
}

// A folder of the running test's own, emptied at its first use.
const fs::path& root() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() /
                       (std::string("grainwave-test-paraview-") +
                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(d);
    return d;
  }();
  return dir;
}

gv::RunOptions options(const std::string& out) {
  gv::RunOptions o;
  o.out = root() / out;
  o.cache = root() / "cache";
  o.threads = 1;
  o.config_key = "paraview-test-key";
  return o;
}

std::string file_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  EXPECT_TRUE(in.good()) << file;
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The files of the ParaView output of a results folder, by name relative to it.
std::set<std::string> paraview_files(const fs::path& out) {
  std::set<std::string> names{gv::kParticlesPvd, gv::kContactsPvd};
  for (const auto& entry : fs::directory_iterator(out / gv::kParaviewFolder))
    names.insert(fs::relative(entry.path(), out).generic_string());
  return names;
}

}  // namespace

TEST(ParaviewOutput, EveryStageOpensThroughThePvdAndMeshioReadsEveryVtu) {
  const gv::RunOptions o = options("run");
  const nlohmann::json summary = gv::run_case(spec_with(), o);
  const std::size_t stages = grainwave::results::StageTable::read(o.out / "stages.csv").rows();
  ASSERT_GE(stages, 8u);
  EXPECT_EQ(summary["paraview"]["every_stages"].get<int>(), 1);
  EXPECT_EQ(summary["paraview"]["stages"].get<std::size_t>(), stages);
  ASSERT_EQ(summary["cracks_total"].get<std::size_t>(), 0u);  // cracks.vtu is the empty set
  const std::string pvd = file_text(o.out / gv::kParticlesPvd);
  EXPECT_EQ(occurrences(pvd, "<DataSet "), stages);
  EXPECT_NE(pvd.find("file=\"paraview/particles_0000.vtu\""), std::string::npos) << pvd;
  // The summary lists the per-stage files, each once.
  std::size_t listed = 0;
  for (const auto& entry : summary["outputs"])
    listed += entry["file"].get<std::string>().starts_with("paraview/") ? 1 : 0;
  EXPECT_EQ(listed, 2 * stages);

  const std::string command =
      std::string("/usr/bin/python3 '") + GRAINWAVE_PARAVIEW_CHECK + "' '" + o.out.string() + "' " +
      std::to_string(summary["specimen"]["count"].get<int>()) + " " + std::to_string(stages) + " 0";
  const auto [code, output] = grainwave::testing::run_shell(command);
  EXPECT_EQ(code, 0) << command << "\n"
                     << output << "(meshio missing? scripts/setup installs python3-meshio)";
}

TEST(ParaviewOutput, ResumedRunWritesTheSameFilesAndListsEveryStageOnce) {
  const gv::CaseSpec spec = spec_with();
  const gv::RunOptions whole = options("whole");
  (void)gv::run_case(spec, whole);
  gv::RunOptions parts = options("parts");
  parts.stop_after_stage = 3;
  EXPECT_THROW((void)gv::run_case(spec, parts), gv::CaseInterrupted);
  parts.stop_after_stage = -1;
  parts.resume = true;
  (void)gv::run_case(spec, parts);

  const std::set<std::string> files = paraview_files(whole.out);
  EXPECT_EQ(paraview_files(parts.out), files);
  for (const std::string& name : files)
    EXPECT_EQ(file_text(parts.out / name), file_text(whole.out / name)) << name;
  const std::size_t stages = grainwave::results::StageTable::read(parts.out / "stages.csv").rows();
  EXPECT_EQ(occurrences(file_text(parts.out / gv::kContactsPvd), "<DataSet "), stages);
  EXPECT_EQ(files.size(), 2 + 2 * stages);
}

TEST(ParaviewOutput, EveryThirdStageAndSegmentEndsOrNone) {
  const gv::RunOptions third = options("third");
  const nlohmann::json summary = gv::run_case(spec_with("paraview: {every_stages: 3}\n"), third);
  const std::size_t stages = grainwave::results::StageTable::read(third.out / "stages.csv").rows();
  // Stages 0, 3, 6, … and the last (the segment's end).
  const std::size_t expected = (stages - 1) / 3 + 1 + ((stages - 1) % 3 == 0 ? 0 : 1);
  EXPECT_EQ(summary["paraview"]["stages"].get<std::size_t>(), expected);
  EXPECT_EQ(occurrences(file_text(third.out / gv::kParticlesPvd), "<DataSet "), expected);

  const gv::RunOptions off = options("off");
  (void)gv::run_case(spec_with("paraview: {every_stages: 0}\n"), off);
  EXPECT_FALSE(fs::exists(off.out / gv::kParaviewFolder));
  EXPECT_FALSE(fs::exists(off.out / gv::kParticlesPvd));
  // A fresh start in the folder of a run with ParaView files removes them.
  (void)gv::run_case(spec_with("paraview: {every_stages: 0}\n"), third);
  EXPECT_FALSE(fs::exists(third.out / gv::kParaviewFolder));
  EXPECT_FALSE(fs::exists(third.out / gv::kContactsPvd));
}
