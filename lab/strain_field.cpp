#include "lab/strain_field.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "common/atomic_file.hpp"
#include "common/nan.hpp"
#include "dem/engine/vtu_output.hpp"

namespace grainwave::lab {

using dem::Box;
using dem::Simulation;
using dem::Vec3;

namespace {

[[noreturn]] void bad_option(const char* name, const std::string& rule, double value) {
  std::ostringstream os;
  os << std::setprecision(17) << "local_strain_slice: option '" << name << "' " << rule << " (got "
     << value << ")";
  throw std::invalid_argument(os.str());
}

[[noreturn]] void bad_input(const std::string& what) {
  throw std::invalid_argument("local_strain_slice: " + what);
}

StrainCell nan_cell(int count) {
  StrainCell c;
  c.strain.setConstant(kNaN);
  c.green_lagrange.setConstant(kNaN);
  c.volumetric_strain = kNaN;
  c.volumetric_strain_finite = kNaN;
  c.displacement.setConstant(kNaN);
  c.d2min = kNaN;
  c.count = count;
  return c;
}

// Particles of the slab binned on a 2D x–z grid of cells at least R wide, so that the sphere of
// radius R around a grid point meets at most 3 × 3 bins. Bins hold particle ids in increasing
// order: results do not depend on anything but the inputs.
struct SlabBins {
  double x0 = 0, z0 = 0, width_x = 1, width_z = 1;
  int nbx = 1, nbz = 1;
  std::vector<int> start;  // nbx·nbz + 1
  std::vector<int> ids;

