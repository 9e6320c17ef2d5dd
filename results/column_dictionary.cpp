#include "results/column_dictionary.hpp"

#include <fmt/ranges.h>

#include <cstring>
#include <stdexcept>
#include <utility>

#include "results/stage_columns.hpp"

namespace grainwave::results {
namespace {

namespace c = columns;
using P = ColumnPresence;

// a + b, appended piecewise (GCC 12 at -O3 warns falsely on "literal" + std::string).
std::string cat(std::string a, const std::string& b) {
  a += b;
  return a;
}

// A placeholder of a pattern and the values it stands for.
struct Placeholder {
  const char* token;
  std::vector<std::string> values;
  const char* meaning;  // for the document
};

const std::vector<Placeholder>& placeholders() {
  static const std::vector<Placeholder> all = [] {
    const std::vector<std::string> axes{"x", "y", "z"};
    std::vector<std::string> pickers, pulses, voigt;
    for (const char* picker : c::kPickerNames) pickers.emplace_back(picker);
    for (const std::string& a : axes)
      for (const std::string& b : axes) pulses.push_back(cat(a == b ? "P_" : "S_", a + b));
    for (auto [i, j] : c::kStiffnessComponents)
      voigt.push_back(c::stiffness_component(i, j).substr(1, 2));
    return std::vector<Placeholder>{
        {"<picker>", pickers, "a picker (signal/travel_times.hpp)"},
        {"<axis>", axes, "an axis: a probed one, or a pulse's propagation axis"},
        {"<polarization>", axes, "the axis an S pulse is polarized along"},
        {"<pulse>", pulses, "a pulse: P or S, its propagation axis, its polarization"},
        {"<ij>", voigt, "Voigt indices 1–6 (xx yy zz yz xz xy) of the components written"}};
  }();
  return all;
}

// What the dictionary keeps of a column beyond ColumnInfo: the words of its axis label and when
// stages.csv has it.
struct Entry {
  ColumnInfo info;
  std::string quantity;
  ColumnPresence presence = P::always;
};

struct Row {
  std::string name;
  const char *unit, *symbol, *quantity;
  std::string meaning;
};

void add(std::vector<Entry>& to, ColumnPresence presence, std::initializer_list<Row> rows) {
  for (const Row& r : rows)
    to.push_back({{r.name, r.unit, r.symbol, r.meaning}, r.quantity, presence});
}

// Where the stage is, the plates' and the contacts' stresses, the measured strains.
void add_stresses_and_strains(std::vector<Entry>& e) {
  const std::string measure =
      " (numerics.strain_measure: the interior gauge or the plates), from the "
      "path's start, compression positive.";
  add(e, P::always,
      {
          {c::kStage, "1", "", "stage",
           "The stage's number along the path, from 0 (stages.every_stress or every_strain)."},
          {c::kTime, "s", "t", "time", "The simulation's clock at the stage."},
          {c::kStep, "count", "", "step", "The engine's step count at the stage."},
          {c::kSegment, "1", "", "segment",
           "The place of the stage's segment in the path, from 0 (summary.json segments)."},
          {c::kSigmaX, "MPa", "σ_x", "stress",
           "Normal stress on the x plates: their force over the current area, compression "
           "positive."},
          {c::kSigmaY, "MPa", "σ_y", "stress",
           "Normal stress on the y plates: their force over the current area, compression "
           "positive."},
          {c::kSigmaZ, "MPa", "σ_z", "axial stress",
           "Normal stress on the z plates: their force over the current area, compression "
           "positive."},
          {c::kSigmaMean, "MPa", "σ_m", "mean stress",
           "Mean of the three plate stresses, (σ_x + σ_y + σ_z)/3."},
          {c::kSigmaXInternal, "MPa", "σ_x,LW", "internal stress",
           "The xx component of the Love–Weber stress of the contacts over the wall box."},
          {c::kSigmaYInternal, "MPa", "σ_y,LW", "internal stress",
           "The yy component of the Love–Weber stress of the contacts over the wall box."},
          {c::kSigmaZInternal, "MPa", "σ_z,LW", "internal stress",
           "The zz component of the Love–Weber stress of the contacts over the wall box."},
          {c::kEpsX, "1", "ε_x", "strain", cat("The measured strain along x", measure)},
          {c::kEpsY, "1", "ε_y", "strain", cat("The measured strain along y", measure)},
          {c::kEpsZ, "1", "ε_z", "axial strain", cat("The measured strain along z", measure)},
          {c::kEpsV, "1", "ε_v", "volumetric strain",
           cat("The measured volumetric strain ε_x + ε_y + ε_z", measure)},
      });
}

// The static tangent moduli: slopes of local fits of the record around the stage.
void add_static_moduli(std::vector<Entry>& e) {
  add(e, P::always,
      {
          {c::kKStatic, "GPa", "K_static", "static bulk modulus",
           "Δσ_m/Δε_v in an all-stress segment, eq (14)."},
          {c::kEStatic, "GPa", "E_static", "static Young's modulus",
           "Δσ_z/Δε_z with both lateral stresses held (triaxial), eq (17)."},
          {c::kNuStatic, "1", "ν_static", "static Poisson's ratio",
           "−Δε_h/Δε_z, ε_h = (ε_x + ε_y)/2, with both lateral stresses held, eq (18)."},
          {c::kHStatic, "GPa", "H_static", "static uniaxial-strain modulus",
           "Δσ_z/Δε_z with both lateral plates fixed (uniaxial strain), eq (22)."},
          {c::kNuStaticUniaxial, "1", "ν_static,u", "static Poisson's ratio (uniaxial strain)",
           "Δσ_h/(Δσ_h + Δσ_z) with both lateral plates fixed, eq (21)."},
      });
}

// The contacts, the bonds, equilibrium, the packing.
void add_micro_scale(std::vector<Entry>& e) {
  add(e, P::always,
      {
          {c::kCoordination, "1", "Z", "coordination number",
           "2C/N, C the pair contacts in the contact list, unloaded bonds included: the paper's "
           "coordination number (§5.1)."},
          {c::kCoordinationLoadBearing, "1", "Z_lb", "load-bearing coordination",
           "2C/N, C the pair contacts that carry load."},
          {c::kRattlers, "count", "", "rattlers",
           "Elements with fewer than two load-bearing contacts."},
          {c::kBonds, "count", "", "bonds", "Intact bonds (the Li–Fjær law; 0 for other laws)."},
          {c::kCracksTensile, "count", "", "tensile cracks",
           "Bonds broken in tension so far, eq (9)."},
          {c::kCracksCompressive, "count", "", "compressive cracks",
           "Bonds broken in compression so far, eq (9)."},
          {c::kCracksShear, "count", "", "shear cracks", "Bonds broken in shear so far, eq (9)."},
          {c::kCracksTotal, "count", "", "cracks", "Bonds broken so far, every mode, eq (9)."},
          {c::kPlasticIndicator, "1", "ε_c,pz", "plastic deformation indicator",
           "Mean over the pair contacts of u_n,p/(r_1 + r_2) projected on z "
           "(law.plastic_strain_projection), eq (16)."},
          {c::kUnbalancedForce, "1", "", "unbalanced-force ratio",
           "Mean net force on an element over the mean contact force: how far the stage is from "
           "equilibrium."},
          {c::kKineticEnergy, "J", "E_kin", "kinetic energy", "Kinetic energy of the elements."},
          {c::kServoError, "1", "", "servo error",
           "Largest relative servo error since the previous stage, |σ − target|/max(|target|, "
           "0.1 MPa)."},
          {c::kProbeSeconds, "s", "", "probe wall time",
           "Wall-clock time of the stage's probe (blank without one; differs between runs)."},
          {c::kPorosity, "1", "φ", "porosity", "1 − solid volume / wall-box volume."},
          {c::kPorosityInterior, "1", "φ_int", "interior porosity",
           "Porosity of the box shrunk by two mean diameters on every side (blank for a specimen "
           "too small)."},
          {c::kCoordinationInterior, "1", "Z_int", "interior coordination",
           "Pair coordination 2C/N of the elements in that interior box."},
          {c::kKAffine, "GPa", "K_affine", "affine bulk modulus",
           "Voigt (affine) bulk modulus of the interior's contacts "
           "(verification/affine_contacts.hpp)."},
          {c::kGAffine, "GPa", "G_affine", "affine shear modulus",
           "Voigt (affine) shear modulus of the interior's contacts "
           "(verification/affine_contacts.hpp)."},
      });
}

// Both strain measures behind eps_x..eps_v.
void add_strain_measures(std::vector<Entry>& e) {
  const std::string plates = " from the plates' positions, from the path's start.";
  const std::string gauge =
      " of the interior gauge: an affine fit of the elements "
      "numerics.gauge_margin_diameters inside every plate (blank without one).";
  add(e, P::always,
      {
          {c::kEpsXPlates, "1", "ε_x,plates", "plate strain", cat("Strain along x", plates)},
          {c::kEpsYPlates, "1", "ε_y,plates", "plate strain", cat("Strain along y", plates)},
          {c::kEpsZPlates, "1", "ε_z,plates", "plate strain", cat("Strain along z", plates)},
          {c::kEpsXInterior, "1", "ε_x,int", "interior strain", cat("Strain along x", gauge)},
          {c::kEpsYInterior, "1", "ε_y,int", "interior strain", cat("Strain along y", gauge)},
          {c::kEpsZInterior, "1", "ε_z,int", "interior strain", cat("Strain along z", gauge)},
      });
}

// The probe's velocities and dynamic moduli along the primary axis, ρ the specimen density.
void add_dynamic_moduli(std::vector<Entry>& e) {
  const std::string pickers =
      cat(cat(" from one picker (", fmt::format("{}", fmt::join(c::kPickerNames, ", "))), ").");
  add(e, P::probed,
      {
          {c::kVp, "m/s", "Vp", "P velocity", "P-wave velocity along the primary axis."},
          {c::kVs, "m/s", "Vs", "S velocity",
           "S-wave velocity along the primary axis: the mean of its two polarizations."},
          {c::kKDynamic, "GPa", "K_dynamic", "dynamic bulk modulus", "ρVp² − (4/3)ρVs², eq (15)."},
          {c::kGDynamic, "GPa", "G_dynamic", "dynamic shear modulus", "ρVs²."},
          {c::kEDynamic, "GPa", "E_dynamic", "dynamic Young's modulus",
           "ρVs²(3Vp² − 4Vs²)/(Vp² − Vs²), eq (19)."},
          {c::kNuDynamic, "1", "ν_dynamic", "dynamic Poisson's ratio",
           "(Vp² − 2Vs²)/(2(Vp² − Vs²)), eq (20)."},
          {c::kHDynamic, "GPa", "H_dynamic", "dynamic uniaxial-strain modulus", "ρVp², eq (23)."},
      });
  add(e, P::probed_k_static,
      {
          {c::kNonElasticCompliance, "1/GPa", "P", "non-elastic compliance",
           "(1/K_static − 1/K_dynamic)/3, eq (24)."},
          {c::kInverseP, "GPa", "1/P", "inverse non-elastic compliance",
           "1/P, eq (24); linear in the mean stress in the paper (¶16)."},
      });
  add(e, P::probed,
      {
          {c::velocity_by_picker(c::kVp, "<picker>"), "m/s", "Vp", "<picker> P velocity",
           cat("The primary axis' Vp", pickers)},
          {c::velocity_by_picker(c::kVs, "<picker>"), "m/s", "Vs", "<picker> S velocity",
           cat("The primary axis' Vs", pickers)},
      });
}

// Per axis and per pulse, then the probe's diagnostics.
void add_probe_cells(std::vector<Entry>& e) {
  add(e, P::probed_other_axes,
      {
          {c::velocity_along(c::kVp, "<axis>"), "m/s", "Vp_<axis>", "P velocity",
           "P-wave velocity along a probed axis other than the primary one."},
          {c::velocity_along(c::kVs, "<axis>"), "m/s", "Vs_<axis>", "S velocity",
           "S-wave velocity along a probed axis other than the primary one."},
      });
  add(e, P::probed_shear,
      {
          {c::velocity_along(c::kVs, "<axis><polarization>"), "m/s", "Vs_<axis><polarization>",
           "S velocity", "Velocity of one S pulse, along <axis> polarized along <polarization>."},
      });
  const std::string verdict =
      "1 if the reference picker's pick of the pulse is admissible "
      "(signal/admissibility.hpp), else 0.";
  add(e, P::probed,
      {{c::pulse_admissible(c::kVp, "<axis>"), "1", "", "P pick admissible, <axis>", verdict}});
  add(e, P::probed_shear,
      {{c::pulse_admissible(c::kVs, "<axis><polarization>"), "1", "",
        "S pick admissible, <axis><polarization>", verdict}});
  add(e, P::probed,
      {
          {c::kProbeBackgroundVelocity, "m/s", "", "probe background velocity",
           "RMS element speed once the probe has settled the held stage: the noise a pulse "
           "competes with."},
          {c::kProbeSettleForceRatio, "1", "", "probe settle force ratio",
           "Unbalanced-force ratio the probe's settle reached before the pulses."},
          {c::kProbeDistance, "m", "L", "probe travel distance",
           "The distance the velocities use: the transmitter's front face to the receiver's "
           "centroid plane (lab/probe.hpp)."},
          {c::kProbeFrontDistance, "m", "", "probe front distance",
           "The same distance from the transmitter's front face, under the name of the trace "
           "headers."},
          {c::kProbeCentroidDistance, "m", "", "probe centroid distance",
           "The distance between the transmitter's and the receiver's centroid planes."},
          {c::probe_box("<axis>"), "m", "W_<axis>", "box width",
           "Wall spacing along an axis across the primary one: the guide width of an S wave "
           "polarized along it."},
          {c::kProbeBackgroundSubtracted, "count", "", "background-subtracted pulses",
           "Pulses whose receiver had a silent twin's drift subtracted (probes.background)."},
          {c::wave_strain("<pulse>"), "1", "", "wave strain of <pulse>",
           "A pulse's peak receiver velocity over its first-peak velocity: the wave's strain "
           "amplitude."},
          {c::kProbeFOverFcP, "1", "f/f_c", "P frequency over cut-off",
           "The P pulse's frequency over f_c = Vp/(π s), s = d̄/√2 (docs/theory.md §2.3)."},
          {c::kProbeFOverFcS, "1", "f/f_c", "S frequency over cut-off",
           "The S pulses' frequency over f_c = Vs/(π s), s = d̄/√2 (docs/theory.md §2.3)."},
          {c::kProbeFrequencyP, "Hz", "f_P", "P pulse frequency",
           "Frequency of the single-cycle P pulse (probes.p_frequency)."},
          {c::kProbeFrequencyS, "Hz", "f_S", "S pulse frequency",
           "Frequency of the single-cycle S pulses (probes.s_frequency)."},
      });
}

// The relaxed elastic stiffness C of the packing, plasticity frozen (lab/elastic_stiffness.hpp).
void add_elastic_tangent(std::vector<Entry>& e) {
  add(e, P::elastic_tangent,
      {
          {c::kMElastic, "GPa", "M_el", "relaxed P-wave modulus",
           "C_aa along the primary axis a: the long-wave limit of ρVp² (eq 23)."},
          {c::kKElastic, "GPa", "K_el", "relaxed bulk modulus",
           "(1/9) Σ C_ij over the normal block: the bulk modulus under isotropic strain."},
          {c::kGElastic, "GPa", "G_el", "relaxed shear modulus",
           "Mean of the shear moduli of the two S waves along the primary axis (z: C44, C55)."},
          {c::kEElastic, "GPa", "E_el", "relaxed Young's modulus",
           "1/S_aa along the primary axis, S = C⁻¹."},
          {c::kNuElastic, "1", "ν_el", "relaxed Poisson's ratio",
           "−S_ba/S_aa along the primary axis a, the mean over the other two axes b."},
          {c::stiffness_component("<ij>"), "GPa", "C_<ij>", "relaxed stiffness",
           "A component of C in Voigt notation with engineering shears."},
          {c::kElasticAsymmetry, "1", "", "stiffness asymmetry",
           "‖C − Cᵀ‖/‖C‖ (Frobenius): small for a relaxed elastic network."},
          {c::kElasticForceRatio, "1", "", "relaxation force ratio",
           "The largest interior unbalanced-force ratio a relaxation ended at."},
          {c::kElasticRelaxSteps, "count", "", "relaxation steps",
           "Engine steps of the seven relaxations (the reference and six strain tests)."},
          {c::kElasticSeconds, "s", "", "elastic tangent wall time",
           "Wall-clock time of the measurement (differs between runs)."},
      });
}

const std::vector<Entry>& entries() {
  static const std::vector<Entry> all = [] {
    std::vector<Entry> e;
    add_stresses_and_strains(e);
    add_static_moduli(e);
    add_micro_scale(e);
    add_strain_measures(e);
    add_dynamic_moduli(e);
    add_probe_cells(e);
    add_elastic_tangent(e);
    return e;
  }();
  return all;
}

using Choices = std::vector<std::pair<const char*, std::string>>;

// Whether `name` is `pattern` with each placeholder replaced by one of its values; the values
// taken go to `chosen`, in order.
bool matches(std::string_view pattern, std::string_view name, Choices& chosen) {
  if (pattern.empty()) return name.empty();
  if (pattern.front() == '<')
    for (const Placeholder& p : placeholders()) {
      if (!pattern.starts_with(p.token)) continue;
      for (const std::string& v : p.values) {
        if (!name.starts_with(v)) continue;
        chosen.emplace_back(p.token, v);
        if (matches(pattern.substr(std::strlen(p.token)), name.substr(v.size()), chosen))
          return true;
        chosen.pop_back();
      }
      return false;
    }
  return !name.empty() && name.front() == pattern.front() &&
         matches(pattern.substr(1), name.substr(1), chosen);
}

// The index of the entry describing `name` (a column, or a pattern itself), with the placeholder
// values it took; -1 if none.
std::ptrdiff_t find_entry(std::string_view name, Choices& chosen) {
  const std::vector<Entry>& all = entries();
  chosen.clear();
  for (std::size_t i = 0; i < all.size(); ++i)
    if (all[i].info.name == name) return static_cast<std::ptrdiff_t>(i);
  for (std::size_t i = 0; i < all.size(); ++i) {
    chosen.clear();
    if (matches(all[i].info.name, name, chosen)) return static_cast<std::ptrdiff_t>(i);
  }
  return -1;
}

std::string with_choices(std::string text, const Choices& chosen) {
  for (const auto& [token, value] : chosen)
    if (const std::size_t at = text.find(token); at != std::string::npos)
      text.replace(at, std::strlen(token), value);
  return text;
}

// A table cell's text, escaped: a '|' would end the cell, a '<' open an HTML tag.
std::string markdown_cell(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '|' || ch == '<') out += '\\';
    out += ch;
  }
  return out;
}

