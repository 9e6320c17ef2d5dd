// Atomic result files (common/atomic_file.hpp): the content lands whole, parent folders are made,
// a failure names the path and leaves no temporary file behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "common/atomic_file.hpp"
#include "tests/file_support.hpp"

namespace {

namespace fs = std::filesystem;

using grainwave::testing::read_text;

TEST(AtomicFile, WritesTheWholeContentAndReplacesTheOldFile) {
  const fs::path dir = fs::temp_directory_path() / "grainwave-test-atomic-file";
  fs::remove_all(dir);
  const fs::path file = dir / "a" / "b" / "table.csv";
  grainwave::common::write_file_atomically(file, "x,y\n1,2\n");
  EXPECT_EQ(read_text(file), "x,y\n1,2\n");
  grainwave::common::write_file_atomically(file, "x\n");
  EXPECT_EQ(read_text(file), "x\n");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(file.parent_path())) ++entries;
  EXPECT_EQ(entries, 1);  // no temporary left beside it
  fs::remove_all(dir);
}

TEST(AtomicFile, FailureNamesThePathAndLeavesNoTemporary) {
  const fs::path dir = fs::temp_directory_path() / "grainwave-test-atomic-file-fail";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path target = dir / "occupied";
  fs::create_directories(target / "child");  // a non-empty folder cannot be renamed over
  try {
    grainwave::common::write_file_atomically(target, "data");
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("occupied"), std::string::npos) << e.what();
  }
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1);  // just the folder that was there
  fs::remove_all(dir);
}

}  // namespace
