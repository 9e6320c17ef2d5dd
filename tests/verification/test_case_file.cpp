// Case files of `grainwave run`: every path type parses; bad files fail with file, line and key.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <variant>

#include "verification/case_file.hpp"
#include "verification/config.hpp"

using namespace grainwave::verification;
using namespace grainwave::results;

namespace {

const char* kGood = R"(name: t
specimen:
  count: 200
  radius_min: 0.4 mm
  radius_max: 0.6 mm
  porosity: 0.45
  seed: 3
law:
  name: li-fjaer
  s_t: 4 MPa
path:
  type: triaxial
  stress: 2 MPa
  stress_rate: 500 MPa/s
  strain_rate: 0.2 /s
  until_strain: 0.01
  cycles:
    - at_strain: 0.004
      unload_by: 1 MPa
stages:
  every_strain: 0.0005
numerics:
  scaled_timestep: 1 us
)";

CaseSpec parse(const std::string& text) {
  return read_case(ConfigSection::load_string(text, "case.yaml"));
}

// The ConfigError of a bad case file.
ConfigError error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return ConfigError("", 0, "", "");
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST(CaseFile, ReadsATriaxialCase) {
  const CaseSpec c = parse(kGood);
  EXPECT_EQ(c.name, "t");
  EXPECT_EQ(c.genesis.count, 200);
  EXPECT_DOUBLE_EQ(c.genesis.radius_min, 0.4e-3);
  EXPECT_EQ(c.path_type, "triaxial");
  ASSERT_EQ(c.segments.size(), 2u);
  EXPECT_DOUBLE_EQ(c.segments[0].axes[0].stress, 2e6);
  EXPECT_DOUBLE_EQ(c.segments[0].axes[0].stress_rate, 500e6);
  EXPECT_DOUBLE_EQ(c.segments[1].axes[2].strain_rate, 0.2);
  EXPECT_DOUBLE_EQ(c.segments[1].until_strain, 0.01);
  ASSERT_EQ(c.segments[1].cycles.size(), 1u);
  EXPECT_DOUBLE_EQ(c.segments[1].cycles[0].unload_by, 1e6);
  EXPECT_DOUBLE_EQ(c.stages.every, 5e-4);
  EXPECT_DOUBLE_EQ(c.scaled_timestep, 1e-6);
  const auto& law = std::get<grainwave::dem::LawChoice<grainwave::dem::LiFjaerLaw>>(c.pair_law);
  EXPECT_DOUBLE_EQ(law.params.s_t, 4e6);
  EXPECT_DOUBLE_EQ(c.confining_stress, 2e6);
}

TEST(CaseFile, SpecimenHashFollowsEverythingThatMakesIt) {
  const CaseSpec a = parse(kGood);
  EXPECT_EQ(parse(kGood).specimen_hash, a.specimen_hash);
  EXPECT_NE(parse(replace(kGood, "seed: 3", "seed: 4")).specimen_hash, a.specimen_hash);
  EXPECT_NE(parse(replace(kGood, "porosity: 0.45", "porosity: 0.46")).specimen_hash,
            a.specimen_hash);
  // The law and the path do not change the specimen.
  EXPECT_EQ(parse(replace(kGood, "s_t: 4 MPa", "s_t: 3 MPa")).specimen_hash, a.specimen_hash);
  EXPECT_EQ(parse(replace(kGood, "stress: 2 MPa", "stress: 5 MPa")).specimen_hash, a.specimen_hash);
}

