"""The reference models: effective-medium theory of dry sphere packs
(analytic/effective_medium.hpp, ``grainwave emt``) and Fjær's elastic / non-elastic model
(analytic/fjaer_model.hpp, ``grainwave fjaer``).

Every dimensional argument takes a plain SI number or a text with units ("10 MPa",
"2650 kg/m3"); every result is SI, the unit in the column name.
"""

from . import _core
from ._tables import Table, tabulate


def emt_models():
    """hertz-mindlin, walton-rough, walton-smooth, digby, power2, power2-bonded."""
    return _core.emt_model_names()


def emt(model, pressure, *, porosity, coordination, grain_shear, grain_poisson=None,
        grain_bulk=None, grain_density="2650 kg/m3", coordination_gain=None,
        coordination_exponent=None, coordination_reference="1 MPa", frame=None, **parameters):
    """Effective moduli and velocities of a dry pack at each pressure (a scalar or a sequence).

    Give exactly one of grain_poisson and grain_bulk. C(P) = coordination + coordination_gain
    (P / coordination_reference)^coordination_exponent when the gain is given. The model's own
    parameters go as keywords: hertz-mindlin shear_factor (1 rough, 0 smooth); digby
    bond_radius_ratio (required); power2 a_k (1/m), radius, b_ub; power2-bonded a_k, radius,
    bond_modulus, b_b. A keyword the model does not take is a ValueError.

    Columns: pressure_Pa, coordination, K_Pa, G_Pa, E_Pa, nu, density_kg_m3, Vp_m_s, Vs_m_s,
    and the analytic stress exponents d ln X / d ln P: exponent_K, exponent_G, exponent_Vp,
    exponent_Vs.
    """
    return tabulate(_core.emt(model, pressure, porosity, coordination, grain_shear,
                              grain_poisson, grain_bulk, grain_density, coordination_gain,
                              coordination_exponent, coordination_reference, parameters), frame)


class FjaerRun:
    """The model along one path: samples (one row per output point: leg, event, sigma_z_Pa,
    sigma_x_Pa, sigma_m_Pa, eps_z, eps_x, eps_v, gamma, E/nu/K/G/H_dynamic, K/E/H_static_Pa,
    nu_static, P_per_Pa, inv_P_Pa, P_eq24_per_Pa (eq 24 from the moduli, hydrostatic legs),
    q, chi_a, chi_b; NaN where a static modulus is not defined
    for the leg), peaks (maxima of sigma_z - sigma_x on loading legs) and, for one triaxial
    loading that peaks, summary = {E50_Pa, nu50}."""

    def __init__(self, result, frame):
        self.samples = tabulate(result["samples"], frame)
        self.peaks = tabulate(result["peaks"], frame)
        self.summary = result["summary"]

    def __repr__(self):
        def rows(table):
            return table.rows if isinstance(table, Table) else len(table)
        return (f"FjaerRun({rows(self.samples)} samples, {rows(self.peaks)} peaks, "
                f"summary={self.summary})")


def _dynamic_table(table):
    """Stress, E and nu arrays from a table with sigma_m_Pa or pressure_Pa, E_dynamic_Pa or E_Pa,
    nu_dynamic or nu columns (e.g. what emt() returns)."""
    def column(*names):
        for name in names:
            if name in table:
                return table[name]
        raise ValueError(f"dynamic table: no column {' or '.join(names)}")
    return (column("sigma_m_Pa", "pressure_Pa"), column("E_dynamic_Pa", "E_Pa"),
            column("nu_dynamic", "nu"))


def fjaer(path, initial_stress, to, *, points=50, stop_at_peak=False, inv_P0="1 GPa", P1=2300.0,
          D=350e3, beta_d=1.5, nu_a=0.0, kappa_u=1.0, sigma_ref="mean", term_a=True,
          term_b=True, E0="3 GPa", E1="2.2 GPa", E_exponent=0.5, nu_d=0.18, sigma0="1 MPa",
          dynamic=None, solver="cvode", frame=None):
    """Fjær's model along a 'hydrostatic' (stress-controlled), 'triaxial' or 'uniaxial-strain'
    (axial-strain-controlled) path from the hydrostatic initial_stress, through the leg
    targets `to` (stresses for hydrostatic; axial strains, fractions or "1%", otherwise; a
    reversal unloads or reloads). Defaults are ``grainwave fjaer``'s (docs/theory.md §4.5), but
    SI: D in sqrt(Pa) (350 sqrt(MPa) = 3.5e5 sqrt(Pa)).

    Dynamic moduli: E_d = E0 + E1 (sigma_m / sigma0)^E_exponent with nu_d, or `dynamic`, a table
    of them versus mean stress (columns sigma_m_Pa or pressure_Pa, E_dynamic_Pa or E_Pa,
    nu_dynamic or nu: what emt() returns will do). solver: 'cvode' or 'rk4' (the cross-check).
    """
    parameters = dict(inv_P0=inv_P0, P1=P1, D=D, beta_d=beta_d, nu_a=nu_a, kappa_u=kappa_u,
                      sigma_ref=sigma_ref, term_a=bool(term_a), term_b=bool(term_b))
    power_law = dict(E0=E0, E1=E1, E_exponent=E_exponent, nu_d=nu_d, sigma0=sigma0)
    stress = youngs = poisson = None
    if dynamic is not None:
        stress, youngs, poisson = _dynamic_table(dynamic)
    result = _core.fjaer(path, initial_stress, to, points, stop_at_peak, parameters, power_law,
                         stress, youngs, poisson, solver)
    return FjaerRun(result, frame)


__all__ = ["emt", "emt_models", "fjaer", "FjaerRun", "Table"]
