// The engine's VTU files (dem/engine/vtu_output.hpp) and .pvd collections.
#include "dem/engine/vtu_output.hpp"

#include <iomanip>
#include <sstream>
#include <variant>

#include "common/atomic_file.hpp"
#include "dem/engine/simulation.hpp"
#include "dem/engine/vtu_writer.hpp"
#include "dem/laws/li_fjaer_law.hpp"

namespace grainwave::dem {

namespace {

// The state of every contact of Simulation::contacts(), in its order: the same walk over the
// particles' pair slots, then their wall slots.
std::vector<ContactState> contact_states(const State& st) {
  const auto* bonds = std::get_if<HistoryArray<LiFjaerLaw>>(&st.pair_history);
  auto pair_state = [&](int k) {
    if (bonds) {
      if (bonds->history[k].state == LiFjaerLaw::State::bonded) return ContactState::bonded;
      if (bonds->history[k].state == LiFjaerLaw::State::broken) return ContactState::broken;
    }
    return ContactState::unbonded;
  };
  std::vector<ContactState> out;
  const int n = static_cast<int>(st.id.size());
  for (int i = 0; i < n; ++i) {
    for (int k = st.pair_start[i]; k < st.pair_start[i + 1]; ++k)
      if (st.pair_active[k]) out.push_back(pair_state(k));
    for (int k = st.wall_start[i]; k < st.wall_start[i + 1]; ++k)
      if (st.wall_active[k]) out.push_back(ContactState::wall);
  }
  return out;
}

// Per particle (by id): how its contacts stand, and how many of its bonds have failed.
struct ParticleContacts {
  std::vector<std::int32_t> bonds_intact, bonds_broken, unbonded, wall, load_bearing;
  explicit ParticleContacts(std::size_t n)
      : bonds_intact(n), bonds_broken(n), unbonded(n), wall(n), load_bearing(n) {}
};

ParticleContacts particle_contacts(const Simulation& sim) {
  ParticleContacts out(sim.size());
  const std::vector<ContactInfo> all = sim.contacts();
  const std::vector<ContactState> states = contact_states(sim.state());
  for (std::size_t c = 0; c < all.size(); ++c) {
    const ContactInfo& ci = all[c];
    const bool pair = ci.id_j >= 0;
    auto& count = states[c] == ContactState::wall     ? out.wall
                  : states[c] == ContactState::bonded ? out.bonds_intact
                                                      : out.unbonded;
    ++count[ci.id_i];
    if (pair) ++count[ci.id_j];
    if (!(ci.force_on_j.squaredNorm() > 0.0)) continue;
    ++out.load_bearing[ci.id_i];
    if (pair) ++out.load_bearing[ci.id_j];
  }
  for (const Crack& crack : sim.crack_log().cracks()) {
    ++out.bonds_broken[crack.particle_i];
    ++out.bonds_broken[crack.particle_j];
  }
  return out;
}

std::string seconds(double t) {
  std::ostringstream os;
  os << std::setprecision(9) << t << " s";
  return os.str();
}

}  // namespace

void Simulation::write_particles_vtu(const std::filesystem::path& file) const {
  const std::size_t n = size();
  std::vector<Vec3> x(n), v(n), w(n), f(n);
  std::vector<double> r(n);
  std::vector<std::int32_t> id(n);
  for (std::size_t i = 0; i < n; ++i) {  // by id, so files of one run line up
    const int k = state_.index_of[i];
    x[i] = state_.position[k];
    v[i] = state_.velocity[k];
    w[i] = state_.spin[k];
    f[i] = state_.force[k];
    r[i] = state_.radius[k];
    id[i] = static_cast<std::int32_t>(i);
  }
  const ParticleContacts counts = particle_contacts(*this);
  VtuWriter vtu(VtuWriter::Encoding::binary,
                "grainwave particles at t = " + seconds(time()) +
                    ": SI units as named; bonds_broken counts the failures of its bonds so far");
  vtu.set_points(x);
  vtu.set_vertex_cells();
  vtu.add_point_array("radius_m", r);
  vtu.add_point_array("velocity_m_per_s", v);
  vtu.add_point_array("spin_rad_per_s", w);
  vtu.add_point_array("force_N", f);
  vtu.add_point_array("id", id);
  vtu.add_point_array("bonds_intact", counts.bonds_intact);
  vtu.add_point_array("bonds_broken", counts.bonds_broken);
  vtu.add_point_array("contacts_unbonded", counts.unbonded);
  vtu.add_point_array("contacts_wall", counts.wall);
  vtu.add_point_array("contacts_load_bearing", counts.load_bearing);
  vtu.write(file);
}

void Simulation::write_contacts_vtu(const std::filesystem::path& file) const {
  const std::size_t n = size();
  const std::vector<ContactInfo> all = contacts();
  const std::vector<ContactState> states = contact_states(state_);
  std::vector<Vec3> points(n);
  for (std::size_t i = 0; i < n; ++i) points[i] = state_.position[state_.index_of[i]];
  std::vector<std::int32_t> first, second, state;
  std::vector<double> fn, fs, overlap;
  for (std::size_t c = 0; c < all.size(); ++c) {
    const ContactInfo& ci = all[c];
    first.push_back(ci.id_i);
    if (ci.id_j >= 0) {
      second.push_back(ci.id_j);
    } else {  // a wall contact ends at its contact point on the plate
      second.push_back(static_cast<std::int32_t>(points.size()));
      points.push_back(ci.point);
    }
    fn.push_back(ci.normal_force);
    fs.push_back(ci.shear_force.norm());
    overlap.push_back(ci.overlap);
    state.push_back(static_cast<std::int32_t>(states[c]));
  }
  VtuWriter vtu(VtuWriter::Encoding::binary,
                "grainwave contact network at t = " + seconds(time()) + ": points 0.." +
                    std::to_string(n) +
                    "-1 the particle centres by id, then wall contact points; state 0 unbonded, "
                    "1 intact bond, 2 broken bond still touching, 3 wall; forces in N "
                    "(compression positive), overlap in m");
  vtu.set_points(points);
  vtu.set_line_cells(first, second);
  vtu.add_cell_array("normal_force_N", fn);
  vtu.add_cell_array("shear_force_N", fs);
  vtu.add_cell_array("overlap_m", overlap);
  vtu.add_cell_array("state", state);
  vtu.write(file);
}

void write_pvd(const std::filesystem::path& pvd_file, const std::vector<PvdEntry>& entries) {
  std::ostringstream os;
  os << std::setprecision(17);
  os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
        "byte_order=\"LittleEndian\">\n<Collection>\n";
  for (const PvdEntry& e : entries)
    os << "<DataSet timestep=\"" << e.time << "\" group=\"\" part=\"0\" file=\"" << e.file
       << "\"/>\n";
  os << "</Collection>\n</VTKFile>\n";
  common::write_file_atomically(pvd_file, os.str());
}

PvdSeries::PvdSeries(std::filesystem::path pvd_file) : file_(std::move(pvd_file)) {}

void PvdSeries::add(double time, const std::filesystem::path& vtu_file) {
  std::filesystem::path rel = vtu_file;
  if (vtu_file.is_absolute() && file_.has_parent_path())
    rel = std::filesystem::relative(vtu_file, std::filesystem::absolute(file_).parent_path());
  entries_.push_back({time, rel.generic_string()});
  write_pvd(file_, entries_);
}

}  // namespace grainwave::dem