constexpr const char* kPreamble =
    "# stages.csv columns\n\n"
    "Generated by `grainwave columns` from the column dictionary "
    "(results/column_dictionary.hpp),\n"
    "whose names are the constants the writer uses (results/stage_columns.hpp): every "
    "column of\n"
    "DIR/<case>/stages.csv, one row per stage of a stress path. Do not edit; `make docs` writes "
    "it\n"
    "again, and a test fails when it is not the dictionary or when a case writes a column the\n"
    "dictionary does not describe.\n\n"
    "The unit is part of the name (MPa, GPa, m_s = m/s, 1/GPa as per_GPa, s, J, m, Hz); unit 1 is "
    "a\n"
    "plain number (a strain, a ratio, a fraction), count a whole number. Compression is positive "
    "and\n"
    "strains are fractions. A blank cell was not measured at that stage. Equation numbers are "
    "those\n"
    "of Li & Fjær (2012) (docs/theory.md §1.6); ρ is the specimen density at the stage. A name "
    "with\n"
    "`<...>` stands for a family of columns:\n";

struct Section {
  ColumnPresence presence;
  const char *title, *text;
};

constexpr Section kSections[] = {
    {P::always, "Every stage",
     "On every path. The static moduli are tangents: slopes of a local quadratic fit of the "
     "record\nover ± numerics.moduli_strain_window around the stage, within its segment and "
     "branch; blank\nwhere the segment does not measure them."},
    {P::probed, "Probed stages",
     "With probes (probes.every > 0), filled at the probed stages. The primary axis is z when "
     "probed,\nelse the first of probes.axes; the velocities and moduli are those of the "
     "reference picker\n(probes.reference_picker), blank where its pick is not admissible "
     "(picks.csv has every pick\nwith its verdict)."},
    {P::probed_shear, "Probed stages with S pulses",
     "With probes.shear_waves (the default): one column per S pulse."},
    {P::probed_other_axes, "Probed stages, the other axes",
     "With more than one axis in probes.axes: the velocities along the axes other than the "
     "primary\none (anisotropy, ¶69)."},
    {P::probed_k_static, "Probed stages with K_static",
     "Where a probed stage also has the static bulk modulus (an all-stress segment)."},
    {P::elastic_tangent, "Probed stages with the relaxed elastic tangent",
     "With probes.elastic_tangent (the default) on a specimen with an interior beyond the "
     "clamped\nboundary layer: the relaxed 6 × 6 stiffness C of the packing with its plasticity "
     "frozen\n(lab/elastic_stiffness.hpp), Voigt order xx yy zz yz xz xy."},
};

