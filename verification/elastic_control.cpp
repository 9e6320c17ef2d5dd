#include "verification/elastic_control.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <variant>

#include "common/nan.hpp"
#include "results/stage_columns.hpp"
#include "verification/config.hpp"
#include "verification/stress_path_case.hpp"

namespace grainwave::verification {
namespace {

constexpr const char* kUnloadingGapClosed = "unloading_gap_closed";

// A static modulus and the dynamic one it is compared with (the paper's pairs).
struct RatioPair {
  const char* name;  // prefix of the ratios.csv columns and of the measurements
  const char* static_column;
  const char* dynamic_column;
};

constexpr std::array<RatioPair, 5> kPairs{{
    {"k", results::columns::kKStatic, results::columns::kKDynamic},     // eqs 14 / 15
    {"e", results::columns::kEStatic, results::columns::kEDynamic},     // eqs 17 / 19
    {"nu", results::columns::kNuStatic, results::columns::kNuDynamic},  // eqs 18 / 20
    {"h", results::columns::kHStatic, results::columns::kHDynamic},     // eqs 22 / 23
    {"nu_uniaxial", results::columns::kNuStaticUniaxial,
     results::columns::kNuDynamic}  // eqs 21 / 20
}};

std::vector<double> pair_ratios(const results::StageTable& t, const RatioPair& p) {
  const auto s = t.column_or_nan(p.static_column), d = t.column_or_nan(p.dynamic_column);
  std::vector<double> r(t.rows());
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = results::finite_ratio(s[i], d[i]);
  return r;
}

std::string ratio_column(const RatioPair& p, const char* suffix) {
  return std::string(p.name) + "_ratio" + suffix;
}

}  // namespace

CaseSpec elastic_control_spec(const CaseSpec& spec) {
  CaseSpec control = spec;
  control.name = spec.name + "-elastic-control";
  control.paraview_every = 0;  // the twin's particles are the case's to within its plasticity
  bool has_switch = false;
  std::visit(
      [&](auto& choice) {
        if constexpr (requires { choice.params.freeze_plasticity; }) {
          choice.params.freeze_plasticity = true;
          has_switch = true;
        }
      },
      control.pair_law);
  if (!has_switch)
    throw ConfigError(spec.file, spec.control_line, "control",
                      "an elastic control needs a contact law with plasticity to freeze "
                      "(li-fjaer); allowed for this law: none");
  return control;
}

results::StageTable control_ratios(const results::StageTable& case_stages,
                                   const results::StageTable& control_stages) {
  std::vector<std::string> names{results::columns::kStage, results::columns::kSigmaMean,
                                 results::columns::kEpsZ};
  for (const RatioPair& p : kPairs)
    for (const char* suffix : {"", "_control", "_normalised"})
      names.push_back(ratio_column(p, suffix));
  results::StageTable out(names);
  // The control's row of each stage number.
  std::map<double, std::size_t> control_row;
  const auto control_stage = control_stages.column(results::columns::kStage);
  for (std::size_t i = 0; i < control_stage.size(); ++i) control_row[control_stage[i]] = i;
  std::vector<std::vector<double>> case_ratio, control_ratio;
  for (const RatioPair& p : kPairs) {
    case_ratio.push_back(pair_ratios(case_stages, p));
    control_ratio.push_back(pair_ratios(control_stages, p));
  }
  const auto stage = case_stages.column(results::columns::kStage);
  const auto sm = case_stages.column(results::columns::kSigmaMean),
             ez = case_stages.column(results::columns::kEpsZ);
  for (std::size_t i = 0; i < stage.size(); ++i) {
    std::vector<double> row{stage[i], sm[i], ez[i]};
    const auto at = control_row.find(stage[i]);
    for (std::size_t k = 0; k < kPairs.size(); ++k) {
      const double raw = case_ratio[k][i];
      const double floor = at == control_row.end() ? kNaN : control_ratio[k][at->second];
      row.insert(row.end(), {raw, floor, results::finite_ratio(raw, floor)});
    }
    out.add_row(row);
  }
  return out;
}

double unloading_gap_closed(const results::StageTable& case_stages,
                            const results::StageTable& control_stages) {
  const CycleRatios c = cycle_ratios(case_stages);
  const double floor = cycle_ratios(control_stages).unloading;
  return results::finite_ratio(c.unloading - c.virgin, floor - c.virgin);
}

std::map<std::string, double> control_ratio_measurements(const results::StageTable& ratios,
                                                         const results::StageTable& case_stages) {
  std::map<std::string, double> m;
  const auto segment = case_stages.column(results::columns::kSegment);
  const double last_segment = segment.empty() ? 0.0 : segment.back();
  for (const RatioPair& p : kPairs) {
    const auto raw = ratios.column(ratio_column(p, "")),
               floor = ratios.column(ratio_column(p, "_control")),
               normalised = ratios.column(ratio_column(p, "_normalised"));
    std::array<double, 3> sum{};
    std::array<double, 3> start{kNaN, kNaN, kNaN};
    int count = 0;
    for (std::size_t i = 0; i < raw.size(); ++i) {
      if (!std::isfinite(normalised[i])) continue;
      const std::array<double, 3> v{raw[i], floor[i], normalised[i]};
      for (int k = 0; k < 3; ++k) sum[k] += v[k];
      ++count;
      if (!std::isfinite(start[0]) && segment[i] == last_segment) start = v;
    }
    const std::array<const char*, 3> kinds{"", "_control", "_normalised"};
    for (int k = 0; k < 3; ++k) {
      m[std::string(p.name) + "_ratio" + kinds[k] + "_mean"] = count > 0 ? sum[k] / count : kNaN;
      m[std::string(p.name) + "_ratio" + kinds[k] + "_start"] = start[k];
    }
  }
  return m;
}

std::vector<std::string> control_ratio_quantities() {
  std::vector<std::string> names;
  for (const RatioPair& p : kPairs)
    for (const char* kind : {"", "_control", "_normalised"})
      for (const char* at : {"_mean", "_start"})
        names.push_back(std::string(p.name) + "_ratio" + kind + at);
  names.emplace_back(kUnloadingGapClosed);
  return names;
}

}  // namespace grainwave::verification