  SlabBins(const std::vector<Vec3>& reference, const std::vector<int>& slab, double radius) {
    if (slab.empty()) {
      start.assign(2, 0);
      return;
    }
    double x1 = -std::numeric_limits<double>::infinity(), z1 = x1;
    x0 = z0 = std::numeric_limits<double>::infinity();
    for (int p : slab) {
      x0 = std::min(x0, reference[p].x());
      x1 = std::max(x1, reference[p].x());
      z0 = std::min(z0, reference[p].z());
      z1 = std::max(z1, reference[p].z());
    }
    // At most kMaxBins per axis: a tiny R must not make a huge table.
    constexpr int kMaxBins = 1024;
    nbx = std::clamp(static_cast<int>((x1 - x0) / radius), 1, kMaxBins);
    nbz = std::clamp(static_cast<int>((z1 - z0) / radius), 1, kMaxBins);
    width_x = std::max((x1 - x0) / nbx, radius);
    width_z = std::max((z1 - z0) / nbz, radius);
    std::vector<int> bin_of(slab.size());
    start.assign(std::size_t(nbx) * nbz + 1, 0);
    for (std::size_t s = 0; s < slab.size(); ++s) {
      const Vec3& x = reference[slab[s]];
      bin_of[s] = bin_z(x.z()) * nbx + bin_x(x.x());
      ++start[bin_of[s] + 1];
    }
    for (std::size_t b = 1; b < start.size(); ++b) start[b] += start[b - 1];
    ids.resize(slab.size());
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (std::size_t s = 0; s < slab.size(); ++s) ids[fill[bin_of[s]]++] = slab[s];
  }
  int bin_x(double x) const { return std::clamp(static_cast<int>((x - x0) / width_x), 0, nbx - 1); }
  int bin_z(double z) const { return std::clamp(static_cast<int>((z - z0) / width_z), 0, nbz - 1); }
};

}  // namespace

void StrainSliceOptions::validate() const {
  if (!std::isfinite(y)) bad_option("y", "must be finite", y);
  if (!(half_thickness > 0.0) || !std::isfinite(half_thickness))
    bad_option("half_thickness", "must be > 0 and finite", half_thickness);
  if (!std::isfinite(x_min)) bad_option("x_min", "must be finite", x_min);
  if (!(x_max > x_min) || !std::isfinite(x_max)) bad_option("x_max", "must be > x_min", x_max);
  if (!std::isfinite(z_min)) bad_option("z_min", "must be finite", z_min);
  if (!(z_max > z_min) || !std::isfinite(z_max)) bad_option("z_max", "must be > z_min", z_max);
  if (nx < 1) bad_option("nx", "must be >= 1", nx);
  if (nz < 1) bad_option("nz", "must be >= 1", nz);
  if (!(radius > 0.0) || !std::isfinite(radius))
    bad_option("radius", "must be > 0 and finite", radius);
  if (kernel != StrainKernel::gaussian && kernel != StrainKernel::top_hat)
    bad_option("kernel", "must be gaussian or top_hat", static_cast<int>(kernel));
  if (min_particles < 4)
    bad_option("min_particles", "must be >= 4 (a 3D affine fit has 12 unknowns)", min_particles);
  if (!(min_conditioning >= 0.0 && min_conditioning < 1.0))
    bad_option("min_conditioning", "must be in [0, 1)", min_conditioning);
}

StrainSliceOptions zox_mid_slice(const Box& box, int nx, int nz, double radius) {
  StrainSliceOptions o;
  o.y = 0.5 * (box.lo.y() + box.hi.y());
  o.half_thickness = radius;
  o.x_min = box.lo.x();
  o.x_max = box.hi.x();
  o.z_min = box.lo.z();
  o.z_max = box.hi.z();
  o.nx = nx;
  o.nz = nz;
  o.radius = radius;
  return o;
}

double StrainSlice::cell_x(int i) const {
  return options.x_min + (i + 0.5) * (options.x_max - options.x_min) / options.nx;
}

double StrainSlice::cell_z(int k) const {
  return options.z_min + (k + 0.5) * (options.z_max - options.z_min) / options.nz;
}

StrainSlice local_strain_slice(const std::vector<Vec3>& reference, const std::vector<Vec3>& current,
                               const std::vector<double>& radii,
                               const StrainSliceOptions& options) {
  options.validate();
  if (current.size() != reference.size())
    bad_input("current has " + std::to_string(current.size()) + " positions, reference " +
              std::to_string(reference.size()));
  if (radii.size() != reference.size())
    bad_input("radii has " + std::to_string(radii.size()) + " entries, reference " +
              std::to_string(reference.size()));
  for (std::size_t p = 0; p < reference.size(); ++p) {
    if (!reference[p].allFinite()) bad_input("reference[" + std::to_string(p) + "] is not finite");
    if (!current[p].allFinite()) bad_input("current[" + std::to_string(p) + "] is not finite");
    if (!(radii[p] > 0.0) || !std::isfinite(radii[p]))
      bad_input("radii[" + std::to_string(p) + "] must be > 0 and finite");
  }

  std::vector<int> slab;
  for (std::size_t p = 0; p < reference.size(); ++p)
    if (std::abs(reference[p].y() - options.y) <= options.half_thickness)
      slab.push_back(static_cast<int>(p));
  const SlabBins bins(reference, slab, options.radius);

  const double r2 = options.radius * options.radius;
  // Gaussian with σ = R/2: exp(−d²/(2σ²)) = exp(−2 d²/R²).
  const auto kernel = [&](double d2) {
    return options.kernel == StrainKernel::gaussian ? std::exp(-2.0 * d2 / r2) : 1.0;
  };

  StrainSlice slice;
  slice.options = options;
  slice.cells.reserve(std::size_t(options.nx) * options.nz);
  std::vector<int> near;
  std::vector<double> weight;
  for (int k = 0; k < options.nz; ++k) {
    for (int i = 0; i < options.nx; ++i) {
      const Vec3 g(slice.cell_x(i), options.y, slice.cell_z(k));
      // Particles within R of g, and their weights.
      near.clear();
      weight.clear();
      if (!slab.empty()) {
        const int bx0 = bins.bin_x(g.x() - options.radius),
                  bx1 = bins.bin_x(g.x() + options.radius);
        const int bz0 = bins.bin_z(g.z() - options.radius),
                  bz1 = bins.bin_z(g.z() + options.radius);
        for (int bz = bz0; bz <= bz1; ++bz)
          for (int bx = bx0; bx <= bx1; ++bx) {
            const int b = bz * bins.nbx + bx;
            for (int s = bins.start[b]; s < bins.start[b + 1]; ++s) {
              const int p = bins.ids[s];
              const double d2 = (reference[p] - g).squaredNorm();
              if (d2 > r2) continue;
              near.push_back(p);
              weight.push_back(radii[p] * radii[p] * radii[p] * kernel(d2));
            }
          }
      }
      const int count = static_cast<int>(near.size());
      if (count < options.min_particles) {
        slice.cells.push_back(nan_cell(count));
        continue;
      }
      // Weighted centroids, then moments about them (centring first keeps the sums exact enough
      // for an affine field to come back to rounding).
      double total = 0.0;
      Vec3 centroid = Vec3::Zero(), mean_u = Vec3::Zero();
      for (int n = 0; n < count; ++n) {
        const int p = near[n];
        total += weight[n];
        centroid += weight[n] * reference[p];
        mean_u += weight[n] * (current[p] - reference[p]);
      }
      centroid /= total;
      mean_u /= total;
      Eigen::Matrix3d position_moment = Eigen::Matrix3d::Zero();  // Y
      Eigen::Matrix3d cross_moment = Eigen::Matrix3d::Zero();     // Z
      for (int n = 0; n < count; ++n) {
        const int p = near[n];
        const Vec3 dx = reference[p] - centroid;
        const Vec3 du = (current[p] - reference[p]) - mean_u;
        position_moment.noalias() += weight[n] * dx * dx.transpose();
        cross_moment.noalias() += weight[n] * du * dx.transpose();
      }
      // The particles must span 3D, else H is not determined.
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> spread(position_moment,
                                                            Eigen::EigenvaluesOnly);
      const Vec3 lambda = spread.eigenvalues();  // ascending
      if (!(lambda[0] > options.min_conditioning * lambda[2]) || !(lambda[0] > 0.0)) {
        slice.cells.push_back(nan_cell(count));
        continue;
      }
      // H Y = Z, Y symmetric: Hᵀ = Y⁻¹ Zᵀ.
      const Eigen::Matrix3d gradient =
          position_moment.ldlt().solve(cross_moment.transpose()).transpose();

      double residual = 0.0;
      for (int n = 0; n < count; ++n) {
        const int p = near[n];
        const Vec3 dx = reference[p] - centroid;
        const Vec3 du = (current[p] - reference[p]) - mean_u;
        residual += weight[n] * (du - gradient * dx).squaredNorm();
      }

      StrainCell c;
      c.strain = -0.5 * (gradient + gradient.transpose());
      c.green_lagrange = -0.5 * (gradient + gradient.transpose() + gradient.transpose() * gradient);
      c.volumetric_strain = c.strain.trace();
      c.volumetric_strain_finite = 1.0 - (Eigen::Matrix3d::Identity() + gradient).determinant();
      c.displacement = mean_u + gradient * (g - centroid);
      c.d2min = residual / total;
      c.count = count;
      slice.cells.push_back(c);
    }
  }
  return slice;
}

std::vector<Vec3> positions_by_id(const Simulation& simulation) {
  std::vector<Vec3> x(simulation.size());
  for (std::size_t id = 0; id < x.size(); ++id) x[id] = simulation.position(static_cast<int>(id));
  return x;
}

StrainSlice local_strain_slice(const std::vector<Vec3>& reference, const Simulation& current,
                               const StrainSliceOptions& options) {
  return local_strain_slice(reference, positions_by_id(current), current.model().radius, options);
}

StrainSlice local_strain_slice(const Simulation& reference, const Simulation& current,
                               const StrainSliceOptions& options) {
  if (reference.size() != current.size())
    bad_input("reference simulation has " + std::to_string(reference.size()) +
              " particles, current " + std::to_string(current.size()));
  return local_strain_slice(positions_by_id(reference), current, options);
}

namespace {

// Base64 (RFC 4648) of raw bytes, as VTK's inline binary format expects.
void append_base64(std::string& out, const unsigned char* data, std::size_t size) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  for (std::size_t i = 0; i < size; i += 3) {
    const std::uint32_t b0 = data[i];
    const std::uint32_t b1 = i + 1 < size ? data[i + 1] : 0;
    const std::uint32_t b2 = i + 2 < size ? data[i + 2] : 0;
    const std::uint32_t triple = (b0 << 16) | (b1 << 8) | b2;
    out += kAlphabet[(triple >> 18) & 63];
    out += kAlphabet[(triple >> 12) & 63];
    out += i + 1 < size ? kAlphabet[(triple >> 6) & 63] : '=';
    out += i + 2 < size ? kAlphabet[triple & 63] : '=';
  }
}

// A Float64 cell-data array in VTK's inline binary format (header_type UInt64, no compression):
// one base64 stream of the byte count followed by the values, as vtkXMLWriter writes it (its
// reader seeks in the decoded stream, so the two must not be padded separately). Binary, because
// ASCII "nan" does not read back in every VTK version and NaN marks the empty cells.
void binary_array(std::ostringstream& os, const char* name, int components,
                  const std::vector<double>& values) {
  os << "<DataArray type=\"Float64\" Name=\"" << name << "\"";
  if (components > 1) os << " NumberOfComponents=\"" << components << "\"";
  os << " format=\"binary\">\n";
  const std::uint64_t bytes = values.size() * sizeof(double);
  std::vector<unsigned char> block(sizeof bytes + bytes);
  std::memcpy(block.data(), &bytes, sizeof bytes);  // little endian, as the file declares
  if (bytes > 0) std::memcpy(block.data() + sizeof bytes, values.data(), bytes);
  std::string text;
  append_base64(text, block.data(), block.size());
  os << text << "\n</DataArray>\n";
}

std::string csv_number(double v) {
  if (std::isnan(v)) return "nan";
  std::ostringstream os;
  os << std::setprecision(17) << (v == 0.0 ? 0.0 : v);  // no "-0"
  return os.str();
}

std::string describe(const StrainSliceOptions& o) {
  std::ostringstream os;
  os << std::setprecision(17) << "y=" << o.y << " m, half_thickness=" << o.half_thickness
     << " m, radius=" << o.radius
     << " m, kernel=" << (o.kernel == StrainKernel::gaussian ? "gaussian" : "top_hat")
     << ", min_particles=" << o.min_particles;
  return os.str();
}

}  // namespace

