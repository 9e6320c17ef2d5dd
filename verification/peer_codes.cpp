#include "verification/peer_codes.hpp"

#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/atomic_file.hpp"
#include "common/program.hpp"

namespace grainwave::verification {

namespace {

// Both inputs take every number from -var on the command line. Plates: xlo xhi ylo yhi zlo zhi.
constexpr const char* kLammpsInput =
    R"(# grainwave peers: LAMMPS, Hertz-Mindlin between six moving plates
units si
atom_style sphere
atom_modify map array
boundary f f f
newton off
comm_modify vel yes
read_data ${data}
neighbor ${skin} bin
neigh_modify delay 0 every 1 check yes
pair_style granular
pair_coeff * * hertz/material ${E} ${e} ${nu} tangential mindlin NULL 1.0 ${mu} damping tsuji
timestep ${dt}
variable t equal time
variable dxlo equal ${vx}*v_t
variable dxhi equal -${vx}*v_t
variable dylo equal ${vy}*v_t
variable dyhi equal -${vy}*v_t
variable dzlo equal ${vz}*v_t
variable dzhi equal -${vz}*v_t
region rxlo plane ${xlo} 0 0 1 0 0 side in move v_dxlo NULL NULL
region rxhi plane ${xhi} 0 0 -1 0 0 side in move v_dxhi NULL NULL
region rylo plane 0 ${ylo} 0 0 1 0 side in move NULL v_dylo NULL
region ryhi plane 0 ${yhi} 0 0 -1 0 side in move NULL v_dyhi NULL
region rzlo plane 0 0 ${zlo} 0 0 1 side in move NULL NULL v_dzlo
region rzhi plane 0 0 ${zhi} 0 0 -1 side in move NULL NULL v_dzhi
variable wall string "granular hertz/material ${Ew} ${e} ${nu} tangential mindlin NULL 1.0 ${muw} damping tsuji"
fix wxlo all wall/gran/region ${wall} region rxlo contacts
fix wxhi all wall/gran/region ${wall} region rxhi contacts
fix wylo all wall/gran/region ${wall} region rylo contacts
fix wyhi all wall/gran/region ${wall} region ryhi contacts
fix wzlo all wall/gran/region ${wall} region rzlo contacts
fix wzhi all wall/gran/region ${wall} region rzhi contacts
fix integr all nve/sphere
compute fxlo all reduce sum f_wxlo[2]
compute fxhi all reduce sum f_wxhi[2]
compute fylo all reduce sum f_wylo[3]
compute fyhi all reduce sum f_wyhi[3]
compute fzlo all reduce sum f_wzlo[4]
compute fzhi all reduce sum f_wzhi[4]
thermo_style custom step c_fxlo c_fxhi c_fylo c_fyhi c_fzlo c_fzhi
thermo_modify norm no lost error format float %.17g
thermo ${every}
run ${steps}
write_dump all custom ${dump} id x y z radius modify format float %.17g
)";

constexpr const char* kLiggghtsInput =
    R"(# grainwave peers: LIGGGHTS, Hertz-Mindlin between six moving plates
units si
hard_particles yes
atom_style sphere
atom_modify map array
boundary f f f
newton off
communicate single vel yes
read_data ${data}
neighbor ${skin} bin
neigh_modify delay 0 every 1 check yes
fix m1 all property/global youngsModulus peratomtype ${E} ${E}
fix m2 all property/global poissonsRatio peratomtype ${nu} ${nu}
fix m3 all property/global coefficientRestitution peratomtypepair 2 ${e} ${e} ${e} ${e}
fix m4 all property/global coefficientFriction peratomtypepair 2 ${mu} ${muw} ${muw} ${muw}
pair_style gran model hertz tangential history
pair_coeff * *
timestep ${dt}
fix pxlo all mesh/surface/stress file xlo.stl type 2 wear off
fix pxhi all mesh/surface/stress file xhi.stl type 2 wear off
fix pylo all mesh/surface/stress file ylo.stl type 2 wear off
fix pyhi all mesh/surface/stress file yhi.stl type 2 wear off
fix pzlo all mesh/surface/stress file zlo.stl type 2 wear off
fix pzhi all mesh/surface/stress file zhi.stl type 2 wear off
fix walls all wall/gran model hertz tangential history mesh n_meshes 6 meshes pxlo pxhi pylo pyhi pzlo pzhi
fix mxlo all move/mesh mesh pxlo linear ${vx} 0 0
fix mxhi all move/mesh mesh pxhi linear -${vx} 0 0
fix mylo all move/mesh mesh pylo linear 0 ${vy} 0
fix myhi all move/mesh mesh pyhi linear 0 -${vy} 0
fix mzlo all move/mesh mesh pzlo linear 0 0 ${vz}
fix mzhi all move/mesh mesh pzhi linear 0 0 -${vz}
fix integr all nve/sphere
thermo_style custom step f_pxlo[1] f_pxhi[1] f_pylo[2] f_pyhi[2] f_pzlo[3] f_pzhi[3]
thermo_modify norm no lost error format float %.17g
thermo ${every}
run ${steps}
dump d all custom 1 ${dump} id x y z radius
dump_modify d format "%d %.17g %.17g %.17g %.17g"
run 0
)";

