#pragma once
// Dynamic probe of one stage, measured: the engine's raw traces (dem/probe.hpp) turned into
// travel times and velocities by every picker of the signal module, the spectral phase velocity,
// and the dynamic moduli of Li & Fjær (2012) (eqs 15, 19, 20, 23, and 24 where K_static is known;
// verification/moduli.hpp) with ρ = the specimen density (true masses over the box volume).
//
// Vs of an axis is the mean of its two S polarizations (both are kept); the moduli assume
// isotropy, which a stressed specimen is not (physics.md §1.6), so they are per axis.
// SI units inside; stages.csv values in the units of their column names. Compression positive.
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dem/probe.hpp"
#include "signal/spectra.hpp"
#include "signal/travel_times.hpp"

namespace grainwave::verification {

// One pulse, picked.
struct PulseMeasurement {
  dem::PulseDirection direction;
  double frequency = 0.0;                 // Hz
  double distance = 0.0;                  // m
  std::vector<signal::TravelTime> picks;  // one per method of the options
  signal::PhaseVelocityCurve phase;       // cross-spectrum phase velocity (in band only)
  // Peak receiver velocity / first-peak velocity: the wave's strain amplitude.
  double wave_strain = 0.0;
  double slip_work = 0.0;  // J, during the pulse
  int contacts_lost = 0;   // contacts before − after the pulse
  // The first pick of `method`; nullptr if that method was not run.
  const signal::TravelTime* pick(signal::Method method) const;
};

// Dynamic moduli of one axis from one picker (Pa, m/s; NaN where a pick is missing).
struct AxisModuli {
  int axis = 2;
  signal::Method method = signal::Method::first_peak;
  double vp = 0.0, vs = 0.0;                                // vs: mean of the two polarizations
  double vs_polarization_a = 0.0, vs_polarization_b = 0.0;  // along (axis+1)%3, (axis+2)%3
  double bulk = 0.0;                                        // eq (15)
  double shear = 0.0;                                       // G = ρ V_s²
  double young = 0.0;                                       // eq (19)
  double poisson = 0.0;                                     // eq (20)
  double oedometric = 0.0;                                  // eq (23)
};

struct DynamicMeasurement {
  dem::ProbeResult probe;
  std::vector<PulseMeasurement> pulses;  // order of probe.traces
  std::vector<AxisModuli> moduli;        // per axis, per method
  double density = 0.0;                  // kg/m³
  const AxisModuli* find(int axis, signal::Method method) const;
};

struct DynamicProbeOptions {
  dem::ProbeOptions probe;
  signal::TravelTimeOptions travel_times;
  signal::PhaseVelocityOptions phase_velocity;
};

// Probes the simulation (non-destructively) and analyses the traces.
DynamicMeasurement measure_dynamic(dem::Simulation& sim, const DynamicProbeOptions& options = {});
// Analysis of already recorded traces.
DynamicMeasurement analyse_probe(dem::ProbeResult probe, const DynamicProbeOptions& options = {});

// stages.csv cells of a measurement (verification/stage_columns.hpp): Vp, Vs and the moduli of
// `axis` from the `reference` picker, Vp/Vs per picker, and P (eq 24) if k_static (Pa) is given.
std::vector<std::pair<std::string, double>> dynamic_stage_values(
    const DynamicMeasurement& m, int axis = 2,
    signal::Method reference = signal::Method::first_peak,
    std::optional<double> k_static = std::nullopt);

// Writes DIR/traces/<stage>_<P|S>_<axis><polarization>.csv (time_s, source_m_s, receiver_m_s,
// transmitter_m_s, receiver_cross_a_m_s, receiver_cross_b_m_s, receiver_background_m_s),
// atomically; returns the files written.
std::vector<std::filesystem::path> write_traces(const dem::ProbeResult& probe,
                                                const std::filesystem::path& dir,
                                                const std::string& stage);

}  // namespace grainwave::verification
