// No file of the project cites a document the repository does not hold (issue 20): the theory
// is docs/theory.md, the case keys docs/case-keys.md; the workspace's planning documents are not
// shipped, so nothing may point to them.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path kRoot = GRAINWAVE_SOURCE_DIR;

std::vector<fs::path> project_text_files() {
  std::vector<fs::path> out;
  for (const char* dir : {"dem", "analytic", "signal", "verification", "reports", "tests", "bench",
                          "scripts", "cmake", "docs", ".ci"}) {
    if (!fs::exists(kRoot / dir)) continue;
    for (const auto& e : fs::recursive_directory_iterator(kRoot / dir)) {
      if (!e.is_regular_file() || e.path().string().find("/corpus/") != std::string::npos) continue;
      const std::string ext = e.path().extension().string();
      if (ext == ".cpp" || ext == ".hpp" || ext == ".yaml" || ext == ".md" || ext == ".sh" ||
          ext == ".cmake" || ext == ".py" || ext == ".txt" || ext.empty())
        out.push_back(e.path());
    }
  }
  for (const char* f : {"README.md", "Makefile", "CMakeLists.txt", "CMakePresets.json"})
    if (fs::exists(kRoot / f)) out.push_back(kRoot / f);
  return out;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(CitedDocuments, NoFileCitesADocumentOutsideTheRepository) {
  // Spelled in pieces so that this file does not cite them itself.
  const std::vector<std::string> outside{
      std::string("physics") + ".md", std::string("DESIGN") + ".md", std::string("STYLE") + ".md",
      std::string("BENCH") + ".md", std::string("../") + "shared"};
  const auto files = project_text_files();
  EXPECT_GT(files.size(), 100u);
  for (const fs::path& f : files) {
    const std::string text = read_text(f);
    for (const std::string& name : outside)
      EXPECT_EQ(text.find(name), std::string::npos)
          << fs::relative(f, kRoot).string() << " cites " << name;
  }
}

namespace {

// "docs/<name>.md" anywhere in a file, the name of letters, digits, '_', '.', '-'.
std::vector<std::string> cited_docs(const std::string& text) {
  std::vector<std::string> out;
  const auto is_name = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-';
  };
  for (std::size_t at = text.find("docs/"); at != std::string::npos;
       at = text.find("docs/", at + 5)) {
    std::size_t end = at + 5;
    while (end < text.size() && is_name(text[end])) ++end;
    const std::string name = text.substr(at + 5, end - at - 5);
    if (name.size() > 3 && name.compare(name.size() - 3, 3, ".md") == 0) out.push_back(name);
  }
  return out;
}

}  // namespace

TEST(CitedDocuments, EveryCitedDocsFileExists) {
  int citations = 0;
  for (const fs::path& f : project_text_files()) {
    for (const std::string& name : cited_docs(read_text(f))) {
      ++citations;
      EXPECT_TRUE(fs::exists(kRoot / "docs" / name))
          << fs::relative(f, kRoot).string() << " cites docs/" << name;
    }
  }
  EXPECT_GT(citations, 100);
}
