// Dynamic probe analysis (verification/dynamic_probe.hpp) on a small bonded random specimen:
// stages.csv values from the moduli of verification/moduli.hpp (eqs 15, 19, 20, 23, 24; the
// formulas themselves are tested against hand values in test_moduli.cpp), trace files.
// (Amplitude independence is checked on a genesis specimen: test_probe_amplitude.cpp.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "tests/dem/test_probe_specimen.hpp"
#include "verification/dynamic_probe.hpp"
#include "verification/moduli.hpp"
#include "verification/results.hpp"
#include "verification/stage_columns.hpp"

#if defined(GRAINWAVE_WITH_LI_FJAER)
namespace {

namespace gv = grainwave::verification;
namespace gs = grainwave::signal;
using grainwave::dem::Simulation;

// 6 × 6 × 14 bonded spheres under 1 MPa, probed along z (transducers at 1/4 and 3/4).
Simulation& specimen() {
  static Simulation sim = grainwave::dem::probe_testing::bonded_specimen(6, 6, 14, 504, 1e6, 1500);
  return sim;
}

gv::DynamicMeasurement measure(double strain_amplitude) {
  gv::DynamicProbeOptions o;
  o.probe.strain_amplitude = strain_amplitude;
  o.probe.settle_max_steps = 3000;
  o.probe.settle_force_ratio = 1e-5;
  return gv::measure_dynamic(specimen(), o);
}

const gv::DynamicMeasurement& reference() {
  static const gv::DynamicMeasurement m = measure(1e-5);
  return m;
}

TEST(DynamicProbe, StageValuesAreTheModuliOfThePickedVelocities) {
  const gv::DynamicMeasurement& m = reference();
  const double k_static = 1e9;
  const auto values = gv::dynamic_stage_values(m, 2, gs::Method::first_peak, k_static);
  std::map<std::string, double> v(values.begin(), values.end());
  const gv::AxisModuli* a = m.find(2, gs::Method::first_peak);
  ASSERT_NE(a, nullptr);
  namespace c = gv::columns;
  const double rho = m.density;
  EXPECT_EQ(v.at(c::kVp), a->vp);
  EXPECT_EQ(v.at(c::kVs), 0.5 * (a->vs_polarization_a + a->vs_polarization_b));
  EXPECT_DOUBLE_EQ(v.at(c::kKDynamic), gv::bulk_modulus_dynamic(rho, a->vp, a->vs) / 1e9);
  EXPECT_DOUBLE_EQ(v.at(c::kEDynamic), gv::young_modulus_dynamic(rho, a->vp, a->vs) / 1e9);
  EXPECT_DOUBLE_EQ(v.at(c::kNuDynamic), gv::poisson_ratio_dynamic(a->vp, a->vs));
  EXPECT_DOUBLE_EQ(v.at(c::kHDynamic), gv::oedometric_modulus_dynamic(rho, a->vp) / 1e9);
  EXPECT_DOUBLE_EQ(v.at(c::kNonElasticCompliance),
                   gv::nonelastic_compliance(k_static, a->bulk) * 1e9);
  // One Vp and one Vs column per picker.
  for (gs::Method method : gs::kAllMethods) {
    const std::string name(gs::method_name(method));
    EXPECT_EQ(v.count(c::velocity_by_picker(c::kVp, name)), 1u) << name;
    EXPECT_EQ(v.count(c::velocity_by_picker(c::kVs, name)), 1u) << name;
  }
  // Without K_static there is no P column.
  const auto no_p = gv::dynamic_stage_values(m, 2, gs::Method::first_peak);
  for (const auto& [name, value] : no_p) EXPECT_NE(name, c::kNonElasticCompliance);
}

TEST(DynamicProbe, TracesAreWrittenPerPulse) {
  const gv::DynamicMeasurement& m = reference();
  const auto dir = std::filesystem::temp_directory_path() / "grainwave_test_dynamic_probe";
  std::filesystem::remove_all(dir);
  const auto files = gv::write_traces(m.probe, dir, "stage003");
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[0].filename(), "stage003_P_zz.csv");
  EXPECT_EQ(files[1].filename(), "stage003_S_zx.csv");
  EXPECT_EQ(files[2].filename(), "stage003_S_zy.csv");
  const gv::StageTable t = gv::StageTable::read(files[0]);
  EXPECT_EQ(t.rows(), m.probe.traces[0].receiver.size());
  const auto receiver = t.column("receiver_m_s");
  EXPECT_EQ(receiver[10], m.probe.traces[0].receiver[10]);
  EXPECT_EQ(t.column("transmitter_m_s")[10], m.probe.traces[0].transmitter[10]);
  std::filesystem::remove_all(dir);
}

// The transmitter trace is the group's actual motion: the prescribed cycle while it lasts, then
// its free motion once released (not zero: its neighbours keep moving).
TEST(DynamicProbe, TransmitterTraceIsThePulseThenTheFreeMotion) {
  const gv::DynamicMeasurement& m = reference();
  for (const grainwave::dem::ProbeTrace& tr : m.probe.traces) {
    ASSERT_EQ(tr.transmitter.size(), tr.source.size());
    const double period = 1.0 / tr.frequency;
    double after = 0.0;
    for (std::size_t k = 0; k < tr.source.size(); ++k) {
      const double t = (double(k) + 0.5) * tr.dt;
      if (t < period)
        EXPECT_NEAR(tr.transmitter[k], tr.source[k], 1e-12 * tr.amplitude) << k;
      else
        after = std::max(after, std::abs(tr.transmitter[k]));
    }
    EXPECT_GT(after, 1e-3 * tr.amplitude);
  }
}

}  // namespace
#endif
