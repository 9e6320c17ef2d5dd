// Local strain slice (Li & Fjær 2012, Fig 16): the best-fit local displacement gradient returns an
// affine field exactly, puts a strain step where it is, leaves empty or flat neighbourhoods NaN;
// the VTU is well-formed XML with one quad per cell, the CSV one row per cell; bad input throws.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/QR>

#include "lab/strain_field.hpp"
#include "tests/dem/dem_test_support.hpp"

using namespace grainwave::dem;
using namespace grainwave::lab;

namespace {

// A specimen-like cloud: the paper's 4509 elements, radii 0.40–0.60 mm, in the box of the default
// specimen (≈ 12.6 × 12.6 × 25.2 mm at porosity 0.39). Random positions (overlaps do not matter
// to the fit).
struct Cloud {
  std::vector<Vec3> reference;
  std::vector<double> radii;
  Box box;
};

Cloud random_cloud(int n, unsigned seed, double side = 12.6e-3) {
  Cloud c;
  c.box.lo = Vec3::Zero();
  c.box.hi = Vec3(side, side, 2 * side);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0), r(0.4e-3, 0.6e-3);
  for (int p = 0; p < n; ++p) {
    c.reference.emplace_back(side * u(rng), side * u(rng), 2 * side * u(rng));
    c.radii.push_back(r(rng));
  }
  return c;
}

std::vector<Vec3> affine(const std::vector<Vec3>& x, const Eigen::Matrix3d& gradient,
                         const Vec3& translation) {
  std::vector<Vec3> y;
  for (const Vec3& p : x) y.push_back(p + gradient * p + translation);
  return y;
}

double max_abs(const Eigen::Matrix3d& m) {
  return m.cwiseAbs().maxCoeff();
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// --- a small XML well-formedness checker (no XML library in the dependencies) ---------------
struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;  // character data directly inside
};

// Parses `xml`, checking: one prolog, comments closed, every attribute quoted and unique, every
// start tag closed by the matching end tag, one root. Returns the elements in document order;
// fails the test (and returns what it has) on the first error.
std::vector<XmlElement> parse_xml(const std::string& xml) {
  std::vector<XmlElement> elements;
  std::vector<std::size_t> open;  // indices into elements
  std::size_t i = 0, roots = 0;
  const auto fail = [&](const std::string& why) {
    ADD_FAILURE() << "XML error at offset " << i << ": " << why;
    return elements;
  };
  if (xml.compare(0, 5, "<?xml") != 0) return fail("no prolog");
  i = xml.find("?>");
  if (i == std::string::npos) return fail("prolog not closed");
  i += 2;
  while (i < xml.size()) {
    if (xml[i] != '<') {
      const std::size_t next = xml.find('<', i);
      const std::string text = xml.substr(i, next == std::string::npos ? next : next - i);
      if (open.empty()) {
        if (text.find_first_not_of(" \t\r\n") != std::string::npos)
          return fail("text outside the root");
      } else {
        elements[open.back()].text += text;
      }
      if (next == std::string::npos) break;
      i = next;
      continue;
    }
    if (xml.compare(i, 4, "<!--") == 0) {
      const std::size_t end = xml.find("-->", i + 4);
      if (end == std::string::npos) return fail("comment not closed");
      if (xml.substr(i + 4, end - i - 4).find("--") != std::string::npos)
        return fail("'--' inside a comment");
      i = end + 3;
      continue;
    }
    const std::size_t end = xml.find('>', i);
    if (end == std::string::npos) return fail("tag not closed");
    std::string tag = xml.substr(i + 1, end - i - 1);
    i = end + 1;
    if (!tag.empty() && tag[0] == '/') {
      if (open.empty() || elements[open.back()].name != tag.substr(1))
        return fail("end tag </" + tag.substr(1) + "> does not match");
      open.pop_back();
      continue;
    }
    const bool self_closing = !tag.empty() && tag.back() == '/';
    if (self_closing) tag.pop_back();
    XmlElement e;
    std::size_t k = 0;
    while (k < tag.size() && !std::isspace(static_cast<unsigned char>(tag[k]))) ++k;
    e.name = tag.substr(0, k);
    if (e.name.empty()) return fail("empty tag name");
    while (true) {
      while (k < tag.size() && std::isspace(static_cast<unsigned char>(tag[k]))) ++k;
      if (k == tag.size()) break;
      const std::size_t eq = tag.find('=', k);
      if (eq == std::string::npos || eq + 1 >= tag.size() || tag[eq + 1] != '"')
        return fail("unquoted attribute in <" + e.name + ">");
      const std::size_t close = tag.find('"', eq + 2);
      if (close == std::string::npos) return fail("attribute quote not closed");
      const std::string key = tag.substr(k, eq - k);
      if (!e.attributes.emplace(key, tag.substr(eq + 2, close - eq - 2)).second)
        return fail("duplicate attribute " + key);
      k = close + 1;
    }
    if (open.empty() && ++roots > 1) return fail("second root element");
    elements.push_back(e);
    if (!self_closing) open.push_back(elements.size() - 1);
  }
  if (!open.empty()) return fail("<" + elements[open.back()].name + "> not closed");
  return elements;
}

