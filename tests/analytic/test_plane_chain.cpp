// The plane chain reference (analytic/plane_chain.hpp): causal to the sample, the long-wave
// speed at low frequency, and refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analytic/plane_chain.hpp"
#include "signal/travel_times.hpp"

namespace ga = grainwave::analytic;

namespace {

// k_p = 1e7 N/m, m = 1e-6 kg: ω_c = 2 sqrt(k/m) ≈ 6.32e6 /s; Δt = 0.05 / ω_c.
ga::PlaneChainPulse chain(double frequency_ratio) {
  ga::PlaneChainPulse p;
  p.planes = 400;
  p.plane_stiffness = 1e7;
  p.particle_mass = 1e-6;
  const double omega_c = 2.0 * std::sqrt(p.plane_stiffness / p.particle_mass);
  p.timestep = 0.05 / omega_c;
  p.frequency = frequency_ratio * omega_c / (2.0 * std::numbers::pi);
  p.amplitude = 1e-3;
  p.transmitter = {99, 100, 101};
  p.receiver = {219, 220, 221};
  p.steps = 6000;
  return p;
}

}  // namespace

TEST(PlaneChain, NothingArrivesBeforeOnePlanePerStep) {
  // The leapfrog chain passes a disturbance one plane per step: the receiver's nearest plane
  // (118 planes beyond the front face) is still exactly at rest after 117 steps.
  const ga::PlaneChainTraces t = ga::plane_chain_pulse(chain(0.3));
  for (int k = 0; k < 117; ++k) EXPECT_EQ(t.receiver[k], 0.0) << k;
  EXPECT_NE(t.receiver[200], 0.0);
  EXPECT_EQ(t.source.size(), 6000u);
}

TEST(PlaneChain, LowFrequencyFirstPeakTravelsAtTheLongWaveSpeed) {
  // V_L = s sqrt(k/m) with s = 1 (distances in plane spacings): the first peak at f/f_c = 0.05
  // over the 119 planes from the front face to the receiver's centre, within 1 %.
  const ga::PlaneChainPulse p = chain(0.05);
  const ga::PlaneChainTraces t = ga::plane_chain_pulse(p);
  grainwave::signal::TravelTimeOptions o;
  o.methods = {grainwave::signal::Method::first_peak};
  o.frequency = p.frequency;
  const double v =
      grainwave::signal::travel_times(t.source, t.receiver, p.timestep, 119.0, o).at(0).velocity;
  EXPECT_NEAR(v / std::sqrt(p.plane_stiffness / p.particle_mass), 1.0, 0.01);
}

TEST(PlaneChain, RefusesPlanesOutsideTheChain) {
  ga::PlaneChainPulse p = chain(0.3);
  p.receiver = {400};
  EXPECT_THROW(ga::plane_chain_pulse(p), std::invalid_argument);
  p = chain(0.3);
  p.timestep = 0.0;
  EXPECT_THROW(ga::plane_chain_pulse(p), std::invalid_argument);
}
