#include "dem/engine/vtu_writer.hpp"

#include <bit>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "common/atomic_file.hpp"

namespace grainwave::dem {

static_assert(std::endian::native == std::endian::little, "the VTU files are LittleEndian");

namespace {

constexpr std::uint8_t kVtkVertex = 1, kVtkPolyVertex = 2, kVtkLine = 3;

std::string base64(std::string_view bytes) {
  static constexpr char kDigits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const auto a = static_cast<unsigned char>(bytes[i]),
               b = static_cast<unsigned char>(bytes[i + 1]),
               c = static_cast<unsigned char>(bytes[i + 2]);
    out += kDigits[a >> 2];
    out += kDigits[((a & 3) << 4) | (b >> 4)];
    out += kDigits[((b & 15) << 2) | (c >> 6)];
    out += kDigits[c & 63];
  }
  if (const std::size_t rest = bytes.size() - i; rest > 0) {
    const auto a = static_cast<unsigned char>(bytes[i]);
    const auto b = rest > 1 ? static_cast<unsigned char>(bytes[i + 1]) : 0u;
    out += kDigits[a >> 2];
    out += kDigits[((a & 3) << 4) | (b >> 4)];
    out += rest > 1 ? kDigits[(b & 15) << 2] : '=';
    out += '=';
  }
  return out;
}

// The scalars of `values` in order (a Vec3 gives its three components).
template <class T>
std::vector<T> flat(std::span<const T> values) {
  return {values.begin(), values.end()};
}
std::vector<double> flat(std::span<const Vec3> values) {
  std::vector<double> out;
  out.reserve(3 * values.size());
  for (const Vec3& v : values) out.insert(out.end(), {v[0], v[1], v[2]});
  return out;
}

template <class T>
T placeholder() {
  if constexpr (std::is_floating_point_v<T>)
    return std::numeric_limits<T>::quiet_NaN();
  else
    return static_cast<T>(-1);
}

}  // namespace

VtuWriter::VtuWriter(Encoding encoding, std::string comment)
    : encoding_(encoding), comment_(std::move(comment)) {}

template <class T>
std::string VtuWriter::data_array(const char* type, const std::string& name, int components,
                                  std::span<const T> values) const {
  std::ostringstream os;
  os << "<DataArray type=\"" << type << "\" Name=\"" << name << "\"";
  if (components > 1) os << " NumberOfComponents=\"" << components << "\"";
  if (encoding_ == Encoding::binary) {
    const std::uint64_t bytes = values.size() * sizeof(T);
    std::string raw(sizeof bytes + bytes, '\0');
    std::memcpy(raw.data(), &bytes, sizeof bytes);
    if (bytes > 0) std::memcpy(raw.data() + sizeof bytes, values.data(), bytes);
    os << " format=\"binary\">\n" << base64(raw) << "\n</DataArray>\n";
  } else {
    os << " format=\"ascii\">\n";  // never empty text: meshio needs it
    os.precision(17);
    for (std::size_t i = 0; i < values.size(); ++i) {
      if constexpr (sizeof(T) == 1)
        os << static_cast<int>(values[i]);
      else
        os << values[i];
      os << ((i + 1) % components == 0 ? '\n' : ' ');
    }
    os << "</DataArray>\n";
  }
  return os.str();
}

template <class T>
void VtuWriter::add(std::vector<Array>& to, std::size_t expected, const char* where,
                    const char* type, const std::string& name, int components,
                    std::span<const T> values) {
  if (values.size() != expected * components)
    throw std::invalid_argument("VtuWriter: " + std::string(where) + " array " + name + " has " +
                                std::to_string(values.size() / components) + " tuples, not " +
                                std::to_string(expected));
  // An empty set's cell arrays carry the placeholder cell's tuple.
  if (&to == &cell_arrays_ && cells_ == 0) {
    const std::vector<T> filler(components, placeholder<T>());
    to.push_back({data_array<T>(type, name, components, filler)});
    return;
  }
  to.push_back({data_array<T>(type, name, components, values)});
}

void VtuWriter::set_points(std::span<const Vec3> points) {
  points_ = points.size();
  const std::vector<double> xyz = flat(points);
  points_xml_ = "<Points>\n" + data_array<double>("Float64", "Points", 3, xyz) + "</Points>\n";
}

