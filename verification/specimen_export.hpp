#pragma once
// `grainwave export`: a specimen as files other DEM codes read directly.
//
//   xyzr      grainwave's own sphere file (verification/sphere_file.hpp): header with the plate
//             box, N and density, then x y z r vx vy vz wx wy wz; `grainwave run` imports it.
//   lammps    a LAMMPS data file for atom_style sphere (Atoms: id type diameter density x y z;
//   liggghts  Velocities: id vx vy vz wx wy wz), one atom type, SI units. The simulation box is
//             the plate box enlarged by two largest diameters on every side, so that spheres
//             pressing into a plate stay inside it; the plate box itself is in the title line
//             (`platens xlo .. zhi ..`), where an input script places its walls. LAMMPS gets the
//             `Atoms # sphere` style hint, which LIGGGHTS 3.8 does not read; LIGGGHTS two atom
//             types, the spheres of type 1 and type 2 free for its mesh walls (a mesh needs a
//             type of its own for its material properties).
// Positions and radii are written with 17 significant digits: they read back bitwise.
#include <filesystem>
#include <string>
#include <vector>

#include "dem/engine/simulation.hpp"
#include "lab/genesis.hpp"
#include "verification/sphere_file.hpp"

namespace grainwave::verification {

enum class ExportFormat { xyzr, lammps, liggghts };
std::vector<std::string> export_format_names();
ExportFormat parse_export_format(const std::string& name);  // std::invalid_argument if unknown

struct ExportedSpecimen {
  SphereSet spheres;       // positions, radii, velocities, spins; box = the plates
  double density = 0.0;    // kg/m³ (true, not density-scaled)
  std::string provenance;  // what it came from (a line for the file's title)
};

// A sphere set as a specimen of that density (positions, radii, velocities, spins, box; the
// porosity and size of the box in its statistics), and back (at rest when it has no motion).
lab::Specimen specimen_of(const SphereSet& set, double density);
SphereSet spheres_of(const lab::Specimen& specimen);

// The end state of a `grainwave run` folder (its final-state.snapshot, and the true density from
// its summary.json), or a snapshot file (the density from its masses, which needs true masses:
// give `density` (> 0) otherwise). std::runtime_error naming the file and what is wrong.
ExportedSpecimen exported_specimen(const std::filesystem::path& source, double density = 0.0);

// Writes the specimen in the format; returns the files written.
std::vector<std::filesystem::path> write_exported_specimen(const ExportedSpecimen& specimen,
                                                           ExportFormat format,
                                                           const std::filesystem::path& file);

}  // namespace grainwave::verification
