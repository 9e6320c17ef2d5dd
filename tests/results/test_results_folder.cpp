// The results schema: checks pass or fail by their stated rule and round-trip through
// checks.json; stage tables round-trip exactly through CSV.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "results/results_folder.hpp"

namespace gres = grainwave::results;

TEST(Check, PassRules) {
  gres::Check c{"lattice.vp", "fcc", "Vp (m/s)", 2750.0, 2739.0, gres::Check::Kind::relative,
                0.01,         ""};
  EXPECT_TRUE(c.pass());  // 0.40 % off, 1 % allowed
  c.measured = 2770.0;    // 1.13 % off
  EXPECT_FALSE(c.pass());
  c.kind = gres::Check::Kind::at_least;
  c.expected = 0.95;
  c.tolerance = 0.0;
  c.measured = 0.949;
  EXPECT_FALSE(c.pass());
  c.measured = 0.95;
  EXPECT_TRUE(c.pass());
  c.kind = gres::Check::Kind::at_most;
  c.expected = 0.005;
  c.measured = 0.0049;
  EXPECT_TRUE(c.pass());
  c.measured = std::numeric_limits<double>::quiet_NaN();  // nothing measured is a failure
  EXPECT_FALSE(c.pass());
  EXPECT_EQ(c.expectation(), "≤ 0.005");
}

TEST(Check, RoundTripsThroughChecksJson) {
  const auto file = std::filesystem::path(::testing::TempDir()) / "res" / "checks.json";
  std::vector<gres::Check> in{
      {"a", "case1", "K (GPa)", 4.93, 4.94, gres::Check::Kind::relative, 0.01, "K_dyn vs EMT"},
      {"b", "case2", "R2", std::numeric_limits<double>::quiet_NaN(), 0.95,
       gres::Check::Kind::at_least, 0.0, "1/P linear"}};
  gres::write_checks(file, in);
  const auto out = gres::read_checks(file);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].detail, "K_dyn vs EMT");
  EXPECT_DOUBLE_EQ(out[0].measured, 4.93);
  EXPECT_TRUE(out[0].pass());
  EXPECT_TRUE(std::isnan(out[1].measured));
  EXPECT_FALSE(out[1].pass());
}

TEST(StageTable, RoundTripsExactlyWithBlanksForNotMeasured) {
  gres::StageTable t({"stage", "sigma_m_MPa", "K_static_GPa"});
  t.add_row({0, 0.1, std::numeric_limits<double>::quiet_NaN()});
  t.add_row({1, 1.0 / 3.0, 2.718281828459045});
  const std::string csv = t.to_csv();
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "stage,sigma_m_MPa,K_static_GPa");
  EXPECT_NE(csv.find("\n0,0.10000000000000001,\n"), std::string::npos) << csv;
  const gres::StageTable back = gres::StageTable::from_csv(csv, "stages.csv");
  EXPECT_EQ(back.rows(), 2u);
  EXPECT_EQ(back.column("sigma_m_MPa")[1], 1.0 / 3.0);  // bitwise
  EXPECT_TRUE(std::isnan(back.column("K_static_GPa")[0]));
  EXPECT_THROW(back.column("nope"), std::out_of_range);
  EXPECT_THROW(t.add_row({1, 2}), std::invalid_argument);
  EXPECT_THROW(gres::StageTable::from_csv("a,b\n1,x\n", "s.csv"), std::runtime_error);
  EXPECT_THROW(gres::StageTable::from_csv("a,b\n1,2,3\n", "s.csv"), std::runtime_error);
}

// A table saved with CRLF line ends reads as the same table (it failed on "'' is not a
// number"); a folder or a device given as a table is refused as not a regular file.
TEST(StageTable, ReadsCrlfAndRefusesWhatIsNotAFile) {
  const gres::StageTable t = gres::StageTable::from_csv("# note\r\na,b\r\n1,\r\n3,4\r\n", "s.csv");
  EXPECT_EQ(t.columns().back(), "b");
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_TRUE(std::isnan(t.column("b")[0]));
  EXPECT_EQ(t.column("b")[1], 4.0);
  const std::filesystem::path folder =
      std::filesystem::path(::testing::TempDir()) / "stages_folder" / "stages.csv";
  std::filesystem::create_directories(folder);
  for (const std::filesystem::path& p : {folder, std::filesystem::path("/dev/zero")}) {
    try {
      gres::StageTable::read(p);
      ADD_FAILURE() << p << ": expected an error";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
    }
  }
}