void VtuWriter::set_cells(std::vector<std::int32_t> connectivity, std::vector<std::int32_t> offsets,
                          std::vector<std::uint8_t> types) {
  cells_ = types.size();
  if (cells_ == 0) {  // the empty set's placeholder: a poly-vertex without points
    offsets = {0};
    types = {kVtkPolyVertex};
  }
  cells_xml_ = "<Cells>\n" + data_array<std::int32_t>("Int32", "connectivity", 1, connectivity) +
               data_array<std::int32_t>("Int32", "offsets", 1, offsets) +
               data_array<std::uint8_t>("UInt8", "types", 1, types) + "</Cells>\n";
  cell_arrays_.clear();
}

void VtuWriter::set_vertex_cells() {
  std::vector<std::int32_t> connectivity(points_), offsets(points_);
  for (std::size_t p = 0; p < points_; ++p) {
    connectivity[p] = static_cast<std::int32_t>(p);
    offsets[p] = static_cast<std::int32_t>(p + 1);
  }
  set_cells(std::move(connectivity), std::move(offsets),
            std::vector<std::uint8_t>(points_, kVtkVertex));
}

void VtuWriter::set_line_cells(std::span<const std::int32_t> first,
                               std::span<const std::int32_t> second) {
  if (first.size() != second.size())
    throw std::invalid_argument("VtuWriter: lines need as many second points as first ones");
  std::vector<std::int32_t> connectivity, offsets;
  connectivity.reserve(2 * first.size());
  offsets.reserve(first.size());
  for (std::size_t c = 0; c < first.size(); ++c) {
    for (const std::int32_t p : {first[c], second[c]}) {
      if (p < 0 || static_cast<std::size_t>(p) >= points_)
        throw std::invalid_argument("VtuWriter: line " + std::to_string(c) + " names point " +
                                    std::to_string(p) + " of " + std::to_string(points_));
      connectivity.push_back(p);
    }
    offsets.push_back(static_cast<std::int32_t>(2 * (c + 1)));
  }
  set_cells(std::move(connectivity), std::move(offsets),
            std::vector<std::uint8_t>(first.size(), kVtkLine));
}

void VtuWriter::add_point_array(const std::string& name, std::span<const double> values) {
  add(point_arrays_, points_, "point", "Float64", name, 1, values);
}
void VtuWriter::add_point_array(const std::string& name, std::span<const std::int32_t> values) {
  add(point_arrays_, points_, "point", "Int32", name, 1, values);
}
void VtuWriter::add_point_array(const std::string& name, std::span<const std::int64_t> values) {
  add(point_arrays_, points_, "point", "Int64", name, 1, values);
}
void VtuWriter::add_point_array(const std::string& name, std::span<const std::uint64_t> values) {
  add(point_arrays_, points_, "point", "UInt64", name, 1, values);
}
void VtuWriter::add_point_array(const std::string& name, std::span<const Vec3> values) {
  const std::vector<double> xyz = flat(values);
  add<double>(point_arrays_, points_, "point", "Float64", name, 3, xyz);
}
void VtuWriter::add_cell_array(const std::string& name, std::span<const double> values) {
  add(cell_arrays_, cells_, "cell", "Float64", name, 1, values);
}
void VtuWriter::add_cell_array(const std::string& name, std::span<const std::int32_t> values) {
  add(cell_arrays_, cells_, "cell", "Int32", name, 1, values);
}
void VtuWriter::add_cell_array(const std::string& name, std::span<const Vec3> values) {
  const std::vector<double> xyz = flat(values);
  add<double>(cell_arrays_, cells_, "cell", "Float64", name, 3, xyz);
}

std::string VtuWriter::text() const {
  if (cells_xml_.empty()) throw std::logic_error("VtuWriter: the cells are not set");
  std::string out = "<?xml version=\"1.0\"?>\n";
  if (!comment_.empty()) out += "<!-- " + comment_ + " -->\n";
  out +=
      "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\"" +
      std::to_string(points_) + "\" NumberOfCells=\"" + std::to_string(cells_ == 0 ? 1 : cells_) +
      "\">\n";
  out += points_xml_ + cells_xml_;
  if (!point_arrays_.empty()) {
    out += "<PointData>\n";
    for (const Array& a : point_arrays_) out += a.xml;
    out += "</PointData>\n";
  }
  if (!cell_arrays_.empty()) {
    out += "<CellData>\n";
    for (const Array& a : cell_arrays_) out += a.xml;
    out += "</CellData>\n";
  }
  out += "</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  return out;
}

void VtuWriter::write(const std::filesystem::path& file) const {
  common::write_file_atomically(file, text());
}

}  // namespace grainwave::dem
