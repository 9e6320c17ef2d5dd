#include "verification/case_file.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "common/hash.hpp"
#include "verification/elastic_control.hpp"
#include "verification/law_parameters.hpp"

namespace grainwave::verification {

namespace {

const std::vector<std::string> kPathTypes{"hydrostatic", "triaxial", "uniaxial-strain", "general"};

// Plausibility bounds (issue 25): values outside them are not a rock-mechanics test of a granular
// specimen, and fail hours later as an escaped particle or a segment that never ends.
// Stresses: a laboratory cell and the engine's servo up to 1 GPa (no sandstone test goes near).
const Bounds kLabStress{0.0, 1e9, true, false};
// Strains of stops, cycles and stages: up to 50 % (a DEM specimen is destroyed long before).
const Bounds kLabStrain{0.0, 0.5, true, false};
// Grain radii from 1 µm (silt) to 10 cm (ballast); densities of real grains, 100–25 000 kg/m³.
const Bounds kGrainRadius{1e-6, 0.1};
const Bounds kGrainDensity{100.0, 25000.0};
// Probe frequencies: 1 kHz (a wavelength of metres, far beyond any specimen) to 50 MHz (below a
// 0.1 mm grain at 6 km/s).
const Bounds kProbeFrequency{1e3, 50e6};
// Plate speed cap: from 1 nm/s (a 1 cm specimen closes 1 % in a day) to 100 m/s (impact).
const Bounds kServoSpeed{1e-9, 100.0};
// The quasi-static time step with density scaling: up to 1 ms.
const Bounds kScaledStep{0.0, 1e-3, true, false};
// Stress rates up to 1 TPa/s (1 GPa in a millisecond: a shock, not a rock-mechanics test); slow
// ones are caught by the step budget (numerics.max_steps_per_segment) before they run.
constexpr double kMaxStressRate = 1e12;
// Strain rates up to 1e4 /s in magnitude (a split Hopkinson bar's); negative on an axis of a
// general segment (extension).
const Bounds kPathStrainRate{0.0, 1e4, true, false};
const Bounds kAxisStrainRate{-1e4, 1e4};
// Contact stiffnesses up to 1e13 N/m, the laws' bound (law.normal_stiffness).
const Bounds kStiffness{0.0, 1e13, true, false};
// Simulated time of a hold: up to a day (quasi-static runs last milliseconds to seconds).
const Bounds kHoldTime{0.0, 86400.0, true, false};
// Imported boxes within a kilometre of the origin.
const Bounds kBoxCorner{-1e3, 1e3};

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

// "500 MPa/s", "5 MPa/ms": a stress per time, in Pa/s.
double stress_rate(const ConfigSection& s, const std::string& key) {
  s.document(key, "stress rate (stress / time, e.g. 500 MPa/s)", "in (0, 1 TPa/s]");
  const std::string text = s.text(key);
  const auto slash = text.rfind('/');
  if (slash == std::string::npos)
    s.fail(key, "'" + text + "' is not a stress rate; write e.g. '500 MPa/s' (stress: " +
                    allowed_units(Dimension::pressure) +
                    "; time: " + allowed_units(Dimension::time) + ")");
  try {
    const double stress = parse_quantity(trim(text.substr(0, slash)), Dimension::pressure);
    const double time = parse_quantity("1 " + trim(text.substr(slash + 1)), Dimension::time);
    const double rate = stress / time;
    if (!(rate > 0.0) || !(rate <= kMaxStressRate))
      s.fail(key, "must be in (0, 1 TPa/s], got '" + text + "'");
    return rate;
  } catch (const UnitError& e) {
    s.fail(key, e.what());
  }
}

}  // namespace

double read_strain_rate(const ConfigSection& s, const std::string& key, Bounds bounds) {
  s.document(key, "strain rate (a number per time, e.g. 0.2 /s)",
             bounds.describe_if_bounded().empty() ? "" : bounds.describe() + " /s");
  const std::string text = s.text(key);
  const auto slash = text.rfind('/');
  double rate = 0.0;
  try {
    if (slash == std::string::npos) {
      rate = parse_quantity(text, Dimension::dimensionless);
      if (rate != 0.0) s.fail(key, "'" + text + "' needs a unit, e.g. '" + text + " /s'");
    } else {
      const std::string head = trim(text.substr(0, slash));
      rate = (head.empty() ? 1.0 : parse_quantity(head, Dimension::dimensionless)) /
             parse_quantity("1 " + trim(text.substr(slash + 1)), Dimension::time);
    }
  } catch (const UnitError& e) {
    s.fail(key, "'" + text + "' is not a strain rate; write e.g. '0.2 /s' (" + e.what() + ")");
  }
  if (!bounds.contains(rate)) s.fail(key, "must be " + bounds.describe() + ", got '" + text + "'");
  return rate;
}

namespace {

// Reads the parameters of a law section other than `name` into the law choice.
// `defaults`, where given and of the chosen law, supplies the parameters the section leaves out.
template <class Variant>
Variant read_law(const ConfigSection& s, const std::vector<std::string>& allowed,
                 const std::string& fallback, const Variant* defaults = nullptr) {
  const std::string name = s.choice("name", allowed, fallback);
  Variant law = dem::law_by_name<Variant>(name);
  if (defaults != nullptr && defaults->index() == law.index()) law = *defaults;
  std::visit(
      [&](auto& choice) {
        using L = typename std::decay_t<decltype(choice)>::Law;
        auto& p = choice.params;
        read_law_parameters(s, L::parameters(), p);  // rejects unknown keys itself
      },
      law);
  return law;
}

}  // namespace

dem::WallLaw stiff_platen(double size_ratio) {
  dem::LawChoice<dem::LinearLaw> platen;  // frictionless, undamped
  platen.params.normal_stiffness = kStiffPlatenStiffness * size_ratio;
  return platen;
}

double grain_size_ratio(const lab::GenesisParams& g) {
  const lab::GenesisParams defaults;
  const double ratio = (g.radius_min + g.radius_max) / (defaults.radius_min + defaults.radius_max);
  // "0.40 mm" parses to within an ulp of 0.40e-3: the default grains keep their values exactly.
  return std::abs(ratio - 1.0) < 1e-9 ? 1.0 : ratio;
}

namespace {

// An axis of a general segment: `hold` (plates still), {strain_rate: ..} or {stress: ..,
// stress_rate: ..}.
lab::AxisProgram read_axis(const ConfigSection& segment, const char* axis) {
  segment.document(axis, "hold, or a section {strain_rate} or {stress, stress_rate}");
  if (!segment.is_section(axis)) {
    if (segment.choice(axis, {"hold"}) == "hold") return lab::AxisProgram::hold();
  }
  const ConfigSection s = segment.section(axis);
  if (s.has("strain_rate")) {
    const double rate = read_strain_rate(s, "strain_rate", kAxisStrainRate);
    s.reject_unknown_keys();
    return lab::AxisProgram::strain(rate);
  }
  const double stress = s.quantity("stress", Dimension::pressure, Bounds{0.0, kLabStress.hi});
  const double rate = s.has("stress_rate") ? stress_rate(s, "stress_rate") : 0.0;
  s.reject_unknown_keys();
  return lab::AxisProgram::hold_stress(stress, rate);
}

void read_general_stops(const ConfigSection& s, lab::Segment& seg);
void refuse_unreachable_cycles(const ConfigSection& s, const lab::Segment& seg);

std::vector<lab::Cycle> read_cycles(const ConfigSection& s) {
  std::vector<lab::Cycle> out;
  if (!s.has("cycles")) return out;
  for (const ConfigSection& c : s.sections("cycles")) {
    lab::Cycle cycle;
    if (c.has("at_strain") == c.has("at_stress"))
      c.fail("at_strain", "give exactly one of at_strain, at_stress");
    if (c.has("at_strain"))
      cycle.at_strain = c.quantity("at_strain", Dimension::dimensionless, kLabStrain);
    else
      cycle.at_stress = c.quantity("at_stress", Dimension::pressure, kLabStress);
    cycle.unload_by = c.quantity("unload_by", Dimension::pressure, kLabStress);
    c.reject_unknown_keys();
    out.push_back(cycle);
  }
  return out;
}

// The stops of a segment. The triaxial and uniaxial-strain paths build their own segments and take
// the strain and stress stops only; until_time, until_steps and until_quiet, which they would drop,
// are then unknown keys (issue 25: they were accepted and ignored).
void read_stops(const ConfigSection& s, lab::Segment& seg, bool general) {
  if (s.has("until_strain"))
    seg.until_strain = s.quantity("until_strain", Dimension::dimensionless, kLabStrain);
  if (s.has("until_stress"))
    seg.until_stress = s.quantity("until_stress", Dimension::pressure, kLabStress);
  if (s.has("past_peak_strain"))
    seg.past_peak_strain = s.quantity("past_peak_strain", Dimension::dimensionless, kLabStrain);
  seg.cycles = read_cycles(s);
  if (general) read_general_stops(s, seg);
  refuse_unreachable_cycles(s, seg);
}

void read_general_stops(const ConfigSection& s, lab::Segment& seg) {
  if (s.has("until_time")) seg.until_time = s.quantity("until_time", Dimension::time, kHoldTime);
  if (s.has("until_steps")) seg.until_steps = s.integer("until_steps", 1, 1'000'000'000'000L);
  if (auto q = s.optional_section("until_quiet")) {
    if (q->has("unbalanced_force_ratio") == q->has("kinetic_energy_ratio"))
      q->fail("unbalanced_force_ratio",
              "give exactly one of unbalanced_force_ratio, kinetic_energy_ratio (kinetic over "
              "elastic energy)");
    if (q->has("unbalanced_force_ratio"))
      seg.quiet_force_ratio =
          q->quantity("unbalanced_force_ratio", Dimension::dimensionless, Bounds::open_unit());
    else
      seg.quiet_energy_ratio =
          q->quantity("kinetic_energy_ratio", Dimension::dimensionless, Bounds::open_unit());
    q->reject_unknown_keys();
  }
}

void refuse_unreachable_cycles(const ConfigSection& s, const lab::Segment& seg) {
  // A cycle the segment ends before would never run (issue 25: it was accepted silently).
  for (std::size_t k = 0; k < seg.cycles.size(); ++k) {
    const lab::Cycle& c = seg.cycles[k];
    if (!std::isnan(c.at_strain) && !std::isnan(seg.until_strain) &&
        c.at_strain >= seg.until_strain)
      s.fail("cycles", fmt::format("cycle {} at_strain {} is not before the segment's until_strain "
                                   "{}: it would never run",
                                   k + 1, c.at_strain, seg.until_strain));
    if (!std::isnan(c.at_stress) && !std::isnan(seg.until_stress) &&
        c.at_stress >= seg.until_stress)
      s.fail("cycles", fmt::format("cycle {} at_stress {} Pa is not below the segment's "
                                   "until_stress {} Pa: it would never run",
                                   k + 1, c.at_stress, seg.until_stress));
  }
}

void read_path(const ConfigSection& s, CaseSpec& c) {
  c.path_type = s.choice("type", kPathTypes);
  if (c.path_type == "general") {
    for (const ConfigSection& g : s.sections("segments")) {
      lab::Segment seg;
      g.document("name", "text", "", "segment-N (N its place in the list, from 0)");
      seg.name = g.text("name", "segment-" + std::to_string(c.segments.size()));
      const char* axes[3] = {"x", "y", "z"};
      for (int a = 0; a < 3; ++a) seg.axes[a] = read_axis(g, axes[a]);
      const std::string drive = g.choice("drive_axis", {"x", "y", "z"}, "z");
      seg.drive_axis = drive[0] - 'x';
      read_stops(g, seg, true);
      const bool strain_controlled = std::any_of(seg.axes.begin(), seg.axes.end(), [](auto& a) {
        return a.mode == lab::AxisMode::strain_rate;
      });
      if (strain_controlled && !lab::has_own_stop(seg))
        g.fail("until_strain",
               "a strain-controlled or hold segment needs a stop (allowed: until_strain, "
               "until_stress, past_peak_strain, until_time, until_steps, until_quiet)");
      if (!seg.cycles.empty() && seg.axes[seg.drive_axis].mode != lab::AxisMode::strain_rate)
        g.fail("cycles", "unload-reload cycles need a strain-controlled drive axis");
      g.reject_unknown_keys();
      c.segments.push_back(seg);
    }
    if (c.segments.empty()) s.fail("segments", "a general path needs at least one segment");
    s.reject_unknown_keys();
    return;
  }
  const double stress = s.quantity("stress", Dimension::pressure, kLabStress);
  const double rate = stress_rate(s, "stress_rate");
  if (c.path_type == "hydrostatic") {
    c.segments = {lab::hydrostatic_segment(stress, rate)};
  } else {
    const double srate = read_strain_rate(s, "strain_rate", kPathStrainRate);
    lab::Segment seg;
    read_stops(s, seg, false);
    if (std::isnan(seg.until_strain) && std::isnan(seg.past_peak_strain))
      s.fail("until_strain", "give until_strain or past_peak_strain (axial strain of the loading)");
    if (c.path_type == "triaxial") {
      c.segments = lab::triaxial_path(stress, rate, srate, seg.until_strain, seg.past_peak_strain);
      c.confining_stress = stress;
    } else {
      c.segments = lab::uniaxial_strain_path(stress, rate, srate, seg.until_strain);
      c.segments[1].past_peak_strain = seg.past_peak_strain;
    }
    c.segments[1].until_stress = seg.until_stress;
    c.segments[1].cycles = seg.cycles;
  }
  s.reject_unknown_keys();
}

void read_specimen(const ConfigSection& s, CaseSpec& c) {
  const std::string source = s.choice("source", {"generate", "import"}, "generate");
  c.bond_gap_tolerance = s.quantity("bond_gap_tolerance", Dimension::dimensionless,
                                    c.bond_gap_tolerance, Bounds{0.0, 0.1});
  const bool imported = source == "import";
  // An imported packing is another code's granular state: unbonded, on its own box, by default.
  c.bond_pairs = s.flag("bonds", !imported);
  const char* platens = imported && !c.bond_pairs ? "box" : "touching";
  c.platens = s.choice("platens", {"touching", "box"}, platens) == "box"
                  ? lab::PlatenPlacement::box
                  : lab::PlatenPlacement::touching;
  if (c.platens == lab::PlatenPlacement::box && c.bond_pairs)
    s.fail(s.has("platens") ? "platens" : "bonds",
           "platens: box keeps the specimen's plate load, which pairs bonded at zero force cannot "
           "carry; set bonds: false, or platens: touching (allowed: touching, box)");
  if (imported) {
    c.source = CaseSpec::Source::import;
    std::filesystem::path f = s.text("file");
    if (f.is_relative()) f = std::filesystem::path(s.file()).parent_path() / f;
    c.import_file = f.string();
    if (s.has("density"))
      c.import_density = s.quantity("density", Dimension::density, kGrainDensity);
    if (auto box = s.optional_section("box")) {
      const auto lo = box->quantity_list("lo", Dimension::length, kBoxCorner);
      const auto hi = box->quantity_list("hi", Dimension::length, kBoxCorner);
      if (lo.size() != 3) box->fail("lo", "needs three lengths [x, y, z]");
      if (hi.size() != 3) box->fail("hi", "needs three lengths [x, y, z]");
      AxisBox b;
      for (int a = 0; a < 3; ++a) {
        b.lo[a] = lo[a];
        b.hi[a] = hi[a];
        if (!(hi[a] > lo[a])) box->fail("hi", "must exceed lo on every axis");
      }
      box->reject_unknown_keys();
      c.import_box = b;
    }
    s.reject_unknown_keys();
    return;
  }
  lab::GenesisParams& g = c.genesis;
  g.count = static_cast<int>(s.integer("count", g.count, 2, 10'000'000));
  g.radius_min = s.quantity("radius_min", Dimension::length, g.radius_min, kGrainRadius);
  g.radius_max = s.quantity("radius_max", Dimension::length, g.radius_max, kGrainRadius);
  if (g.radius_min > g.radius_max)
    s.fail(s.has("radius_max") ? "radius_max" : "radius_min",
           "radius_min must not exceed radius_max");
  g.porosity = s.quantity("porosity", Dimension::dimensionless, g.porosity, Bounds::open_unit());
  g.aspect = s.quantity("aspect", Dimension::dimensionless, g.aspect, Bounds{0.1, 20.0});
  g.density = s.quantity("density", Dimension::density, g.density, kGrainDensity);
  g.seed = static_cast<std::uint64_t>(s.integer("seed", 1, 0, 1L << 62));
  g.normal_stiffness *= grain_size_ratio(g);
  if (auto gen = s.optional_section("genesis")) {
    g.stress = gen->quantity("stress", Dimension::pressure, g.stress, kLabStress);
    g.normal_stiffness =
        gen->quantity("normal_stiffness", Dimension::stiffness, g.normal_stiffness, kStiffness);
    g.friction =
        gen->quantity("friction", Dimension::dimensionless, g.friction, Bounds::non_negative());
    g.tune_friction = gen->flag("tune_friction", g.tune_friction);
    g.unbalanced_force_ratio = gen->quantity("unbalanced_force_ratio", Dimension::dimensionless,
                                             g.unbalanced_force_ratio, Bounds::positive());
    g.floater_iterations =
        static_cast<int>(gen->integer("floater_iterations", g.floater_iterations, 0, 100));
    // compaction_stress 0 and timestep_scale 1: the literal recipe (σ_0 alone, true masses).
    g.compaction_stress = gen->quantity("compaction_stress", Dimension::pressure,
                                        g.compaction_stress, Bounds{0.0, kLabStress.hi});
    g.timestep_scale = gen->quantity("timestep_scale", Dimension::dimensionless, g.timestep_scale,
                                     Bounds{1.0, 4.0});
    gen->reject_unknown_keys();
  }
  s.reject_unknown_keys();
}

// Everything that makes a generated specimen, with the generator's version (lab/genesis.hpp).
std::string describe_genesis(const lab::GenesisParams& g) {
  return lab::genesis_description(g);
}

// probes: {every, from_segment, axes, shear_waves, p_frequency, s_frequency, strain_amplitude,
// quality_factor, freeze_plasticity, background, reference_picker, traces, elastic_tangent,
// elastic_boundary_layer}.
void read_probes(const ConfigSection& s, CaseSpec& c) {
  c.probe_line = s.line();
  c.probe_every = static_cast<int>(s.integer("every", 1, 0, 1'000'000));
  s.document("from_segment", "whole number: the first probed segment's place in the path",
             "in [0, segments - 1]", "0");
  c.probe_from_segment =
      static_cast<int>(s.integer("from_segment", 0, 0, static_cast<long>(c.segments.size()) - 1));
  lab::ProbeOptions& p = c.probe.probe;
  s.document("axes", "each of x, y, z at most once (e.g. z, xyz)", "", "z");
  const std::string axes = s.text("axes", "z");
  p.axes.clear();
  for (char ch : axes) {
    const auto at = std::string("xyz").find(ch);
    const int axis = static_cast<int>(at);
    if (at == std::string::npos || std::find(p.axes.begin(), p.axes.end(), axis) != p.axes.end())
      s.fail("axes", "'" + axes + "': give each of x, y, z at most once (e.g. z or xyz)");
    p.axes.push_back(axis);
  }
  if (p.axes.empty()) s.fail("axes", "give at least one of x, y, z");
  p.shear_waves = s.flag("shear_waves", p.shear_waves);
  p.p_frequency = s.quantity("p_frequency", Dimension::frequency, p.p_frequency, kProbeFrequency);
  p.s_frequency = s.quantity("s_frequency", Dimension::frequency, p.s_frequency, kProbeFrequency);
  p.strain_amplitude = s.quantity("strain_amplitude", Dimension::dimensionless, p.strain_amplitude,
                                  Bounds{0.0, 1e-2, true, false});
  p.quality_factor = s.quantity("quality_factor", Dimension::dimensionless, p.quality_factor,
                                Bounds::non_negative());
  p.freeze_plasticity = s.flag("freeze_plasticity", p.freeze_plasticity);
  const std::string background = s.choice("background", {"auto", "always", "never"}, "auto");
  p.subtract_background = background == "always"  ? lab::BackgroundSubtraction::always
                          : background == "never" ? lab::BackgroundSubtraction::never
                                                  : lab::BackgroundSubtraction::automatic;
  std::vector<std::string> pickers;
  for (signal::Method m : signal::kAllMethods) pickers.emplace_back(signal::method_name(m));
  c.reference_picker = *signal::parse_method(
      s.choice("reference_picker", pickers, std::string(signal::method_name(c.reference_picker))));
  c.write_probe_traces = s.flag("traces", c.write_probe_traces);
  c.elastic_tangent = s.flag("elastic_tangent", c.elastic_tangent);
  c.stiffness.boundary_layer = s.quantity("elastic_boundary_layer", Dimension::length,
                                          c.stiffness.boundary_layer, Bounds{0.0, 1.0});
  s.reject_unknown_keys();
}

// paraview: {every_stages}. Off by default in a suite: a 4509-particle stage is ~1.8 MB.
void read_paraview(const ConfigSection& root, CaseUse use, CaseSpec& c) {
  c.paraview_every = use == CaseUse::suite ? 0 : 1;
  const auto p = root.optional_section("paraview");
  if (!p) return;
  p->document("every_stages",
              "whole number: particles and contacts (.vtu, listed in particles.pvd and "
              "contacts.pvd) at every n-th stage and at each segment's last; 0: none",
              "in [0, 1000000]", "1 for grainwave run, 0 in a suite");
  c.paraview_every = static_cast<int>(p->integer("every_stages", c.paraview_every, 0, 1'000'000));
  p->reject_unknown_keys();
}

}  // namespace

std::string case_name_problem(const std::string& name) {
  if (name.empty() || name.size() > 100) return "a case name has 1 to 100 characters";
  const bool safe = std::all_of(name.begin(), name.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '_' || ch == '-';
  });
  if (!safe || name.front() == '.' || name.front() == '-')
    return "'" + name +
           "': a case name is a folder name: letters, digits, '.', '_' and '-' only, not "
           "starting with '.' or '-'";
  for (const char* reserved : {"report", "specimens", "checks.json", "manifest.json"})
    if (name == reserved)
      return "'" + name + "' is an entry of the results folder itself; choose another name";
  return {};
}

