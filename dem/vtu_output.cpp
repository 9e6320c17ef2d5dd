// VTU (XML UnstructuredGrid, ASCII) writers, no VTK dependency.
#include "dem/vtu_output.hpp"

#include <fstream>
#include <iomanip>
#include <sstream>

#include "dem/simulation.hpp"

namespace grainwave::dem {

namespace {

void begin(std::ostringstream& os, std::size_t points, std::size_t cells) {
  os << std::setprecision(17);
  os << "<?xml version=\"1.0\"?>\n"
     << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
     << "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << points << "\" NumberOfCells=\"" << cells
     << "\">\n";
}

void points(std::ostringstream& os, const std::vector<Vec3>& p) {
  os << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Vec3& x : p) os << x[0] << ' ' << x[1] << ' ' << x[2] << '\n';
  os << "</DataArray>\n</Points>\n";
}

void cells(std::ostringstream& os, std::size_t count, int vertices, int vtk_type) {
  os << "<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t c = 0; c < count * vertices; ++c) os << c << '\n';
  os << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t c = 1; c <= count; ++c) os << c * vertices << '\n';
  os << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t c = 0; c < count; ++c) os << vtk_type << '\n';
  os << "</DataArray>\n</Cells>\n";
}

template <class T>
void scalars(std::ostringstream& os, const char* type, const char* name, const std::vector<T>& v) {
  os << "<DataArray type=\"" << type << "\" Name=\"" << name << "\" format=\"ascii\">\n";
  for (const T& x : v) os << x << '\n';
  os << "</DataArray>\n";
}

void vectors(std::ostringstream& os, const char* name, const std::vector<Vec3>& v) {
  os << "<DataArray type=\"Float64\" Name=\"" << name
     << "\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Vec3& x : v) os << x[0] << ' ' << x[1] << ' ' << x[2] << '\n';
  os << "</DataArray>\n";
}

void end(std::ostringstream& os) {
  os << "</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
}

}  // namespace

void Simulation::write_particles_vtu(const std::filesystem::path& file) const {
  const std::size_t n = size();
  std::vector<Vec3> x(n), v(n), w(n);
  std::vector<double> r(n);
  std::vector<int> id(n), coordination(n, 0);
  for (std::size_t i = 0; i < n; ++i) {  // by id, so files of one run line up
    const int k = state_.index_of[i];
    x[i] = state_.position[k];
    v[i] = state_.velocity[k];
    w[i] = state_.spin[k];
    r[i] = state_.radius[k];
    id[i] = static_cast<int>(i);
  }
  for (const ContactInfo& c : contacts()) {
    if (!(c.force_on_j.squaredNorm() > 0.0)) continue;
    ++coordination[c.id_i];
    if (c.id_j >= 0) ++coordination[c.id_j];
  }
  std::ostringstream os;
  begin(os, n, n);
  points(os, x);
  cells(os, n, 1, 1);  // VTK_VERTEX
  os << "<PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
  scalars(os, "Float64", "radius", r);
  vectors(os, "velocity", v);
  vectors(os, "spin", w);
  scalars(os, "Int32", "coordination", coordination);
  scalars(os, "Int32", "id", id);
  os << "</PointData>\n";
  end(os);
  write_file_atomically(file, os.str());
}

void Simulation::write_contacts_vtu(const std::filesystem::path& file) const {
  const std::vector<ContactInfo> all = contacts();
  std::vector<Vec3> ends;
  std::vector<double> fn, fs;
  std::vector<Vec3> force;
  std::vector<int> id_i, id_j;
  for (const ContactInfo& c : all) {
    const Vec3 xi = state_.position[state_.index_of[c.id_i]];
    ends.push_back(xi);
    ends.push_back(c.id_j >= 0 ? state_.position[state_.index_of[c.id_j]] : c.point);
    fn.push_back(c.normal_force);
    fs.push_back(c.shear_force.norm());
    force.push_back(c.force_on_j);
    id_i.push_back(c.id_i);
    id_j.push_back(c.id_j);
  }
  std::ostringstream os;
  begin(os, ends.size(), all.size());
  points(os, ends);
  cells(os, all.size(), 2, 3);  // VTK_LINE
  os << "<CellData Scalars=\"normal_force\">\n";
  scalars(os, "Float64", "normal_force", fn);
  scalars(os, "Float64", "shear_force", fs);
  vectors(os, "force", force);
  scalars(os, "Int32", "id_i", id_i);
  scalars(os, "Int32", "id_j", id_j);  // −1 − wall for wall contacts
  os << "</CellData>\n";
  end(os);
  write_file_atomically(file, os.str());
}

PvdSeries::PvdSeries(std::filesystem::path pvd_file) : file_(std::move(pvd_file)) {}

void PvdSeries::add(double time, const std::filesystem::path& vtu_file) {
  std::filesystem::path rel = vtu_file;
  if (vtu_file.is_absolute() && file_.has_parent_path())
    rel = std::filesystem::relative(vtu_file, std::filesystem::absolute(file_).parent_path());
  entries_.emplace_back(time, rel.generic_string());
  std::ostringstream os;
  os << std::setprecision(17);
  os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
        "byte_order=\"LittleEndian\">\n<Collection>\n";
  for (const auto& [t, f] : entries_)
    os << "<DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << f << "\"/>\n";
  os << "</Collection>\n</VTKFile>\n";
  write_file_atomically(file_, os.str());
}

}  // namespace grainwave::dem