void write_strain_slice_vtu(const StrainSlice& slice, const std::filesystem::path& path) {
  const StrainSliceOptions& o = slice.options;
  const std::size_t cells = std::size_t(o.nx) * o.nz;
  if (slice.cells.size() != cells)
    throw std::invalid_argument("write_strain_slice_vtu: slice has " +
                                std::to_string(slice.cells.size()) +
                                " cells, nx*nz = " + std::to_string(cells));
  const std::size_t points = std::size_t(o.nx + 1) * (o.nz + 1);
  const double dx = (o.x_max - o.x_min) / o.nx, dz = (o.z_max - o.z_min) / o.nz;

  std::ostringstream os;
  os << std::setprecision(17);
  os << "<?xml version=\"1.0\"?>\n"
     << "<!-- grainwave local strain slice (Li & Fjaer 2012, Fig 16): best-fit local displacement "
        "gradient, compression positive; "
     << describe(o) << " -->\n"
     << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
        "header_type=\"UInt64\">\n"
     << "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << points << "\" NumberOfCells=\"" << cells
     << "\">\n";
  // Points: grid corners, x fastest, in the plane y = o.y.
  os << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (int k = 0; k <= o.nz; ++k)
    for (int i = 0; i <= o.nx; ++i)
      os << o.x_min + i * dx << ' ' << o.y << ' ' << o.z_min + k * dz << '\n';
  os << "</DataArray>\n</Points>\n";
  // Cells: VTK_QUAD (9), corners counter-clockwise in the x–z plane.
  os << "<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (int k = 0; k < o.nz; ++k)
    for (int i = 0; i < o.nx; ++i) {
      const std::size_t a = std::size_t(k) * (o.nx + 1) + i, b = a + o.nx + 1;
      os << a << ' ' << a + 1 << ' ' << b + 1 << ' ' << b << '\n';
    }
  os << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t c = 1; c <= cells; ++c) os << 4 * c << '\n';
  os << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t c = 0; c < cells; ++c) os << "9\n";
  os << "</DataArray>\n</Cells>\n";

  std::vector<double> eps_v, eps_v_finite, strain, green, displacement, d2min;
  for (const StrainCell& c : slice.cells) {
    eps_v.push_back(c.volumetric_strain);
    eps_v_finite.push_back(c.volumetric_strain_finite);
    for (int r = 0; r < 3; ++r)
      for (int s = 0; s < 3; ++s) {
        strain.push_back(c.strain(r, s));
        green.push_back(c.green_lagrange(r, s));
      }
    for (int r = 0; r < 3; ++r) displacement.push_back(c.displacement[r]);
    d2min.push_back(c.d2min);
  }
  os << "<CellData Scalars=\"eps_v\" Tensors=\"strain\" Vectors=\"displacement\">\n";
  binary_array(os, "eps_v", 1, eps_v);
  binary_array(os, "eps_v_finite", 1, eps_v_finite);
  binary_array(os, "strain", 9, strain);
  binary_array(os, "green_lagrange", 9, green);
  binary_array(os, "displacement", 3, displacement);
  binary_array(os, "d2min", 1, d2min);
  os << "<DataArray type=\"Int32\" Name=\"count\" format=\"ascii\">\n";
  for (const StrainCell& c : slice.cells) os << c.count << '\n';
  os << "</DataArray>\n</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  common::write_file_atomically(path, os.str());
}

