// `grainwave export`: a specimen written for grainwave (xyzr), LAMMPS and LIGGGHTS reads back
// with the same positions and radii — by grainwave always, by the peers where installed.
#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/program.hpp"
#include "tests/file_support.hpp"
#include "verification/peer_codes.hpp"
#include "verification/specimen_export.hpp"
#include "verification/sphere_file.hpp"

using namespace grainwave::verification;
using namespace grainwave::common;

namespace {

const std::string kPacking = std::string(GRAINWAVE_TEST_DATA_DIR) + "/hm-equilibrium-1000.txt";

ExportedSpecimen shipped() {
  ExportedSpecimen e;
  e.spheres = read_sphere_file(kPacking);
  e.density = *e.spheres.density;
  e.provenance = "test";
  return e;
}

}  // namespace

TEST(SpecimenExport, XyzrReadsBackBitwiseWithBoxDensityAndMotion) {
  const ExportedSpecimen e = shipped();
  const auto file = grainwave::testing::empty_temp_dir("grainwave-test-export") / "specimen.txt";
  write_exported_specimen(e, ExportFormat::xyzr, file);
  const SphereSet back = read_sphere_file(file.string());
  ASSERT_EQ(back.size(), e.spheres.size());
  EXPECT_EQ(back.x, e.spheres.x);
  EXPECT_EQ(back.z, e.spheres.z);
  EXPECT_EQ(back.r, e.spheres.r);
  EXPECT_EQ(back.velocity, e.spheres.velocity);
  EXPECT_EQ(back.spin, e.spheres.spin);
  EXPECT_EQ(back.box.lo, e.spheres.box.lo);
  EXPECT_EQ(back.box.hi, e.spheres.box.hi);
  EXPECT_EQ(*back.density, e.density);
}

TEST(SpecimenExport, UnknownFormatNamesTheAllowedOnes) {
  try {
    parse_export_format("vtk");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("allowed: xyzr, lammps, liggghts"), std::string::npos);
  }
}

// Round trip through the peers: each installed peer reads the exported data file and dumps what
// it holds; positions and radii come back bitwise (17 digits). Skipped for a peer not installed.
namespace {

std::vector<std::array<double, 4>> peer_reads(Peer peer, const std::filesystem::path& dir) {
  const bool lammps = peer == Peer::lammps;
  write_exported_specimen(shipped(), lammps ? ExportFormat::lammps : ExportFormat::liggghts,
                          dir / "specimen.data");
  const std::string input =
      lammps ? "units si\natom_style sphere\natom_modify map array\nboundary f f f\n"
               "read_data specimen.data\nwrite_dump all custom back.dump id x y z radius modify "
               "format float %.17g\n"
             : "units si\natom_style sphere\natom_modify map array sort 0 0.0\nboundary f f f\n"
               "read_data specimen.data\ndump d all custom 1 back.dump id x y z radius\n"
               "dump_modify d format \"%d %.17g %.17g %.17g %.17g\"\nrun 0\n";
  std::ofstream(dir / "in.back") << input;
  const ProgramOutput out = run_program({peer_executable(peer), "-in", "in.back"}, dir);
  EXPECT_EQ(out.status, 0) << out.text;
  std::ifstream in(dir / "back.dump");
  std::string line;
  while (std::getline(in, line) && line.rfind("ITEM: ATOMS", 0) != 0) {
  }
  std::vector<std::array<double, 4>> back(shipped().spheres.size());
  for (std::size_t id; in >> id && id >= 1 && id <= back.size();)
    in >> back[id - 1][0] >> back[id - 1][1] >> back[id - 1][2] >> back[id - 1][3];
  return back;
}

}  // namespace

TEST(SpecimenExport, LammpsAndLiggghtsReadTheSamePositionsAndRadii) {
  const SphereSet s = shipped().spheres;
  int peers = 0;
  for (Peer peer : {Peer::lammps, Peer::liggghts}) {
    if (peer_executable(peer).empty()) continue;
    ++peers;
    const auto back = peer_reads(peer, grainwave::testing::empty_temp_dir(
                                           std::string("grainwave-test-back-") + peer_name(peer)));
    for (std::size_t i = 0; i < s.size(); ++i) {
      ASSERT_EQ(back[i][0], s.x[i]) << peer_name(peer) << " sphere " << i;
      ASSERT_EQ(back[i][1], s.y[i]);
      ASSERT_EQ(back[i][2], s.z[i]);
      ASSERT_EQ(back[i][3], s.r[i]);
    }
  }
  if (peers == 0) GTEST_SKIP() << "neither lmp (Debian lammps) nor liggghts is installed";
}
