#include "verification/sphere_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <string_view>
#include <utility>

#include "common/atomic_file.hpp"

namespace grainwave::verification {
namespace {

[[noreturn]] void fail(const std::string& path, std::size_t line, const std::string& what) {
  throw SphereFileError(path + ":" + std::to_string(line) + ": " + what);
}

std::vector<std::string_view> split(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == ',' || s[i] == '\r')) ++i;
    std::size_t j = i;
    while (j < s.size() && s[j] != ' ' && s[j] != '\t' && s[j] != ',' && s[j] != '\r') ++j;
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

bool parse_double(std::string_view token, double& value) {
  auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  return ec == std::errc() && ptr == token.data() + token.size();
}

// The header `# L .. | xlo .. zhi .., N .., density ..` (key–value pairs); a comment whose
// pairs do not parse is free text.
void read_header(std::string_view comment, const std::string& path, std::size_t line_no,
                 SphereSet& s) {
  static constexpr std::array<const char*, 6> kFaces{"xlo", "xhi", "ylo", "yhi", "zlo", "zhi"};
  std::array<std::optional<double>, 6> face;
  const auto tokens = split(comment);
  for (std::size_t k = 0; k + 1 < tokens.size(); k += 2) {
    double v = 0.0;
    if (!parse_double(tokens[k + 1], v)) break;  // free-text comment, not a header
    if (tokens[k] == "L") {
      if (!(v > 0.0) || !std::isfinite(v)) fail(path, line_no, "box edge L must be > 0");
      s.box.lo = {0, 0, 0};
      s.box.hi = {v, v, v};
      s.box_from_file = true;
    } else if (tokens[k] == "N") {
      if (!(v >= 1.0) || !(v <= 1e9) || v != std::floor(v))
        fail(path, line_no, "N must be a count from 1 to 1e9");
      s.declared_count = static_cast<std::size_t>(v);
    } else if (tokens[k] == "density") {
      if (!(v > 0.0) || !std::isfinite(v)) fail(path, line_no, "density must be > 0 (kg/m3)");
      s.density = v;
    }
    for (std::size_t f = 0; f < kFaces.size(); ++f)
      if (tokens[k] == kFaces[f]) {
        if (!std::isfinite(v)) fail(path, line_no, std::string(kFaces[f]) + " must be finite");
        face[f] = v;
      }
  }
  const auto given = std::count_if(face.begin(), face.end(), [](auto& f) { return f.has_value(); });
  if (given == 0) return;
  if (given != 6 || s.box_from_file)
    fail(path, line_no, "a header box needs all of xlo xhi ylo yhi zlo zhi (metres), or L alone");
  for (int a = 0; a < 3; ++a) {
    s.box.lo[a] = *face[2 * a];
    s.box.hi[a] = *face[2 * a + 1];
  }
  s.box_from_file = true;
}

// One sphere line of 4, 7 or 10 numbers, the same count as the file's first sphere line.
void read_sphere_line(const std::vector<std::string_view>& tokens, const std::string& path,
                      std::size_t line_no, SphereSet& s) {
  const std::size_t first =
      s.r.empty() ? tokens.size() : 4 + 3 * (!s.velocity.empty()) + 3 * (!s.spin.empty());
  if ((tokens.size() != 4 && tokens.size() != 7 && tokens.size() != 10) || tokens.size() != first) {
    fail(path, line_no,
         "expected 4, 7 or 10 columns `x y z r [vx vy vz [wx wy wz]]` (m, m/s, rad/s), the same "
         "on every line (" +
             std::to_string(first) + " on the first), found " + std::to_string(tokens.size()));
  }
  static constexpr std::array<const char*, 10> kColumn{"x",  "y",  "z",  "r",  "vx",
                                                       "vy", "vz", "wx", "wy", "wz"};
  std::array<double, 10> v{};
  for (std::size_t c = 0; c < tokens.size(); ++c) {
    if (!parse_double(tokens[c], v[c]) || !std::isfinite(v[c])) {
      fail(path, line_no,
           std::string("column ") + kColumn[c] + " is not a finite number: '" +
               std::string(tokens[c]) + "'");
    }
  }
  if (!(v[3] > 0.0)) fail(path, line_no, "radius must be > 0, got " + std::string(tokens[3]));
  s.x.push_back(v[0]);
  s.y.push_back(v[1]);
  s.z.push_back(v[2]);
  s.r.push_back(v[3]);
  if (tokens.size() >= 7) s.velocity.push_back({v[4], v[5], v[6]});
  if (tokens.size() == 10) s.spin.push_back({v[7], v[8], v[9]});
}

AxisBox bounding_box(const SphereSet& s) {
  AxisBox b;
  b.lo.fill(std::numeric_limits<double>::max());
  b.hi.fill(-std::numeric_limits<double>::max());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const std::array<double, 3> c{s.x[i], s.y[i], s.z[i]};
    for (int a = 0; a < 3; ++a) {
      b.lo[a] = std::min(b.lo[a], c[a] - s.r[i]);
      b.hi[a] = std::max(b.hi[a], c[a] + s.r[i]);
    }
  }
  return b;
}

// Centres must lie inside the box (spheres may press into a wall, as in a compacted packing).
void check_inside(const SphereSet& s, const std::vector<std::size_t>& line_of,
                  const std::string& path) {
  for (int a = 0; a < 3; ++a) {
    if (!(s.box.hi[a] > s.box.lo[a]))
      throw SphereFileError(path + ": box has zero or negative size");
  }
  for (std::size_t i = 0; i < s.size(); ++i) {
    const std::array<double, 3> c{s.x[i], s.y[i], s.z[i]};
    for (int a = 0; a < 3; ++a) {
      if (c[a] < s.box.lo[a] || c[a] > s.box.hi[a]) {
        std::ostringstream msg;
        msg << "sphere " << i + 1 << " has its centre outside the box: "
            << "xyz"[a] << " = " << c[a] << " not in [" << s.box.lo[a] << ", " << s.box.hi[a]
            << "]";
        fail(path, line_of[i], msg.str());
      }
    }
  }
}

}  // namespace