std::vector<std::string> path_types() {
  return kPathTypes;
}

CaseSpec read_case(const ConfigSection& root, CaseUse use) {
  CaseSpec c;
  c.file = root.file();
  root.document("name", "text: letters, digits, '.', '_', '-'", "1 to 100 characters",
                "the file's name without .yaml");
  c.name = root.text("name", std::filesystem::path(root.file()).stem().string());
  if (root.has("name"))
    if (const std::string problem = case_name_problem(c.name); !problem.empty())
      root.fail("name", problem);
  read_specimen(root.section("specimen"), c);

  const auto pair_names = dem::law_names<dem::PairLaw>();
  const auto wall_names = dem::law_names<dem::WallLaw>();
  const std::string default_law =
      std::find(pair_names.begin(), pair_names.end(), "li-fjaer") != pair_names.end()
          ? "li-fjaer"
          : pair_names.front();
  if (auto law = root.optional_section("law"))
    c.pair_law = read_law<dem::PairLaw>(*law, pair_names, default_law);
  else
    c.pair_law = dem::law_by_name<dem::PairLaw>(default_law);
  const double size_ratio =
      c.source == CaseSpec::Source::generate ? grain_size_ratio(c.genesis) : 1.0;
  const dem::WallLaw platen = stiff_platen(size_ratio);
  c.wall_law = platen;
  if (auto wall = root.optional_section("wall_law"))
    c.wall_law = read_law<dem::WallLaw>(*wall, wall_names, "linear", &platen);

  read_path(root.section("path"), c);
  c.control_line = root.line("control");
  c.control = root.choice("control", {"none", "elastic"}, "none") == "elastic"
                  ? CaseSpec::Control::elastic
                  : CaseSpec::Control::none;

  // An imported state is the first stage (what the specimen carries before anything moves).
  c.stages.at_start = c.source == CaseSpec::Source::import;
  if (auto st = root.optional_section("stages")) {
    c.stages.at_start = st->flag("at_start", c.stages.at_start);
    if (st->has("every_strain") == st->has("every_stress"))
      st->fail("every_strain", "give exactly one of every_strain, every_stress");
    if (st->has("every_strain")) {
      c.stages.measure = lab::StageRule::Measure::strain;
      c.stages.every = st->quantity("every_strain", Dimension::dimensionless, kLabStrain);
    } else {
      c.stages.measure = lab::StageRule::Measure::stress;
      c.stages.every = st->quantity("every_stress", Dimension::pressure, kLabStress);
    }
    st->reject_unknown_keys();
  } else if (c.path_type == "hydrostatic") {
    c.stages.measure = lab::StageRule::Measure::stress;
    c.stages.every = 1e6;
  }

  c.scaled_timestep *= size_ratio;
  if (auto n = root.optional_section("numerics")) {
    c.local_damping = n->quantity("local_damping", Dimension::dimensionless, c.local_damping,
                                  Bounds{0.0, 1.0, false, true});
    c.density_scaling = n->flag("density_scaling", c.density_scaling);
    c.scaled_timestep =
        n->quantity("scaled_timestep", Dimension::time, c.scaled_timestep, kScaledStep);
    c.path_controls.sample_interval = static_cast<int>(
        n->integer("sample_interval", c.path_controls.sample_interval, 1, 1'000'000));
    c.path_controls.servo_relaxation =
        n->quantity("servo_relaxation", Dimension::dimensionless, c.path_controls.servo_relaxation,
                    Bounds::open_unit());
    c.path_controls.servo_max_velocity = n->quantity(
        "servo_max_velocity", Dimension::velocity, c.path_controls.servo_max_velocity, kServoSpeed);
    c.moduli_strain_window = n->quantity("moduli_strain_window", Dimension::dimensionless,
                                         c.moduli_strain_window, Bounds::positive());
    c.moduli_stress_window = n->quantity("moduli_stress_window", Dimension::pressure,
                                         c.moduli_stress_window, kLabStress);
    c.strain_measure = n->choice("strain_measure", {"interior", "plates"}, "interior") == "plates"
                           ? CaseSpec::StrainMeasure::plates
                           : CaseSpec::StrainMeasure::interior;
    c.strain_measure_line = n->line("strain_measure");  // the section's if not given
    c.strain_measure_given = n->has("strain_measure");
    c.gauge_margin_diameters = n->quantity("gauge_margin_diameters", Dimension::dimensionless,
                                           c.gauge_margin_diameters, Bounds::non_negative());
    // The run budget: a segment needing more steps is refused before it runs, one that takes
    // more fails; a settling segment that stops coming closer fails after stall_steps.
    c.max_steps_per_segment =
        n->integer("max_steps_per_segment", c.max_steps_per_segment, 1, 1'000'000'000'000L);
    c.path_controls.stall_steps =
        n->integer("stall_steps", c.path_controls.stall_steps, 1000, 1'000'000'000'000L);
    n->reject_unknown_keys();
  }
  if (auto pr = root.optional_section("probes")) read_probes(*pr, c);
  if (auto sl = root.optional_section("strain_slice")) {
    c.strain_slice_nx = static_cast<int>(sl->integer("nx", c.strain_slice_nx, 0, 10'000));
    c.strain_slice_nz = static_cast<int>(sl->integer("nz", c.strain_slice_nz, 1, 10'000));
    c.strain_slice_radius_diameters =
        sl->quantity("radius_diameters", Dimension::dimensionless, c.strain_slice_radius_diameters,
                     Bounds::positive());
    sl->reject_unknown_keys();
  }
  read_paraview(root, use, c);
  root.reject_unknown_keys();
  for (lab::Segment& seg : c.segments) seg.max_steps = c.max_steps_per_segment;
  if (c.control == CaseSpec::Control::elastic) (void)elastic_control_spec(c);  // has the switch?

  if (c.source == CaseSpec::Source::generate) {
    c.specimen_description = describe_genesis(c.genesis);
  } else {
    // The file itself is hashed by the cache when it is read; here its name.
    c.specimen_description = "import " + c.import_file;
  }
  c.specimen_hash = common::fnv1a(common::kStoredHashBasis, c.specimen_description);
  return c;
}

CaseSpec read_case_file(const std::string& path) {
  return read_case(ConfigSection::load_file(path));
}

}  // namespace grainwave::verification
