#include "verification/specimen_export.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "common/atomic_file.hpp"
#include "results/results_folder.hpp"
#include "verification/case_runner.hpp"

namespace grainwave::verification {

namespace {

const std::vector<std::string> kFormats{"xyzr", "lammps", "liggghts"};

SphereSet snapshot_spheres(const dem::SnapshotSpheres& s) {
  lab::Specimen specimen;
  specimen.position = s.position;
  specimen.radius = s.radius;
  specimen.velocity = s.velocity;
  specimen.spin = s.spin;
  specimen.box = s.box;
  return spheres_of(specimen);
}

// The one density of true masses m = ρ (4/3)π r³, or 0 if the masses do not share one.
double density_of_masses(const dem::SnapshotSpheres& s) {
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (std::size_t i = 0; i < s.radius.size(); ++i) {
    const double rho = s.mass[i] / (4.0 / 3.0 * std::numbers::pi * std::pow(s.radius[i], 3));
    lo = std::min(lo, rho);
    hi = std::max(hi, rho);
  }
  return hi <= lo * (1.0 + 1e-12) ? 0.5 * (lo + hi) : 0.0;
}

double run_folder_density(const std::filesystem::path& dir) {
  const nlohmann::json summary = results::read_summary(dir / "summary.json");
  const nlohmann::json specimen = summary.value("specimen", nlohmann::json::object());
  if (!specimen.is_object() || !specimen.contains("density_kg_m3") ||
      !specimen["density_kg_m3"].is_number())
    throw std::runtime_error((dir / "summary.json").string() +
                             ": specimen.density_kg_m3 missing (a run of an older build); give "
                             "--density");
  return specimen["density_kg_m3"].get<double>();
}

std::string lammps_data(const ExportedSpecimen& e, bool lammps) {
  const SphereSet& s = e.spheres;
  const double r_max = *std::max_element(s.r.begin(), s.r.end());
  const double pad = 4.0 * r_max;
  std::string out = fmt::format(
      "grainwave export ({}): platens xlo {:.17g} xhi {:.17g} ylo {:.17g} yhi {:.17g} zlo {:.17g} "
      "zhi {:.17g} density {:.17g}\n\n{} atoms\n{} atom types\n\n",
      e.provenance, s.box.lo[0], s.box.hi[0], s.box.lo[1], s.box.hi[1], s.box.lo[2], s.box.hi[2],
      e.density, s.size(), lammps ? 1 : 2);
  for (int a = 0; a < 3; ++a)
    out += fmt::format("{:.17g} {:.17g} {}lo {}hi\n", s.box.lo[a] - pad, s.box.hi[a] + pad,
                       "xyz"[a], "xyz"[a]);
  out += lammps ? "\nAtoms # sphere\n\n" : "\nAtoms\n\n";
  for (std::size_t i = 0; i < s.size(); ++i)
    out += fmt::format("{} 1 {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", i + 1, 2.0 * s.r[i],
                       e.density, s.x[i], s.y[i], s.z[i]);
  if (!s.velocity.empty()) {
    out += "\nVelocities\n\n";
    for (std::size_t i = 0; i < s.size(); ++i) {
      const auto& v = s.velocity[i];
      const std::array<double, 3> w = s.spin.empty() ? std::array<double, 3>{} : s.spin[i];
      out += fmt::format("{} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", i + 1, v[0], v[1],
                         v[2], w[0], w[1], w[2]);
    }
  }
  return out;
}

}  // namespace

lab::Specimen specimen_of(const SphereSet& set, double density) {
  lab::Specimen s;
  s.density = density;
  for (std::size_t i = 0; i < set.size(); ++i) {
    s.position.emplace_back(set.x[i], set.y[i], set.z[i]);
    s.radius.push_back(set.r[i]);
  }
  for (const auto& v : set.velocity) s.velocity.emplace_back(v[0], v[1], v[2]);
  for (const auto& w : set.spin) s.spin.emplace_back(w[0], w[1], w[2]);
  for (int a = 0; a < 3; ++a) {
    s.box.lo[a] = set.box.lo[a];
    s.box.hi[a] = set.box.hi[a];
  }
  s.stats.porosity = lab::porosity(s.radius, s.box);
  s.stats.size = s.box.hi - s.box.lo;
  return s;
}

SphereSet spheres_of(const lab::Specimen& specimen) {
  SphereSet out;
  for (std::size_t i = 0; i < specimen.radius.size(); ++i) {
    out.x.push_back(specimen.position[i][0]);
    out.y.push_back(specimen.position[i][1]);
    out.z.push_back(specimen.position[i][2]);
    out.r.push_back(specimen.radius[i]);
  }
  for (const dem::Vec3& v : specimen.velocity) out.velocity.push_back({v[0], v[1], v[2]});
  for (const dem::Vec3& w : specimen.spin) out.spin.push_back({w[0], w[1], w[2]});
  for (int a = 0; a < 3; ++a) {
    out.box.lo[a] = specimen.box.lo[a];
    out.box.hi[a] = specimen.box.hi[a];
  }
  return out;
}

std::vector<std::string> export_format_names() {
  return kFormats;
}

ExportFormat parse_export_format(const std::string& name) {
  for (std::size_t k = 0; k < kFormats.size(); ++k)
    if (name == kFormats[k]) return static_cast<ExportFormat>(k);
  throw std::invalid_argument("unknown export format '" + name +
                              "' (allowed: xyzr, lammps, liggghts)");
}

ExportedSpecimen exported_specimen(const std::filesystem::path& source, double density) {
  namespace fs = std::filesystem;
  const bool folder = fs::is_directory(source);
  const fs::path snapshot = folder ? source / kFinalStateFile : source;
  if (folder && !fs::exists(snapshot))
    throw std::runtime_error(source.string() + ": no " + kFinalStateFile +
                             " (not the folder of a completed `grainwave run`)");
  dem::SnapshotSpheres state;
  try {
    state = dem::read_snapshot_spheres(snapshot);
  } catch (const dem::SnapshotError& e) {
    throw std::runtime_error(e.what());
  }
  ExportedSpecimen out;
  out.spheres = snapshot_spheres(state);
  out.provenance =
      fmt::format("{} at step {}, t = {:.6g} s", snapshot.string(), state.step, state.time);
  if (density > 0.0) {
    out.density = density;
  } else if (folder) {
    out.density = run_folder_density(source);
  } else {
    out.density = state.masses_scaled ? 0.0 : density_of_masses(state);
    if (!(out.density > 0.0))
      throw std::runtime_error(snapshot.string() +
                               ": its masses are density-scaled (or of several densities), so the "
                               "true density is not in it; give --density (kg/m3)");
  }
  return out;
}

std::vector<std::filesystem::path> write_exported_specimen(const ExportedSpecimen& specimen,
                                                           ExportFormat format,
                                                           const std::filesystem::path& file) {
  if (format == ExportFormat::xyzr)
    write_sphere_file(file.string(), specimen.spheres, specimen.density);
  else
    common::write_file_atomically(file, lammps_data(specimen, format == ExportFormat::lammps));
  return {file};
}

}  // namespace grainwave::verification
