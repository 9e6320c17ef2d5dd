// Case kind `probe-invariance` (cross-check 10, numerics): the dynamic probes are
// non-destructive (lab/probe.hpp). A case's stress path is run twice on its specimen with its law
// and numerics — once with the engine probes (lab::probe: settle, P and S pulses, restore) at the
// probed stages of the case's `probes` section, each followed by the relaxed elastic tangent
// (lab/elastic_stiffness.hpp) where the case measures it, once without — and the two runs must
// not differ:
//
//   final_hash_mismatch      the full State hash at the end of the path differs (1) or not (0)
//   stage_stress_mismatches  stages whose plate stresses or strains differ in any bit, plus the
//                            difference in the number of stages
//   record_mismatches        samples of the stress–strain record (every sample_interval steps)
//                            that differ in any bit, plus the difference in their number
//   restore_mismatches       probes and tangents whose State hash after is not the one before
//                            (the promise of lab::probe and lab::elastic_stiffness themselves)
//   probes, pulses           probes fired and pulses recorded
//   pulses_arrived           pulses whose receiver reached its onset level (the probes really
//                            shook the specimen)
//   tangents                 relaxed tangents measured
//   stages, steps
//
//   kind: probe-invariance
//   case: {...a case file: specimen (generated), law, wall_law, path, stages, numerics, probes...}
#include <fmt/core.h>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "lab/elastic_stiffness.hpp"
#include "lab/probe.hpp"
#include "lab/stress_path.hpp"
#include "verification/case_file.hpp"
#include "verification/case_kinds.hpp"
#include "verification/case_runner.hpp"
#include "verification/stress_path_case.hpp"

namespace grainwave::verification {

namespace {

struct PathRun {
  std::vector<std::array<double, 6>> stages;  // plate stresses and strains at each stage
  std::vector<lab::Sample> record;
  std::uint64_t final_hash = 0;
  std::int64_t steps = 0;
  int probes = 0, pulses = 0, pulses_arrived = 0, restore_mismatches = 0, tangents = 0;
};

// The relaxed elastic tangent of a probed stage, as the case runner measures it (case_file.hpp:
// probes.elastic_tangent): counts it and whether it left the State hash as it found it.
void measure_tangent(dem::Simulation& s, const CaseSpec& spec, PathRun& out) {
  if (!spec.elastic_tangent || !lab::elastic_stiffness_unfit(s, spec.stiffness).empty()) return;
  const std::uint64_t before = s.state_hash();
  lab::elastic_stiffness(s, spec.stiffness);
  out.restore_mismatches += s.state_hash() != before;
  ++out.tangents;
}

PathRun run_path(const CaseSpec& spec, const lab::Specimen& specimen, int threads, bool probe,
                 const CaseContext& ctx) {
  dem::Simulation sim = case_simulation(specimen, spec, threads);
  lab::StressPath path(spec.segments, spec.stages, spec.path_controls);
  PathRun out;
  path.run(sim, [&](dem::Simulation& s, const lab::StageEvent& ev) {
    const dem::Vec3 stress = s.wall_stresses(), strain = s.wall_strain();
    out.stages.push_back({stress[0], stress[1], stress[2], strain[0], strain[1], strain[2]});
    if (!probe || spec.probe_every <= 0 || ev.segment < spec.probe_from_segment ||
        !(ev.stage % spec.probe_every == 0 || ev.segment_end))
      return;
    ctx.report(fmt::format("stage {}: probe", ev.stage));
    const std::uint64_t before = s.state_hash();
    const lab::ProbeResult result = lab::probe(s, spec.probe.probe);
    out.restore_mismatches += s.state_hash() != before;
    ++out.probes;
    for (const lab::ProbeTrace& t : result.traces) {
      ++out.pulses;
      out.pulses_arrived += std::isfinite(t.onset_time);
    }
    measure_tangent(s, spec, out);
  });
  out.record = path.record();
  out.final_hash = sim.state_hash();
  out.steps = sim.step_count();
  return out;
}

bool same_bits(const dem::Vec3& a, const dem::Vec3& b) {
  return std::memcmp(a.data(), b.data(), 3 * sizeof(double)) == 0;
}

// Entries that differ in any bit, plus the difference in length.
template <class T, class Same>
double mismatches(const std::vector<T>& a, const std::vector<T>& b, Same same) {
  const std::size_t n = std::min(a.size(), b.size());
  double count = std::abs(double(a.size()) - double(b.size()));
  for (std::size_t i = 0; i < n; ++i) count += !same(a[i], b[i]);
  return count;
}

}  // namespace

CaseKind probe_invariance_case_kind() {
  CaseKind kind;
  kind.name = "probe-invariance";
  kind.summary =
      "non-destructive probes: the stress path with and without probes at its stages ends on "
      "the same State hash with bitwise the same stage stresses";
  kind.quantities = {"final_hash_mismatch",
                     "stage_stress_mismatches",
                     "record_mismatches",
                     "restore_mismatches",
                     "probes",
                     "pulses",
                     "pulses_arrived",
                     "tangents",
                     "stages",
                     "steps"};
  kind.expected_seconds = 15.0;
  kind.warms_up = true;
  kind.prepare = [](const ConfigSection& c) -> CaseRun {
    const CaseSpec spec = read_case(c.section("case"), CaseUse::suite);
    if (spec.source != CaseSpec::Source::generate)
      c.fail("case", "probe-invariance needs a generated specimen (specimen.source: generate)");
    if (spec.probe_every <= 0)
      c.fail("case", "probe-invariance needs probes (case.probes.every >= 1)");
    return [spec](const CaseContext& ctx) -> Measurements {
      const lab::Specimen specimen = suite_specimen(spec, ctx);
      if (ctx.warm_up) return {};
      ctx.report("path with probes");
      const PathRun probed = run_path(spec, specimen, ctx.threads, true, ctx);
      ctx.report("path without probes");
      const PathRun plain = run_path(spec, specimen, ctx.threads, false, ctx);
      const double stage_mismatches =
          mismatches(probed.stages, plain.stages, [](const auto& a, const auto& b) {
            return std::memcmp(a.data(), b.data(), sizeof(a)) == 0;
          });
      const double record_mismatches =
          mismatches(probed.record, plain.record, [](const lab::Sample& a, const lab::Sample& b) {
            return a.step == b.step && std::memcmp(&a.time, &b.time, sizeof(double)) == 0 &&
                   same_bits(a.stress, b.stress) && same_bits(a.strain, b.strain) &&
                   a.segment == b.segment && a.branch == b.branch;
          });
      return Measurements{
          {"final_hash_mismatch", probed.final_hash == plain.final_hash ? 0.0 : 1.0},
          {"stage_stress_mismatches", stage_mismatches},
          {"record_mismatches", record_mismatches},
          {"restore_mismatches", double(probed.restore_mismatches)},
          {"probes", double(probed.probes)},
          {"pulses", double(probed.pulses)},
          {"pulses_arrived", double(probed.pulses_arrived)},
          {"tangents", double(probed.tangents)},
          {"stages", double(probed.stages.size())},
          {"steps", double(probed.steps)}};
    };
  };
  return kind;
}

}  // namespace grainwave::verification
