// Dynamic probe analysis (verification/dynamic_probe.hpp) on a small bonded random specimen:
// stages.csv values from the moduli of verification/moduli.hpp (eqs 15, 19, 20, 23, 24; the
// formulas themselves are tested against hand values in test_moduli.cpp), trace files.
// (Amplitude independence is checked on a genesis specimen: test_probe_amplitude.cpp.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "results/results_folder.hpp"
#include "results/stage_columns.hpp"
#include "signal/trace_csv.hpp"
#include "tests/lab/test_probe_specimen.hpp"
#include "verification/dynamic_probe.hpp"
#include "verification/moduli.hpp"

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

// Every pick's verdict, for the failure messages.
std::string verdicts(const gv::DynamicMeasurement& m) {
  std::string s;
  for (const gv::PulseMeasurement& pm : m.pulses)
    for (const gs::Verdict& v : pm.verdicts)
      s += pm.name() + " " + std::string(gs::method_name(v.method)) + " " +
           std::to_string(v.velocity) + " m/s q " + std::to_string(v.quality) + " " +
           gs::reason_text(v.reasons) + " (strain ratio " +
           std::to_string(pm.context.peak_receiver_velocity / pm.context.amplitude) + ")\n";
  return s;
}

TEST(DynamicProbe, StageValuesAreTheModuliOfThePickedVelocities) {
  const gv::DynamicMeasurement& m = reference();
  std::printf("%s", verdicts(m).c_str());
  const double k_static = 1e9;
  const auto values = gv::dynamic_stage_values(m, 2, gs::Method::first_peak, k_static);
  std::map<std::string, double> v(values.begin(), values.end());
  const gv::AxisModuli* a = m.find(2, gs::Method::first_peak);
  ASSERT_NE(a, nullptr);
  namespace c = grainwave::results::columns;
  const double rho = m.density;
  // Equal, or both NaN (no admissible pick).
  auto same = [](double x, double y) {
    return (std::isnan(x) && std::isnan(y)) || std::abs(x - y) <= 1e-12 * std::abs(y);
  };
  EXPECT_EQ(v.at(c::kVp), a->vp);
  EXPECT_TRUE(same(v.at(c::kVs), a->vs));
  EXPECT_TRUE(same(v.at(c::kKDynamic), gv::bulk_modulus_dynamic(rho, a->vp, a->vs) / 1e9));
  EXPECT_TRUE(same(v.at(c::kEDynamic), gv::young_modulus_dynamic(rho, a->vp, a->vs) / 1e9));
  EXPECT_TRUE(same(v.at(c::kNuDynamic), gv::poisson_ratio_dynamic(a->vp, a->vs)));
  EXPECT_TRUE(same(v.at(c::kHDynamic), gv::oedometric_modulus_dynamic(rho, a->vp) / 1e9));
  EXPECT_TRUE(
      same(v.at(c::kNonElasticCompliance), gv::nonelastic_compliance(k_static, a->bulk) * 1e9));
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

// The moduli use admissible picks only: a velocity is its verdict's if admissible, else NaN;
// Vs is the mean of the admissible polarizations.
TEST(DynamicProbe, ModuliUseAdmissiblePicksOnly) {
  const gv::DynamicMeasurement& m = reference();
  ASSERT_EQ(m.pulses.size(), 3u);
  int inadmissible = 0;
  for (gs::Method method : gs::kAllMethods) {
    const gv::AxisModuli* a = m.find(2, method);
    ASSERT_NE(a, nullptr);
    double v[3];
    for (int i = 0; i < 3; ++i) {
      const gs::Verdict* verdict = m.pulses[i].verdict(method);
      ASSERT_NE(verdict, nullptr);
      inadmissible += !verdict->admissible();
      v[i] = verdict->admissible() ? verdict->velocity : std::nan("");
    }
    const std::string name(gs::method_name(method));
    EXPECT_TRUE(std::isnan(a->vp) ? std::isnan(v[0]) : a->vp == v[0]) << name;
    EXPECT_TRUE(std::isnan(a->vs_polarization_a) ? std::isnan(v[1]) : a->vs_polarization_a == v[1])
        << name;
    EXPECT_TRUE(std::isnan(a->vs_polarization_b) ? std::isnan(v[2]) : a->vs_polarization_b == v[2])
        << name;
    const double mean = std::isnan(v[1]) ? v[2] : std::isnan(v[2]) ? v[1] : 0.5 * (v[1] + v[2]);
    EXPECT_TRUE(std::isnan(a->vs) ? std::isnan(mean) : a->vs == mean) << name;
    if (std::isnan(a->vp) || std::isnan(a->vs)) {
      EXPECT_TRUE(std::isnan(a->bulk)) << name;
    }
  }
  // This 504-sphere specimen's S picks scatter (300-900 m/s): some must have been rejected,
  // else the rules were not applied.
  EXPECT_GT(inadmissible, 0) << verdicts(m);
}

// A written trace read back by `grainwave pick`'s code judges every pick as the stage did.
TEST(DynamicProbe, TraceHeaderReproducesTheStageVerdicts) {
  const gv::DynamicMeasurement& m = reference();
  const auto dir = std::filesystem::temp_directory_path() / "grainwave_test_trace_header";
  std::filesystem::remove_all(dir);
  const auto files = gv::write_traces(m, dir, "stage003", {1e6, 1e6, 2e6});
  ASSERT_EQ(files.size(), m.pulses.size());
  for (std::size_t i = 0; i < files.size(); ++i) {
    const gs::TraceTable t = gs::read_trace_table(files[i].string());
    EXPECT_EQ(t.header_number("sigma_z", "Pa"), 2e6);
    const gs::TimeAxis axis = gs::uniform_time_axis(t, 0);
    const gv::TraceJudgement j =
        gv::judge_trace(t, t.columns[t.column("source_m_s", "source")],
                        t.columns[t.column("receiver_m_s", "receiver")], axis.dt, 0.0);
    EXPECT_EQ(j.pulse, m.pulses[i].name());
    EXPECT_EQ(j.stage, "stage003");
    ASSERT_EQ(j.verdicts.size(), m.pulses[i].verdicts.size());
    for (std::size_t k = 0; k < j.verdicts.size(); ++k) {
      const gs::Verdict &got = j.verdicts[k], &want = m.pulses[i].verdicts[k];
      const std::string what = m.pulses[i].name() + " " + std::string(gs::method_name(want.method));
      EXPECT_EQ(got.method, want.method) << what;
      if (std::isnan(want.velocity))
        EXPECT_TRUE(std::isnan(got.velocity)) << what;
      else
        EXPECT_NEAR(got.velocity, want.velocity, 1e-9 * want.velocity) << what;
      EXPECT_NEAR(got.quality, want.quality, 1e-9) << what;
      EXPECT_EQ(got.reasons, want.reasons) << what << ": " << gs::reason_text(got.reasons) << " vs "
                                           << gs::reason_text(want.reasons);
    }
    // The header's arrivals (what the report marks) are the picks on the file's own time axis.
    const std::vector<grainwave::results::TracePick> marks =
        grainwave::results::trace_picks(files[i]);
    std::size_t arrivals = 0;
    for (const gs::TravelTime& pick : j.picks) {
      if (!std::isfinite(pick.receiver_time)) continue;
      const std::string name(gs::method_name(pick.method));
      ASSERT_LT(arrivals, marks.size()) << name;
      EXPECT_EQ(marks[arrivals].picker, name);
      EXPECT_NEAR(marks[arrivals].arrival_s, axis.start + pick.receiver_time, 1e-12 * axis.dt)
          << name;
      const auto v = std::find_if(j.verdicts.begin(), j.verdicts.end(),
                                  [&](const gs::Verdict& d) { return d.method == pick.method; });
      EXPECT_EQ(marks[arrivals].admissible, v->admissible()) << name;
      ++arrivals;
    }
    EXPECT_EQ(arrivals, marks.size());
  }
  // A bad header value names its line.
  {
    std::ofstream out(dir / "bad.csv");
    out << "# distance: 20 mm\ntime_s,source,receiver\n0,0,0\n1,1,0\n2,0,1\n3,0,0\n";
  }
  const gs::TraceTable bad = gs::read_trace_table((dir / "bad.csv").string());
  try {
    (void)bad.header_number("distance", "m");
    ADD_FAILURE() << "no error";
  } catch (const gs::TraceFileError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:1: header 'distance': unit 'mm'"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(DynamicProbe, TracesAreWrittenPerPulse) {
  const gv::DynamicMeasurement& m = reference();
  const auto dir = std::filesystem::temp_directory_path() / "grainwave_test_dynamic_probe";
  std::filesystem::remove_all(dir);
  const auto files = gv::write_traces(m, dir, "stage003");
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[0].filename(), "stage003_P_zz.csv");
  EXPECT_EQ(files[1].filename(), "stage003_S_zx.csv");
  EXPECT_EQ(files[2].filename(), "stage003_S_zy.csv");
  const grainwave::results::StageTable t = grainwave::results::StageTable::read(files[0]);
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
  for (const grainwave::lab::ProbeTrace& tr : m.probe.traces) {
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
