#include "verification/dynamic_probe.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <fmt/core.h>

#include "common/atomic_file.hpp"
#include "common/nan.hpp"
#include "results/results_folder.hpp"
#include "results/stage_columns.hpp"
#include "verification/moduli.hpp"

namespace grainwave::verification {
namespace {

const char* kAxisNames[] = {"x", "y", "z"};

double raw_velocity_of(const PulseMeasurement* p, signal::Method method) {
  if (p == nullptr) return kNaN;
  const signal::TravelTime* t = p->pick(method);
  return t ? t->velocity : kNaN;
}

// The velocity of `method`'s pick if it is admissible, else NaN.
double velocity_of(const PulseMeasurement* p, signal::Method method) {
  if (p == nullptr) return kNaN;
  const signal::Verdict* v = p->verdict(method);
  return v && v->admissible() ? v->velocity : kNaN;
}

// The mean of the finite ones of a and b (NaN if neither).
double mean_of_finite(double a, double b) {
  if (std::isfinite(a) && std::isfinite(b)) return 0.5 * (a + b);
  return std::isfinite(a) ? a : b;
}

// The trace's context for the admissibility rules, with what the probe knows.
signal::PulseContext pulse_context(const lab::ProbeTrace& tr,
                                   const signal::TravelTimeOptions& travel_times,
                                   double grain_speed) {
  signal::PulseContext c = signal::trace_context(tr.source, tr.receiver, tr.dt, travel_times);
  c.shear = !tr.direction.is_p();
  c.distance = tr.distance;
  c.front_distance = tr.front_distance > 0.0 ? tr.front_distance : kNaN;
  c.grain_speed = grain_speed;
  c.amplitude = tr.amplitude;
  c.peak_receiver_velocity = tr.peak_receiver_velocity;
  return c;
}

// P pulses first: an S pulse's verdict compares it with its axis' P verdicts.
void judge_pulses(std::vector<PulseMeasurement>& pulses,
                  const signal::AdmissibilityOptions& options) {
  for (bool shear : {false, true})
    for (PulseMeasurement& pm : pulses) {
      if (pm.direction.is_p() == shear) continue;
      std::span<const signal::Verdict> p_verdicts;
      if (shear)
        for (const PulseMeasurement& p : pulses)
          if (p.direction.axis == pm.direction.axis && p.direction.is_p()) p_verdicts = p.verdicts;
      pm.verdicts = signal::judge_pulse(pm.picks, pm.context, options, p_verdicts);
    }
}

// The phase velocity between the transmitter and the receiver, two points of the medium: it
// needs the transmitter's actual motion, since once released the transmitter keeps moving (the
// lattice's dispersive tail rings at it, the back wall's echo passes through it) and that motion
// reaches the receiver too. Against the prescribed pulse alone the phase of the frequencies the
// pulse carries little of is biased (FCC lattice, 0.5 f_c pulse: 3.3 % low at 0.1 f_c). The
// transmitter's motion is ended where it could no longer reach the receiver within the record
// (record end less the arrival time), with a half-cosine taper over the half arrival time before
// (a sharp cut leaves a ±0.5 % ripple in V(f)), so that the receiver record holds the response to
// nearly all of it; the pulse's own duration sets the record-end trim of the band.
signal::PhaseVelocityCurve spectral_phase_velocity(const lab::ProbeTrace& tr,
                                                   signal::PhaseVelocityOptions options) {
  std::vector<double> near = tr.transmitter.empty() ? tr.source : tr.transmitter;
  if (!tr.transmitter.empty() && std::isfinite(tr.onset_time)) {
    const double end = static_cast<double>(tr.receiver.size()) * tr.dt - tr.onset_time;
    const double start = end - 0.5 * tr.onset_time;
    for (std::size_t k = 0; k < near.size(); ++k) {
      const double t = (static_cast<double>(k) + 0.5) * tr.dt;
      if (t >= end)
        near[k] = 0.0;
      else if (t > start)
        near[k] *= 0.5 * (1.0 + std::cos(std::numbers::pi * (t - start) / (end - start)));
    }
  }
  if (options.source_duration <= 0.0 && tr.frequency > 0.0)
    options.source_duration = 1.0 / tr.frequency;
  return signal::phase_velocity(near, tr.receiver, tr.dt, tr.distance, options);
}

}  // namespace

const signal::TravelTime* PulseMeasurement::pick(signal::Method method) const {
  for (const auto& t : picks)
    if (t.method == method) return &t;
  return nullptr;
}

const signal::Verdict* PulseMeasurement::verdict(signal::Method method) const {
  for (const auto& v : verdicts)
    if (v.method == method) return &v;
  return nullptr;
}

std::string PulseMeasurement::name() const {
  return std::string(direction.is_p() ? "P_" : "S_") + kAxisNames[direction.axis] +
         kAxisNames[direction.polarization];
}

const AxisModuli* DynamicMeasurement::find(int axis, signal::Method method) const {
  for (const auto& m : moduli)
    if (m.axis == axis && m.method == method) return &m;
  return nullptr;
}

DynamicMeasurement analyse_probe(lab::ProbeResult probe, const DynamicProbeOptions& options) {
  DynamicMeasurement out;
  out.density = probe.density;
  for (const lab::ProbeTrace& tr : probe.traces) {
    PulseMeasurement pm;
    pm.direction = tr.direction;
    pm.frequency = tr.frequency;
    pm.distance = tr.distance;
    signal::TravelTimeOptions travel_times = options.travel_times;
    travel_times.frequency = tr.frequency;
    pm.picks = signal::travel_times(tr.source, tr.receiver, tr.dt, tr.distance, travel_times);
    pm.context = pulse_context(tr, travel_times, options.grain_speed);
    pm.phase = spectral_phase_velocity(tr, options.phase_velocity);
    const double v_first = raw_velocity_of(&pm, signal::Method::first_peak);
    pm.wave_strain = std::isfinite(v_first) ? tr.peak_receiver_velocity / v_first : kNaN;
    pm.slip_work = tr.slip_work;
    pm.contacts_lost = tr.contacts_before - tr.contacts_after;
    out.pulses.push_back(std::move(pm));
  }
  judge_pulses(out.pulses, options.admissibility);
  // Moduli per axis and method: the P pulse and the two S pulses of each axis.
  for (const auto& transducers : probe.transducers) {
    const int a = transducers.axis;
    const PulseMeasurement *p = nullptr, *s_a = nullptr, *s_b = nullptr;
    for (const auto& pm : out.pulses) {
      if (pm.direction.axis != a) continue;
      if (pm.direction.is_p())
        p = &pm;
      else if (pm.direction.polarization == (a + 1) % 3)
        s_a = &pm;
      else
        s_b = &pm;
    }
    for (signal::Method method : options.travel_times.methods) {
      AxisModuli m;
      m.axis = a;
      m.method = method;
      m.vp = velocity_of(p, method);
      m.vs_polarization_a = velocity_of(s_a, method);
      m.vs_polarization_b = velocity_of(s_b, method);
      m.vs = mean_of_finite(m.vs_polarization_a, m.vs_polarization_b);
      const double rho = out.density;
      m.bulk = bulk_modulus_dynamic(rho, m.vp, m.vs);
      m.shear = shear_modulus_dynamic(rho, m.vs);
      m.young = young_modulus_dynamic(rho, m.vp, m.vs);
      m.poisson = poisson_ratio_dynamic(m.vp, m.vs);
      m.oedometric = oedometric_modulus_dynamic(rho, m.vp);
      out.moduli.push_back(m);
    }
  }
  out.probe = std::move(probe);
  return out;
}

DynamicMeasurement measure_dynamic(dem::Simulation& sim, const DynamicProbeOptions& options) {
  return analyse_probe(lab::probe(sim, options.probe), options);
}

std::vector<std::pair<std::string, double>> dynamic_stage_values(const DynamicMeasurement& m,
                                                                 int axis, signal::Method reference,
                                                                 std::optional<double> k_static) {
  namespace c = results::columns;
  std::vector<std::pair<std::string, double>> v;
  const AxisModuli* ref = m.find(axis, reference);
  if (ref == nullptr) return v;
  constexpr double GPa = 1e9;
  v.emplace_back(c::kVp, ref->vp);
  v.emplace_back(c::kVs, ref->vs);
  v.emplace_back(c::kKDynamic, ref->bulk / GPa);
  v.emplace_back(c::kGDynamic, ref->shear / GPa);
  v.emplace_back(c::kEDynamic, ref->young / GPa);
  v.emplace_back(c::kNuDynamic, ref->poisson);
  v.emplace_back(c::kHDynamic, ref->oedometric / GPa);
  if (k_static) {
    const double p = nonelastic_compliance(*k_static, ref->bulk);
    v.emplace_back(c::kNonElasticCompliance, p * GPa);
    v.emplace_back(c::kInverseP, 1.0 / (p * GPa));
  }
  for (const auto& mod : m.moduli) {
    if (mod.axis != axis) continue;
    const std::string name(signal::method_name(mod.method));
    v.emplace_back(c::velocity_by_picker(c::kVp, name), mod.vp);
    v.emplace_back(c::velocity_by_picker(c::kVs, name), mod.vs);
  }
  return v;
}

namespace {

// "# key: value unit" (unit empty for plain numbers); nothing for a value not known.
void header_line(std::string& out, const std::string& key, double value, const char* unit) {
  if (!std::isfinite(value)) return;
  out += fmt::format("# {}: {:.17g}{}{}\n", key, value, *unit ? " " : "", unit);
}

std::string trace_header_text(const PulseMeasurement& pm, const lab::ProbeTrace& tr,
                              const DynamicMeasurement& m, const std::string& stage,
                              const std::array<double, 3>& stresses) {
  namespace h = results::trace_header;
  std::string s = fmt::format("# grainwave probe trace\n# {}: {}\n# {}: {}\n", h::kStage, stage,
                              h::kPulse, pm.name());
  header_line(s, h::kDistance, tr.distance, "m");
  header_line(s, h::kFrontDistance, tr.front_distance, "m");
  for (int a = 0; a < 3; ++a) header_line(s, h::kSigma[a], stresses[a], "Pa");
  header_line(s, h::kFrequency, tr.frequency, "Hz");
  header_line(s, h::kDt, tr.dt, "s");
  header_line(s, h::kAmplitude, tr.amplitude, "m/s");
  header_line(s, h::kPeakReceiverVelocity, tr.peak_receiver_velocity, "m/s");
  header_line(s, h::kGrainSpeed, pm.context.grain_speed, "m/s");
  if (!tr.direction.is_p())
    for (const PulseMeasurement& p : m.pulses)
      if (p.direction.axis == tr.direction.axis && p.direction.is_p())
        for (const signal::Verdict& v : p.verdicts)
          if (v.admissible())
            header_line(s, h::p_velocity(std::string(signal::method_name(v.method))), v.velocity,
                        "m/s");
  // Where each picker put the arrival, on the file's time axis (sample k at (k + 1/2) Δt).
  for (std::size_t k = 0; k < pm.picks.size() && k < pm.verdicts.size(); ++k) {
    const std::string name(signal::method_name(pm.picks[k].method));
    header_line(s, h::arrival(name), 0.5 * tr.dt + pm.picks[k].receiver_time, "s");
    if (std::isfinite(pm.picks[k].receiver_time))
      header_line(s, h::admissible(name), pm.verdicts[k].admissible() ? 1.0 : 0.0, "");
  }
  return s;
}

}  // namespace

std::vector<std::filesystem::path> write_traces(const DynamicMeasurement& m,
                                                const std::filesystem::path& dir,
                                                const std::string& stage,
                                                const std::array<double, 3>& stresses) {
  std::vector<std::filesystem::path> files;
  const std::filesystem::path folder = dir / "traces";
  std::filesystem::create_directories(folder);
  for (std::size_t i = 0; i < m.probe.traces.size(); ++i) {
    const lab::ProbeTrace& tr = m.probe.traces[i];
    // receiver_background_m_s: the silent twin's drift already subtracted from receiver_m_s
    // (0 where the probe did not subtract one).
    // transmitter_m_s after receiver_m_s: `grainwave pick` takes the two columns after the time
    // as source and receiver.
    results::StageTable table({"time_s", "source_m_s", "receiver_m_s", "transmitter_m_s",
                               "receiver_cross_a_m_s", "receiver_cross_b_m_s",
                               "receiver_background_m_s"});
    for (std::size_t k = 0; k < tr.receiver.size(); ++k)
      table.add_row({(k + 0.5) * tr.dt, tr.source[k], tr.receiver[k], tr.transmitter[k],
                     tr.receiver_cross_a[k], tr.receiver_cross_b[k],
                     tr.background_subtracted ? tr.receiver_background[k] : 0.0});
    const std::string name = stage + "_" + (tr.direction.is_p() ? "P" : "S") + "_" +
                             kAxisNames[tr.direction.axis] + kAxisNames[tr.direction.polarization] +
                             ".csv";
    common::write_file_atomically(
        folder / name, trace_header_text(m.pulses.at(i), tr, m, stage, stresses) + table.to_csv());
    files.push_back(folder / name);
  }
  return files;
}

namespace {

// The header's pulse name: P_<axis><axis> or S_<axis><axis>.
std::string header_pulse(const signal::TraceTable& table) {
  const signal::HeaderEntry* e = table.header_entry(results::trace_header::kPulse);
  if (e == nullptr) return "";
  const std::string& v = e->value;
  auto axis = [](char c) { return c == 'x' || c == 'y' || c == 'z'; };
  if (v.size() != 4 || (v[0] != 'P' && v[0] != 'S') || v[1] != '_' || !axis(v[2]) || !axis(v[3]))
    throw signal::TraceFileError(table.path + ":" + std::to_string(e->line) + ": header '" +
                                 results::trace_header::kPulse + "': '" + v +
                                 "'; allowed: P_<axis><axis> or S_<axis><axis>, axes x, y, z "
                                 "(e.g. S_zx)");
  return v;
}

}  // namespace

TraceJudgement judge_trace(const signal::TraceTable& table, std::span<const double> source,
                           std::span<const double> receiver, double dt, double distance,
                           signal::TravelTimeOptions options,
                           const signal::AdmissibilityOptions& admissibility) {
  namespace h = results::trace_header;
  constexpr double kUnknown = signal::PulseContext::kUnknown;
  TraceJudgement out;
  out.pulse = header_pulse(table);
  if (const signal::HeaderEntry* e = table.header_entry(h::kStage)) out.stage = e->value;
  const bool own_distance = distance > 0.0;
  if (!own_distance) distance = table.header_number(h::kDistance, "m").value_or(0.0);
  options.frequency = table.header_number(h::kFrequency, "Hz").value_or(options.frequency);
  out.picks = signal::travel_times(source, receiver, dt, distance, options);
  signal::PulseContext& c = out.context;
  c = signal::trace_context(source, receiver, dt, options);
  c.shear = !out.pulse.empty() && out.pulse[0] == 'S';
  c.distance = distance > 0.0 ? distance : kUnknown;
  const double front = table.header_number(h::kFrontDistance, "m").value_or(0.0);
  c.front_distance = !own_distance && front > 0.0 ? front : kUnknown;
  c.grain_speed = table.header_number(h::kGrainSpeed, "m/s").value_or(kUnknown);
  c.amplitude = table.header_number(h::kAmplitude, "m/s").value_or(kUnknown);
  std::vector<signal::Verdict> compressional;
  for (signal::Method m : signal::kAllMethods)
    if (const auto v =
            table.header_number(h::p_velocity(std::string(signal::method_name(m))), "m/s"))
      compressional.push_back({m, *v, kUnknown, 1.0, 0});
  out.verdicts = signal::judge_pulse(out.picks, c, admissibility, compressional);
  return out;
}

}  // namespace grainwave::verification