std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> w;
  for (std::string s; in >> s;) w.push_back(s);
  return w;
}

// Strict base64: padding only at the very end (VTK decodes one stream and seeks in it).
std::vector<unsigned char> base64_decode(const std::string& text) {
  std::vector<unsigned char> out;
  std::uint32_t buffer = 0;
  int bits = 0;
  const std::size_t padding = text.find('=');
  if (padding != std::string::npos) {
    EXPECT_GE(padding + 2, text.size()) << "padding inside the stream";
    EXPECT_EQ(text.find_first_not_of('=', padding), std::string::npos);
  }
  EXPECT_EQ(text.size() % 4, 0u);
  for (char ch : text.substr(0, padding)) {
    int v = -1;
    if (ch >= 'A' && ch <= 'Z') v = ch - 'A';
    if (ch >= 'a' && ch <= 'z') v = ch - 'a' + 26;
    if (ch >= '0' && ch <= '9') v = ch - '0' + 52;
    if (ch == '+') v = 62;
    if (ch == '/') v = 63;
    EXPECT_GE(v, 0) << "not base64: " << ch;
    buffer = (buffer << 6) | std::uint32_t(v & 63);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<unsigned char>((buffer >> bits) & 0xff));
    }
  }
  return out;
}

// VTK inline binary, header_type UInt64, uncompressed: the byte count, then the values.
std::vector<double> decode_float64_array(const std::string& text) {
  const std::vector<std::string> w = words(text);
  EXPECT_EQ(w.size(), 1u);
  const std::vector<unsigned char> block = base64_decode(w.empty() ? "" : w[0]);
  EXPECT_GE(block.size(), 8u);
  if (block.size() < 8) return {};
  std::uint64_t bytes = 0;
  std::memcpy(&bytes, block.data(), 8);
  EXPECT_EQ(block.size() - 8, bytes);
  std::vector<double> values((block.size() - 8) / sizeof(double));
  std::memcpy(values.data(), block.data() + 8, values.size() * sizeof(double));
  return values;
}

bool same_or_both_nan(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) || a == b;
}

}  // namespace

