// The specimen cache trusts an entry only when its spheres match their checksum (issue 25: an
// edited cache entry was trusted).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/file_support.hpp"
#include "verification/specimen_cache.hpp"

namespace gv = grainwave::verification;
namespace gd = grainwave::dem;
namespace lab = grainwave::lab;

namespace {

lab::Specimen two_spheres() {
  lab::Specimen s;
  s.position = {{1e-3, 1e-3, 1e-3}, {2e-3, 1e-3, 1e-3}};
  s.radius = {0.5e-3, 0.5e-3};
  s.box.lo = gd::Vec3::Zero();
  s.box.hi = gd::Vec3::Constant(3e-3);
  return s;
}

}  // namespace

TEST(SpecimenCache, EntryRoundTripsAndAnEditedOneIsRefusedSayingWhy) {
  const auto cache = grainwave::testing::empty_temp_dir("grainwave-test-cache-edit");
  gv::store_cached_specimen(cache, 42, "two spheres", two_spheres());
  std::string why;
  const auto back = gv::load_cached_specimen(cache, 42, "two spheres", &why);
  ASSERT_TRUE(back.has_value()) << why;
  EXPECT_EQ(back->radius, two_spheres().radius);
  EXPECT_EQ(back->position[1], two_spheres().position[1]);

  // One digit of one radius changed, the file otherwise intact and parseable.
  const auto file = gv::specimen_cache_entry(cache, 42) / "specimen.txt";
  std::stringstream text;
  text << std::ifstream(file).rdbuf();
  std::string edited = text.str();
  const auto at = edited.rfind("0.0005");
  ASSERT_NE(at, std::string::npos);
  edited.replace(at, 6, "0.0006");
  std::ofstream(file, std::ios::trunc) << edited;
  why.clear();
  EXPECT_FALSE(gv::load_cached_specimen(cache, 42, "two spheres", &why).has_value());
  EXPECT_NE(why.find("does not match its checksum"), std::string::npos) << why;
  EXPECT_NE(why.find(gv::specimen_cache_entry(cache, 42).string()), std::string::npos) << why;

  why.clear();
  EXPECT_FALSE(gv::load_cached_specimen(cache, 7, "two spheres", &why).has_value());
  EXPECT_TRUE(why.empty()) << why;  // no entry at all: nothing wrong to say
}
