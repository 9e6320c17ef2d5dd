#include "verification/dynamic_probe.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "verification/moduli.hpp"
#include "verification/results.hpp"
#include "verification/stage_columns.hpp"

namespace grainwave::verification {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const char* kAxisNames[] = {"x", "y", "z"};

double velocity_of(const PulseMeasurement* p, signal::Method method) {
  if (p == nullptr) return kNaN;
  const signal::TravelTime* t = p->pick(method);
  return t ? t->velocity : kNaN;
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
signal::PhaseVelocityCurve spectral_phase_velocity(const dem::ProbeTrace& tr,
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

const AxisModuli* DynamicMeasurement::find(int axis, signal::Method method) const {
  for (const auto& m : moduli)
    if (m.axis == axis && m.method == method) return &m;
  return nullptr;
}

DynamicMeasurement analyse_probe(dem::ProbeResult probe, const DynamicProbeOptions& options) {
  DynamicMeasurement out;
  out.density = probe.density;
  for (const dem::ProbeTrace& tr : probe.traces) {
    PulseMeasurement pm;
    pm.direction = tr.direction;
    pm.frequency = tr.frequency;
    pm.distance = tr.distance;
    pm.picks =
        signal::travel_times(tr.source, tr.receiver, tr.dt, tr.distance, options.travel_times);
    pm.phase = spectral_phase_velocity(tr, options.phase_velocity);
    const double v_first = velocity_of(&pm, signal::Method::first_peak);
    pm.wave_strain = std::isfinite(v_first) ? tr.peak_receiver_velocity / v_first : kNaN;
    pm.slip_work = tr.slip_work;
    pm.contacts_lost = tr.contacts_before - tr.contacts_after;
    out.pulses.push_back(std::move(pm));
  }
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
      m.vs = 0.5 * (m.vs_polarization_a + m.vs_polarization_b);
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
  return analyse_probe(dem::probe(sim, options.probe), options);
}

std::vector<std::pair<std::string, double>> dynamic_stage_values(const DynamicMeasurement& m,
                                                                 int axis, signal::Method reference,
                                                                 std::optional<double> k_static) {
  namespace c = columns;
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

std::vector<std::filesystem::path> write_traces(const dem::ProbeResult& probe,
                                                const std::filesystem::path& dir,
                                                const std::string& stage) {
  std::vector<std::filesystem::path> files;
  const std::filesystem::path folder = dir / "traces";
  std::filesystem::create_directories(folder);
  for (const dem::ProbeTrace& tr : probe.traces) {
    // receiver_background_m_s: the silent twin's drift already subtracted from receiver_m_s
    // (0 where the probe did not subtract one).
    // transmitter_m_s after receiver_m_s: `grainwave pick` takes the two columns after the time
    // as source and receiver.
    StageTable table({"time_s", "source_m_s", "receiver_m_s", "transmitter_m_s",
                      "receiver_cross_a_m_s", "receiver_cross_b_m_s", "receiver_background_m_s"});
    for (std::size_t k = 0; k < tr.receiver.size(); ++k)
      table.add_row({(k + 0.5) * tr.dt, tr.source[k], tr.receiver[k], tr.transmitter[k],
                     tr.receiver_cross_a[k], tr.receiver_cross_b[k],
                     tr.background_subtracted ? tr.receiver_background[k] : 0.0});
    const std::string name = stage + "_" + (tr.direction.is_p() ? "P" : "S") + "_" +
                             kAxisNames[tr.direction.axis] + kAxisNames[tr.direction.polarization] +
                             ".csv";
    table.write(folder / name);
    files.push_back(folder / name);
  }
  return files;
}

}  // namespace grainwave::verification