// An affine displacement u = A X + b comes back exactly in every cell, for both kernels, for a
// small and a large gradient (small-strain and Green–Lagrange tensors, 1 − det F), with the fitted
// displacement A g + b at the cell centre and no non-affine residual. Counts agree with a
// brute-force search (the cell list finds every particle in range).
TEST(StrainField, AffineCompressionAndShearRecoveredExactly) {
  const Cloud cloud = random_cloud(4509, 7);
  Eigen::Matrix3d small_gradient;  // axial compression with lateral bulging and shear
  small_gradient << 0.004, 0.0012, -0.003, 0.0007, 0.0035, 0.0021, 0.0018, -0.0009, -0.015;
  const Eigen::Matrix3d large_gradient = 12.0 * small_gradient;
  const Vec3 translation(2e-5, -3e-5, 1e-4);
  for (const Eigen::Matrix3d& a : {small_gradient, large_gradient}) {
    const std::vector<Vec3> current = affine(cloud.reference, a, translation);
    const Eigen::Matrix3d small = -0.5 * (a + a.transpose());
    const Eigen::Matrix3d green = -0.5 * (a + a.transpose() + a.transpose() * a);
    const double volume_change = 1.0 - (Eigen::Matrix3d::Identity() + a).determinant();
    for (StrainKernel kernel : {StrainKernel::gaussian, StrainKernel::top_hat}) {
      StrainSliceOptions o = zox_mid_slice(cloud.box, 40, 80, 2.5e-3);
      o.kernel = kernel;
      const StrainSlice slice = local_strain_slice(cloud.reference, current, cloud.radii, o);
      ASSERT_EQ(slice.cells.size(), 40u * 80u);
      for (int k = 0; k < o.nz; ++k)
        for (int i = 0; i < o.nx; ++i) {
          const StrainCell& c = slice.at(i, k);
          const Vec3 g(slice.cell_x(i), o.y, slice.cell_z(k));
          ASSERT_TRUE(std::isfinite(c.volumetric_strain)) << i << ' ' << k << ' ' << c.count;
          EXPECT_LT(max_abs(c.strain - small), 1e-12);
          EXPECT_LT(max_abs(c.green_lagrange - green), 1e-12);
          EXPECT_NEAR(c.volumetric_strain, small.trace(), 1e-12);
          EXPECT_NEAR(c.volumetric_strain_finite, volume_change, 1e-12);
          EXPECT_LT((c.displacement - (a * g + translation)).norm(), 1e-15);
          EXPECT_LT(c.d2min, 1e-30);
        }
    }
  }
  // Counts against brute force, including the box corners where the sphere is cut.
  const StrainSliceOptions o = zox_mid_slice(cloud.box, 9, 17, 2.5e-3);
  const StrainSlice slice = local_strain_slice(cloud.reference, cloud.reference, cloud.radii, o);
  for (int k = 0; k < o.nz; ++k)
    for (int i = 0; i < o.nx; ++i) {
      const Vec3 g(slice.cell_x(i), o.y, slice.cell_z(k));
      int expected = 0;
      for (const Vec3& x : cloud.reference)
        if (std::abs(x.y() - o.y) <= o.half_thickness && (x - g).norm() <= o.radius) ++expected;
      EXPECT_EQ(slice.at(i, k).count, expected) << i << ' ' << k;
    }
}

