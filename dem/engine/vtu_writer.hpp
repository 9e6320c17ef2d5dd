#pragma once
// One VTK XML UnstructuredGrid piece (.vtu) built in memory, without a VTK dependency: the
// particle and contact-network files of a run (dem/engine/vtu_output.cpp) and the crack log
// (dem/engine/crack_log.cpp). ParaView and meshio read both encodings:
//   binary — each array inline, base64 of a UInt64 byte count followed by the little-endian
//            values (header and data in one base64 run, as VTK and meshio write it), ~1.4 bytes
//            per byte of data;
//   ascii  — decimal text, 17 significant digits (round-trips doubles).
//
// An empty set (no cells) is written as one VTK_POLY_VERTEX cell without points, and each cell
// array with one placeholder tuple (NaN, or −1 for integers): meshio (≤ 7.0, Debian 12) raises on
// a piece without cells, while it skips a poly-vertex (it reads zero cells) and VTK draws an
// empty poly-vertex as nothing.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "dem/contact/contact_law.hpp"

namespace grainwave::dem {

class VtuWriter {
 public:
  enum class Encoding { binary, ascii };

  // `comment` (optional) goes into an XML comment after the declaration: units, codes.
  explicit VtuWriter(Encoding encoding = Encoding::binary, std::string comment = "");

  void set_points(std::span<const Vec3> points);
  // The cells: one VTK_VERTEX per point, or one VTK_LINE per pair of point indices.
  void set_vertex_cells();
  void set_line_cells(std::span<const std::int32_t> first, std::span<const std::int32_t> second);

  // Point (per point) and cell (per cell) arrays, written in the order added. Throws
  // std::invalid_argument if the count differs from the points' or cells'.
  void add_point_array(const std::string& name, std::span<const double> values);
  void add_point_array(const std::string& name, std::span<const std::int32_t> values);
  void add_point_array(const std::string& name, std::span<const std::int64_t> values);
  void add_point_array(const std::string& name, std::span<const std::uint64_t> values);
  void add_point_array(const std::string& name, std::span<const Vec3> values);
  void add_cell_array(const std::string& name, std::span<const double> values);
  void add_cell_array(const std::string& name, std::span<const std::int32_t> values);
  void add_cell_array(const std::string& name, std::span<const Vec3> values);

  std::size_t point_count() const { return points_; }
  std::size_t cell_count() const { return cells_; }  // 0 for an empty set (placeholder aside)

  // The whole .vtu document.
  std::string text() const;
  // Writes it atomically (common/atomic_file.hpp); throws std::runtime_error naming the file.
  void write(const std::filesystem::path& file) const;

 private:
  struct Array {
    std::string xml;  // the complete <DataArray> element
  };
  template <class T>
  std::string data_array(const char* type, const std::string& name, int components,
                         std::span<const T> values) const;
  template <class T>
  void add(std::vector<Array>& to, std::size_t expected, const char* where, const char* type,
           const std::string& name, int components, std::span<const T> values);
  void set_cells(std::vector<std::int32_t> connectivity, std::vector<std::int32_t> offsets,
                 std::vector<std::uint8_t> types);

  Encoding encoding_;
  std::string comment_;
  std::size_t points_ = 0, cells_ = 0;
  std::string points_xml_, cells_xml_;
  std::vector<Array> point_arrays_, cell_arrays_;
};

}  // namespace grainwave::dem
