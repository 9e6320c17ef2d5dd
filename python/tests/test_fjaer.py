"""Fjær's model against closed-form limits and against `grainwave fjaer --json`."""

import json
import subprocess

import numpy as np
import pytest

import grainwave as gw


def test_a_hydrostatic_leg_satisfies_eq_24_and_the_linear_inverse_compliance():
    run = gw.fjaer("hydrostatic", "1 MPa", "20 MPa", points=20, frame=False)
    s = run.samples
    assert len(s["sigma_m_Pa"]) == 21  # the start and 20 points
    assert s["sigma_m_Pa"][-1] == pytest.approx(20e6)
    # 1/P = 1/P0 + P1 sigma_m (the defaults: 1 GPa, 2300).
    np.testing.assert_allclose(s["inv_P_Pa"], 1e9 + 2300 * s["sigma_m_Pa"], rtol=1e-12)
    # Eq (24): 1/K_static - 1/K_dynamic = 3 P, exact with nu_a = 0 on a virgin leg.
    loaded = slice(1, None)
    lhs = 1 / s["K_static_Pa"][loaded] - 1 / s["K_dynamic_Pa"][loaded]
    np.testing.assert_allclose(lhs, 3 * s["P_per_Pa"][loaded], rtol=1e-6)
    np.testing.assert_allclose(s["P_eq24_per_Pa"][loaded], s["P_per_Pa"][loaded], rtol=1e-6)
    assert np.isnan(s["E_static_Pa"]).all()  # not a hydrostatic leg's modulus


def test_without_the_non_elastic_terms_the_static_moduli_are_the_dynamic_ones():
    run = gw.fjaer("triaxial", "5 MPa", "0.5%", term_a=False, term_b=False, E1=0.0,
                   frame=False)
    s = run.samples
    np.testing.assert_allclose(s["E_static_Pa"][1:], 3e9, rtol=1e-8)
    np.testing.assert_allclose(s["nu_static"][1:], 0.18, rtol=1e-8)
    # Linear elastic: sigma_z - sigma_x = E eps_z.
    np.testing.assert_allclose(s["sigma_z_Pa"] - 5e6, 3e9 * s["eps_z"], rtol=1e-8, atol=1e-3)
    assert len(run.peaks["leg"]) == 0 and run.summary is None
    assert repr(run).startswith(f"FjaerRun({len(s['eps_z'])} samples, 0 peaks")


def test_a_triaxial_loading_is_what_the_command_line_prints(grainwave_binary):
    run = gw.fjaer("triaxial", "5 MPa", 0.02, points=40, stop_at_peak=True, frame=False)
    cli = json.loads(subprocess.run(
        [str(grainwave_binary), "fjaer", "--path", "triaxial", "--confining", "5 MPa",
         "--to", "2%", "--points", "40", "--stop-at-peak", "--json"],
        check=True, capture_output=True, text=True).stdout)
    assert len(run.samples["sigma_z_Pa"]) == len(cli["rows"])
    for column in ("sigma_z_Pa", "eps_x", "E_dynamic_Pa", "inv_P_Pa", "chi_b"):
        expected = [row[column] for row in cli["rows"]]
        np.testing.assert_allclose(run.samples[column], expected, rtol=1e-12, err_msg=column)
    assert run.peaks["sigma_z_Pa"][0] == pytest.approx(cli["peaks"][0]["sigma_z_Pa"], rel=1e-12)
    assert run.summary["E50_Pa"] == pytest.approx(cli["summary"]["E50_Pa"], rel=1e-12)
    assert run.summary["nu50"] == pytest.approx(cli["summary"]["nu50"], rel=1e-12)


def test_dynamic_moduli_from_an_emt_table():
    table = gw.emt("power2", np.linspace(1e6, 30e6, 30), porosity=0.39, coordination=6.5,
                   grain_shear="4 GPa", grain_poisson=0.2)
    run = gw.fjaer("hydrostatic", "2 MPa", "10 MPa", points=5, dynamic=table, frame=False)
    e_at_10 = np.interp(10e6, table["pressure_Pa"], table["E_Pa"])
    assert run.samples["E_dynamic_Pa"][-1] == pytest.approx(e_at_10, rel=1e-3)


def test_mistakes_are_value_errors():
    with pytest.raises(ValueError, match="unknown path 'shear'"):
        gw.fjaer("shear", "5 MPa", "1%")
    with pytest.raises(ValueError, match="stop_at_peak"):
        gw.fjaer("hydrostatic", "5 MPa", "10 MPa", stop_at_peak=True)
    with pytest.raises(gw.UnitError, match="initial_stress"):
        gw.fjaer("triaxial", "5 mm", "1%")
    with pytest.raises(ValueError, match="dynamic table: no column"):
        gw.fjaer("hydrostatic", "5 MPa", "10 MPa", dynamic={"x": [1.0]})