// For a non-affine field the gradient, the fitted displacement and D²_min are those of the
// weighted least-squares problem as documented (w = r³ exp(−2 d²/R²) within R, slab only), solved
// here independently by QR of the weighted design matrix [1, X].
TEST(StrainField, NonAffineFitMatchesAnIndependentLeastSquaresSolve) {
  const Cloud cloud = random_cloud(4509, 29);
  std::vector<Vec3> current;
  for (const Vec3& x : cloud.reference)
    current.push_back(x + 1e-4 * Vec3(std::sin(300 * x.z()), std::cos(250 * x.x()) * x.y() / 0.01,
                                      -std::sin(200 * x.x() + 100 * x.z())));
  const StrainSliceOptions o = zox_mid_slice(cloud.box, 7, 13, 2.5e-3);
  const StrainSlice slice = local_strain_slice(cloud.reference, current, cloud.radii, o);
  for (int k : {0, 6, 12})
    for (int i : {0, 3, 6}) {
      const Vec3 g(slice.cell_x(i), o.y, slice.cell_z(k));
      std::vector<int> near;
      for (std::size_t p = 0; p < cloud.reference.size(); ++p)
        if (std::abs(cloud.reference[p].y() - o.y) <= o.half_thickness &&
            (cloud.reference[p] - g).norm() <= o.radius)
          near.push_back(static_cast<int>(p));
      const int n = static_cast<int>(near.size());
      Eigen::MatrixXd design(n, 4);
      Eigen::MatrixXd rhs(n, 3);
      Eigen::VectorXd weight(n);
      for (int m = 0; m < n; ++m) {
        const int p = near[m];
        const Vec3 dx = cloud.reference[p] - g;
        weight[m] =
            std::pow(cloud.radii[p], 3) * std::exp(-2.0 * dx.squaredNorm() / (o.radius * o.radius));
        const double root = std::sqrt(weight[m]);
        design.row(m) << root, root * dx.transpose();
        rhs.row(m) = root * (current[p] - cloud.reference[p]).transpose();
      }
      const Eigen::MatrixXd solution = design.colPivHouseholderQr().solve(rhs);  // 4 × 3
      const Eigen::Matrix3d gradient = solution.bottomRows(3).transpose();
      const Vec3 at_g = solution.row(0).transpose();
      const Eigen::MatrixXd residual = design * solution - rhs;
      const double d2min = residual.squaredNorm() / weight.sum();
      const StrainCell& c = slice.at(i, k);
      EXPECT_EQ(c.count, n);
      EXPECT_LT(max_abs(c.strain + 0.5 * (gradient + gradient.transpose())), 1e-12);
      EXPECT_LT((c.displacement - at_g).norm(), 1e-15);
      EXPECT_NEAR(c.d2min, d2min, 1e-9 * d2min);
      EXPECT_GT(d2min, 0.0);
    }
}

// Upper half compressed axially by e, lower half at rest (continuous displacement): cells more
// than R from the boundary see exactly e or 0 and no non-affine residual; each column's ε_v
// crosses e/2 within R of the boundary, where D²_min is positive.
TEST(StrainField, StepInVolumetricStrainSitsAtTheBoundary) {
  const Cloud cloud = random_cloud(4509, 11);
  const double e = 0.01, z_step = 0.55 * cloud.box.hi.z();
  std::vector<Vec3> current = cloud.reference;
  for (Vec3& x : current)
    if (x.z() > z_step) x.z() -= e * (x.z() - z_step);
  const double radius = 2.5e-3;
  const StrainSliceOptions o = zox_mid_slice(cloud.box, 20, 80, radius);
  const StrainSlice slice = local_strain_slice(cloud.reference, current, cloud.radii, o);
  for (int i = 0; i < o.nx; ++i) {
    double crossing = std::nan("");
    for (int k = 0; k < o.nz; ++k) {
      const double z = slice.cell_z(k), eps_v = slice.at(i, k).volumetric_strain;
      ASSERT_TRUE(std::isfinite(eps_v));
      if (z < z_step - radius) {
        EXPECT_NEAR(eps_v, 0.0, 1e-12) << i << ' ' << k;
      }
      if (z > z_step + radius) {
        EXPECT_NEAR(eps_v, e, 1e-12) << i << ' ' << k;
        EXPECT_NEAR(slice.at(i, k).strain(2, 2), e, 1e-12);
      }
      // The kink is the only non-affine part of the field: D²_min sees it and nothing else.
      if (std::abs(z - z_step) > radius) {
        EXPECT_LT(slice.at(i, k).d2min, 1e-30);
      }
      if (std::abs(z - z_step) < 0.25 * radius) {
        EXPECT_GT(slice.at(i, k).d2min, 1e-14);
      }
      EXPECT_GT(eps_v, -0.25 * e);
      EXPECT_LT(eps_v, 1.25 * e);
      if (k > 0 && std::isnan(crossing)) {
        const double below = slice.at(i, k - 1).volumetric_strain;
        if (below < 0.5 * e && eps_v >= 0.5 * e) {
          const double z0 = slice.cell_z(k - 1);
          crossing = z0 + (0.5 * e - below) / (eps_v - below) * (z - z0);
        }
      }
    }
    ASSERT_TRUE(std::isfinite(crossing)) << "column " << i;
    EXPECT_LT(std::abs(crossing - z_step), radius) << "column " << i;
  }
}

