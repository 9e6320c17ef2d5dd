#pragma once
// Report figures: each is rendered by gnuplot to SVG and ships with the .csv data and the .gp
// script behind it, so a user can restyle it (edit the .gp, run `gnuplot NAME.gp`).
#include <filesystem>
#include <string>
#include <vector>

namespace grainwave::reports {

struct Series {
  std::string label;
  std::vector<double> x, y;
  std::string style = "linespoints";  // gnuplot `with` style: lines, points, linespoints
  bool right_axis = false;            // plot against the y2 axis
  // A map: the colour of each point (x, y) from the palette, e.g. a strain field over a slice.
  // Empty for an ordinary series; when given, as long as x and drawn `with points palette`.
  std::vector<double> colour;
};

struct Figure {
  std::string name;  // file stem: NAME.csv, NAME.gp, NAME.svg
  std::string title;
  std::string x_label, y_label, y2_label;
  std::string colour_label;  // the palette's colour box, for series with a colour column
  bool equal_axes = false;   // one unit is as long on x as on y (a map of a slice)
  bool log_x = false, log_y = false;
  std::vector<Series> series;
};

struct RenderedFigure {
  std::filesystem::path csv, script, svg;
};

// Writes NAME.csv (one x,y column pair per series, x,y,colour for a map series, blank where a
// series is shorter), NAME.gp
// and NAME.svg into `dir`. Throws std::runtime_error if gnuplot fails (its message included).
RenderedFigure render_figure(const Figure& figure, const std::filesystem::path& dir);

}  // namespace grainwave::reports
