#include "verification/key_reference.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <map>
#include <memory>
#include <set>

#include "verification/case_file.hpp"

namespace grainwave::verification {
namespace {

// An exemplar case file and the choices that decide which keys the reader asks for: per top-level
// section, its discriminating key and the value the exemplar gives it ("path" -> path.type,
// general).
struct Tag {
  std::string key, value;
};
struct Exemplar {
  std::map<std::string, Tag> tags;
  const char* yaml;
};

Exemplar make_exemplar(const std::string& source, const std::string& law,
                       const std::string& wall_law, const std::string& path, const char* yaml) {
  return {{{"specimen", {"specimen.source", source}},
           {"path", {"path.type", path}},
           {"law", {"law.name", law}},
           {"wall_law", {"wall_law.name", wall_law}}},
          yaml};
}

// Between them the exemplars take every branch of read_case: each path type, both specimen
// sources, every law as pair and as wall law, each stop, cycle, stage rule and quiet criterion,
// and every optional section with all its keys.
const std::vector<Exemplar>& exemplars() {
  static const std::vector<Exemplar> all{
      make_exemplar("generate", "li-fjaer", "linear", "triaxial", R"(name: triaxial
specimen:
  source: generate
  count: 200
  radius_min: 0.4 mm
  radius_max: 0.6 mm
  porosity: 0.4
  aspect: 2
  density: 2650 kg/m3
  seed: 1
  bonds: true
  platens: touching
  bond_gap_tolerance: 0.01
  genesis: {stress: 0.1 MPa, normal_stiffness: 2e6 N/m, friction: 0, tune_friction: false,
            unbalanced_force_ratio: 0.01, floater_iterations: 2, compaction_stress: 3 MPa,
            timestep_scale: 2}
law: {name: li-fjaer}
wall_law: {name: linear, normal_stiffness: 1e8 N/m}
path:
  type: triaxial
  stress: 5 MPa
  stress_rate: 1000 MPa/s
  strain_rate: 0.4 /s
  until_strain: 0.015
  until_stress: 40 MPa
  past_peak_strain: 0.002
  cycles: [{at_strain: 0.005, unload_by: 2 MPa}, {at_stress: 20 MPa, unload_by: 2 MPa}]
control: elastic
stages: {every_strain: 0.001, at_start: false}
numerics: {local_damping: 0.7, density_scaling: true, scaled_timestep: 1 us, sample_interval: 100,
           servo_relaxation: 0.5, servo_max_velocity: 0.05 m/s, moduli_strain_window: 0.001,
           moduli_stress_window: 1 MPa, strain_measure: interior, gauge_margin_diameters: 2,
           max_steps_per_segment: 1000000, stall_steps: 100000}
probes: {every: 1, from_segment: 0, axes: z, shear_waves: true, p_frequency: 600 kHz,
         s_frequency: 400 kHz, strain_amplitude: 1e-6, quality_factor: 0, freeze_plasticity: true,
         background: auto, reference_picker: aic, traces: false, elastic_tangent: true,
         elastic_boundary_layer: 0 m}
strain_slice: {nx: 20, nz: 40, radius_diameters: 2}
paraview: {every_stages: 1}
)"),
      make_exemplar("import", "hertz-mindlin", "hertz-mindlin", "hydrostatic",
                    R"(name: hydrostatic
specimen:
  source: import
  file: packing.txt
  density: 2650 kg/m3
  box: {lo: [0 m, 0 m, 0 m], hi: [5 mm, 5 mm, 10 mm]}
  bonds: false
  platens: box
  bond_gap_tolerance: 0
law: {name: hertz-mindlin, youngs_modulus: 70 GPa, poisson_ratio: 0.2, friction_coefficient: 0.3,
      restitution: 0.5}
wall_law: {name: hertz-mindlin, youngs_modulus: 70 GPa, poisson_ratio: 0.2,
           friction_coefficient: 0, restitution: 0.5}
path: {type: hydrostatic, stress: 10 MPa, stress_rate: 1000 MPa/s}
stages: {every_stress: 1 MPa}
numerics: {}
probes: {}
strain_slice: {}
paraview: {}
)"),
      make_exemplar("generate", "linear", "linear", "uniaxial-strain", R"(name: uniaxial
specimen: {count: 200, genesis: {}}
law: {name: linear, normal_stiffness: 1e7 N/m, shear_stiffness: 1e7 N/m, friction_coefficient: 0.5,
      restitution: 0.5}
path:
  type: uniaxial-strain
  stress: 2 MPa
  stress_rate: 1000 MPa/s
  strain_rate: 0.2 /s
  until_strain: 0.015
  until_stress: 40 MPa
  past_peak_strain: 0.002
  cycles: [{at_strain: 0.005, unload_by: 2 MPa}, {at_stress: 20 MPa, unload_by: 2 MPa}]
numerics: {}
probes: {}
strain_slice: {}
paraview: {}
)"),
      make_exemplar("generate", "li-fjaer", "linear", "general", R"(name: general
specimen: {count: 200, genesis: {}}
path:
  type: general
  segments:
    - name: load
      x: hold
      y: {stress: 5 MPa, stress_rate: 100 MPa/s}
      z: {strain_rate: 0.1 /s}
      drive_axis: z
      until_strain: 0.01
      until_stress: 30 MPa
      past_peak_strain: 0.002
      until_time: 1 s
      until_steps: 100000
      until_quiet: {unbalanced_force_ratio: 0.01}
      cycles: [{at_strain: 0.005, unload_by: 1 MPa}, {at_stress: 20 MPa, unload_by: 1 MPa}]
    - name: sideways
      x: {strain_rate: -0.1 /s}
      y: hold
      z: {stress: 5 MPa, stress_rate: 100 MPa/s}
      drive_axis: x
      until_strain: 0.01
    - name: across
      x: {stress: 5 MPa, stress_rate: 100 MPa/s}
      y: {strain_rate: 0.1 /s}
      z: hold
      drive_axis: y
      until_strain: 0.01
    - name: settle
      x: hold
      y: hold
      z: hold
      until_quiet: {kinetic_energy_ratio: 1e-6}
numerics: {}
probes: {}
strain_slice: {}
paraview: {}
)"),
  };
  return all;
}

std::string top_section(const std::string& path) {
  return path.substr(0, path.find_first_of(".["));
}

std::string describe(const KeyUse& u) {
  return u.path + '\x1f' + u.value + '\x1f' + u.bounds + '\x1f' + u.fallback + '\x1f' +
         (u.required ? "1" : "0");
}

void collect_keys(const YAML::Node& node, const std::string& prefix,
                  std::vector<std::string>& out) {
  if (node.IsMap()) {
    for (const auto& kv : node) {
      const std::string path = (prefix.empty() ? "" : prefix + ".") + kv.first.Scalar();
      const YAML::Node& v = kv.second;
      const bool list_of_maps = v.IsSequence() && v.size() > 0 && v[0].IsMap();
      if (v.IsMap()) {
        out.push_back(path);
        collect_keys(v, path, out);
      } else if (list_of_maps) {
        out.push_back(path);
        for (const auto& item : v) collect_keys(item, path + "[]", out);
      } else {
        out.push_back(path);
      }
    }
  }
}

// The choice that tells the exemplars a key's variant was seen in (`seen`) from the others its
// section was seen in (`section`): the key's own section's tag if its values on the two sets do not
// overlap. A key with several variants (a default that depends on another choice) may be told
// apart by another section's tag too. "" where the variant is seen wherever its section is, or
// where no such choice tells them apart.
std::string when(const std::set<std::size_t>& seen, const std::set<std::size_t>& section,
                 const std::vector<Exemplar>& all, const std::string& own_section,
                 bool several_variants) {
  if (seen == section) return "";
  std::vector<std::string> order{own_section};
  if (several_variants) order.insert(order.end(), {"specimen", "path", "law", "wall_law"});
  for (const std::string& tag_section : order) {
    std::set<std::string> in, out;
    std::string key;
    for (std::size_t e : section) {
      const auto t = all[e].tags.find(tag_section);
      if (t == all[e].tags.end()) continue;
      key = t->second.key;
      (seen.count(e) ? in : out).insert(t->second.value);
    }
    if (in.empty() || out.empty()) continue;
    if (std::none_of(in.begin(), in.end(), [&](const std::string& v) { return out.count(v); })) {
      std::string values;
      std::size_t k = 0;
      for (const std::string& v : in)
        values += (k++ == 0 ? "" : k == in.size() ? " or " : ", ") + v;
      return key + ": " + values;
    }
  }
  return "";
}

}  // namespace

std::vector<KeyEntry> case_key_reference() {
  struct Variant {
    KeyUse use;
    std::set<std::size_t> seen_in;
  };
  std::vector<Variant> variants;
  std::map<std::string, std::size_t> index;                      // describe() -> variant
  std::map<std::string, std::set<std::size_t>> section_seen_in;  // top section -> exemplars
  const auto& all = exemplars();
  for (std::size_t e = 0; e < all.size(); ++e) {
    ConfigSection root = ConfigSection::load_string(all[e].yaml, "exemplar.yaml");
    auto recorder = std::make_shared<KeyRecorder>();
    root.record_keys_to(recorder);
    (void)read_case(root);
    for (const KeyUse& u : recorder->uses()) {
      section_seen_in[top_section(u.path)].insert(e);
      const auto [it, fresh] = index.emplace(describe(u), variants.size());
      if (fresh) variants.push_back({u, {}});
      variants[it->second].seen_in.insert(e);
    }
  }
  // Each section's keys together, in the order sections first appear, and each key's variants
  // together, in the order keys first appear.
  std::vector<std::string> section_order, path_order;
  for (const Variant& v : variants)
    if (std::find(section_order.begin(), section_order.end(), top_section(v.use.path)) ==
        section_order.end())
      section_order.push_back(top_section(v.use.path));
  for (const std::string& section : section_order)
    for (const Variant& v : variants)
      if (top_section(v.use.path) == section &&
          std::find(path_order.begin(), path_order.end(), v.use.path) == path_order.end())
        path_order.push_back(v.use.path);
  std::vector<KeyEntry> out;
  for (const std::string& path : path_order) {
    for (const Variant& v : variants) {
      if (v.use.path != path) continue;
      const auto variants_here = std::count_if(
          variants.begin(), variants.end(), [&](const Variant& w) { return w.use.path == path; });
      out.push_back({v.use, when(v.seen_in, section_seen_in[top_section(path)], all,
                                 top_section(path), variants_here > 1)});
    }
  }
  return out;
}

std::string case_key_reference_markdown() {
  std::string md =
      "# Case-file keys\n\n"
      "Generated by `grainwave keys` from the case reader itself "
      "(verification/key_reference.hpp):\n"
      "every key `grainwave run` accepts, with what it takes, its bounds and its default. Do not\n"
      "edit; `make docs` writes it again, and a test fails when it is not what the reader does.\n\n"
      "Quantities need a unit (`5 MPa`, `0.4 mm`, `600 kHz`, `1.5e5 1/m`); a bare number other "
      "than 0 is\n"
      "refused for them. Plain numbers (strains, ratios) also take `%` and `\u2030` (`1.5 %`).\n"
      "Defaults are in SI units with a prefix. Where a default depends on the grains' size\n"
      "(stiffnesses, time steps: case_file.hpp grain_size_ratio), it is given for the default\n"
      "grains of 0.4–0.6 mm. \"required\" keys have no default; keys with neither a default nor\n"
      "\"required\" are optional and off when absent. \"when\" names the choice a key belongs "
      "to.\n";
  std::string section;
  for (const KeyEntry& k : case_key_reference()) {
    const std::string top = top_section(k.use.path);
    if (top != section) {
      section = top;
      md += "\n## `" + section +
            "`\n\n| key | takes | bounds | default | when |\n|---|---|---|---|---|\n";
    }
    auto cell = [](std::string s) {
      std::string out;
      for (char ch : s) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
      return out;
    };
    md += "| `" + k.use.path + "` | " + cell(k.use.value) + " | " + cell(k.use.bounds) + " | " +
          (k.use.required ? std::string("required") : cell(k.use.fallback)) + " | " + cell(k.when) +
          " |\n";
  }
  return md;
}

std::vector<std::string> keys_in_case_text(const std::string& yaml_text, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(name, e.mark.line + 1, "", "YAML syntax error: " + e.msg);
  }
  std::vector<std::string> out;
  collect_keys(root, "", out);
  return out;
}

}  // namespace grainwave::verification
