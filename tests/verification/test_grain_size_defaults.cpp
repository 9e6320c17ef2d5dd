// Defaults that carry a size (stiffnesses in N/m, time steps in s) follow the grains' size
// (case_file.hpp grain_size_ratio): a specimen of 2–3 um grains is the default one scaled down.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <string>
#include <tuple>
#include <vector>

#include "lab/genesis.hpp"
#include "verification/case_file.hpp"
#include "verification/config.hpp"

namespace lab = grainwave::lab;

using namespace grainwave::verification;
using namespace grainwave::results;
namespace dem = grainwave::dem;

namespace {

CaseSpec parse(const std::string& specimen, const std::string& extra = "") {
  return read_case(
      ConfigSection::load_string("name: s\nspecimen: {count: 300, porosity: 0.42, "
                                 "seed: 5" +
                                     specimen +
                                     "}\n"
                                     "path: {type: hydrostatic, stress: 2 MPa, "
                                     "stress_rate: 500 MPa/s}\n" +
                                     extra,
                                 "s.yaml"));
}

double platen_stiffness(const CaseSpec& c) {
  return std::get<dem::LawChoice<dem::LinearLaw>>(c.wall_law).params.normal_stiffness;
}

}  // namespace

TEST(GrainSizeDefaults, DefaultGrainsKeepTheirValuesExactly) {
  for (const std::string& radii : {std::string(), std::string(", radius_min: 0.40 mm, "
                                                              "radius_max: 0.60 mm")}) {
    const CaseSpec c = parse(radii);
    EXPECT_EQ(c.genesis.normal_stiffness, lab::GenesisParams{}.normal_stiffness) << radii;
    EXPECT_EQ(platen_stiffness(c), kStiffPlatenStiffness) << radii;
    EXPECT_EQ(c.scaled_timestep, 1e-6) << radii;
  }
}

TEST(GrainSizeDefaults, StiffnessesAndTimeStepGoAsTheGrainSize) {
  const CaseSpec c = parse(", radius_min: 2 um, radius_max: 3 um");
  const double ratio = 2.5e-6 / 0.5e-3;
  EXPECT_DOUBLE_EQ(grain_size_ratio(c.genesis), ratio);
  EXPECT_DOUBLE_EQ(c.genesis.normal_stiffness, ratio * lab::GenesisParams{}.normal_stiffness);
  EXPECT_DOUBLE_EQ(platen_stiffness(c), ratio * kStiffPlatenStiffness);
  EXPECT_DOUBLE_EQ(c.scaled_timestep, ratio * 1e-6);
}

TEST(GrainSizeDefaults, ValuesGivenInTheFileWin) {
  const CaseSpec c =
      parse(", radius_min: 2 um, radius_max: 3 um, genesis: {normal_stiffness: 3e6 N/m}",
            "wall_law: {name: linear, normal_stiffness: 2e8 N/m}\n"
            "numerics: {scaled_timestep: 2 us}\n");
  EXPECT_EQ(c.genesis.normal_stiffness, 3e6);
  EXPECT_EQ(platen_stiffness(c), 2e8);
  EXPECT_EQ(c.scaled_timestep, 2e-6);
}

// Issue 25: genesis of 2–3 um grains ran its floater reduction to the step limit (the packing's
// contacts 200× stiffer, relative to the grains' load, than those genesis was tuned for). Scaled,
// it makes packings like the default specimen's: the two are one problem in other units, and
// differ only by round-off grown through the packing's chaotic dynamics, i.e. like another seed.
// So over four seeds the means of porosity and coordination agree within three standard errors
// of their difference (each size's seed scatter over sqrt(4)).
TEST(GrainSizeDefaults, AMicronSpecimenPacksLikeTheDefaultOne) {
  struct Sample {
    std::vector<double> porosity, coordination;
  } mm, um;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    for (auto [sample, radii] : {std::pair{&mm, ""}, std::pair{&um,
                                                               ", radius_min: 2 um, "
                                                               "radius_max: 3 um"}}) {
      CaseSpec c = parse(radii);
      c.genesis.seed = seed;
      c.genesis.threads = 1;
      const lab::Specimen s = lab::generate_specimen(c.genesis);
      sample->porosity.push_back(s.stats.porosity);
      sample->coordination.push_back(s.stats.coordination);
    }
  }
  auto mean = [](const std::vector<double>& x) {
    return std::accumulate(x.begin(), x.end(), 0.0) / x.size();
  };
  auto variance_of_mean = [&](const std::vector<double>& x) {
    const double m = mean(x);
    double ss = 0.0;
    for (double v : x) ss += (v - m) * (v - m);
    return ss / (x.size() - 1) / x.size();
  };
  for (auto [name, a, b] : {std::tuple{"porosity", &mm.porosity, &um.porosity},
                            std::tuple{"coordination", &mm.coordination, &um.coordination}}) {
    const double standard_error = std::sqrt(variance_of_mean(*a) + variance_of_mean(*b));
    EXPECT_LE(std::abs(mean(*b) - mean(*a)), 3.0 * standard_error)
        << name << ": 0.4-0.6 mm " << mean(*a) << ", 2-3 um " << mean(*b);
  }
}
