// Case kind `rate-check` (cross-check 10, numerics): is the loading quasi-static? The same case
// (a generated specimen, its law and numerics, a path ending in a strain-controlled segment such
// as a triaxial test) run at its strain rate and at `rate_factor` times it; a quasi-static
// response does not depend on the rate (docs/theory.md §6.5, the paper's own criterion; DEM
// practice asks for an inertial number I = ε̇ d̄ sqrt(ρ/σ_m) below 1e-3).
//
//   peak_axial_stress_MPa, peak_axial_stress_slow_MPa   peak of the last segment, both rates
//   peak_change              |peak − peak_slow| / peak_slow
//   E50_GPa, E50_slow_GPa, e50_change   likewise for E_50 (tangent at 50 % of the peak
//                            differential stress)
//   stress_at_strain_change  largest |σ_z − σ_z,slow| at the strains of the stages of the last
//                            segment up to its first softening (the slow run's record
//                            interpolated in ε_z), over the slow run's peak. The first softening:
//                            the last stage before the first whose σ_z is below its
//                            predecessor's, in either run, or the peak if earlier. A small
//                            specimen's stress drops in discrete crack avalanches from there on,
//                            often before its largest stress, and their timing is one sample of
//                            a chaotic process, not a rate effect
//   stress_at_strain_change_to_peak  the same up to the peak (avalanches before it included)
//   stress_at_strain_change_post_peak  the same over the stages past the peak: both reported
//                            beside the hardening figure rather than mixed into it
//   inertial_number, inertial_number_slow   of the last segment (ρ the scaled density when
//                            density scaling is on: what the dynamics see)
//   strain_rate_per_s, strain_rate_slow_per_s, path_seconds (both runs)
//
//   kind: rate-check
//   case: {...a case file: specimen (generated), law, wall_law, path, stages, numerics...}
//   rate_factor: 0.5          # the slow run's strain rates over the case's
//
// Both runs write their case folders as `grainwave run` does, in DIR/<case>/rate-1 and
// DIR/<case>/rate-<factor>.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "common/nan.hpp"
#include "results/results_folder.hpp"
#include "results/stage_columns.hpp"
#include "verification/case_file.hpp"
#include "verification/case_kinds.hpp"
#include "verification/case_runner.hpp"
#include "verification/stress_path_case.hpp"

