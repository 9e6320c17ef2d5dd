// `grainwave export SNAPSHOT|RUN_DIR --format xyzr|lammps|liggghts [--out FILE] [--density RHO]`:
// a specimen as a file another code reads directly (verification/specimen_export.hpp).
#include <fmt/core.h>

#include <filesystem>
#include <memory>
#include <string>

#include "app/command.hpp"
#include "verification/config.hpp"
#include "verification/specimen_export.hpp"

namespace grainwave::cli {

namespace {

namespace gv = grainwave::verification;

std::string default_name(gv::ExportFormat format) {
  switch (format) {
    case gv::ExportFormat::xyzr:
      return "specimen.txt";
    case gv::ExportFormat::lammps:
      return "specimen.lammps.data";
    case gv::ExportFormat::liggghts:
      return "specimen.liggghts.data";
  }
  return "specimen.txt";
}

const Registration kExport{
    "export",
    "write a specimen (a run folder's end state or a snapshot) for LAMMPS, LIGGGHTS or grainwave",
    [](CLI::App& sub) -> Action {
      auto source = std::make_shared<std::string>();
      auto format = std::make_shared<std::string>("xyzr");
      auto out = std::make_shared<std::string>();
      auto density = std::make_shared<std::string>();
      sub.add_option("source", *source, "a `grainwave run` folder or a snapshot file")->required();
      sub.add_option("--format", *format, "xyzr (grainwave), lammps or liggghts (data files)")
          ->check(CLI::IsMember(gv::export_format_names()));
      sub.add_option("--out", *out,
                     "file to write (default: specimen.txt, specimen.lammps.data or "
                     "specimen.liggghts.data in the source's folder)");
      sub.add_option("--density", *density,
                     "true particle density, e.g. '2650 kg/m3' (needed for a snapshot of "
                     "density-scaled masses)");
      return [=]() -> int {
        const gv::ExportFormat f = gv::parse_export_format(*format);
        double rho = 0.0;
        if (!density->empty()) {
          try {
            rho = gv::parse_quantity(*density, gv::Dimension::density);
          } catch (const gv::UnitError& e) {
            throw UsageError(std::string("--density: ") + e.what());
          }
          if (!(rho > 0.0)) throw UsageError("--density: must be > 0, got '" + *density + "'");
        }
        const std::filesystem::path src(*source);
        if (!std::filesystem::exists(src)) throw UsageError(*source + ": no such file or folder");
        gv::ExportedSpecimen specimen;
        try {
          specimen = gv::exported_specimen(src, rho);
        } catch (const std::runtime_error& e) {
          throw UsageError(e.what());
        }
        const std::filesystem::path folder =
            std::filesystem::is_directory(src) ? src : src.parent_path();
        const std::filesystem::path file =
            out->empty() ? folder / default_name(f) : std::filesystem::path(*out);
        for (const auto& written : gv::write_exported_specimen(specimen, f, file))
          fmt::print("export: {} spheres, density {} kg/m3 -> {}\n", specimen.spheres.size(),
                     specimen.density, written.string());
        return 0;
      };
    }};

}  // namespace

}  // namespace grainwave::cli