// A cell with too few particles within R is NaN in every field and reports its count; so is a
// cell whose particles lie in one plane (H is undetermined), however many there are.
TEST(StrainField, CellsWithTooFewOrFlatParticlesAreNaN) {
  Cloud cloud = random_cloud(4509, 13);
  const double x_half = 0.5 * cloud.box.hi.x(), radius = 2e-3;
  std::vector<Vec3> left;
  std::vector<double> left_radii;
  for (std::size_t p = 0; p < cloud.reference.size(); ++p)
    if (cloud.reference[p].x() < x_half) {
      left.push_back(cloud.reference[p]);
      left_radii.push_back(cloud.radii[p]);
    }
  const StrainSliceOptions o = zox_mid_slice(cloud.box, 24, 10, radius);
  const StrainSlice slice = local_strain_slice(left, left, left_radii, o);
  int empty = 0, filled = 0;
  for (int k = 0; k < o.nz; ++k)
    for (int i = 0; i < o.nx; ++i) {
      const StrainCell& c = slice.at(i, k);
      const double x = slice.cell_x(i);
      if (x > x_half + radius) {
        ++empty;
        EXPECT_EQ(c.count, 0);
        EXPECT_TRUE(std::isnan(c.volumetric_strain));
        EXPECT_TRUE(std::isnan(c.volumetric_strain_finite));
        EXPECT_TRUE(c.strain.array().isNaN().all());
        EXPECT_TRUE(c.green_lagrange.array().isNaN().all());
        EXPECT_TRUE(c.displacement.array().isNaN().all());
        EXPECT_TRUE(std::isnan(c.d2min));
      } else if (x < x_half - radius) {
        ++filled;
        EXPECT_GE(c.count, o.min_particles);
        EXPECT_NEAR(c.volumetric_strain, 0.0, 1e-12);
      }
    }
  EXPECT_GT(empty, 0);
  EXPECT_GT(filled, 0);

  // min_particles above every count: all NaN, counts unchanged.
  StrainSliceOptions strict = o;
  strict.min_particles = 100000;
  const StrainSlice none = local_strain_slice(left, left, left_radii, strict);
  for (std::size_t c = 0; c < none.cells.size(); ++c) {
    EXPECT_TRUE(std::isnan(none.cells[c].volumetric_strain));
    EXPECT_EQ(none.cells[c].count, slice.cells[c].count);
  }

  // Every particle on the plane y = y0: plenty of them, but no extent in y.
  std::vector<Vec3> flat = cloud.reference;
  for (Vec3& x : flat) x.y() = o.y;
  const StrainSlice flat_slice = local_strain_slice(flat, flat, cloud.radii, o);
  for (const StrainCell& c : flat_slice.cells) {
    EXPECT_GT(c.count, o.min_particles);
    EXPECT_TRUE(std::isnan(c.volumetric_strain));
  }
}

