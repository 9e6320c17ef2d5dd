#pragma once
// Imported specimens: sphere packings from other codes or from scans, one sphere per line as
// `x y z r` in metres, `#` starting a comment. The box is the cube [0, L]³ when the file's first
// comment line declares `# L <edge> N <count> ...` (the format of the benchmark packings), or is
// given by the caller; otherwise it is the bounding box of the spheres.
#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace grainwave::verification {

struct AxisBox {
  std::array<double, 3> lo{0, 0, 0};
  std::array<double, 3> hi{0, 0, 0};
};

struct SphereSet {
  std::vector<double> x, y, z, r;  // metres
  AxisBox box;
  bool box_from_file = false;                 // declared by a `# L ...` header
  std::optional<std::size_t> declared_count;  // `N` of the header, checked against the data
  std::string source;                         // the file it came from
  std::size_t size() const { return r.size(); }
};

// A malformed sphere file: what() reads "FILE:LINE: problem (allowed ...)".
class SphereFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads and validates a sphere file: exactly four numeric columns, finite values, r > 0, every
// centre inside the box, the header's N equal to the number of spheres. `box` (if given) takes
// precedence over the header.
SphereSet read_sphere_file(const std::string& path, const std::optional<AxisBox>& box = {});

}  // namespace grainwave::verification