SphereSet read_sphere_file(const std::string& path, const std::optional<AxisBox>& box) {
  std::ifstream in(path);
  if (!in) throw SphereFileError(path + ": cannot open sphere file");
  SphereSet s;
  s.source = path;
  std::string text;
  std::size_t line_no = 0;
  std::vector<std::size_t> line_of;  // file line of each sphere, for messages
  bool seen_header = false;
  while (std::getline(in, text)) {
    ++line_no;
    std::string_view line(text);
    const std::size_t hash = line.find('#');
    if (hash != std::string_view::npos) {
      if (!seen_header && s.r.empty()) {
        seen_header = true;
        read_header(line.substr(hash + 1), path, line_no, s);
      }
      line = line.substr(0, hash);
    }
    const auto tokens = split(line);
    if (tokens.empty()) continue;
    read_sphere_line(tokens, path, line_no, s);
    line_of.push_back(line_no);
  }
  if (s.r.empty()) throw SphereFileError(path + ": no spheres (expected lines `x y z r`)");
  if (s.declared_count && *s.declared_count != s.r.size()) {
    fail(path, 1,
         "header declares N " + std::to_string(*s.declared_count) + " spheres, file has " +
             std::to_string(s.r.size()));
  }
  if (box) {
    s.box = *box;
    s.box_from_file = false;
  } else if (!s.box_from_file) {
    s.box = bounding_box(s);  // no box anywhere: the spheres' own
  }
  check_inside(s, line_of, path);
  return s;
}

namespace {

// The first pair (i < j) overlapping by more than `fraction` of the smaller radius, by a cell
// grid of edge 2 r_max; {-1, -1} if none.
std::pair<long, long> deep_overlap(const SphereSet& s, double fraction) {
  const double r_max = *std::max_element(s.r.begin(), s.r.end());
  const double cell = 2.0 * r_max;
  std::map<std::array<long, 3>, std::vector<std::size_t>> grid;
  auto key = [&](std::size_t i) {
    return std::array<long, 3>{static_cast<long>(std::floor((s.x[i] - s.box.lo[0]) / cell)),
                               static_cast<long>(std::floor((s.y[i] - s.box.lo[1]) / cell)),
                               static_cast<long>(std::floor((s.z[i] - s.box.lo[2]) / cell))};
  };
  for (std::size_t i = 0; i < s.size(); ++i) grid[key(i)].push_back(i);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto k = key(i);
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz) {
          const auto it = grid.find({k[0] + dx, k[1] + dy, k[2] + dz});
          if (it == grid.end()) continue;
          for (std::size_t j : it->second) {
            if (j <= i) continue;
            const double d = std::hypot(s.x[i] - s.x[j], s.y[i] - s.y[j], s.z[i] - s.z[j]);
            if (s.r[i] + s.r[j] - d > fraction * std::min(s.r[i], s.r[j]))
              return {static_cast<long>(i), static_cast<long>(j)};
          }
        }
  }
  return {-1, -1};
}

}  // namespace

std::string packing_problem(const SphereSet& s) {
  std::ostringstream why;
  if (s.size() < 10) {
    why << s.size() << " spheres: a packing between six plates needs at least 10";
    return why.str();
  }
  const double r_max = *std::max_element(s.r.begin(), s.r.end());
  double box = 1.0, solid = 0.0;
  for (int a = 0; a < 3; ++a) {
    const double edge = s.box.hi[a] - s.box.lo[a];
    box *= edge;
    if (edge < 4.0 * r_max) {
      why << "the box is " << edge << " m along "
          << "xyz"[a] << ", less than two largest "
          << "diameters (" << 4.0 * r_max << " m): a planar packing has no interior";
      return why.str();
    }
  }
  for (double r : s.r) solid += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const auto [i, j] = deep_overlap(s, 0.1);
  if (i >= 0) {
    why << "spheres " << i + 1 << " and " << j + 1 << " (in file order) overlap by more than 10 % "
        << "of the smaller radius: not a packing (overlapping spheres or wrong units?)";
    return why.str();
  }
  if (solid >= box) {
    why << "the spheres fill more than the box (porosity " << 1.0 - solid / box
        << "): a box too small for them";
    return why.str();
  }
  return {};
}

void write_sphere_file(const std::string& path, const SphereSet& set, double density) {
  std::ostringstream os;
  os.precision(17);
  os << "# xlo " << set.box.lo[0] << " xhi " << set.box.hi[0] << " ylo " << set.box.lo[1] << " yhi "
     << set.box.hi[1] << " zlo " << set.box.lo[2] << " zhi " << set.box.hi[2] << " N " << set.size()
     << " density " << density << "\n";
  os << "# x y z r (m)" << (set.velocity.empty() ? "" : " vx vy vz (m/s)")
     << (set.spin.empty() ? "" : " wx wy wz (rad/s)") << "\n";
  for (std::size_t i = 0; i < set.size(); ++i) {
    os << set.x[i] << ' ' << set.y[i] << ' ' << set.z[i] << ' ' << set.r[i];
    if (!set.velocity.empty())
      os << ' ' << set.velocity[i][0] << ' ' << set.velocity[i][1] << ' ' << set.velocity[i][2];
    if (!set.spin.empty())
      os << ' ' << set.spin[i][0] << ' ' << set.spin[i][1] << ' ' << set.spin[i][2];
    os << '\n';
  }
  common::write_file_atomically(path, os.str());
}

}  // namespace grainwave::verification
