// The frozen-plasticity control (verification/elastic_control.hpp): the control case, the ratios
// table matched by stage number, and the measurements made of it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <variant>

#include "common/nan.hpp"
#include "results/stage_columns.hpp"
#include "verification/config.hpp"
#include "verification/elastic_control.hpp"

namespace gv = grainwave::verification;
namespace col = grainwave::results::columns;

namespace {

using grainwave::kNaN;

// Stages with K (all-stress) rows in segment 0 and E, ν rows in segment 1.
grainwave::results::StageTable stages(double k_static, double e_static, double nu_static) {
  grainwave::results::StageTable t({col::kStage, "segment", col::kSigmaMean, col::kEpsZ,
                                    col::kKStatic, col::kKDynamic, col::kEStatic, col::kEDynamic,
                                    col::kNuStatic, col::kNuDynamic});
  t.add_row({0, 0, 1.0, 0.001, k_static, 4.0, kNaN, kNaN, kNaN, kNaN});
  t.add_row({1, 0, 2.0, 0.002, 2.0 * k_static, 8.0, kNaN, kNaN, kNaN, kNaN});
  t.add_row({2, 1, 3.0, 0.003, kNaN, kNaN, e_static, 10.0, nu_static, 0.25});
  t.add_row({3, 1, 4.0, 0.004, kNaN, kNaN, 0.5 * e_static, 10.0, 2.0 * nu_static, 0.25});
  return t;
}

const char* kCase = R"(name: c
specimen: {count: 600, porosity: 0.46, seed: 5}
law: {name: li-fjaer}
path: {type: hydrostatic, stress: 4 MPa, stress_rate: 1000 MPa/s}
control: elastic
)";

}  // namespace

TEST(ElasticControl, FreezesTheLawsPlasticityAndRenamesTheCase) {
  const gv::CaseSpec spec = gv::read_case(gv::ConfigSection::load_string(kCase, "c.yaml"));
  EXPECT_EQ(spec.control, gv::CaseSpec::Control::elastic);
  const gv::CaseSpec control = gv::elastic_control_spec(spec);
  EXPECT_EQ(control.name, "c-elastic-control");
  const auto& law =
      std::get<grainwave::dem::LawChoice<grainwave::dem::LiFjaerLaw>>(control.pair_law);
  EXPECT_TRUE(law.params.freeze_plasticity);
  const auto& original =
      std::get<grainwave::dem::LawChoice<grainwave::dem::LiFjaerLaw>>(spec.pair_law);
  EXPECT_FALSE(original.params.freeze_plasticity);
}

TEST(ElasticControl, ALawWithoutPlasticityIsRefusedAtItsKey) {
  std::string text = kCase;
  text.replace(text.find("{name: li-fjaer}"), 16, "{name: hertz-mindlin}");
  try {
    gv::read_case(gv::ConfigSection::load_string(text, "c.yaml"));
    ADD_FAILURE() << "no error";
  } catch (const gv::ConfigError& e) {
    EXPECT_EQ(e.key(), "control");
    EXPECT_EQ(e.line(), 5);
    EXPECT_NE(std::string(e.what()).find("allowed for this law: none"), std::string::npos);
  }
}

TEST(ElasticControl, RatiosAreMatchedByStageAndNormalised) {
  // Case: K_s 2 (of K_d 4, 8), E_s 5 and 2.5 (of 10), ν_s 0.2, 0.4 (of 0.25).
  // Control: K_s 3, E_s 8 and 4, ν_s 0.2 and 0.4 — and it lacks stage 3.
  grainwave::results::StageTable control = stages(3.0, 8.0, 0.2);
  grainwave::results::StageTable control_short(control.columns());
  for (int i = 0; i < 3; ++i) {
    std::vector<double> row;
    for (const auto& c : control.columns()) row.push_back(control.column(c)[i]);
    control_short.add_row(row);
  }
  const grainwave::results::StageTable r = gv::control_ratios(stages(2.0, 5.0, 0.2), control_short);
  ASSERT_EQ(r.rows(), 4u);
  EXPECT_DOUBLE_EQ(r.column("k_ratio")[0], 0.5);
  EXPECT_DOUBLE_EQ(r.column("k_ratio_control")[0], 0.75);
  EXPECT_DOUBLE_EQ(r.column("k_ratio_normalised")[1], (4.0 / 8.0) / (6.0 / 8.0));
  EXPECT_DOUBLE_EQ(r.column("e_ratio_normalised")[2], 0.5 / 0.8);
  EXPECT_DOUBLE_EQ(r.column("nu_ratio_normalised")[2], 1.0);
  EXPECT_TRUE(std::isnan(r.column("e_ratio_control")[3]));  // the control has no stage 3
  EXPECT_TRUE(std::isnan(r.column("e_ratio_normalised")[3]));
  EXPECT_TRUE(std::isnan(r.column("k_ratio")[2]));  // no K in the deviatoric stages

  const auto m = gv::control_ratio_measurements(r, stages(2.0, 5.0, 0.2));
  EXPECT_DOUBLE_EQ(m.at("k_ratio_mean"), 0.5);
  EXPECT_DOUBLE_EQ(m.at("k_ratio_normalised_mean"), 0.5 / 0.75);
  EXPECT_DOUBLE_EQ(m.at("e_ratio_start"), 0.5);  // the first stage of the last segment
  EXPECT_DOUBLE_EQ(m.at("e_ratio_normalised_start"), 0.5 / 0.8);
  EXPECT_TRUE(std::isnan(m.at("h_ratio_mean")));
  EXPECT_TRUE(std::isnan(m.at("k_ratio_start")));  // K has no stage in the last segment
}
