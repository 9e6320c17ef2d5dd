#pragma once
// ParaView output of the engine: the particles and the contact network of one moment as VTU
// files (Simulation::write_particles_vtu / write_contacts_vtu, dem/engine/vtu_writer.hpp: binary,
// SI units named in the field names), and .pvd collections listing such files by time.
//
// particles: one VTK_VERTEX per particle, by id. Point data radius_m, velocity_m_per_s,
//   spin_rad_per_s, force_N (contact resultant of the last step), id, bonds_intact, bonds_broken
//   (bond failures of the particle so far, from the crack log), contacts_unbonded (pair contacts
//   without an intact bond: never bonded, or broken and still touching), contacts_wall,
//   contacts_load_bearing (pair and wall contacts carrying a force).
// contacts: points 0 … N−1 are the particle centres by id, then one point per wall contact (its
//   contact point on the plate); one VTK_LINE per contact. Cell data normal_force_N (compression
//   positive), shear_force_N (magnitude), overlap_m (negative: a bonded pair's gap) and state
//   (ContactState). No contacts: an empty set (dem/engine/vtu_writer.hpp), still valid.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace grainwave::dem {

// The `state` cell data of the contact network.
enum class ContactState : int { unbonded = 0, bonded = 1, broken = 2, wall = 3 };

// A .pvd collection's entry: a VTU file (relative to the .pvd's folder) at a time (s).
struct PvdEntry {
  double time = 0.0;
  std::string file;
};

// Writes the collection (atomically), entries in the order given.
void write_pvd(const std::filesystem::path& pvd_file, const std::vector<PvdEntry>& entries);

class PvdSeries {
 public:
  explicit PvdSeries(std::filesystem::path pvd_file);
  // Adds `vtu_file` (relative to the .pvd's folder, or absolute) at `time` and rewrites the .pvd
  // (atomically), so a partly finished run still opens.
  void add(double time, const std::filesystem::path& vtu_file);

 private:
  std::filesystem::path file_;
  std::vector<PvdEntry> entries_;
};

}  // namespace grainwave::dem