// The VTU parses as XML, has (nx+1)(nz+1) points in the slice plane and nx·nz quads, and its cell
// data decode to the slice's values bit for bit (NaN included).
TEST(StrainField, VtuIsWellFormedWithOneQuadPerCell) {
  Cloud cloud = random_cloud(1500, 17);
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  a(2, 2) = -0.01;
  std::vector<Vec3> current = affine(cloud.reference, a, Vec3::Zero());
  StrainSliceOptions o = zox_mid_slice(cloud.box, 5, 7, 2e-3);
  o.x_max *= 1.6;  // the right-hand cells lie outside the cloud: NaN
  const StrainSlice slice = local_strain_slice(cloud.reference, current, cloud.radii, o);
  int nan_cells = 0;
  for (const StrainCell& c : slice.cells) nan_cells += std::isnan(c.volumetric_strain);
  ASSERT_GT(nan_cells, 0);
  ASSERT_LT(nan_cells, 35);

  const auto path = std::filesystem::temp_directory_path() / "grainwave_test_strain_slice.vtu";
  write_strain_slice_vtu(slice, path);
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".tmp"));
  const std::vector<XmlElement> xml = parse_xml(read_file(path));
  ASSERT_FALSE(xml.empty());
  EXPECT_EQ(xml[0].name, "VTKFile");
  EXPECT_EQ(xml[0].attributes.at("type"), "UnstructuredGrid");
  EXPECT_EQ(xml[0].attributes.at("header_type"), "UInt64");
  const std::size_t points = 6 * 8, cells = 5 * 7;
  std::map<std::string, const XmlElement*> arrays;
  const XmlElement* point_array = nullptr;
  for (std::size_t e = 0; e < xml.size(); ++e) {
    if (xml[e].name == "Piece") {
      EXPECT_EQ(xml[e].attributes.at("NumberOfPoints"), std::to_string(points));
      EXPECT_EQ(xml[e].attributes.at("NumberOfCells"), std::to_string(cells));
    }
    if (xml[e].name == "DataArray") {
      if (xml[e - 1].name == "Points")
        point_array = &xml[e];
      else
        arrays[xml[e].attributes.at("Name")] = &xml[e];
    }
  }
  ASSERT_NE(point_array, nullptr);
  const std::vector<std::string> xyz = words(point_array->text);
  ASSERT_EQ(xyz.size(), 3 * points);
  for (std::size_t p = 0; p < points; ++p) EXPECT_DOUBLE_EQ(std::stod(xyz[3 * p + 1]), o.y);
  EXPECT_DOUBLE_EQ(std::stod(xyz[3 * points - 3]), o.x_max);
  EXPECT_DOUBLE_EQ(std::stod(xyz[3 * points - 1]), o.z_max);
  // Connectivity: valid point indices, 4 per cell; all VTK_QUAD.
  const std::vector<std::string> connectivity = words(arrays.at("connectivity")->text);
  ASSERT_EQ(connectivity.size(), 4 * cells);
  for (const std::string& v : connectivity) EXPECT_LT(std::stoul(v), points);
  const std::vector<std::string> offsets = words(arrays.at("offsets")->text);
  ASSERT_EQ(offsets.size(), cells);
  EXPECT_EQ(offsets.back(), std::to_string(4 * cells));
  const std::vector<std::string> types = words(arrays.at("types")->text);
  ASSERT_EQ(types.size(), cells);
  for (const std::string& t : types) EXPECT_EQ(t, "9");
  // Cell data.
  const std::vector<double> eps_v = decode_float64_array(arrays.at("eps_v")->text);
  const std::vector<double> strain = decode_float64_array(arrays.at("strain")->text);
  ASSERT_EQ(eps_v.size(), cells);
  ASSERT_EQ(strain.size(), 9 * cells);
  EXPECT_EQ(arrays.at("strain")->attributes.at("NumberOfComponents"), "9");
  EXPECT_EQ(decode_float64_array(arrays.at("green_lagrange")->text).size(), 9 * cells);
  EXPECT_EQ(decode_float64_array(arrays.at("displacement")->text).size(), 3 * cells);
  EXPECT_EQ(decode_float64_array(arrays.at("eps_v_finite")->text).size(), cells);
  EXPECT_EQ(decode_float64_array(arrays.at("d2min")->text).size(), cells);
  const std::vector<std::string> count = words(arrays.at("count")->text);
  ASSERT_EQ(count.size(), cells);
  for (std::size_t c = 0; c < cells; ++c) {
    EXPECT_TRUE(same_or_both_nan(eps_v[c], slice.cells[c].volumetric_strain)) << c;
    EXPECT_TRUE(same_or_both_nan(strain[9 * c + 8], slice.cells[c].strain(2, 2))) << c;
    EXPECT_EQ(count[c], std::to_string(slice.cells[c].count));
  }
  std::filesystem::remove(path);

  // A parent that is a regular file cannot become a folder (not even for root).
  const std::filesystem::path blocker =
      std::filesystem::temp_directory_path() / "grainwave-slice-blocker-vtu";
  { std::ofstream(blocker) << "file"; }
  try {
    write_strain_slice_vtu(slice, blocker / "slice.vtu");
    FAIL() << "no exception";
  } catch (const std::exception& error) {
    EXPECT_NE(std::string(error.what()).find("grainwave-slice-blocker-vtu"), std::string::npos)
        << error.what();
  }
  std::filesystem::remove(blocker);
}