bool dimensionless(const std::string& unit) {
  return unit == "1" || unit == "count";
}

}  // namespace

const std::vector<ColumnInfo>& stage_column_dictionary() {
  static const std::vector<ColumnInfo> all = [] {
    std::vector<ColumnInfo> out;
    for (const Entry& e : entries()) out.push_back(e.info);
    return out;
  }();
  return all;
}

const ColumnInfo* describe_stage_column(std::string_view name) {
  Choices chosen;
  const std::ptrdiff_t i = find_entry(name, chosen);
  return i < 0 ? nullptr : &stage_column_dictionary()[static_cast<std::size_t>(i)];
}

std::string axis_label(std::string_view name) {
  Choices chosen;
  const std::ptrdiff_t i = find_entry(name, chosen);
  if (i < 0) return std::string(name);
  const Entry& e = entries()[static_cast<std::size_t>(i)];
  std::string label = with_choices(e.quantity, chosen);
  if (!e.info.symbol.empty()) {
    label += ' ';
    label += with_choices(e.info.symbol, chosen);
  }
  if (!dimensionless(e.info.unit)) {
    label += " (";
    label += e.info.unit;
    label += ')';
  }
  return label;
}

ColumnPresence stage_column_presence(const ColumnInfo& entry) {
  for (const Entry& e : entries())
    if (e.info.name == entry.name) return e.presence;
  throw std::invalid_argument(entry.name + ": not an entry of the column dictionary");
}

std::string stage_columns_markdown() {
  std::string md = kPreamble;
  md += "\n| placeholder | stands for | values |\n|---|---|---|\n";
  for (const Placeholder& p : placeholders())
    md += fmt::format("| `{}` | {} | {} |\n", p.token, p.meaning, fmt::join(p.values, ", "));
  for (const Section& section : kSections) {
    md += fmt::format("\n## {}\n\n{}\n\n", section.title, section.text);
    md += "| column | unit | symbol | meaning |\n|---|---|---|---|\n";
    for (const Entry& e : entries())
      if (e.presence == section.presence)
        md += fmt::format("| `{}` | {} | {} | {} |\n", e.info.name, e.info.unit,
                          markdown_cell(e.info.symbol), markdown_cell(e.info.meaning));
  }
  return md;
}

}  // namespace grainwave::results
