#pragma once
// A case's ParaView files (case file `paraview: {every_stages: N}`, verification/case_file.hpp):
//
//   DIR/particles.pvd, DIR/contacts.pvd   the time series (stage times in s): open these
//   DIR/paraview/particles_<stage>.vtu    the particles at the stage (dem/engine/vtu_output.hpp)
//   DIR/paraview/contacts_<stage>.vtu     the contact network at the stage
//
// written at every N-th stage and at each segment's last, the .pvd files rewritten after each
// so that a running or interrupted case opens too. They are made from the stages a run has
// measured (its checkpoint carries them), so after a resume they list every stage once.
// Writing reads the engine's state only: the results do not depend on it.
#include <filesystem>
#include <string>
#include <vector>

#include "dem/engine/simulation.hpp"

namespace grainwave::verification {

inline constexpr const char* kParaviewFolder = "paraview";
inline constexpr const char* kParticlesPvd = "particles.pvd";
inline constexpr const char* kContactsPvd = "contacts.pvd";

// Does a case with paraview.every_stages = `every` write this stage (0: never)?
bool paraview_stage(int every, int stage, bool segment_end);

// Writes the stage's particle and contact files; returns their paths relative to `out`.
std::vector<std::string> write_paraview_stage(const dem::Simulation& sim,
                                              const std::filesystem::path& out, int stage);

// A stage in the series: its number and time (s).
struct ParaviewStage {
  int stage = 0;
  double time = 0.0;
};

// Writes DIR/particles.pvd and DIR/contacts.pvd listing `stages` in order; returns their names.
std::vector<std::string> write_paraview_series(const std::filesystem::path& out,
                                               const std::vector<ParaviewStage>& stages);

}  // namespace grainwave::verification
