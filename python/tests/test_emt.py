"""Effective-medium theory against its closed forms (docs/theory.md §3)."""

import math

import numpy as np
import pytest

import grainwave as gw

# Quartz grains, a random close pack.
G_S, NU_S, RHO_S = 44e9, 0.08, 2650.0
PHI, C = 0.36, 9.0


def hertz_mindlin_closed_form(p, f=1.0):
    """Mavko, Mukerji & Dvorkin, The Rock Physics Handbook, eqs 5.4.1-5.4.2."""
    k = (C**2 * (1 - PHI) ** 2 * G_S**2 * p / (18 * math.pi**2 * (1 - NU_S) ** 2)) ** (1 / 3)
    g = ((2 + 3 * f - NU_S * (1 + 3 * f)) / (5 * (2 - NU_S))
         * (3 * C**2 * (1 - PHI) ** 2 * G_S**2 * p / (2 * math.pi**2 * (1 - NU_S) ** 2))
         ** (1 / 3))
    return k, g


def test_hertz_mindlin_is_the_closed_form_at_every_pressure():
    pressures = [1e6, 10e6, 30e6]
    table = gw.emt("hertz-mindlin", ["1 MPa", "10 MPa", 30e6], porosity=PHI, coordination=C,
                   grain_shear="44 GPa", grain_poisson=NU_S, grain_density="2650 kg/m3",
                   frame=False)
    np.testing.assert_allclose(table["pressure_Pa"], pressures)
    for i, p in enumerate(pressures):
        k, g = hertz_mindlin_closed_form(p)
        assert table["K_Pa"][i] == pytest.approx(k, rel=1e-12)
        assert table["G_Pa"][i] == pytest.approx(g, rel=1e-12)
        rho = (1 - PHI) * RHO_S
        assert table["density_kg_m3"][i] == pytest.approx(rho)
        assert table["Vp_m_s"][i] == pytest.approx(math.sqrt((k + 4 * g / 3) / rho), rel=1e-12)
        assert table["Vs_m_s"][i] == pytest.approx(math.sqrt(g / rho), rel=1e-12)
    np.testing.assert_allclose(table["exponent_K"], 1 / 3, rtol=1e-9)
    np.testing.assert_allclose(table["exponent_Vp"], 1 / 6, rtol=1e-9)


def test_smooth_hertz_mindlin_and_the_grain_bulk_modulus():
    k_s = 2 * G_S * (1 + NU_S) / (3 * (1 - 2 * NU_S))
    table = gw.emt("hertz-mindlin", 10e6, porosity=PHI, coordination=C, grain_shear=G_S,
                   grain_bulk=k_s, shear_factor=0.0, frame=False)
    k, g = hertz_mindlin_closed_form(10e6, f=0.0)
    assert table["K_Pa"][0] == pytest.approx(k, rel=1e-12)
    assert table["G_Pa"][0] == pytest.approx(g, rel=1e-12)


def test_the_power2_law_has_the_exponents_of_docs_theory_3_6():
    table = gw.emt("power2", ["2 MPa", "20 MPa"], porosity=0.39, coordination=6.5,
                   grain_shear="4 GPa", grain_poisson=0.2, radius="0.5 mm", frame=False)
    np.testing.assert_allclose(table["exponent_K"], 0.5, rtol=1e-9)
    np.testing.assert_allclose(table["exponent_Vs"], 0.25, rtol=1e-9)
    assert table["K_Pa"][1] / table["K_Pa"][0] == pytest.approx(10**0.5, rel=1e-9)


def test_mistakes_are_value_errors():
    common = dict(porosity=PHI, coordination=C, grain_shear=G_S)
    with pytest.raises(ValueError, match="exactly one of grain_poisson and grain_bulk"):
        gw.emt("walton-rough", 1e6, **common)
    with pytest.raises(ValueError, match="does not take"):
        gw.emt("walton-rough", 1e6, grain_poisson=NU_S, shear_factor=0.5, **common)
    with pytest.raises(ValueError, match="digby needs bond_radius_ratio"):
        gw.emt("digby", 1e6, grain_poisson=NU_S, **common)
    with pytest.raises(ValueError, match="unknown model 'hertz'"):
        gw.emt("hertz", 1e6, grain_poisson=NU_S, **common)
    with pytest.raises(ValueError, match="porosity"):
        gw.emt("walton-smooth", 1e6, grain_poisson=NU_S, porosity=1.5, coordination=C,
               grain_shear=G_S)
    with pytest.raises(gw.UnitError, match="grain_shear"):
        gw.emt("walton-smooth", 1e6, grain_poisson=NU_S, porosity=PHI, coordination=C,
               grain_shear="44 mm")