TEST(CaseFile, ReadsHydrostaticUniaxialAndGeneralPaths) {
  std::string h = replace(kGood, "type: triaxial", "type: hydrostatic");
  h = replace(h, "  strain_rate: 0.2 /s\n  until_strain: 0.01\n", "");
  h = replace(h, "  cycles:\n    - at_strain: 0.004\n      unload_by: 1 MPa\n", "");
  EXPECT_EQ(parse(h).segments.size(), 1u);
  const CaseSpec u = parse(replace(kGood, "type: triaxial", "type: uniaxial-strain"));
  EXPECT_EQ(u.segments[1].axes[0].mode, grainwave::lab::AxisMode::strain_rate);
  EXPECT_EQ(u.segments[1].axes[0].strain_rate, 0.0);
  const std::string general = R"(specimen: {count: 100}
path:
  type: general
  segments:
    - name: squeeze
      x: {stress: 1 MPa, stress_rate: 100 MPa/s}
      y: {stress: 2 MPa}
      z: {strain_rate: 0.1 /s}
      until_stress: 5 MPa
)";
  const CaseSpec g = parse(general);
  ASSERT_EQ(g.segments.size(), 1u);
  EXPECT_EQ(g.segments[0].name, "squeeze");
  EXPECT_DOUBLE_EQ(g.segments[0].axes[1].stress, 2e6);
  EXPECT_DOUBLE_EQ(g.segments[0].until_stress, 5e6);
}

TEST(CaseFile, UnknownKeyNamesFileLineAndKey) {
  const ConfigError e = error_of(replace(kGood, "  seed: 3\n", "  seed: 3\n  colour: red\n"));
  EXPECT_EQ(e.file(), "case.yaml");
  EXPECT_EQ(e.line(), 8);
  EXPECT_EQ(e.key(), "specimen.colour");
  EXPECT_NE(std::string(e.what()).find("radius_min"), std::string::npos);  // the allowed keys
}

TEST(CaseFile, NegativeRadiusNamesFileLineAndKey) {
  const ConfigError e = error_of(replace(kGood, "radius_min: 0.4 mm", "radius_min: -0.4 mm"));
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.key(), "specimen.radius_min");
  // A grain radius is plausible from 1 µm to 10 cm (issue 25's bounds), so also not below 0.
  EXPECT_NE(std::string(e.what()).find("must be in [1 um, 10 cm]"), std::string::npos) << e.what();
}

TEST(CaseFile, MinimumRadiusAboveMaximumNamesTheKey) {
  const ConfigError e = error_of(replace(kGood, "radius_min: 0.4 mm", "radius_min: 0.7 mm"));
  EXPECT_EQ(e.line(), 5);
  EXPECT_EQ(e.key(), "specimen.radius_max");
  EXPECT_NE(std::string(e.what()).find("radius_min must not exceed radius_max"), std::string::npos);
}

TEST(CaseFile, UnknownPathListsTheAllowedOnes) {
  const ConfigError e = error_of(replace(kGood, "type: triaxial", "type: brazilian"));
  EXPECT_EQ(e.line(), 12);
  EXPECT_EQ(e.key(), "path.type");
  const std::string what = e.what();
  for (const char* allowed : {"hydrostatic", "triaxial", "uniaxial-strain", "general"})
    EXPECT_NE(what.find(allowed), std::string::npos) << what;
}

TEST(CaseFile, BadRatesAndLawParametersAreRejected) {
  EXPECT_EQ(error_of(replace(kGood, "500 MPa/s", "500 MPa")).key(), "path.stress_rate");
  EXPECT_EQ(error_of(replace(kGood, "0.2 /s", "fast")).key(), "path.strain_rate");
  EXPECT_EQ(error_of(replace(kGood, "s_t: 4 MPa", "s_t: 4 mm")).key(), "law.s_t");
  EXPECT_EQ(error_of(replace(kGood, "name: li-fjaer", "name: glue")).key(), "law.name");
  EXPECT_EQ(error_of(replace(kGood, "  until_strain: 0.01\n", "")).key(), "path.until_strain");
}