namespace grainwave::verification {

namespace {

struct RateCheckSpec {
  CaseSpec spec;
  double rate_factor = 0.5;
};

double number(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : kNaN;
}

double number(const nlohmann::json& array, std::size_t index) {
  return array.is_array() && index < array.size() && array[index].is_number()
             ? array[index].get<double>()
             : kNaN;
}

double relative_change(double a, double b) {
  return std::isfinite(a) && std::isfinite(b) && b != 0.0 ? std::abs(a - b) / std::abs(b) : kNaN;
}

// y(x) on a piecewise-linear curve through (xs, ys) with xs non-decreasing; NaN outside it.
double interpolate(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
  if (xs.empty() || x < xs.front() || x > xs.back()) return kNaN;
  const auto hi = std::lower_bound(xs.begin(), xs.end(), x);
  const std::size_t k = static_cast<std::size_t>(hi - xs.begin());
  if (k == 0 || xs[k] == x) return ys[k];
  const double t = (x - xs[k - 1]) / (xs[k] - xs[k - 1]);
  return ys[k - 1] + t * (ys[k] - ys[k - 1]);
}

// ε_z of the last stage of `segment` before the first whose σ_z is below its predecessor's
// (+inf if none): where the stress starts to drop in crack avalanches.
double first_softening_strain(const std::filesystem::path& dir, int segment) {
  namespace c = results::columns;
  const results::StageTable t = results::StageTable::read(dir / "stages.csv");
  const auto seg = t.column(c::kSegment), ez = t.column(c::kEpsZ), sz = t.column(c::kSigmaZ);
  std::optional<std::size_t> previous;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    if (seg[i] != segment) continue;
    if (previous && sz[i] < sz[*previous]) return ez[*previous];
    previous = i;
  }
  return std::numeric_limits<double>::infinity();
}

// The largest |σ_z(fast) − σ_z(slow)| over the fast run's stages of the last segment with ε_z in
// [from, to], the slow run's record interpolated at the same ε_z (its part of the last segment up
// to its largest ε_z, where the strain is still monotonic in a test without cycles); MPa.
double largest_stage_stress_difference(const std::filesystem::path& fast_dir,
                                       const std::filesystem::path& slow_dir, int last_segment,
                                       double from, double to) {
  namespace c = results::columns;
  const results::StageTable fast = results::StageTable::read(fast_dir / "stages.csv");
  const results::StageTable slow = results::StageTable::read(slow_dir / "record.csv");
  const auto fast_segment = fast.column(c::kSegment), fast_ez = fast.column(c::kEpsZ),
             fast_sz = fast.column(c::kSigmaZ);
  const auto slow_segment = slow.column(c::kSegment), slow_ez = slow.column(c::kEpsZ),
             slow_sz = slow.column(c::kSigmaZ);
  std::vector<double> ez, sz;
  for (std::size_t i = 0; i < slow.rows(); ++i) {
    if (slow_segment[i] != last_segment) continue;
    if (!ez.empty() && slow_ez[i] < ez.back()) break;  // the strain turned back
    ez.push_back(slow_ez[i]);
    sz.push_back(slow_sz[i]);
  }
  double worst = kNaN;
  for (std::size_t i = 0; i < fast.rows(); ++i) {
    if (fast_segment[i] != last_segment || fast_ez[i] < from || fast_ez[i] > to) continue;
    const double d = std::abs(fast_sz[i] - interpolate(ez, sz, fast_ez[i]));
    if (std::isfinite(d) && !(d <= worst)) worst = d;
  }
  return worst;
}

}  // namespace

