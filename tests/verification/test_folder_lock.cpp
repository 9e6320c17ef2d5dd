// One writer per results folder (issue 25: two cases on one --out both exited 0 and left a folder
// mixing both).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/cli_support.hpp"
#include "tests/file_support.hpp"
#include "verification/folder_lock.hpp"

namespace gv = grainwave::verification;

TEST(FolderLock, SecondWriterIsRefusedNamingTheHolderUntilTheFirstEnds) {
  const auto dir = grainwave::testing::empty_temp_dir("grainwave-test-lock");
  {
    const gv::FolderLock first(dir);
    try {
      const gv::FolderLock second(dir);
      FAIL() << "two writers on one folder";
    } catch (const gv::FolderInUse& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("is in use by another grainwave run (pid "), std::string::npos) << what;
      EXPECT_NE(what.find(dir.string()), std::string::npos) << what;
    }
  }
  EXPECT_NO_THROW(gv::FolderLock again(dir));  // released with the first
}

TEST(FolderLock, VerifyAndRunRefuseAFolderAnotherRunHolds) {
  const auto dir = grainwave::testing::empty_temp_dir("grainwave-test-lock-cli");
  const gv::FolderLock held(dir);
  const std::vector<std::string> commands{
      "verify contact-laws --out ",
      "run " + std::string(GRAINWAVE_CASES_DIR) + "/hydrostatic-15MPa.yaml --out "};
  for (const std::string& command : commands) {
    const auto r = grainwave::testing::run_grainwave(command + dir.string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("is in use by another grainwave run"), std::string::npos) << r.output;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "checks.json"));  // nothing was written
}