// One plate as two triangles, `half` beyond the box on its other two axes (it must stay
// inside the data file's box, which is 4 r_max beyond the plates).
std::string plate_stl(int axis, double at, const AxisBox& box, double half) {
  const int b = (axis + 1) % 3, c = (axis + 2) % 3;
  auto corner = [&](double u, double v) {
    std::array<double, 3> p{};
    p[axis] = at;
    p[b] = u;
    p[c] = v;
    return fmt::format("    vertex {:.17g} {:.17g} {:.17g}\n", p[0], p[1], p[2]);
  };
  const double u0 = box.lo[b] - half, u1 = box.hi[b] + half;
  const double v0 = box.lo[c] - half, v1 = box.hi[c] + half;
  std::string s = "solid plate\n";
  for (const auto& tri :
       {std::array<std::string, 3>{corner(u0, v0), corner(u1, v0), corner(u1, v1)},
        std::array<std::string, 3>{corner(u0, v0), corner(u1, v1), corner(u0, v1)}})
    s += "  facet normal 0 0 0\n   outer loop\n" + tri[0] + tri[1] + tri[2] +
         "   endloop\n  endfacet\n";
  return s + "endsolid plate\n";
}

std::vector<std::string> variables(Peer peer, const PeerSetup& s) {
  const AxisBox& b = s.start.spheres.box;
  const double nu = s.poisson_ratio;
  // LAMMPS's plates take E* = E/(2(1 − ν)): E/(1 + ν) gives them the particles' E/(2(1 − ν²)).
  const double wall_e = peer == Peer::lammps ? s.youngs_modulus / (1.0 + nu) : s.youngs_modulus;
  const std::vector<std::pair<const char*, double>> values{{"skin", s.skin},
                                                           {"E", s.youngs_modulus},
                                                           {"Ew", wall_e},
                                                           {"e", s.restitution},
                                                           {"nu", nu},
                                                           {"mu", s.grain_friction},
                                                           {"muw", s.platen_friction},
                                                           {"dt", s.timestep},
                                                           {"xlo", b.lo[0]},
                                                           {"xhi", b.hi[0]},
                                                           {"ylo", b.lo[1]},
                                                           {"yhi", b.hi[1]},
                                                           {"zlo", b.lo[2]},
                                                           {"zhi", b.hi[2]},
                                                           {"vx", s.plate_speed[0]},
                                                           {"vy", s.plate_speed[1]},
                                                           {"vz", s.plate_speed[2]},
                                                           {"every", double(s.every)},
                                                           {"steps", double(s.steps)}};
  std::vector<std::string> args;
  for (const auto& [name, v] : values) {
    args.insert(args.end(), {"-var", name, fmt::format("{:.17g}", v)});
  }
  args.insert(args.end(), {"-var", "data", "specimen.data", "-var", "dump", "end.dump"});
  return args;
}

// Thermo rows `step f1 .. f6` of the log, from the first sample after step 0 on.
void read_thermo(const std::string& log, const PeerSetup& s, PeerRun& run) {
  std::istringstream in(log);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::int64_t step = 0;
    std::array<double, 6> f{};
    if (!(row >> step)) continue;
    bool ok = true;
    for (double& v : f) ok = ok && static_cast<bool>(row >> v);
    std::string extra;
    if (!ok || (row >> extra) || step <= 0 || step % s.every != 0 || step > s.steps) continue;
    if (!run.step.empty() && step <= run.step.back()) continue;  // the dump's `run 0` repeats
    for (double& v : f) v = std::abs(v);
    run.step.push_back(step);
    run.wall_force.push_back(f);
  }
}