// The CSV: the header, then nx·nz rows with x fastest, NaN cells written as "nan".
TEST(StrainField, CsvHasOneRowPerCell) {
  Cloud cloud = random_cloud(1500, 19);
  StrainSliceOptions o = zox_mid_slice(cloud.box, 6, 4, 2e-3);
  o.x_max *= 1.6;
  const StrainSlice slice = local_strain_slice(cloud.reference, cloud.reference, cloud.radii, o);
  const auto path = std::filesystem::temp_directory_path() / "grainwave_test_strain_slice.csv";
  write_strain_slice_csv(slice, path);
  std::istringstream in(read_file(path));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line,
            "x_m,z_m,eps_v,eps_xx,eps_zz,eps_xz,count,eps_yy,eps_xy,eps_yz,eps_v_finite,d2min_m2");
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::istringstream row(line);
    for (std::string f; std::getline(row, f, ',');) fields.push_back(f);
    EXPECT_EQ(fields.size(), 12u) << line;
    rows.push_back(fields);
  }
  ASSERT_EQ(rows.size(), 24u);
  for (int k = 0; k < o.nz; ++k)
    for (int i = 0; i < o.nx; ++i) {
      const std::vector<std::string>& r = rows[k * o.nx + i];
      EXPECT_DOUBLE_EQ(std::stod(r[0]), slice.cell_x(i));
      EXPECT_DOUBLE_EQ(std::stod(r[1]), slice.cell_z(k));
      EXPECT_EQ(r[6], std::to_string(slice.at(i, k).count));
      if (std::isnan(slice.at(i, k).volumetric_strain)) {
        EXPECT_EQ(r[2], "nan");
      } else {
        EXPECT_DOUBLE_EQ(std::stod(r[2]), slice.at(i, k).volumetric_strain);
      }
    }
  EXPECT_EQ(rows.back()[2], "nan");  // the right-hand cells are outside the cloud
  std::filesystem::remove(path);
  // A parent that is a regular file cannot become a folder (not even for root).
  const std::filesystem::path blocker =
      std::filesystem::temp_directory_path() / "grainwave-slice-blocker-csv";
  { std::ofstream(blocker) << "file"; }
  try {
    write_strain_slice_csv(slice, blocker / "slice.csv");
    FAIL() << "no exception";
  } catch (const std::exception& error) {
    EXPECT_NE(std::string(error.what()).find("grainwave-slice-blocker-csv"), std::string::npos)
        << error.what();
  }
  std::filesystem::remove(blocker);
}

