#include "verification/paraview_output.hpp"

#include <fmt/core.h>

#include "dem/engine/vtu_output.hpp"

namespace grainwave::verification {

namespace {

std::string stage_file(const char* what, int stage) {
  return fmt::format("{}/{}_{:04d}.vtu", kParaviewFolder, what, stage);
}

}  // namespace

bool paraview_stage(int every, int stage, bool segment_end) {
  return every > 0 && (stage % every == 0 || segment_end);
}

std::vector<std::string> write_paraview_stage(const dem::Simulation& sim,
                                              const std::filesystem::path& out, int stage) {
  const std::string particles = stage_file("particles", stage);
  const std::string contacts = stage_file("contacts", stage);
  sim.write_particles_vtu(out / particles);
  sim.write_contacts_vtu(out / contacts);
  return {particles, contacts};
}

std::vector<std::string> write_paraview_series(const std::filesystem::path& out,
                                               const std::vector<ParaviewStage>& stages) {
  std::vector<dem::PvdEntry> particles, contacts;
  for (const ParaviewStage& s : stages) {
    particles.push_back({s.time, stage_file("particles", s.stage)});
    contacts.push_back({s.time, stage_file("contacts", s.stage)});
  }
  dem::write_pvd(out / kParticlesPvd, particles);
  dem::write_pvd(out / kContactsPvd, contacts);
  return {kParticlesPvd, kContactsPvd};
}

}  // namespace grainwave::verification
