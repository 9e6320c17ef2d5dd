#include "verification/calibrate_spec.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

#include "results/results_folder.hpp"

namespace grainwave::verification {

const std::vector<CalibrateQuantity>& calibrate_quantities() {
  static const std::vector<CalibrateQuantity> quantities{
      {"peak_axial_stress", "peak_axial_stress_MPa", Dimension::pressure, 1e6,
       "the loading's peak axial stress"},
      {"peak_differential_stress", "peak_differential_stress_MPa", Dimension::pressure, 1e6,
       "the loading's peak axial minus lateral stress"},
      {"peak_axial_strain", "peak_axial_strain", Dimension::dimensionless, 1.0,
       "the loading's axial strain at its peak"},
      {"E50", "E50_GPa", Dimension::pressure, 1e9,
       "the triaxial loading's secant Young's modulus at half its peak"},
      {"nu50", "nu50", Dimension::dimensionless, 1.0, "its Poisson ratio there"},
      {"cracks_total", "cracks_total", Dimension::dimensionless, 1.0,
       "the bonds broken by the end of the case"},
  };
  return quantities;
}

std::string calibrate_quantity_names() {
  std::string names;
  for (const CalibrateQuantity& q : calibrate_quantities())
    names += (names.empty() ? "" : ", ") + q.name;
  return names;
}

std::string CalibrateParameter::case_value(double si) const {
  switch (key.kind) {
    case SweptKey::Kind::stress_rate:
      return fmt::format("{} Pa/s", si);
    case SweptKey::Kind::strain_rate:
      return fmt::format("{} /s", si);
    default:
      return key.si_unit == "1" ? fmt::format("{}", si) : fmt::format("{} {}", si, key.si_unit);
  }
}

std::vector<SweepRun> CalibrateSpec::runs_at(const std::vector<double>& p,
                                             const std::string& folder) const {
  std::vector<SweepRun> runs;
  for (const CalibrateTest& test : tests) {
    std::vector<SweepOverride> overrides = test.overrides;
    for (std::size_t j = 0; j < parameters.size(); ++j)
      overrides.push_back(
          {parameters[j].key.key, parameters[j].case_value(p[j]), parameters[j].line});
    runs.push_back(make_sweep_run(test.base, folder.empty() ? test.name : folder + "/" + test.name,
                                  std::move(overrides), file, nullptr, test.name));
  }
  return runs;
}

namespace {

// A parameter as written, before the reader has said what its key is.
struct RawParameter {
  std::string key, start, min, max;
  int line = 0, start_line = 0, min_line = 0, max_line = 0;
};

std::vector<RawParameter> read_parameters(const ConfigSection& root) {
  root.document("parameters", "section: case-file key -> {start, min, max}");
  if (!root.has("parameters"))
    root.fail_missing("parameters",
                      "name the case-file keys to fit, e.g. law.C: {start: 6 MPa, "
                      "min: 2 MPa, max: 20 MPa}");
  const ConfigSection ps = root.section("parameters");
  std::vector<RawParameter> out;
  for (const std::string& key : ps.keys()) {
    if (const std::string problem = sweep_key_problem(key); !problem.empty()) ps.fail(key, problem);
    if (!ps.is_section(key))
      ps.fail(key, "give the parameter's {start, min, max}, each as the case file writes it");
    const ConfigSection p = ps.section(key);
    RawParameter r{key,          p.text("start"), p.text("min"), p.text("max"),
                   ps.line(key), p.line("start"), p.line("min"), p.line("max")};
    p.reject_unknown_keys();
    out.push_back(std::move(r));
  }
  if (out.empty()) root.fail("parameters", "give at least one parameter to fit");
  return out;
}

// The test's quantities, each a target; keys that are neither case, overrides nor a quantity
// are refused with the quantities' names.
void read_quantities(const ConfigSection& t, std::size_t test, const std::string& name,
                     std::vector<CalibrateTarget>& targets) {
  for (const std::string& key : t.keys()) {
    if (key == "case" || key == "overrides") continue;
    const auto& qs = calibrate_quantities();
    if (std::none_of(qs.begin(), qs.end(), [&](const auto& q) { return q.name == key; })) {
      std::vector<std::string> names;
      for (const auto& q : qs) names.push_back(q.name);
      const std::string guess = closest_of(key, names);
      t.fail(key, "not a quantity of the summary; " +
                      (guess.empty() ? "" : "did you mean '" + guess + "'? ") +
                      "allowed quantities: " + calibrate_quantity_names() +
                      " (a test's other keys: case, overrides)");
    }
  }
  const std::size_t before = targets.size();
  for (const CalibrateQuantity& q : calibrate_quantities()) {
    if (!t.has(q.name)) continue;
    if (!t.is_section(q.name))
      t.fail(q.name,
             "give the target as {value: ..., sigma: ...} (sigma: its 1-sigma uncertainty)");
    const ConfigSection s = t.section(q.name);
    CalibrateTarget target;
    target.test = test;
    target.quantity = &q;
    target.value = s.quantity("value", q.dimension);
    target.sigma = s.quantity("sigma", q.dimension, Bounds::positive());
    target.value_text = s.text("value");
    target.sigma_text = s.text("sigma");
    target.line = t.line(q.name);
    target.label = name + "." + q.name;
    target.si_unit = q.dimension == Dimension::dimensionless ? "1" : si_unit(q.dimension);
    s.reject_unknown_keys();
    targets.push_back(std::move(target));
  }
  if (targets.size() == before)
    t.fail("", "a test needs at least one quantity to match (allowed: " +
                   calibrate_quantity_names() + ")");
}

void read_tests(const ConfigSection& section, const std::vector<RawParameter>& parameters,
                CalibrateSpec& spec) {
  for (const std::string& name : section.keys()) {
    if (const std::string problem = case_name_problem(name); !problem.empty())
      section.fail(name, "a test's name names its run folder: " + problem);
    if (!section.is_section(name))
      section.fail(name, "a test is a section: case, overrides and the quantities to match");
    const ConfigSection t = section.section(name);
    CalibrateTest test;
    test.name = name;
    test.file = section.file();
    test.line = section.line(name);
    test.base = read_sweep_base(t, "case");
    if (t.has("overrides")) {
      t.document("overrides", "section: case-file key -> value");
      const ConfigSection o = t.section("overrides");
      for (const std::string& key : o.keys()) {
        if (const std::string problem = sweep_key_problem(key); !problem.empty())
          o.fail(key, problem);
        if (std::any_of(parameters.begin(), parameters.end(),
                        [&](const RawParameter& p) { return p.key == key; }))
          o.fail(key, "a fitted parameter: the calibration sets it in every test");
        test.overrides.push_back({key, o.text(key), o.line(key)});
      }
    }
    read_quantities(t, spec.tests.size(), name, spec.targets);
    t.reject_unknown_keys();
    // The test's own overrides, read on their own so that their mistakes are at their lines.
    (void)make_sweep_run(test.base, name, test.overrides, test.file);
    spec.tests.push_back(std::move(test));
  }
  if (spec.tests.empty()) section.fail("", "give at least one test with its quantities");
}

// `targets:` inline, or a file holding `targets:` (relative to the spec).
void read_targets(const ConfigSection& root, const std::vector<RawParameter>& parameters,
                  CalibrateSpec& spec) {
  namespace fs = std::filesystem;
  root.document("targets", "section: test name -> {case, overrides, quantities}; or a file");
  if (!root.has("targets")) root.fail_missing("targets", "name the tests and their targets");
  if (root.is_section("targets")) {
    spec.targets_file = spec.file;
    read_tests(root.section("targets"), parameters, spec);
    return;
  }
  fs::path file = root.text("targets");
  if (file.is_relative()) file = fs::path(root.file()).parent_path() / file;
  spec.targets_file = file.lexically_normal().string();
  std::error_code ec;
  if (!fs::is_regular_file(spec.targets_file, ec))
    root.fail("targets",
              "'" + root.text("targets") + "': no such targets file (" + spec.targets_file + ")");
  const ConfigSection other = ConfigSection::load_file(spec.targets_file);
  other.document("targets", "section: test name -> {case, overrides, quantities}");
  read_tests(other.section("targets"), parameters, spec);
  other.reject_unknown_keys();
}

void read_optimiser(const ConfigSection& root, CalibrateSpec& spec, std::size_t parameters) {
  analytic::LeastSquaresOptions& o = spec.optimiser;
  spec.method_name = "levenberg-marquardt";
  const auto s = root.optional_section("optimiser");
  if (!s) return;
  spec.method_name = s->choice("method", {"levenberg-marquardt", "dogleg"}, spec.method_name);
  o.method = spec.method_name == "dogleg"
                 ? analytic::LeastSquaresOptions::Method::dogleg
                 : analytic::LeastSquaresOptions::Method::levenberg_marquardt;
  o.max_evaluations = static_cast<int>(s->integer("max_evaluations", o.max_evaluations, 2, 100000));
  o.fd_step = s->quantity("fd_step", Dimension::dimensionless, o.fd_step, {0.0, 0.5, true, false});
  o.xtol = s->quantity("xtol", Dimension::dimensionless, o.xtol, Bounds::open_unit());
  o.ftol = s->quantity("ftol", Dimension::dimensionless, o.ftol, {0.0, 1.0, false, true});
  o.gtol = s->quantity("gtol", Dimension::dimensionless, o.gtol, {0.0, 1.0, false, true});
  s->reject_unknown_keys();
  if (o.max_evaluations < static_cast<int>(parameters) + 1)
    s->fail("max_evaluations",
            fmt::format("{} cannot hold the start and its Jacobian ({} evaluations)",
                        o.max_evaluations, parameters + 1));
}

// Each parameter's key as the reader reads it (every test's case with the start values), then
// its values in SI and every test's case at min, max and one difference step.
void read_parameter_values(const std::vector<RawParameter>& raw, CalibrateSpec& spec) {
  auto recorder = std::make_shared<KeyRecorder>();
  auto with = [&](auto text_of, auto line_of) {
    for (const CalibrateTest& test : spec.tests) {
      std::vector<SweepOverride> overrides = test.overrides;
      for (const RawParameter& r : raw) overrides.push_back({r.key, text_of(r), line_of(r)});
      (void)make_sweep_run(test.base, test.name, overrides, spec.file, recorder);
    }
  };
  with([](const RawParameter& r) { return r.start; },
       [](const RawParameter& r) { return r.start_line; });
  with([](const RawParameter& r) { return r.min; },
       [](const RawParameter& r) { return r.min_line; });
  with([](const RawParameter& r) { return r.max; },
       [](const RawParameter& r) { return r.max_line; });
  for (const RawParameter& r : raw) {
    CalibrateParameter p;
    p.key = swept_key(r.key, *recorder, spec.tests.front().base.text);
    p.line = r.line;
    p.start_text = r.start, p.min_text = r.min, p.max_text = r.max;
    if (p.key.si_unit.empty())
      throw ConfigError(spec.file, r.line, "parameters." + r.key,
                        "not a number in the case file: only numbers and quantities are fitted");
    p.start = p.key.in_si(r.start), p.lo = p.key.in_si(r.min), p.hi = p.key.in_si(r.max);
    if (!(p.lo < p.start && p.start < p.hi))
      throw ConfigError(spec.file, r.line, "parameters." + r.key,
                        fmt::format("needs min < start < max: {} < {} < {} does not hold", r.min,
                                    r.start, r.max));
    spec.parameters.push_back(std::move(p));
  }
  std::vector<double> step;
  for (const CalibrateParameter& p : spec.parameters)
    step.push_back(std::min(p.hi, p.start + spec.optimiser.fd_step * (p.hi - p.lo)));
  (void)spec.runs_at(step, "");  // the values as the calibration writes them (SI, exact)
}

}  // namespace

CalibrateSpec parse_calibrate_spec(const std::string& text, const std::string& file) {
  const ConfigSection root = ConfigSection::load_string(text, file);
  CalibrateSpec spec;
  spec.file = file;
  spec.name = root.text("calibrate", std::filesystem::path(file).stem().string());
  if (root.has("calibrate"))
    if (const std::string problem = case_name_problem(spec.name); !problem.empty())
      root.fail("calibrate", "the calibration's name names its results folder: " + problem);
  spec.description = root.text("description", "");
  const std::vector<RawParameter> raw = read_parameters(root);
  read_targets(root, raw, spec);
  read_optimiser(root, spec, raw.size());
  root.reject_unknown_keys();
  if (spec.targets.size() < raw.size())
    root.fail("targets", fmt::format("{} targets cannot determine {} parameters: give at least as "
                                     "many quantities as parameters",
                                     spec.targets.size(), raw.size()));
  read_parameter_values(raw, spec);
  return spec;
}

CalibrateSpec load_calibrate_spec(const std::string& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw ConfigError(file, 0, "", "cannot open the calibration spec (no such file)");
  return parse_calibrate_spec(results::read_text_file(file), file);
}

}  // namespace grainwave::verification
