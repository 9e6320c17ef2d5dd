#include "dem/engine/crack_log.hpp"

#include <algorithm>
#include <stdexcept>
#include <tuple>

#include "dem/engine/vtu_writer.hpp"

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

void write_cracks_vtu(const CrackLog& log, const std::string& path) {
  const std::span<const Crack> cracks = log.cracks();
  const std::size_t n = cracks.size();
  std::vector<Vec3> position(n), normal(n);
  std::vector<std::int32_t> mode(n);
  std::vector<std::int64_t> step(n);
  std::vector<std::uint64_t> particle_i(n), particle_j(n);
  std::vector<double> time(n), normal_stress(n), shear_stress(n), radius(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Crack& c = cracks[k];
    position[k] = c.position;
    normal[k] = c.normal;
    mode[k] = static_cast<std::int32_t>(c.mode);
    step[k] = c.step;
    particle_i[k] = c.particle_i;
    particle_j[k] = c.particle_j;
    time[k] = c.time;
    normal_stress[k] = c.normal_stress;
    shear_stress[k] = c.shear_stress;
    radius[k] = c.radius;
  }
  // ASCII: a run's cracks are few, and the file stays readable as text.
  VtuWriter vtu(VtuWriter::Encoding::ascii,
                "grainwave crack log: bond failures (Li & Fjaer 2012, eq 9); mode 1 tensile, "
                "2 compressive, 3 shear; time in s, stresses in Pa, compression positive, radius "
                "in m");
  vtu.set_points(position);
  vtu.set_vertex_cells();
  vtu.add_point_array("mode", mode);
  vtu.add_point_array("step", step);
  vtu.add_point_array("time", time);
  vtu.add_point_array("particle_i", particle_i);
  vtu.add_point_array("particle_j", particle_j);
  vtu.add_point_array("normal_stress", normal_stress);
  vtu.add_point_array("shear_stress", shear_stress);
  vtu.add_point_array("radius", radius);
  vtu.add_point_array("normal", normal);
  vtu.write(path);
}

}  // namespace grainwave::dem
