#include "analytic/plane_chain.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace grainwave::analytic {
namespace {

void require_valid(const PlaneChainPulse& p) {
  if (p.planes < 2) throw std::invalid_argument("plane chain: at least two planes");
  if (!(p.plane_stiffness > 0.0 && p.particle_mass > 0.0 && p.timestep > 0.0 && p.frequency > 0.0 &&
        p.steps > 0))
    throw std::invalid_argument(
        "plane chain: stiffness, mass, time step, frequency and steps must be > 0");
  for (const std::vector<int>* group : {&p.transmitter, &p.receiver}) {
    if (group->empty()) throw std::invalid_argument("plane chain: empty transducer");
    for (int j : *group)
      if (j < 0 || j >= p.planes)
        throw std::invalid_argument("plane chain: transducer plane " + std::to_string(j) +
                                    " outside 0.." + std::to_string(p.planes - 1));
  }
}

// Spring force on plane j from its neighbours (walls beyond the ends), displacements u.
double force(const std::vector<double>& u, int j, double k) {
  const double left = j > 0 ? u[j - 1] : 0.0;
  const double right = j + 1 < static_cast<int>(u.size()) ? u[j + 1] : 0.0;
  return k * (left + right - 2.0 * u[j]);
}

}  // namespace

PlaneChainTraces plane_chain_pulse(const PlaneChainPulse& p) {
  require_valid(p);
  std::vector<double> u(p.planes, 0.0), v(p.planes, 0.0);
  std::vector<char> driven(p.planes, 0);
  for (int j : p.transmitter) driven[j] = 1;
  const double period = 1.0 / p.frequency, omega = 2.0 * std::numbers::pi * p.frequency;
  PlaneChainTraces out;
  out.source.reserve(p.steps);
  out.receiver.reserve(p.steps);
  for (int k = 0; k < p.steps; ++k) {
    // Leapfrog as the engine: v_{k+½} = v_{k−½} + Δt F(u_k)/m, then u_{k+1} = u_k + Δt v_{k+½};
    // a driven plane's v_{k+½} is prescribed instead while the pulse lasts.
    const double t_mid = (k + 0.5) * p.timestep;
    const bool pulse_on = t_mid < period;
    const double v_source = pulse_on ? p.amplitude * std::sin(omega * t_mid) : 0.0;
    for (int j = 0; j < p.planes; ++j) {
      v[j] = pulse_on && driven[j]
                 ? v_source
                 : v[j] + p.timestep * force(u, j, p.plane_stiffness) / p.particle_mass;
    }
    for (int j = 0; j < p.planes; ++j) u[j] += p.timestep * v[j];
    double mean = 0.0;
    for (int j : p.receiver) mean += v[j];
    out.source.push_back(v_source);
    out.receiver.push_back(mean / static_cast<double>(p.receiver.size()));
  }
  return out;
}

}  // namespace grainwave::analytic
