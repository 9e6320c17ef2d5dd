#pragma once
// A report as plain data — sections of paragraphs, tables and figures — rendered twice: to a
// self-contained HTML page (figures inlined as SVG) and to Markdown (figures linked).
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

namespace grainwave::reports {

struct Paragraph {
  std::string text;
};

struct Table {
  std::string caption;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  // Row classes for HTML (e.g. "pass" / "fail"); empty or one per row.
  std::vector<std::string> row_classes;
  // Where each row's first cell links to ("#case-x", a section_anchor); empty or one per row.
  std::vector<std::string> row_links{};
};

struct FigureBlock {
  std::filesystem::path svg;  // rendered file (see figure.hpp)
  std::string caption;
};

using Block = std::variant<Paragraph, Table, FigureBlock>;

struct Section {
  std::string title;
  std::vector<Block> blocks;
};

struct Document {
  std::string title;
  std::string subtitle;  // provenance line: version, commit, date, suite
  std::vector<Section> sections;
  // Sections listed (linked) under the title, after the first `contents_after` sections.
  bool contents = true;
  std::size_t contents_after = 0;
};

// The anchor of a section title, as GitHub makes it for Markdown headings (lowercase; letters,
// digits, '-' and '_' kept, spaces to '-', the rest dropped), used as the HTML id too, so one
// link works in both renderings: "Case triaxial-5MPa" -> "case-triaxial-5mpa".
std::string section_anchor(const std::string& title);

// Markdown; figures are linked relative to `base` (the folder report.md is written to).
std::string to_markdown(const Document& doc, const std::filesystem::path& base);
// One self-contained HTML page: styles inline, SVG figures embedded.
std::string to_html(const Document& doc);

// Writes DIR/index.html and DIR/report.md atomically.
void write_report(const Document& doc, const std::filesystem::path& dir);

}  // namespace grainwave::reports
