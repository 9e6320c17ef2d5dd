#pragma once
// The exact reference of a plane P wave along [100] through an FCC lattice: the chain of (100)
// planes (one particle per plane and cross-section site, mass m, and between neighbouring planes
// a spring k_p = 2(k_n + k_t): each particle's four neighbours in the next plane at 45°), driven
// and read as the transducers do (lab/probe.hpp) — the transmitter planes moved together with the
// single-cycle sine velocity for one period and then released, the receiver planes' mean velocity
// recorded — and integrated with the engine's leapfrog at its Δt. A lattice block whose lateral
// walls hold the cross-section is this chain exactly for such a wave, so a picker's velocity on
// the block must equal the same picker's on the chain's traces, at any f/f_c: the chain carries
// the lattice's dispersion and the pulse's whole spectrum, which no single-frequency formula does.
#include <vector>

namespace grainwave::analytic {

struct PlaneChainPulse {
  int planes = 0;                // planes 0 .. planes−1, ends tied to fixed walls by k_p
  double plane_stiffness = 0.0;  // k_p per particle (N/m)
  double particle_mass = 0.0;    // kg
  double timestep = 0.0;         // s
  std::vector<int> transmitter;  // driven planes
  std::vector<int> receiver;     // recorded planes
  double frequency = 0.0;        // Hz: the pulse lasts one period
  double amplitude = 0.0;        // m/s
  int steps = 0;                 // samples recorded
};

struct PlaneChainTraces {
  std::vector<double> source;    // the prescribed velocity at (k + ½) Δt, 0 after one period
  std::vector<double> receiver;  // the receiver planes' mean velocity v_{k+½}
};

// Throws std::invalid_argument for a chain without planes, a plane index outside it, or a
// non-positive stiffness, mass, time step, frequency or step count.
PlaneChainTraces plane_chain_pulse(const PlaneChainPulse& pulse);

}  // namespace grainwave::analytic
