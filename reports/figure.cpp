#include "reports/figure.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <vector>

#include "common/atomic_file.hpp"
#include "common/program.hpp"
#include "reports/dependencies.hpp"

namespace grainwave::reports {
using common::ProgramOutput;
using common::run_program;
namespace {

// gnuplot strings are single-quoted; a quote inside is doubled.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    out += c;
    if (c == '\'') out += '\'';
  }
  return out + "'";
}

std::string csv_header_name(const std::string& s) {
  std::string out;
  for (char c : s) out += (c == ',' || c == '"' || c == '\n') ? '_' : c;
  return out;
}

// Okabe & Ito's colours, told apart with every common colour-vision deficiency; their yellow
// is left out (too faint as a line on white) and their black is kept for guides.
constexpr const char* kLineColours[] = {"#0072B2", "#D55E00", "#009E73",
                                        "#CC79A7", "#E69F00", "#56B4E9"};

// viridis in eight stops: a sequential palette that is perceptually uniform, readable in grey
// and by colour-blind readers (a rainbow is none of these).
constexpr const char* kSequentialPalette =
    "set palette defined (0 '#440154', 1 '#46327e', 2 '#365c8d', 3 '#277f8e', 4 '#1fa187', "
    "5 '#4ac16d', 6 '#a0da39', 7 '#fde725')\n";

std::string line_colours() {
  std::string gp;
  int type = 1;
  for (const char* colour : kLineColours)
    gp += fmt::format("set linetype {} lc rgb '{}' lw 1.5\n", type++, colour);
  return gp + fmt::format("set linetype cycle {}\n", std::size(kLineColours));
}

}  // namespace

std::string style::measured(std::size_t points) {
  if (points <= 40) return "linespoints pt 7 ps 0.6";
  return fmt::format("linespoints pt 7 ps 0.6 pi {}", (points + 29) / 30);
}

RenderedFigure render_figure(const Figure& figure, const std::filesystem::path& dir) {
  if (figure.name.empty()) throw std::invalid_argument("render_figure: figure without a name");
  if (figure.series.empty()) {
    throw std::invalid_argument("render_figure: figure '" + figure.name + "' has no series");
  }
  RenderedFigure out{dir / (figure.name + ".csv"), dir / (figure.name + ".gp"),
                     dir / (figure.name + ".svg")};

  // Data: columns x1,y1,x2,y2,... (x,y,colour for a map series); %.17g keeps every double
  // exactly. first_column[s]: the 1-based column of series s's x.
  std::string csv;
  std::size_t rows = 0;
  std::vector<std::size_t> first_column;
  std::size_t next_column = 1;
  for (std::size_t s = 0; s < figure.series.size(); ++s) {
    const Series& series = figure.series[s];
    if (series.x.size() != series.y.size() ||
        (!series.colour.empty() && series.colour.size() != series.x.size())) {
      throw std::invalid_argument("render_figure: series '" + series.label + "' of '" +
                                  figure.name + "' has columns of different lengths");
    }
    rows = std::max(rows, series.x.size());
    const std::string label = csv_header_name(series.label);
    csv += fmt::format("{}{} x,{} y", s ? "," : "", label, label);
    if (!series.colour.empty()) csv += fmt::format(",{} colour", label);
    first_column.push_back(next_column);
    next_column += series.colour.empty() ? 2 : 3;
  }
  csv += "\n";
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t s = 0; s < figure.series.size(); ++s) {
      const Series& series = figure.series[s];
      const bool map = !series.colour.empty();
      if (s) csv += ",";
      if (r < series.x.size() && std::isfinite(series.x[r]) && std::isfinite(series.y[r]) &&
          (!map || std::isfinite(series.colour[r]))) {
        csv += fmt::format("{:.17g},{:.17g}", series.x[r], series.y[r]);
        if (map) csv += fmt::format(",{:.17g}", series.colour[r]);
      } else {
        csv += map ? ",," : ",";
      }
    }
    csv += "\n";
  }

  std::string gp;
  gp += "# " + figure.title + " — data in " + out.csv.filename().string() + "\n";
  gp += "set terminal svg size 800,560 dynamic enhanced font 'Helvetica,13' background '#ffffff'\n";
  gp += "set output " + quoted(out.svg.filename().string()) + "\n";
  gp += "set datafile separator ','\nset datafile missing ''\n";
  gp += line_colours();
  gp += "set title " + quoted(figure.title) + " noenhanced\n";
  gp += "set xlabel " + quoted(figure.x_label) + " noenhanced\n";
  gp += "set ylabel " + quoted(figure.y_label) + " noenhanced\n";
  const bool any_right = std::any_of(figure.series.begin(), figure.series.end(),
                                     [](const Series& s) { return s.right_axis; });
  if (any_right) {
    gp +=
        "set y2label " + quoted(figure.y2_label) + " noenhanced\nset y2tics\nset ytics nomirror\n";
  }
  const bool any_map = std::any_of(figure.series.begin(), figure.series.end(),
                                   [](const Series& s) { return !s.colour.empty(); });
  if (any_map) {
    gp += kSequentialPalette;
    gp += "set cblabel " + quoted(figure.colour_label) + " noenhanced\n";
  }
  if (figure.equal_axes) gp += "set size ratio -1\n";
  if (figure.log_x) gp += "set logscale x\n";
  if (figure.log_y) gp += "set logscale y\n";
  if (figure.y_range)
    gp += fmt::format("set yrange [{:.17g}:{:.17g}]\n", figure.y_range->first,
                      figure.y_range->second);
  // The key below the plot: beside it, long labels would take half the width from the data.
  gp += "set grid\nset key outside bottom center horizontal noenhanced\n";
  gp += "plot ";
  for (std::size_t s = 0; s < figure.series.size(); ++s) {
    const Series& series = figure.series[s];
    const std::size_t c = first_column[s];
    const std::string columns = series.colour.empty() ? fmt::format("{}:{}", c, c + 1)
                                                      : fmt::format("{}:{}:{}", c, c + 1, c + 2);
    gp += fmt::format("{}{} skip 1 using {} with {} title {}{}", s ? ", \\\n     " : "",
                      s ? "''" : quoted(out.csv.filename().string()), columns, series.style,
                      quoted(series.label), series.right_axis ? " axes x1y2" : "");
  }
  gp += "\n";

  common::write_file_atomically(out.csv, csv);
  common::write_file_atomically(out.script, gp);

  // gnuplot runs in the figure folder so the script's relative paths work when re-run by hand.
  const common::ProgramOutput run =
      common::run_program({gnuplot_path(), out.script.filename().string()}, dir);
  if (run.status != 0 || !std::filesystem::exists(out.svg)) {
    throw std::runtime_error("gnuplot failed on " + out.script.string() + ": " + run.text);
  }
  return out;
}

}  // namespace grainwave::reports
