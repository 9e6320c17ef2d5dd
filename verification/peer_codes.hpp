#pragma once
// The field's standard DEM codes as peers (`grainwave verify peers`): LAMMPS (Debian `lammps`,
// `pair_style granular` hertz/material + mindlin, walls `fix wall/gran/region` on moving planes)
// and LIGGGHTS-PUBLIC 3.8 (Debian `liggghts`, `pair_style gran model hertz tangential history`,
// walls `fix wall/gran` on moving STL plates), run without a shell on the same start state, the
// same constants and the same plate motion as grainwave. What differs by construction, each
// measured by the suite (verification/suites/peers.yaml):
//  * LAMMPS's wall fix takes E* = E / (2(1 − ν)) (its fix_wall_gran.cpp), not the particles'
//    E / (2(1 − ν²)): it is given E / (1 + ν) so that its plates are as stiff as the others';
//  * LAMMPS's normal dashpot is Tsuji's fitted polynomial in e (`damping tsuji`; this version
//    has no `coeff_restitution`), LIGGGHTS and grainwave use −2 sqrt(5/6) β sqrt(k_n m*);
//  * LAMMPS's mindlin spring stores the tangential displacement (F_t = −k_t ξ with today's k_t),
//    LIGGGHTS and grainwave the elastic force, incremented by −k_t Δξ;
//  * neither peer evaluates forces before its first step (LIGGGHTS's plate forces read 0 at step
//    0), so samples start after it.
// Units SI.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "verification/specimen_export.hpp"

namespace grainwave::verification {

enum class Peer { lammps, liggghts };
const char* peer_name(Peer peer);
const char* peer_package(Peer peer);  // the Debian package that provides it
// The peer's executable (lmp, liggghts) on PATH, or empty if it is not installed.
std::string peer_executable(Peer peer);

struct PeerSetup {
  ExportedSpecimen start;  // positions, radii, density; spheres.box = the plates at the start
  double youngs_modulus = 10e9, poisson_ratio = 0.2, restitution = 0.5;  // Pa, -, -
  double grain_friction = 0.0, platen_friction = 0.0;
  std::array<double, 3> plate_speed{};  // m/s, each plate of the axis inwards
  double timestep = 1e-7;               // s
  std::int64_t steps = 0;
  int every = 500;     // steps between samples
  double skin = 1e-4;  // m, neighbour skin
};

struct PeerRun {
  std::vector<std::int64_t> step;                 // of each sample (from `every` on)
  std::vector<std::array<double, 6>> wall_force;  // |normal force| on xlo xhi ylo yhi zlo zhi (N)
  std::vector<std::array<double, 3>> position;    // at the end, by id (m)
  std::vector<double> radius;                     // by id (m)
  double seconds = 0.0;
};

// Runs the peer in `dir` (input, data, log and dump files stay there); std::runtime_error with
// the end of its log if it fails or its output cannot be read.
PeerRun run_peer(Peer peer, const PeerSetup& setup, const std::filesystem::path& dir);

// The plate stress per axis of a sample, σ_a = (|F_lo| + |F_hi|) / 2 / A_a, with A_a the plate
// area after `time` seconds of the setup's plate motion (Pa).
std::array<double, 3> plate_stress(const PeerSetup& setup, const std::array<double, 6>& force,
                                   double time);

}  // namespace grainwave::verification