void read_dump(const std::filesystem::path& file, std::size_t n, PeerRun& run) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line) && line.rfind("ITEM: ATOMS", 0) != 0) {
  }
  run.position.assign(n, {});
  run.radius.assign(n, 0.0);
  std::size_t seen = 0;
  for (std::size_t id; in >> id;) {
    std::array<double, 3> x{};
    double r = 0.0;
    if (!(in >> x[0] >> x[1] >> x[2] >> r) || id < 1 || id > n)
      throw std::runtime_error(file.string() + ": unreadable atom line");
    run.position[id - 1] = x;
    run.radius[id - 1] = r;
    ++seen;
  }
  if (seen != n)
    throw std::runtime_error(fmt::format("{}: {} atoms, expected {}", file.string(), seen, n));
}

void write_inputs(Peer peer, const PeerSetup& s, const std::filesystem::path& dir) {
  write_exported_specimen(s.start,
                          peer == Peer::lammps ? ExportFormat::lammps : ExportFormat::liggghts,
                          dir / "specimen.data");
  common::write_file_atomically(dir / "in.peer",
                                peer == Peer::lammps ? kLammpsInput : kLiggghtsInput);
  if (peer != Peer::liggghts) return;
  const AxisBox& box = s.start.spheres.box;
  double r_max = 0.0;
  for (double r : s.start.spheres.r) r_max = std::max(r_max, r);
  const char* names[6] = {"xlo", "xhi", "ylo", "yhi", "zlo", "zhi"};
  for (int w = 0; w < 6; ++w) {
    const double at = w % 2 == 0 ? box.lo[w / 2] : box.hi[w / 2];
    common::write_file_atomically(dir / (std::string(names[w]) + ".stl"),
                                  plate_stl(w / 2, at, box, 2.0 * r_max));
  }
}

}  // namespace

const char* peer_name(Peer peer) {
  return peer == Peer::lammps ? "lammps" : "liggghts";
}

const char* peer_package(Peer peer) {
  return peer == Peer::lammps ? "lammps" : "liggghts";
}

std::string peer_executable(Peer peer) {
  const char* name = peer == Peer::lammps ? "lmp" : "liggghts";
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "/usr/bin");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::filesystem::path candidate = std::filesystem::path(dir) / name;
    std::error_code ec;
    if (!dir.empty() && std::filesystem::is_regular_file(candidate, ec)) return candidate.string();
  }
  return {};
}

PeerRun run_peer(Peer peer, const PeerSetup& setup, const std::filesystem::path& dir) {
  const std::string exe = peer_executable(peer);
  if (exe.empty()) throw std::runtime_error(std::string(peer_name(peer)) + " is not installed");
  std::filesystem::create_directories(dir);
  write_inputs(peer, setup, dir);
  // LIGGGHTS 3.8 crashes printing mesh messages with `-screen none`: its screen goes to the log.
  std::vector<std::string> argv{exe, "-in", "in.peer", "-log", "log.peer"};
  const std::vector<std::string> vars = variables(peer, setup);
  argv.insert(argv.end(), vars.begin(), vars.end());
  const auto started = std::chrono::steady_clock::now();
  const common::ProgramOutput out = common::run_program(argv, dir);
  PeerRun run;
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  common::write_file_atomically(dir / "screen.peer", out.text);
  const std::string tail =
      out.text.size() > 2000 ? out.text.substr(out.text.size() - 2000) : out.text;
  if (out.status != 0)
    throw std::runtime_error(fmt::format("{} exited with {}: {}", exe, out.status, tail));
  read_thermo(out.text, setup, run);
  const std::size_t expected = static_cast<std::size_t>(setup.steps / setup.every);
  if (run.step.size() != expected)
    throw std::runtime_error(fmt::format("{}: {} thermo samples, expected {}: {}", exe,
                                         run.step.size(), expected, tail));
  read_dump(dir / "end.dump", setup.start.spheres.size(), run);
  return run;
}

std::array<double, 3> plate_stress(const PeerSetup& setup, const std::array<double, 6>& force,
                                   double time) {
  const AxisBox& b = setup.start.spheres.box;
  std::array<double, 3> length{}, stress{};
  for (int a = 0; a < 3; ++a) length[a] = b.hi[a] - b.lo[a] - 2.0 * setup.plate_speed[a] * time;
  for (int a = 0; a < 3; ++a)
    stress[a] =
        0.5 * (force[2 * a] + force[2 * a + 1]) / (length[(a + 1) % 3] * length[(a + 2) % 3]);
  return stress;
}

}  // namespace grainwave::verification
