#pragma once
// The measurements of the `stress-path` case kind (verification/stress_path_case.cpp) from a
// finished run's stages.csv and summary.json: the quantities its suite checks name.
#include <array>
#include <limits>
#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

#include "lab/genesis.hpp"
#include "results/results_folder.hpp"
#include "verification/case_file.hpp"
#include "verification/suite.hpp"

namespace grainwave::verification {

// Quantities as documented at the top of stress_path_case.cpp; NaN where the path or the probes
// do not give them. `summary` is run_case()'s (segments, cracks_by_mode, specimen.bonds, probes,
// path_seconds).
// A probed stage's dynamic values are kept when its ν_dynamic (eq 20) is in [0, 0.5) (or not
// measured): outside it the picks give Vs > Vp/√2, no elastic wave.
bool admissible_dynamic(double nu_dynamic);

// A stage's static over dynamic modulus: K (eqs 14, 15), E (17, 19) or H (22, 23), whichever the
// stage has with its pair; NaN if none, or if its ν_dynamic is not admissible.
class StaticOverDynamic {
 public:
  explicit StaticOverDynamic(const results::StageTable& stages);
  double operator()(std::size_t row) const;

 private:
  std::vector<double> nu_dynamic_;
  std::array<std::pair<std::vector<double>, std::vector<double>>, 3> pairs_;
};

// The static/dynamic ratio (StaticOverDynamic) around unload-reload cycles (Fjær's rule, ¶18):
// at the last stage before the first unloading, averaged over the unloading stages (ε_z below
// the previous stage's) and over the reloading stages below the largest earlier ε_z; NaN where a
// path has none of them.
struct CycleRatios {
  double virgin = std::numeric_limits<double>::quiet_NaN();
  double unloading = std::numeric_limits<double>::quiet_NaN();
  double reloading = std::numeric_limits<double>::quiet_NaN();
};
CycleRatios cycle_ratios(const results::StageTable& stages);

Measurements stress_path_measurements(const results::StageTable& stages,
                                      const nlohmann::json& summary);

// What every case kind built on run_case() shares: the suite's specimen cache (DIR/specimens,
// beside the case folders, so cases with the same specimen generate it once), the specimen of a
// generated CaseSpec from it (made with the context's threads and progress if missing), and the
// run of the case into ctx.out_dir (or `out`, e.g. a folder inside it) with that cache
// (run_case()'s summary).
lab::Specimen suite_specimen(const CaseSpec& spec, const CaseContext& ctx);
nlohmann::json run_case_in_suite(const CaseSpec& spec, const CaseContext& ctx,
                                 const std::filesystem::path& out = {});

}  // namespace grainwave::verification