void write_strain_slice_csv(const StrainSlice& slice, const std::filesystem::path& path) {
  const StrainSliceOptions& o = slice.options;
  if (slice.cells.size() != std::size_t(o.nx) * o.nz)
    throw std::invalid_argument("write_strain_slice_csv: slice has " +
                                std::to_string(slice.cells.size()) +
                                " cells, nx*nz = " + std::to_string(std::size_t(o.nx) * o.nz));
  std::ostringstream os;
  os << "x_m,z_m,eps_v,eps_xx,eps_zz,eps_xz,count,eps_yy,eps_xy,eps_yz,eps_v_finite,d2min_m2\n";
  for (int k = 0; k < o.nz; ++k)
    for (int i = 0; i < o.nx; ++i) {
      const StrainCell& c = slice.at(i, k);
      os << csv_number(slice.cell_x(i)) << ',' << csv_number(slice.cell_z(k)) << ','
         << csv_number(c.volumetric_strain) << ',' << csv_number(c.strain(0, 0)) << ','
         << csv_number(c.strain(2, 2)) << ',' << csv_number(c.strain(0, 2)) << ',' << c.count << ','
         << csv_number(c.strain(1, 1)) << ',' << csv_number(c.strain(0, 1)) << ','
         << csv_number(c.strain(1, 2)) << ',' << csv_number(c.volumetric_strain_finite) << ','
         << csv_number(c.d2min) << '\n';
    }
  common::write_file_atomically(path, os.str());
}

}  // namespace grainwave::lab
