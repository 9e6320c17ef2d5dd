#pragma once
// Imported specimens: sphere packings from other codes or from scans, one sphere per line as
// `x y z r [vx vy vz [wx wy wz]]` (metres, m/s, rad/s; velocities and spins optional, the same
// number of columns on every line), `#` starting a comment. The first comment line may be a
// header of key–value pairs: `L <edge>` (the cube [0, L]³, the format of the benchmark
// packings), or `xlo <m> xhi <m> ylo .. yhi .. zlo .. zhi ..` (any box), `N <count>` (checked
// against the data) and `density <kg/m³>`. The box given by the caller takes precedence over
// the header's; without either it is the bounding box of the spheres.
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
  // Per sphere, empty when the file has no such columns (at rest).
  std::vector<std::array<double, 3>> velocity;  // m/s
  std::vector<std::array<double, 3>> spin;      // rad/s
  AxisBox box;
  bool box_from_file = false;                 // declared by a `# L ...` header
  std::optional<std::size_t> declared_count;  // `N` of the header, checked against the data
  std::optional<double> density;              // `density` of the header (kg/m³)
  std::string source;                         // the file it came from
  std::size_t size() const { return r.size(); }
};

// A malformed sphere file: what() reads "FILE:LINE: problem (allowed ...)".
class SphereFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads and validates a sphere file: 4, 7 or 10 numeric columns (the same on every line), finite
// values, r > 0, every centre inside the box, the header's N equal to the number of spheres.
// `box` (if given) takes precedence over the header.
SphereSet read_sphere_file(const std::string& path, const std::optional<AxisBox>& box = {});

// Why the set is not a packing a stress path can run on, or "" (issue 25: 1–3 spheres,
// overlapping or planar packings ran, "porosity −0.81"): at least 10 spheres; no pair overlapping
// by more than 10 % of the smaller radius (a packing's contacts overlap by 1e-4 to 1e-2 r);
// the spheres' volume inside the box's; every box edge at least two largest diameters.
std::string packing_problem(const SphereSet& set);

// Writes a sphere file that read_sphere_file() reads back bitwise (%.17g): a header with the box
// (xlo .. zhi), N and density, then `x y z r` per sphere, with velocity and spin columns when the
// set has them. Throws std::runtime_error if the file cannot be written.
void write_sphere_file(const std::string& path, const SphereSet& set, double density);

}  // namespace grainwave::verification