CaseKind rate_check_case_kind() {
  CaseKind kind;
  kind.name = "rate-check";
  kind.summary =
      "quasi-static loading: the case at its strain rate and at a fraction of it, peak stress, "
      "E_50 and stage stresses compared, inertial numbers reported";
  kind.quantities = {"peak_axial_stress_MPa",
                     "peak_axial_stress_slow_MPa",
                     "peak_change",
                     "E50_GPa",
                     "E50_slow_GPa",
                     "e50_change",
                     "stress_at_strain_change",
                     "stress_at_strain_change_to_peak",
                     "stress_at_strain_change_post_peak",
                     "inertial_number",
                     "inertial_number_slow",
                     "strain_rate_per_s",
                     "strain_rate_slow_per_s",
                     "path_seconds"};
  kind.expected_seconds = 30.0;
  kind.warms_up = true;
  kind.note = [](const std::string& quantity, const Measurements& m) -> std::string {
    auto at = [&](const char* key) { return m.count(key) ? m.at(key) : kNaN; };
    if (quantity == "peak_change")
      return fmt::format("peak {:.4g} MPa at {:.3g} /s, {:.4g} MPa at {:.3g} /s",
                         at("peak_axial_stress_MPa"), at("strain_rate_per_s"),
                         at("peak_axial_stress_slow_MPa"), at("strain_rate_slow_per_s"));
    if (quantity == "e50_change")
      return fmt::format("E_50 {:.4g} GPa and {:.4g} GPa", at("E50_GPa"), at("E50_slow_GPa"));
    if (quantity == "inertial_number" || quantity == "inertial_number_slow")
      return fmt::format("I = {:.3g} at {:.3g} /s, {:.3g} at {:.3g} /s", at("inertial_number"),
                         at("strain_rate_per_s"), at("inertial_number_slow"),
                         at("strain_rate_slow_per_s"));
    return {};
  };
  kind.prepare = [](const ConfigSection& c) -> CaseRun {
    RateCheckSpec r;
    r.spec = read_case(c.section("case"), CaseUse::suite);
    if (r.spec.source != CaseSpec::Source::generate)
      c.fail("case", "rate-check needs a generated specimen (specimen.source: generate)");
    const lab::Segment& last = r.spec.segments.back();
    if (last.axes[last.drive_axis].mode != lab::AxisMode::strain_rate ||
        !(last.axes[last.drive_axis].strain_rate > 0.0))
      c.fail("case",
             "rate-check needs a path whose last segment is strain-controlled on its "
             "driving axis (type triaxial or uniaxial-strain, or a general path so)");
    r.rate_factor =
        c.quantity("rate_factor", Dimension::dimensionless, r.rate_factor, Bounds::open_unit());
    return [r](const CaseContext& ctx) -> Measurements {
      if (ctx.warm_up) {
        suite_specimen(r.spec, ctx);
        return {};
      }
      CaseSpec slow = r.spec;
      for (lab::Segment& s : slow.segments)
        for (lab::AxisProgram& a : s.axes)
          if (a.mode == lab::AxisMode::strain_rate) a.strain_rate *= r.rate_factor;
      const std::filesystem::path fast_dir = ctx.out_dir / "rate-1";
      const std::filesystem::path slow_dir = ctx.out_dir / fmt::format("rate-{:g}", r.rate_factor);
      auto run = [&](const CaseSpec& spec, const std::filesystem::path& dir) {
        RunOptions options;
        options.out = dir;
        options.cache = (ctx.out_dir / "..").lexically_normal() / "specimens";
        options.threads = ctx.threads;
        options.log = [&ctx, &dir](const std::string& message) {
          ctx.report(dir.filename().string() + ": " + message);
        };
        return run_case(spec, options);
      };
      const nlohmann::json fast = run(r.spec, fast_dir);
      const nlohmann::json slow_summary = run(slow, slow_dir);
      const nlohmann::json& a = fast["segments"].back();
      const nlohmann::json& b = slow_summary["segments"].back();
      const int last_segment = static_cast<int>(fast["segments"].size()) - 1;
      Measurements m;
      m["peak_axial_stress_MPa"] = number(a, "peak_axial_stress_MPa");
      m["peak_axial_stress_slow_MPa"] = number(b, "peak_axial_stress_MPa");
      m["peak_change"] =
          relative_change(m["peak_axial_stress_MPa"], m["peak_axial_stress_slow_MPa"]);
      m["E50_GPa"] = number(a, "E50_GPa");
      m["E50_slow_GPa"] = number(b, "E50_GPa");
      m["e50_change"] = relative_change(m["E50_GPa"], m["E50_slow_GPa"]);
      // The peak's ε_z from the path's start (stage strains are): the segment's own peak strain
      // plus where the segment began.
      const double origin =
          last_segment > 0 ? number(fast["segments"][last_segment - 1]["end_strain"], 2) : 0.0;
      const double peak_strain = origin + number(a, "peak_axial_strain");
      const double inf = std::numeric_limits<double>::infinity();
      const double softening =
          std::min({peak_strain, first_softening_strain(fast_dir, last_segment),
                    first_softening_strain(slow_dir, last_segment)});
      m["stress_at_strain_change"] =
          largest_stage_stress_difference(fast_dir, slow_dir, last_segment, -inf, softening) /
          m["peak_axial_stress_slow_MPa"];
      m["stress_at_strain_change_to_peak"] =
          largest_stage_stress_difference(fast_dir, slow_dir, last_segment, -inf, peak_strain) /
          m["peak_axial_stress_slow_MPa"];
      m["stress_at_strain_change_post_peak"] =
          largest_stage_stress_difference(fast_dir, slow_dir, last_segment, peak_strain, inf) /
          m["peak_axial_stress_slow_MPa"];
      m["inertial_number"] = number(a, "inertial_number");
      m["inertial_number_slow"] = number(b, "inertial_number");
      m["strain_rate_per_s"] = number(a, "strain_rate_per_s");
      m["strain_rate_slow_per_s"] = number(b, "strain_rate_per_s");
      m["path_seconds"] = number(fast, "path_seconds") + number(slow_summary, "path_seconds");
      return m;
    };
  };
  return kind;
}

}  // namespace grainwave::verification
