// Imported specimens: `x y z r` files are read exactly, and malformed ones are refused with the
// line number.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "verification/sphere_file.hpp"

namespace gv = grainwave::verification;

namespace {

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& path) {
  try {
    gv::read_sphere_file(path);
  } catch (const gv::SphereFileError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SphereFile, ReadsHeaderBoxAndSpheres) {
  const auto path = write_file("ok.txt",
                               "# L 1.0e-2 N 2 Zpp 5.9 p_int 7e5\n"
                               "1e-3 2e-3 3e-3 5e-4\n"
                               "\n"
                               "# a comment between spheres\n"
                               "5e-3 5e-3 5e-3 6e-4  # trailing comment\n");
  const gv::SphereSet s = gv::read_sphere_file(path);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_TRUE(s.box_from_file);
  EXPECT_DOUBLE_EQ(s.box.hi[2], 1e-2);
  EXPECT_DOUBLE_EQ(s.x[0], 1e-3);
  EXPECT_DOUBLE_EQ(s.r[1], 6e-4);
}

TEST(SphereFile, BoxFromCallerOrFromTheSpheres) {
  const auto path = write_file("nobox.txt", "0 0 0 1\n4 0 0 1\n");
  const gv::SphereSet s = gv::read_sphere_file(path);
  EXPECT_FALSE(s.box_from_file);
  EXPECT_DOUBLE_EQ(s.box.lo[0], -1.0);
  EXPECT_DOUBLE_EQ(s.box.hi[0], 5.0);
  const gv::AxisBox given{{-2, -2, -2}, {6, 2, 2}};
  EXPECT_DOUBLE_EQ(gv::read_sphere_file(path, given).box.hi[0], 6.0);
}

TEST(SphereFile, ReadsTheBenchmarkPacking) {
  const gv::SphereSet s = gv::read_sphere_file(GRAINWAVE_BENCH_DATA "/pack_4500.txt");
  EXPECT_EQ(s.size(), 4500u);
  EXPECT_TRUE(s.box_from_file);
  EXPECT_NEAR(s.box.hi[0], 3.161810357055e-02, 1e-15);
}

TEST(SphereFile, RejectsMalformedLinesWithTheirLineNumber) {
  EXPECT_NE(error_of(write_file("cols.txt", "0 0 0 1\n1 2 3\n")).find("cols.txt:2: expected 4"),
            std::string::npos);
  EXPECT_NE(error_of(write_file("nan.txt", "# x\n0 nan 0 1\n")).find("nan.txt:2: column y"),
            std::string::npos);
  EXPECT_NE(error_of(write_file("neg.txt", "0 0 0 -1\n")).find("neg.txt:1: radius must be > 0"),
            std::string::npos);
  EXPECT_NE(error_of(write_file("txt.txt", "0 0 zero 1\n")).find("txt.txt:1: column z"),
            std::string::npos);
  EXPECT_NE(error_of(write_file("out.txt", "# L 1 N 2\n0.5 0.5 0.5 0.1\n# c\n0.5 1.5 0.5 0.1\n"))
                .find("out.txt:4: sphere 2 has its centre outside the box: y"),
            std::string::npos);
  EXPECT_NE(error_of(write_file("count.txt", "# L 1 N 3\n0.5 0.5 0.5 0.1\n")).find("declares N 3"),
            std::string::npos);
  EXPECT_NE(error_of(write_file("empty.txt", "# nothing\n")).find("no spheres"), std::string::npos);
  EXPECT_NE(error_of("/nonexistent/file.txt").find("cannot open"), std::string::npos);
}

TEST(SphereFile, ReadsVelocitiesSpinsAndAHeaderBox) {
  const auto path = write_file("motion.txt",
                               "# xlo -1 xhi 1 ylo -2 yhi 2 zlo 0 zhi 5 N 2 density 2650\n"
                               "0 0 1 0.5 1 2 3 4 5 6\n"
                               "0 1 2 0.5 -1 -2 -3 -4 -5 -6\n");
  const gv::SphereSet s = gv::read_sphere_file(path);
  EXPECT_TRUE(s.box_from_file);
  EXPECT_DOUBLE_EQ(s.box.lo[1], -2.0);
  EXPECT_DOUBLE_EQ(s.box.hi[2], 5.0);
  EXPECT_DOUBLE_EQ(*s.density, 2650.0);
  ASSERT_EQ(s.velocity.size(), 2u);
  EXPECT_DOUBLE_EQ(s.velocity[1][2], -3.0);
  EXPECT_DOUBLE_EQ(s.spin[0][0], 4.0);
  const auto seven = write_file("seven.txt", "0 0 0 1 1 2 3\n");
  EXPECT_EQ(gv::read_sphere_file(seven).velocity.size(), 1u);
  EXPECT_TRUE(gv::read_sphere_file(seven).spin.empty());
}

TEST(SphereFile, RejectsMixedColumnCountsAndPartialHeaderBoxes) {
  EXPECT_NE(error_of(write_file("mixed.txt", "0 0 0 1 1 2 3\n1 1 1 1\n"))
                .find("mixed.txt:2: expected 4, 7 or 10 columns"),
            std::string::npos);
  EXPECT_NE(error_of(write_file("five.txt", "0 0 0 1 1\n")).find("five.txt:1: expected 4, 7"),
            std::string::npos);
  EXPECT_NE(error_of(write_file("half.txt", "# xlo 0 xhi 1\n0.5 0.5 0.5 0.1\n"))
                .find("half.txt:1: a header box needs all of xlo"),
            std::string::npos);
}

// What is not a packing a stress path can run on is refused, saying why (issue 25).
TEST(SphereFile, PackingProblemsAreNamed) {
  auto lattice = [](int n, double spacing, double r) {
    std::ostringstream os;
    os << "# xlo 0 xhi " << n * spacing << " ylo 0 yhi " << n * spacing << " zlo 0 zhi "
       << n * spacing << "\n";
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k)
          os << (i + 0.5) * spacing << ' ' << (j + 0.5) * spacing << ' ' << (k + 0.5) * spacing
             << ' ' << r << '\n';
    return os.str();
  };
  const auto ok = gv::read_sphere_file(write_file("lattice.txt", lattice(3, 1.0, 0.5)));
  EXPECT_EQ(gv::packing_problem(ok), "");
  const auto few =
      gv::read_sphere_file(write_file("few.txt", "0.5 0.5 0.5 0.5\n1.5 0.5 0.5 0.5\n"));
  EXPECT_NE(
      gv::packing_problem(few).find("2 spheres: a packing between six plates needs at least 10"),
      std::string::npos);
  const auto deep = gv::read_sphere_file(write_file("deep.txt", lattice(3, 1.0, 0.7)));
  EXPECT_NE(gv::packing_problem(deep).find("overlap by more than 10 %"), std::string::npos);
  std::string flat = "# xlo 0 xhi 20 ylo 0 yhi 20 zlo 0 zhi 1.2\n";
  for (int i = 0; i < 12; ++i) flat += std::to_string(1.0 + i) + " 1 0.6 0.5\n";
  EXPECT_NE(gv::packing_problem(gv::read_sphere_file(write_file("flat.txt", flat)))
                .find("a planar packing has no interior"),
            std::string::npos);
}
