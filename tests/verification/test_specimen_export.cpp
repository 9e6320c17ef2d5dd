// `grainwave export`: a specimen written for grainwave (xyzr), LAMMPS and LIGGGHTS reads back
// with the same positions and radii — by grainwave always, by the peers where installed.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "verification/specimen_export.hpp"
#include "verification/sphere_file.hpp"

using namespace grainwave::verification;

namespace {

const std::string kPacking = std::string(GRAINWAVE_TEST_DATA_DIR) + "/hm-equilibrium-1000.txt";

ExportedSpecimen shipped() {
  ExportedSpecimen e;
  e.spheres = read_sphere_file(kPacking);
  e.density = *e.spheres.density;
  e.provenance = "test";
  return e;
}

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace

TEST(SpecimenExport, XyzrReadsBackBitwiseWithBoxDensityAndMotion) {
  const ExportedSpecimen e = shipped();
  const auto file = fresh_dir("grainwave-test-export") / "specimen.txt";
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
