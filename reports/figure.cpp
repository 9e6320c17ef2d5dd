#include "reports/figure.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "reports/dependencies.hpp"
#include "verification/atomic_file.hpp"

namespace grainwave::reports {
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

}  // namespace

RenderedFigure render_figure(const Figure& figure, const std::filesystem::path& dir) {
  if (figure.name.empty()) throw std::invalid_argument("render_figure: figure without a name");
  if (figure.series.empty()) {
    throw std::invalid_argument("render_figure: figure '" + figure.name + "' has no series");
  }
  RenderedFigure out{dir / (figure.name + ".csv"), dir / (figure.name + ".gp"),
                     dir / (figure.name + ".svg")};

  // Data: columns x1,y1,x2,y2,...; %.17g keeps every double exactly.
  std::string csv;
  std::size_t rows = 0;
  for (std::size_t s = 0; s < figure.series.size(); ++s) {
    const Series& series = figure.series[s];
    if (series.x.size() != series.y.size()) {
      throw std::invalid_argument("render_figure: series '" + series.label + "' of '" +
                                  figure.name + "' has x and y of different lengths");
    }
    rows = std::max(rows, series.x.size());
    const std::string label = csv_header_name(series.label);
    csv += fmt::format("{}{} x,{} y", s ? "," : "", label, label);
  }
  csv += "\n";
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t s = 0; s < figure.series.size(); ++s) {
      const Series& series = figure.series[s];
      if (s) csv += ",";
      if (r < series.x.size() && std::isfinite(series.x[r]) && std::isfinite(series.y[r])) {
        csv += fmt::format("{:.17g},{:.17g}", series.x[r], series.y[r]);
      } else {
        csv += ",";
      }
    }
    csv += "\n";
  }

  std::string gp;
  gp += "# " + figure.title + " — data in " + out.csv.filename().string() + "\n";
  gp += "set terminal svg size 800,520 dynamic enhanced font 'Helvetica,13' background '#ffffff'\n";
  gp += "set output " + quoted(out.svg.filename().string()) + "\n";
  gp += "set datafile separator ','\nset datafile missing ''\n";
  gp += "set title " + quoted(figure.title) + " noenhanced\n";
  gp += "set xlabel " + quoted(figure.x_label) + " noenhanced\n";
  gp += "set ylabel " + quoted(figure.y_label) + " noenhanced\n";
  const bool any_right = std::any_of(figure.series.begin(), figure.series.end(),
                                     [](const Series& s) { return s.right_axis; });
  if (any_right) {
    gp +=
        "set y2label " + quoted(figure.y2_label) + " noenhanced\nset y2tics\nset ytics nomirror\n";
  }
  if (figure.log_x) gp += "set logscale x\n";
  if (figure.log_y) gp += "set logscale y\n";
  gp += "set grid\nset key outside right top noenhanced\n";
  gp += "plot ";
  for (std::size_t s = 0; s < figure.series.size(); ++s) {
    const Series& series = figure.series[s];
    gp += fmt::format("{}{} skip 1 using {}:{} with {} title {}{}", s ? ", \\\n     " : "",
                      s ? "''" : quoted(out.csv.filename().string()), 2 * s + 1, 2 * s + 2,
                      series.style, quoted(series.label), series.right_axis ? " axes x1y2" : "");
  }
  gp += "\n";

  verification::write_file_atomically(out.csv, csv);
  verification::write_file_atomically(out.script, gp);

  // gnuplot runs in the figure folder so the script's relative paths work when re-run by hand.
  const std::string command = "cd '" + dir.string() + "' && '" + gnuplot_path() + "' '" +
                              out.script.filename().string() + "' 2>&1";
  const CommandOutput run = run_command(command);
  if (run.status != 0 || !std::filesystem::exists(out.svg)) {
    throw std::runtime_error("gnuplot failed on " + out.script.string() + ": " + run.text);
  }
  return out;
}

}  // namespace grainwave::reports
