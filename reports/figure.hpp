#pragma once
// Report figures: each is rendered by gnuplot to SVG and ships with the .csv data and the .gp
// script behind it, so a user can restyle it (edit the .gp, run `gnuplot NAME.gp`).
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace grainwave::reports {

// gnuplot `with` styles by role, so that a measurement and the reference it is read against never
// look alike: references are dashed lines drawn first, measurements markers on top.
namespace style {
inline constexpr const char* kReference = "lines lw 2 dt 2";
// Open circles, never joined: a value that was measured but judged not to be the wave.
inline constexpr const char* kFlagged = "points pt 6 ps 1.3";
inline constexpr const char* kMarker = "points pt 9 ps 2";  // one point that matters (a peak)
// Markers joined by a thin line; on a dense series (a stress-strain record) only about 30 of
// its points carry a marker, so the curve stays readable.
std::string measured(std::size_t points);
}  // namespace style

struct Series {
  std::string label;
  std::vector<double> x, y;
  std::string style = "linespoints";  // gnuplot `with` style (see namespace style)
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
  // The left axis' range; unset: gnuplot's autoscale over every left-axis series.
  std::optional<std::pair<double, double>> y_range;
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
