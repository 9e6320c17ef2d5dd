// Case kind `contact-loops`: the Li–Fjær law on one contact through the loops of the paper's
// Fig 6 and shear loops, DEM incremental update vs the exact reference (cross-check 1).
//
//   kind: contact-loops
//   radius: 0.5 mm              # of both elements (default 0.5 mm)
//   steps_per_segment: 2000     # increments per straight segment of the history
//   law_parameters: {...}       # overrides of the Li–Fjær parameter table (optional)
#include <fmt/core.h>

#include <algorithm>
#include <limits>

#include "results/results_folder.hpp"
#include "verification/case_kinds.hpp"
#include "verification/contact_law_check.hpp"
#include "verification/law_parameters.hpp"

namespace grainwave::verification {

CaseKind contact_loops_case_kind() {
  CaseKind kind;
  kind.name = "contact-loops";
  kind.summary = "one Li–Fjær contact through Fig 6's loops and shear loops vs the exact reference";
  kind.quantities = {"max_normal_force_error", "max_shear_force_error", "state_mismatches",
                     "states_visited"};
  kind.expected_seconds = 2.0;
  kind.prepare = [](const ConfigSection& c) -> CaseRun {
    const double radius = c.quantity("radius", Dimension::length, 0.5e-3, Bounds::positive());
    const int steps = static_cast<int>(c.integer("steps_per_segment", 2000, 1, 10'000'000));
    dem::LiFjaerLaw::Params params;
    if (auto section = c.optional_section("law_parameters")) {
      read_law_parameters(*section, dem::LiFjaerLaw::parameters(), params);
    }
    return [=](const CaseContext& ctx) -> Measurements {
      ctx.report("driving the contact loops");
      const auto loops = standard_contact_loops(params, radius, steps);
      Measurements m{{"max_normal_force_error", 0.0},
                     {"max_shear_force_error", 0.0},
                     {"state_mismatches", 0.0}};
      int visited = 0;
      bool seen[3] = {false, false, false};
      for (std::size_t i = 0; i < loops.size(); ++i) {
        const ContactLoop& loop = loops[i];
        const bool normal = loop.name.rfind("normal", 0) == 0;
        double& err = m[normal ? "max_normal_force_error" : "max_shear_force_error"];
        err = std::max(err, loop.max_relative_force_error);
        m["state_mismatches"] += loop.state_mismatches;
        // One table per loop, in µm and N, for the Fig 6 figures.
        results::StageTable t({normal ? "u_n_um" : "u_s_um", normal ? "F_n_N" : "F_s_N",
                               normal ? "F_n_reference_N" : "F_s_reference_N", "u_np_um", "state"});
        for (const auto& s : loop.samples) {
          t.add_row({1e6 * s.displacement, s.force, s.reference_force, 1e6 * s.plastic_overlap,
                     double(s.state)});
          seen[s.state] = true;
        }
        t.write(ctx.out_dir / fmt::format("loop{}.csv", i + 1));
      }
      for (bool s : seen) visited += s;
      m["states_visited"] = visited;
      return m;
    };
  };
  return kind;
}

}  // namespace grainwave::verification
