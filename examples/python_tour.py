#!/usr/bin/python3
"""A tour of the grainwave Python module on a small specimen.

Notebook-style: each "# %%" starts a cell (VS Code, Spyder and Jupytext run them one by one);
the whole file runs as a script too:

    /usr/bin/python3 examples/python_tour.py [OUT]      # default OUT: runs/python-tour

It needs the module built (make build; README "Python"). Every input carries its units or is SI;
every output is SI, the unit in the column name. About 3 s (2.6 s of CPU, most of it the DEM
run; 13 s wall on 2 cores that three compilers shared).
"""

# %% Setup: the module, an output folder, and pandas if it is installed (tables are then
# DataFrames; without it, dicts of numpy arrays).
import sys
import time
from pathlib import Path

import numpy as np

import grainwave as gw

out = Path(sys.argv[1] if len(sys.argv) > 1 else "runs/python-tour")
started = time.monotonic()
print(f"grainwave module: {gw.__file__}; pandas: {gw.has_pandas()}")

# %% 1. Effective-medium theory (docs/theory.md §3): a quartz pack with Hertz–Mindlin contacts
# against the paper's power-2 contacts. Velocities grow as P^(1/6) and P^(1/4): the
# exponent_* columns are the analytic d ln X / d ln P.
pressures = np.geomspace(1e6, 30e6, 6)  # Pa
pack = dict(porosity=0.39, coordination=6.5, grain_density="2650 kg/m3")
hertz = gw.emt("hertz-mindlin", pressures, grain_shear="44 GPa", grain_poisson=0.08,
               frame=False, **pack)
power2 = gw.emt("power2", pressures, grain_shear="44 GPa", grain_poisson=0.08,
                radius="0.5 mm", frame=False, **pack)
for p, vp_h, vp_2 in zip(pressures, hertz["Vp_m_s"], power2["Vp_m_s"]):
    print(f"P = {p / 1e6:5.1f} MPa   Vp Hertz-Mindlin {vp_h:6.0f} m/s   power-2 {vp_2:6.0f} m/s")
print(f"exponents of Vp: {hertz['exponent_Vp'][0]:.3f} (Hertz), {power2['exponent_Vp'][0]:.3f}")

# %% 2. Fjær's elastic / non-elastic model (docs/theory.md §4): a triaxial test at 5 MPa to its
# peak, with the indicative Castlegate parameters. E_50, ν_50: tangents at half the peak.
fjaer = gw.fjaer("triaxial", "5 MPa", "2%", stop_at_peak=True, frame=False)
peak = fjaer.peaks["sigma_z_Pa"][0]
print(f"Fjær model: peak σ_z {peak / 1e6:.1f} MPa, E_50 {fjaer.summary['E50_Pa'] / 1e9:.2f} GPa, "
      f"ν_50 {fjaer.summary['nu50']:.3f}; at the start E_static/E_dynamic = "
      f"{fjaer.samples['E_static_Pa'][1] / fjaer.samples['E_dynamic_Pa'][1]:.2f}")

# %% 3. A DEM case, the same format as `grainwave run` (verification/cases/*.yaml) but a dict:
# 200 bonded elements (a specimen of the quick suite's numerics cases), confined at 5 MPa and
# loaded axially to 1 % strain, with P and S probes along z at every second stage of the axial
# loading. Every dimensional
# value carries its unit. The specimen is generated once and cached in OUT/specimens.
case = {
    "name": "tour-triaxial",
    "specimen": {"count": 200, "radius_min": "0.40 mm", "radius_max": "0.60 mm",
                 "porosity": 0.45, "aspect": 2, "density": "3310 kg/m3", "seed": 1,
                 "genesis": {"unbalanced_force_ratio": 0.02}},
    "law": {"name": "li-fjaer"},
    "wall_law": {"name": "linear", "normal_stiffness": "1e8 N/m"},
    "path": {"type": "triaxial", "stress": "5 MPa", "stress_rate": "1000 MPa/s",
             "strain_rate": "0.4 /s", "until_strain": 0.01},
    "stages": {"every_strain": 0.001},
    "numerics": {"strain_measure": "plates", "scaled_timestep": "1 us"},
    "strain_slice": {"nx": 0},
    "probes": {"every": 2, "from_segment": 1, "axes": "z", "elastic_tangent": False},
}
# One engine thread: 200 elements are too few to share between threads.
result = gw.run(case, out=out / "tour-triaxial", cache=out / "specimens", threads=1)
summary = result.summary
print(f"specimen: {summary['specimen']['count']} elements, porosity "
      f"{summary['specimen']['porosity']:.3f}, {summary['specimen']['bonds']} bonds")

# %% 4. Its stages in SI (stages.csv keeps MPa and GPa; read here, sigma_z_MPa is sigma_z_Pa),
# as a DataFrame with pandas. The static Young's modulus (local fits of the record) falls to zero
# and below past the peak while the dynamic one (from Vp and Vs at the probed stages; NaN
# elsewhere) stays near its start: the paper's §5.2 observation, noisy on 200 elements.
stages = result.stages
stages["q_Pa"] = stages["sigma_z_Pa"] - stages["sigma_x_Pa"]
columns = ["stage", "eps_z", "q_Pa", "E_static_Pa", "E_dynamic_Pa", "Vp_m_s", "Vs_m_s"]
if gw.has_pandas():
    print(stages[columns].to_string(index=False, float_format="{:.4g}".format))
else:
    for i in range(stages.rows):
        print("  ".join(f"{name} {stages[name][i]:.4g}" for name in columns))

# %% 5. The last P trace picked again from Python: every picker, judged as `grainwave pick`
# judges it from the trace file's header (distance, frequency, pulse).
traces = [t for t in result.traces() if "_P_" in t.name]
if traces:
    picks = gw.pick_file(traces[-1], frame=False)
    print(f"{traces[-1].name}:")
    for method, v, ok in zip(picks["method"], picks["velocity_m_s"], picks["admissible"]):
        print(f"  {method:<18} {v:7.0f} m/s  {'admissible' if ok else 'flagged'}")

print(f"tour done in {time.monotonic() - started:.1f} s; results in {out}")
