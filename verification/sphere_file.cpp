#include "verification/sphere_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string_view>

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
      // The first comment line may declare the box and count: `# L <edge> N <count> ...`.
      if (!seen_header && s.r.empty()) {
        seen_header = true;
        const auto tokens = split(line.substr(hash + 1));
        for (std::size_t k = 0; k + 1 < tokens.size(); k += 2) {
          double v = 0.0;
          if (!parse_double(tokens[k + 1], v)) break;  // free-text comment, not a header
          if (tokens[k] == "L") {
            if (!(v > 0.0) || !std::isfinite(v)) fail(path, line_no, "box edge L must be > 0");
            s.box.hi = {v, v, v};
            s.box_from_file = true;
          } else if (tokens[k] == "N") {
            if (!(v >= 1.0) || v != std::floor(v)) fail(path, line_no, "N must be a count >= 1");
            s.declared_count = static_cast<std::size_t>(v);
          }
        }
      }
      line = line.substr(0, hash);
    }
    const auto tokens = split(line);
    if (tokens.empty()) continue;
    if (tokens.size() != 4) {
      fail(path, line_no,
           "expected 4 columns `x y z r` (metres), found " + std::to_string(tokens.size()));
    }
    std::array<double, 4> v{};
    for (std::size_t c = 0; c < 4; ++c) {
      static constexpr std::array<const char*, 4> kColumn{"x", "y", "z", "r"};
      if (!parse_double(tokens[c], v[c]) || !std::isfinite(v[c])) {
        fail(path, line_no,
             std::string("column ") + kColumn[c] + " is not a finite number: '" +
                 std::string(tokens[c]) + "'");
      }
    }
    if (!(v[3] > 0.0)) {
      fail(path, line_no, "radius must be > 0, got " + std::string(tokens[3]));
    }
    line_of.push_back(line_no);
    s.x.push_back(v[0]);
    s.y.push_back(v[1]);
    s.z.push_back(v[2]);
    s.r.push_back(v[3]);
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
    // No box anywhere: the bounding box of the spheres themselves.
    s.box.lo = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
                std::numeric_limits<double>::max()};
    s.box.hi = {-s.box.lo[0], -s.box.lo[1], -s.box.lo[2]};
    for (std::size_t i = 0; i < s.size(); ++i) {
      const std::array<double, 3> c{s.x[i], s.y[i], s.z[i]};
      for (int a = 0; a < 3; ++a) {
        s.box.lo[a] = std::min(s.box.lo[a], c[a] - s.r[i]);
        s.box.hi[a] = std::max(s.box.hi[a], c[a] + s.r[i]);
      }
    }
  }
  for (int a = 0; a < 3; ++a) {
    if (!(s.box.hi[a] > s.box.lo[a]))
      throw SphereFileError(path + ": box has zero or negative size");
  }
  // Centres must lie inside the box (spheres may press into a wall, as in a compacted packing).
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
  return s;
}

}  // namespace grainwave::verification
