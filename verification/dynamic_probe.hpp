#pragma once
// Dynamic probe of one stage, measured: the engine's raw traces (lab/probe.hpp) turned into
// travel times and velocities by every picker of the signal module, the spectral phase velocity,
// and the dynamic moduli of Li & Fjær (2012) (eqs 15, 19, 20, 23, and 24 where K_static is known;
// verification/moduli.hpp) with ρ = the specimen density (true masses over the box volume).
//
// Every pick is judged by the rules of signal/admissibility.hpp (PulseMeasurement::verdicts);
// AxisModuli use admissible picks only: an inadmissible velocity is NaN there, Vs of an axis is
// the mean of its admissible S polarizations, and a modulus needing a missing velocity is NaN.
// Vs of an axis is the mean of its two S polarizations (both are kept); the moduli assume
// isotropy, which a stressed specimen is not (docs/theory.md §1.6), so they are per axis.
// SI units inside; stages.csv values in the units of their column names. Compression positive.
#include <array>
#include <filesystem>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "lab/probe.hpp"
#include "results/trace_header.hpp"
#include "signal/admissibility.hpp"
#include "signal/spectra.hpp"
#include "signal/trace_csv.hpp"
#include "signal/travel_times.hpp"

namespace grainwave::verification {

// One pulse, picked.
struct PulseMeasurement {
  lab::PulseDirection direction;
  double frequency = 0.0;                 // Hz
  double distance = 0.0;                  // m
  std::vector<signal::TravelTime> picks;  // one per method of the options
  std::vector<signal::Verdict> verdicts;  // one per pick, same order
  signal::PulseContext context;           // what the verdicts were judged against
  signal::PhaseVelocityCurve phase;       // cross-spectrum phase velocity (in band only)
  // Peak receiver velocity / first-peak velocity: the wave's strain amplitude.
  double wave_strain = 0.0;
  double slip_work = 0.0;  // J, during the pulse
  int contacts_lost = 0;   // contacts before − after the pulse
  // The first pick (verdict) of `method`; nullptr if that method was not run.
  const signal::TravelTime* pick(signal::Method method) const;
  const signal::Verdict* verdict(signal::Method method) const;
  // "P_zz" for the P pulse along z, "S_zx" for the S pulse along z polarized along x.
  std::string name() const;
};

// Dynamic moduli of one axis from one picker (Pa, m/s; NaN where no admissible pick).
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
  lab::ProbeResult probe;
  std::vector<PulseMeasurement> pulses;  // order of probe.traces
  std::vector<AxisModuli> moduli;        // per axis, per method
  double density = 0.0;                  // kg/m³
  const AxisModuli* find(int axis, signal::Method method) const;
};

struct DynamicProbeOptions {
  lab::ProbeOptions probe;
  signal::TravelTimeOptions travel_times;
  signal::PhaseVelocityOptions phase_velocity;
  signal::AdmissibilityOptions admissibility;
  // P-wave speed of the grain material (m/s; signal::p_wave_speed of the contact law's grain
  // moduli and the particle density), the bound of every velocity; NaN: no bound.
  double grain_speed = std::numeric_limits<double>::quiet_NaN();
};

// Probes the simulation (non-destructively) and analyses the traces.
DynamicMeasurement measure_dynamic(dem::Simulation& sim, const DynamicProbeOptions& options = {});
// Analysis of already recorded traces.
DynamicMeasurement analyse_probe(lab::ProbeResult probe, const DynamicProbeOptions& options = {});

// stages.csv cells of a measurement (results/stage_columns.hpp): Vp, Vs and the moduli of
// `axis` from the `reference` picker, Vp/Vs per picker, and P (eq 24) if k_static (Pa) is given.
std::vector<std::pair<std::string, double>> dynamic_stage_values(
    const DynamicMeasurement& m, int axis = 2,
    signal::Method reference = signal::Method::first_peak,
    std::optional<double> k_static = std::nullopt);

// Writes DIR/traces/<stage>_<P|S>_<axis><polarization>.csv (time_s, source_m_s, receiver_m_s,
// transmitter_m_s, receiver_cross_a_m_s, receiver_cross_b_m_s, receiver_background_m_s),
// atomically, each led by a header of "# key: value unit" lines (trace_header_keys() below:
// stage, pulse, distances, stresses, frequency, dt, amplitude, grain speed, and for an S pulse
// the admissible P velocity of each picker on its axis) from which `grainwave pick` judges the
// trace as the stage did; returns the files written. `stresses`: σx, σy, σz (Pa); a number that
// is not finite (not known) is left out of the header.
inline constexpr std::array<double, 3> kUnknownStresses{std::numeric_limits<double>::quiet_NaN(),
                                                        std::numeric_limits<double>::quiet_NaN(),
                                                        std::numeric_limits<double>::quiet_NaN()};
std::vector<std::filesystem::path> write_traces(
    const DynamicMeasurement& m, const std::filesystem::path& dir, const std::string& stage,
    const std::array<double, 3>& stresses = kUnknownStresses);

// A trace file judged from its own header as its stage judged it (what `grainwave pick` prints):
// the header's distance (unless `distance` > 0 replaces it, and then its front distance too),
// frequency, amplitude, grain speed, pulse name and, for an S pulse, its axis' P velocities.
// A plain trace without a header gets the rules that need only the traces. Throws
// signal::TraceFileError naming the line of a bad header value.
struct TraceJudgement {
  std::vector<signal::TravelTime> picks;
  signal::PulseContext context;
  std::vector<signal::Verdict> verdicts;
  std::string stage, pulse;  // from the header; empty for a plain trace
};
TraceJudgement judge_trace(const signal::TraceTable& table, std::span<const double> source,
                           std::span<const double> receiver, double dt, double distance,
                           signal::TravelTimeOptions options = {},
                           const signal::AdmissibilityOptions& admissibility = {});

}  // namespace grainwave::verification