// The linear law's stiffnesses are stiffnesses (N/m, kN/m, MN/m, GN/m), read through its
// parameter table; a bare number is refused like any dimensional value (youngs_modulus alike),
// except 0, the same in every unit.
TEST(CaseFile, LinearLawStiffnessesAreForcePerLength) {
  using grainwave::dem::LawChoice;
  using grainwave::dem::LinearLaw;
  const std::string linear = replace(kGood, "  name: li-fjaer\n  s_t: 4 MPa\n",
                                     "  name: linear\n  normal_stiffness: 2 MN/m\n"
                                     "  shear_stiffness: 500 kN/m\n"
                                     "wall_law: {name: linear, normal_stiffness: 0.1 GN/m}\n");
  const CaseSpec c = parse(linear);
  const auto& law = std::get<LawChoice<LinearLaw>>(c.pair_law);
  EXPECT_DOUBLE_EQ(law.params.normal_stiffness, 2e6);
  EXPECT_DOUBLE_EQ(law.params.shear_stiffness, 5e5);
  EXPECT_DOUBLE_EQ(std::get<LawChoice<LinearLaw>>(c.wall_law).params.normal_stiffness, 1e8);
  EXPECT_DOUBLE_EQ(std::get<LawChoice<LinearLaw>>(parse(replace(linear, "500 kN/m", "0")).pair_law)
                       .params.shear_stiffness,
                   0.0);

  const ConfigError bare = error_of(replace(linear, "2 MN/m", "2e6"));
  EXPECT_EQ(bare.key(), "law.normal_stiffness");
  EXPECT_NE(bare.reason().find("'2e6' needs a unit, e.g. '2e6 N/m'"), std::string::npos)
      << bare.what();
  const ConfigError pressure = error_of(replace(linear, "2 MN/m", "2 MPa"));
  EXPECT_EQ(pressure.key(), "law.normal_stiffness");
  EXPECT_NE(pressure.reason().find("unknown stiffness unit 'MPa'"), std::string::npos)
      << pressure.what();
  // As a modulus is: a bare Young's modulus is refused the same way.
  const ConfigError modulus = error_of(replace(kGood, "  name: li-fjaer\n  s_t: 4 MPa\n",
                                               "  name: hertz-mindlin\n  youngs_modulus: 70e9\n"));
  EXPECT_EQ(modulus.key(), "law.youngs_modulus");
  EXPECT_NE(modulus.reason().find("'70e9' needs a unit, e.g. '70e9 MPa'"), std::string::npos)
      << modulus.what();
}

TEST(CaseFile, ProbesSectionIsReadAndBadEntriesAreRejected) {
  const CaseSpec c = parse(std::string(kGood) +
                           "probes: {every: 3, axes: xz, p_frequency: 500 kHz, "
                           "reference_picker: cross-correlation, traces: false}\n");
  EXPECT_EQ(c.probe_every, 3);
  EXPECT_EQ(c.probe.probe.axes, (std::vector<int>{0, 2}));
  EXPECT_DOUBLE_EQ(c.probe.probe.p_frequency, 500e3);
  EXPECT_EQ(c.reference_picker, grainwave::signal::Method::cross_correlation);
  EXPECT_FALSE(c.write_probe_traces);
  EXPECT_EQ(parse(kGood).probe_every, 0);  // no section: no probes
  EXPECT_EQ(c.probe_from_segment, 0);      // every segment unless asked
  // The triaxial path has two segments (hydrostatic, triaxial): 1 probes the loading only.
  EXPECT_EQ(parse(std::string(kGood) + "probes: {from_segment: 1}\n").probe_from_segment, 1);
  EXPECT_EQ(error_of(std::string(kGood) + "probes: {from_segment: 2}\n").key(),
            "probes.from_segment");
  EXPECT_EQ(error_of(std::string(kGood) + "probes: {axes: zz}\n").key(), "probes.axes");
  EXPECT_EQ(error_of(std::string(kGood) + "probes: {axes: w}\n").key(), "probes.axes");
  EXPECT_EQ(error_of(std::string(kGood) + "probes: {p_frequency: 600 kPa}\n").key(),
            "probes.p_frequency");
  const ConfigError picker = error_of(std::string(kGood) + "probes: {reference_picker: guess}\n");
  EXPECT_EQ(picker.key(), "probes.reference_picker");
  EXPECT_NE(std::string(picker.what()).find("sta-lta"), std::string::npos);  // the allowed ones
  EXPECT_EQ(error_of(std::string(kGood) + "probes: {colour: red}\n").key(), "probes.colour");
}