// Each bad option, and mismatched or bad particle data, throws std::invalid_argument naming it.
TEST(StrainField, BadOptionsThrowNamingTheOption) {
  const Cloud cloud = random_cloud(200, 23);
  const StrainSliceOptions good = zox_mid_slice(cloud.box, 4, 8, 2e-3);
  const auto expect_named = [&](const StrainSliceOptions& o, const std::vector<Vec3>& reference,
                                const std::vector<Vec3>& current, const std::vector<double>& radii,
                                const std::string& name) {
    try {
      local_strain_slice(reference, current, radii, o);
      ADD_FAILURE() << name << ": no exception";
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find(name), std::string::npos) << error.what();
    }
  };
  const auto with = [&](auto change) {
    StrainSliceOptions o = good;
    change(o);
    return o;
  };
  const auto& x = cloud.reference;
  const auto& r = cloud.radii;
  expect_named(with([](auto& o) { o.nx = 0; }), x, x, r, "'nx'");
  expect_named(with([](auto& o) { o.nz = -3; }), x, x, r, "'nz'");
  expect_named(with([](auto& o) { o.radius = 0.0; }), x, x, r, "'radius'");
  expect_named(with([](auto& o) { o.radius = -1e-3; }), x, x, r, "'radius'");
  expect_named(with([](auto& o) { o.half_thickness = 0.0; }), x, x, r, "'half_thickness'");
  expect_named(with([](auto& o) { o.x_max = o.x_min; }), x, x, r, "'x_max'");
  expect_named(with([](auto& o) { o.z_max = o.z_min - 1e-3; }), x, x, r, "'z_max'");
  expect_named(with([](auto& o) { o.y = std::nan(""); }), x, x, r, "'y'");
  expect_named(with([](auto& o) { o.min_particles = 3; }), x, x, r, "'min_particles'");
  expect_named(with([](auto& o) { o.min_conditioning = 1.0; }), x, x, r, "'min_conditioning'");
  std::vector<Vec3> shorter(x.begin(), x.end() - 1);
  expect_named(good, x, shorter, r, "current");
  expect_named(good, x, x, std::vector<double>(r.begin(), r.end() - 1), "radii");
  std::vector<Vec3> bad = x;
  bad[5].x() = std::nan("");
  expect_named(good, bad, x, r, "reference[5]");
  expect_named(good, x, bad, r, "current[5]");
  std::vector<double> negative = r;
  negative[9] = -1e-4;
  expect_named(good, x, x, negative, "radii[9]");
}

// From a Simulation: positions by id; an affine move of every particle comes back as its strain,
// through both convenience overloads.
TEST(StrainField, FromSimulationStates) {
  namespace gt = grainwave::dem::testing;
  gt::Pack pack = gt::jittered_lattice(12, 1.1e-3, 0.4e-3, 0.5e-3, 0.2e-3, 5);
  gt::no_walls(pack.model);
  Simulation reference(pack.model, pack.positions);
  reference.rebuild_neighbours();  // re-sorts the storage order: ids must still map
  const std::vector<Vec3> stored = positions_by_id(reference);
  ASSERT_EQ(stored.size(), pack.positions.size());
  for (std::size_t id = 0; id < stored.size(); ++id) EXPECT_EQ(stored[id], pack.positions[id]);

  Simulation current(pack.model, pack.positions);
  Eigen::Matrix3d a;
  a << 0.002, 0.0, 0.001, 0.0, 0.002, 0.0, -0.0005, 0.0, -0.01;
  for (std::size_t id = 0; id < stored.size(); ++id)
    current.set_position(static_cast<int>(id), stored[id] + a * stored[id]);
  current.rebuild_neighbours();
  const StrainSliceOptions o = zox_mid_slice(current.model().box, 6, 6, 3e-3);
  const Eigen::Matrix3d expected = -0.5 * (a + a.transpose());
  for (const StrainSlice& slice :
       {local_strain_slice(stored, current, o), local_strain_slice(reference, current, o)}) {
    for (const StrainCell& c : slice.cells) {
      ASSERT_TRUE(std::isfinite(c.volumetric_strain)) << c.count;
      EXPECT_LT(max_abs(c.strain - expected), 1e-12);
    }
  }
  gt::Pack other = gt::jittered_lattice(3, 1.1e-3, 0.4e-3, 0.5e-3, 0.0, 5);
  gt::no_walls(other.model);
  const Simulation small(other.model, other.positions);
  EXPECT_THROW(local_strain_slice(small, current, o), std::invalid_argument);
}
