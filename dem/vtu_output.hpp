#pragma once
// ParaView collections: a .pvd file listing VTU files by time. The particle and contact VTU
// files themselves are written by Simulation::write_particles_vtu / write_contacts_vtu.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "dem/atomic_file.hpp"

namespace grainwave::dem {

class PvdSeries {
 public:
  explicit PvdSeries(std::filesystem::path pvd_file);
  // Adds `vtu_file` (relative to the .pvd's folder, or absolute) at `time` and rewrites the .pvd
  // (atomically), so a partly finished run still opens.
  void add(double time, const std::filesystem::path& vtu_file);

 private:
  std::filesystem::path file_;
  std::vector<std::pair<double, std::string>> entries_;
};

}  // namespace grainwave::dem