// probes.elastic_tangent: on unless switched off; anything but a flag is refused at its line.
TEST(CaseFile, ElasticTangentIsOnByDefaultAndAFlag) {
  EXPECT_TRUE(parse(std::string(kGood) + "probes: {every: 2}\n").elastic_tangent);
  EXPECT_FALSE(parse(std::string(kGood) + "probes: {elastic_tangent: false}\n").elastic_tangent);
  const std::string text = std::string(kGood) + "probes: {elastic_tangent: sometimes}\n";
  const ConfigError e = error_of(text);
  EXPECT_EQ(e.key(), "probes.elastic_tangent");
  EXPECT_EQ(e.file(), "case.yaml");
  EXPECT_EQ(e.line(), static_cast<int>(std::count(text.begin(), text.end(), '\n')));
}

// paraview.every_stages: every stage for grainwave run, none in a suite's case unless given;
// 0 switches it off; a negative count or another key is refused naming the key.
TEST(CaseFile, ParaviewIsEveryStageForARunAndOffInASuite) {
  const auto suite_case = [](const std::string& text) {
    return read_case(ConfigSection::load_string(text, "case.yaml"), CaseUse::suite);
  };
  EXPECT_EQ(parse(kGood).paraview_every, 1);
  EXPECT_EQ(suite_case(kGood).paraview_every, 0);
  EXPECT_EQ(parse(std::string(kGood) + "paraview: {every_stages: 0}\n").paraview_every, 0);
  EXPECT_EQ(suite_case(std::string(kGood) + "paraview: {every_stages: 5}\n").paraview_every, 5);
  EXPECT_EQ(error_of(std::string(kGood) + "paraview: {every_stages: -1}\n").key(),
            "paraview.every_stages");
  EXPECT_EQ(error_of(std::string(kGood) + "paraview: {every: 2}\n").key(), "paraview.every");
}

// numerics.strain_measure: the interior gauge by default, the plates on request; anything else
// is refused naming the allowed values, and the gauge margin must not be negative.
TEST(CaseFile, StrainMeasureIsInteriorOrPlates) {
  EXPECT_EQ(parse(kGood).strain_measure, CaseSpec::StrainMeasure::interior);
  EXPECT_DOUBLE_EQ(parse(kGood).gauge_margin_diameters, 2.0);
  const CaseSpec plates = parse(replace(kGood, "  scaled_timestep: 1 us\n",
                                        "  scaled_timestep: 1 us\n  strain_measure: plates\n"
                                        "  gauge_margin_diameters: 3\n"));
  EXPECT_EQ(plates.strain_measure, CaseSpec::StrainMeasure::plates);
  EXPECT_DOUBLE_EQ(plates.gauge_margin_diameters, 3.0);
  EXPECT_EQ(plates.strain_measure_line, 24);
  const ConfigError e = error_of(replace(kGood, "  scaled_timestep: 1 us\n",
                                         "  scaled_timestep: 1 us\n  strain_measure: lvdt\n"));
  EXPECT_EQ(e.key(), "numerics.strain_measure");
  EXPECT_EQ(e.line(), 24);
  const std::string what = e.what();
  EXPECT_NE(what.find("interior"), std::string::npos) << what;
  EXPECT_NE(what.find("plates"), std::string::npos) << what;
  EXPECT_EQ(error_of(replace(kGood, "  scaled_timestep: 1 us\n",
                             "  scaled_timestep: 1 us\n  gauge_margin_diameters: -1\n"))
                .key(),
            "numerics.gauge_margin_diameters");
}

