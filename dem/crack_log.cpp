#include "dem/crack_log.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <tuple>

namespace grainwave::dem {

const char* failure_mode_name(BondFailure mode) {
  switch (mode) {
    case BondFailure::tensile:
      return "tensile";
    case BondFailure::compressive:
      return "compressive";
    case BondFailure::shear:
      return "shear";
    case BondFailure::none:
      break;
  }
  return "none";
}

void CrackLog::record(double time, std::int64_t step, std::uint64_t particle_i,
                      std::uint64_t particle_j, const Vec3& position, const Vec3& normal,
                      double radius, const ContactResponse& response) {
  if (response.failure == BondFailure::none) return;
  record(Crack{time, step, response.failure, position, normal, particle_i, particle_j, radius,
               response.failure_normal_stress, response.failure_shear_stress});
}

void CrackLog::record(const Crack& crack) {
  switch (crack.mode) {
    case BondFailure::tensile:
      ++counts_.tensile;
      break;
    case BondFailure::compressive:
      ++counts_.compressive;
      break;
    case BondFailure::shear:
      ++counts_.shear;
      break;
    case BondFailure::none:
      return;
  }
  cracks_.push_back(crack);
}

void CrackLog::append(const CrackLog& other) {
  for (const Crack& crack : other.cracks_) record(crack);
}

void CrackLog::sort() {
  std::stable_sort(cracks_.begin(), cracks_.end(), [](const Crack& a, const Crack& b) {
    return std::tie(a.step, a.particle_i, a.particle_j) <
           std::tie(b.step, b.particle_i, b.particle_j);
  });
}

void CrackLog::clear() {
  cracks_.clear();
  counts_ = {};
}

namespace {

// One <DataArray> of point data, ASCII, one value (or vector) per crack.
template <class Value>
void write_array(std::ofstream& out, const char* type, const char* name, int components,
                 std::span<const Crack> cracks, Value value) {
  out << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\"";
  if (components > 1) out << " NumberOfComponents=\"" << components << "\"";
  out << " format=\"ascii\">\n";
  for (const Crack& c : cracks) {
    out << "          ";
    value(out, c);
    out << "\n";
  }
  out << "        </DataArray>\n";
}

void write_vector(std::ofstream& out, const Vec3& v) {
  out << v.x() << " " << v.y() << " " << v.z();
}

}  // namespace

void write_cracks_vtu(const CrackLog& log, const std::string& path) {
  const std::span<const Crack> cracks = log.cracks();
  const std::size_t n = cracks.size();
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary);
    if (!out) throw std::runtime_error("cannot write " + temporary);
    out.precision(17);
    out << "<?xml version=\"1.0\"?>\n"
        << "<!-- grainwave crack log: bond failures (Li & Fjaer 2012, eq 9); mode 1 tensile, "
           "2 compressive, 3 shear; stresses in Pa, compression positive -->\n"
        << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
           "header_type=\"UInt64\">\n"
        << "  <UnstructuredGrid>\n"
        << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << n << "\">\n"
        << "      <PointData Scalars=\"mode\" Vectors=\"normal\">\n";
    write_array(out, "Int32", "mode", 1, cracks,
                [](std::ofstream& o, const Crack& c) { o << static_cast<int>(c.mode); });
    write_array(out, "Int64", "step", 1, cracks,
                [](std::ofstream& o, const Crack& c) { o << c.step; });
    write_array(out, "Float64", "time", 1, cracks,
                [](std::ofstream& o, const Crack& c) { o << c.time; });
    write_array(out, "UInt64", "particle_i", 1, cracks,
                [](std::ofstream& o, const Crack& c) { o << c.particle_i; });
    write_array(out, "UInt64", "particle_j", 1, cracks,
                [](std::ofstream& o, const Crack& c) { o << c.particle_j; });
    write_array(out, "Float64", "normal_stress", 1, cracks,
                [](std::ofstream& o, const Crack& c) { o << c.normal_stress; });
    write_array(out, "Float64", "shear_stress", 1, cracks,
                [](std::ofstream& o, const Crack& c) { o << c.shear_stress; });
    write_array(out, "Float64", "radius", 1, cracks,
                [](std::ofstream& o, const Crack& c) { o << c.radius; });
    write_array(out, "Float64", "normal", 3, cracks,
                [](std::ofstream& o, const Crack& c) { write_vector(o, c.normal); });
    out << "      </PointData>\n"
        << "      <Points>\n";
    write_array(out, "Float64", "Points", 3, cracks,
                [](std::ofstream& o, const Crack& c) { write_vector(o, c.position); });
    out << "      </Points>\n"
        << "      <Cells>\n"
        << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i) out << "          " << i << "\n";
    out << "        </DataArray>\n"
        << "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i) out << "          " << i + 1 << "\n";
    out << "        </DataArray>\n"
        << "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i) out << "          1\n";  // VTK_VERTEX
    out << "        </DataArray>\n"
        << "      </Cells>\n"
        << "    </Piece>\n"
        << "  </UnstructuredGrid>\n"
        << "</VTKFile>\n";
    if (!out) throw std::runtime_error("cannot write " + temporary);
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) throw std::runtime_error("cannot rename " + temporary + " to " + path);
}

}  // namespace grainwave::dem
