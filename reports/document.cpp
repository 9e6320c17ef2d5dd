#include "reports/document.hpp"

#include <cctype>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/atomic_file.hpp"

namespace grainwave::reports {
namespace {

std::string html_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// (Cells are appended piecewise: GCC 12 -O3 gives a false -Wrestrict on " " + std::string.)
std::string md_cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n')
      out += ' ';
    else
      out += c;
  }
  return out;
}

std::string read_svg(const std::filesystem::path& p) {
  std::ifstream in(p);
  if (!in) throw std::runtime_error("report: cannot read figure " + p.string());
  std::stringstream s;
  s << in.rdbuf();
  std::string svg = s.str();
  // Drop the XML prolog and doctype so the SVG can sit inside HTML.
  const auto start = svg.find("<svg");
  return start == std::string::npos ? svg : svg.substr(start);
}

constexpr const char* kStyle = R"(body{font-family:Helvetica,Arial,sans-serif;max-width:1100px;
margin:2em auto;padding:0 1em;color:#222}h1{font-size:1.8em}h2{border-bottom:1px solid #ccc;
padding-bottom:.2em;margin-top:2em}table{border-collapse:collapse;margin:1em 0;font-size:.92em}
th,td{border:1px solid #bbb;padding:.3em .6em;text-align:left}
th{background:#eee}table{max-width:100%}figure svg{max-width:100%;height:auto}
tr.pass td{background:#eaf7ea}tr.fail td{background:#fbe3e3}figure{margin:1.5em 0}
figcaption{font-size:.9em;color:#555}.subtitle{color:#666}.verdict-pass{color:#1a7f1a}
.verdict-fail{color:#b00020}nav ul{columns:2;font-size:.92em})";

// The first cell of a table row, linked where the table says.
std::string md_first_cell(const Table& t, std::size_t r) {
  const std::string text = md_cell(t.rows[r].empty() ? "" : t.rows[r][0]);
  return r < t.row_links.size() && !t.row_links[r].empty()
             ? "[" + text + "](" + t.row_links[r] + ")"
             : text;
}

// An escaped cell text in which a long identifier may wrap after '_', '/', '@' and a '.' that
// follows a letter (plates_over_interior_volumetric_strain, hydrostatic.k-gap-grows; a browser
// already wraps after '-'), so no table widens the page past the window, while a short word or
// a number (0.987) never breaks.
std::string breakable(const std::string& escaped) {
  std::string out;
  for (std::size_t i = 0; i < escaped.size(); ++i) {
    out += escaped[i];
    const char c = escaped[i];
    const bool after_letter = i > 0 && std::isalpha(static_cast<unsigned char>(escaped[i - 1]));
    if (c == '_' || c == '/' || c == '@' || (c == '.' && after_letter)) out += "<wbr>";
  }
  return out;
}

std::string html_cell(const Table& t, std::size_t r, std::size_t c) {
  const std::string text = breakable(html_escape(t.rows[r][c]));
  if (c != 0 || r >= t.row_links.size() || t.row_links[r].empty()) return text;
  return "<a href=\"" + html_escape(t.row_links[r]) + "\">" + text + "</a>";
}

}  // namespace

std::string section_anchor(const std::string& title) {
  std::string out;
  for (unsigned char c : title) {
    if (std::isalnum(c) || c == '-' || c == '_')
      out += static_cast<char>(std::tolower(c));
    else if (c == ' ')
      out += '-';
  }
  return out;
}

std::string to_markdown(const Document& doc, const std::filesystem::path& base) {
  std::string md = "# " + doc.title + "\n\n";
  if (!doc.subtitle.empty()) md += "*" + doc.subtitle + "*\n\n";
  for (std::size_t i = 0; i < doc.sections.size(); ++i) {
    const Section& section = doc.sections[i];
    if (doc.contents && i == doc.contents_after) {
      md += "## Contents\n\n";
      for (std::size_t j = doc.contents_after; j < doc.sections.size(); ++j)
        md += "- [" + doc.sections[j].title + "](#" + section_anchor(doc.sections[j].title) + ")\n";
      md += "\n";
    }
    md += "## " + section.title + "\n\n";
    for (const Block& block : section.blocks) {
      if (const auto* p = std::get_if<Paragraph>(&block)) {
        md += p->text + "\n\n";
      } else if (const auto* t = std::get_if<Table>(&block)) {
        if (!t->caption.empty()) md += "**" + t->caption + "**\n\n";
        md += "|";
        for (const auto& h : t->header) md.append(" ").append(md_cell(h)).append(" |");
        md += "\n|";
        for (std::size_t i = 0; i < t->header.size(); ++i) md += "---|";
        md += "\n";
        for (std::size_t r = 0; r < t->rows.size(); ++r) {
          md += "|";
          for (std::size_t c = 0; c < t->rows[r].size(); ++c)
            md.append(" ")
                .append(c == 0 ? md_first_cell(*t, r) : md_cell(t->rows[r][c]))
                .append(" |");
          md += "\n";
        }
        md += "\n";
      } else if (const auto* f = std::get_if<FigureBlock>(&block)) {
        const std::string rel = std::filesystem::relative(f->svg, base).generic_string();
        md += "![" + md_cell(f->caption) + "](" + rel + ")\n\n*" + f->caption + "*\n\n";
      }
    }
  }
  return md;
}

std::string to_html(const Document& doc) {
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" +
                  html_escape(doc.title) + "</title><style>" + kStyle + "</style></head><body>\n";
  h += "<h1>" + html_escape(doc.title) + "</h1>\n";
  if (!doc.subtitle.empty()) h += "<p class=\"subtitle\">" + html_escape(doc.subtitle) + "</p>\n";
  for (std::size_t i = 0; i < doc.sections.size(); ++i) {
    const Section& section = doc.sections[i];
    if (doc.contents && i == doc.contents_after) {
      h += "<nav><h2 id=\"contents\">Contents</h2><ul>\n";
      for (std::size_t j = doc.contents_after; j < doc.sections.size(); ++j)
        h += "<li><a href=\"#" + section_anchor(doc.sections[j].title) + "\">" +
             html_escape(doc.sections[j].title) + "</a></li>\n";
      h += "</ul></nav>\n";
    }
    h += "<h2 id=\"" + section_anchor(section.title) + "\">" + html_escape(section.title) +
         "</h2>\n";
    for (const Block& block : section.blocks) {
      if (const auto* p = std::get_if<Paragraph>(&block)) {
        h += "<p>" + html_escape(p->text) + "</p>\n";
      } else if (const auto* t = std::get_if<Table>(&block)) {
        h += "<table>";
        if (!t->caption.empty()) h += "<caption>" + html_escape(t->caption) + "</caption>";
        h += "<tr>";
        for (const auto& c : t->header) h += "<th>" + html_escape(c) + "</th>";
        h += "</tr>\n";
        for (std::size_t r = 0; r < t->rows.size(); ++r) {
          const std::string cls = r < t->row_classes.size() ? t->row_classes[r] : "";
          h += cls.empty() ? "<tr>" : "<tr class=\"" + html_escape(cls) + "\">";
          for (std::size_t c = 0; c < t->rows[r].size(); ++c)
            h += "<td>" + html_cell(*t, r, c) + "</td>";
          h += "</tr>\n";
        }
        h += "</table>\n";
      } else if (const auto* f = std::get_if<FigureBlock>(&block)) {
        h += "<figure>" + read_svg(f->svg) + "<figcaption>" + html_escape(f->caption) +
             "</figcaption></figure>\n";
      }
    }
  }
  return h + "</body></html>\n";
}

void write_report(const Document& doc, const std::filesystem::path& dir) {
  common::write_file_atomically(dir / "index.html", to_html(doc));
  common::write_file_atomically(dir / "report.md", to_markdown(doc, dir));
}

}  // namespace grainwave::reports