TEST(CaseFile, HoldAxesAndTimeStepsAndQuietStopsAreReadAndValidated) {
  const std::string hold = R"(specimen: {count: 100}
path:
  type: general
  segments:
    - {name: settle, x: hold, y: hold, z: hold, until_time: 2 ms, until_steps: 5000,
       until_quiet: {kinetic_energy_ratio: 1e-6}}
)";
  const grainwave::lab::Segment s = parse(hold).segments.at(0);
  EXPECT_EQ(s.axes[0].mode, grainwave::lab::AxisMode::strain_rate);
  EXPECT_EQ(s.axes[2].strain_rate, 0.0);
  EXPECT_DOUBLE_EQ(s.until_time, 2e-3);
  EXPECT_EQ(s.until_steps, 5000);
  EXPECT_DOUBLE_EQ(s.quiet_energy_ratio, 1e-6);
  EXPECT_TRUE(std::isnan(s.quiet_force_ratio));

  const ConfigError sideways = error_of(replace(hold, "x: hold", "x: sideways"));
  EXPECT_EQ(sideways.key(), "path.segments.0.x");
  EXPECT_NE(std::string(sideways.what()).find("hold"), std::string::npos);
  const ConfigError both =
      error_of(replace(hold, "{kinetic_energy_ratio: 1e-6}",
                       "{kinetic_energy_ratio: 1e-6, unbalanced_force_ratio: 1e-3}"));
  EXPECT_NE(std::string(both.what()).find("exactly one of"), std::string::npos);
  const ConfigError no_stop = error_of(replace(
      hold,
      "until_time: 2 ms, until_steps: 5000,\n       until_quiet: {kinetic_energy_ratio: 1e-6}",
      ""));
  EXPECT_NE(std::string(no_stop.what()).find("needs a stop"), std::string::npos);
  const ConfigError bad_time = error_of(replace(hold, "until_time: 2 ms", "until_time: 2 m"));
  EXPECT_EQ(bad_time.key(), "path.segments.0.until_time");
}

// Values no laboratory test has are refused naming the key, before anything runs (issue 25).
TEST(CaseFile, ImplausibleValuesAreRefusedNamingTheKeyAndTheRange) {
  struct Bad {
    const char* from;
    const char* to;
    const char* key;
  };
  for (const Bad& b :
       {Bad{"radius_min: 0.4 mm", "radius_min: 1e300 m", "specimen.radius_min"},
        Bad{"stress: 2 MPa", "stress: 1e6 MPa", "path.stress"},
        Bad{"scaled_timestep: 1 us", "scaled_timestep: 1 s", "numerics.scaled_timestep"},
        Bad{"scaled_timestep: 1 us", "scaled_timestep: 1 us\n  servo_max_velocity: 1e-30 m/s",
            "numerics.servo_max_velocity"},
        Bad{"until_strain: 0.01", "until_strain: 5", "path.until_strain"},
        Bad{"numerics:\n", "probes: {p_frequency: 1000 MHz}\nnumerics:\n", "probes.p_frequency"},
        Bad{"s_t: 4 MPa", "s_t: 1e30 GPa", "law.s_t"}}) {
    const ConfigError e = error_of(replace(kGood, b.from, b.to));
    EXPECT_EQ(e.key(), b.key) << e.what();
    EXPECT_NE(std::string(e.what()).find("must be"), std::string::npos) << e.what();
  }
}

TEST(CaseFile, StepBudgetReachesEverySegment) {
  const CaseSpec c = parse(replace(kGood, "scaled_timestep: 1 us",
                                   "scaled_timestep: 1 us\n  max_steps_per_segment: 12345"));
  ASSERT_EQ(c.segments.size(), 2u);
  for (const auto& s : c.segments) EXPECT_EQ(s.max_steps, 12345);
}

TEST(CaseFile, CycleTheSegmentEndsBeforeIsRefused) {
  const ConfigError e = error_of(replace(kGood, "at_strain: 0.004", "at_strain: 0.02"));
  EXPECT_EQ(e.key(), "path.cycles");
  EXPECT_NE(std::string(e.what()).find("cycle 1 at_strain 0.02 is not before the segment's "
                                       "until_strain 0.01: it would never run"),
            std::string::npos)
      << e.what();
}
