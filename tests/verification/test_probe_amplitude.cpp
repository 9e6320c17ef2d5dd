// Amplitude independence of the dynamic probe (issue 7; Li & Fjær 2012 §3: the pulse must be
// small enough that no contact slips or yields, docs/theory.md §6.7): on a bonded random specimen
// made by genesis (tests/verification/data/genesis-1000-seed7.txt, 1000 spheres at 0.1 MPa) loaded
// hydrostatically to 5 MPa with the Li–Fjær law, halving the strain amplitude of the pulse
// changes the first-peak Vp and both S polarizations by less than 0.5 %.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "lab/genesis.hpp"
#include "lab/stress_path.hpp"
#include "verification/dynamic_probe.hpp"
#include "verification/sphere_file.hpp"

namespace {

namespace gv = grainwave::verification;
namespace gs = grainwave::signal;
namespace dem = grainwave::dem;
namespace lab = grainwave::lab;

// The specimen bonded at zero force and taken to 5 MPa the way `grainwave run` does (α = 0.7,
// density scaling to a 1 µs step, HM walls).
dem::Simulation& loaded_specimen() {
  static dem::Simulation sim = [] {
    const gv::SphereSet spheres =
        gv::read_sphere_file(std::string(GRAINWAVE_TEST_DATA_DIR) + "/genesis-1000-seed7.txt");
    lab::Specimen specimen;
    specimen.radius = spheres.r;
    for (std::size_t i = 0; i < spheres.r.size(); ++i)
      specimen.position.emplace_back(spheres.x[i], spheres.y[i], spheres.z[i]);
    specimen.density = 3310.0;
    const double r_min = *std::min_element(spheres.r.begin(), spheres.r.end());
    int bonds = 0;
    dem::Simulation s =
        lab::make_bonded_simulation(specimen, dem::LawChoice<dem::LiFjaerLaw>{},
                                    dem::LawChoice<dem::HertzMindlinLaw>{}, 1e-6 * r_min, &bonds);
    EXPECT_GT(bonds, 2000);
    s.set_threads(2);
    s.controls().local_damping = 0.7;
    s.controls().track_energy = false;
    s.controls().density_scaling = true;
    s.controls().scaled_timestep = 1e-6;
    lab::StageRule stages;
    stages.measure = lab::StageRule::Measure::stress;
    stages.every = 5e6;
    lab::StressPath path({lab::hydrostatic_segment(5e6, 1e9)}, stages);
    path.run(s);
    return s;
  }();
  return sim;
}

gv::DynamicMeasurement measure(double strain_amplitude) {
  gv::DynamicProbeOptions o;
  o.probe.strain_amplitude = strain_amplitude;
  return gv::measure_dynamic(loaded_specimen(), o);
}

}  // namespace

TEST(ProbeAmplitude, HalvingTheAmplitudeChangesVelocitiesByLessThanHalfAPercent) {
  const gv::DynamicMeasurement full = measure(1e-5);
  const gv::DynamicMeasurement half = measure(0.5e-5);
  EXPECT_NEAR(loaded_specimen().wall_stresses().mean(), 5e6, 0.05e6);
  const gv::AxisModuli* a = full.find(2, gs::Method::first_peak);
  const gv::AxisModuli* b = half.find(2, gs::Method::first_peak);
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  std::printf("Vp %.2f / %.2f m/s, Vs (%.2f, %.2f) / (%.2f, %.2f) m/s; settle ratio %.2g\n", a->vp,
              b->vp, a->vs_polarization_a, a->vs_polarization_b, b->vs_polarization_a,
              b->vs_polarization_b, full.probe.settle_force_ratio);
  ASSERT_TRUE(std::isfinite(a->vp) && std::isfinite(a->vs_polarization_a) &&
              std::isfinite(a->vs_polarization_b));
  // A bonded sandstone: Vp/Vs between sqrt(4/3) (K = 0) and 3.
  EXPECT_GT(a->vp / a->vs, std::sqrt(4.0 / 3.0));
  EXPECT_LT(a->vp / a->vs, 3.0);
  EXPECT_LT(std::abs(b->vp / a->vp - 1.0), 0.005);
  EXPECT_LT(std::abs(b->vs_polarization_a / a->vs_polarization_a - 1.0), 0.005);
  EXPECT_LT(std::abs(b->vs_polarization_b / a->vs_polarization_b - 1.0), 0.005);
  // The wave strain is far below the contact strains. A few contacts at nearly zero force open
  // or close during a record at either amplitude (the residual motion of the settled stage, not
  // the pulse: the counts do not scale with it); the slip work is reported.
  for (std::size_t k = 0; k < full.pulses.size(); ++k) {
    const auto& p = full.pulses[k];
    const int contacts = full.probe.traces[k].contacts_before;
    std::printf(
        "pulse %zu: contacts lost %d of %d (half amplitude: %d), slip work %.3g J (%.3g J), "
        "wave strain %.3g\n",
        k, p.contacts_lost, contacts, half.pulses[k].contacts_lost, p.slip_work,
        half.pulses[k].slip_work, p.wave_strain);
    EXPECT_LE(std::abs(p.contacts_lost), 0.005 * contacts);
    EXPECT_LE(std::abs(half.pulses[k].contacts_lost), 0.005 * contacts);
    EXPECT_LT(p.wave_strain, 1e-4);
  }
  EXPECT_TRUE(full.probe.plasticity_frozen);
}
