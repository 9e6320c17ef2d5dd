"""Quantities through the project's unit parser; SI columns named after their unit."""

import subprocess

import numpy as np
import pytest

import grainwave as gw


def test_texts_with_units_are_parsed_to_si():
    assert gw.parse_quantity("5 MPa", "pressure") == 5e6
    assert gw.parse_quantity("0.5 mm", "length") == pytest.approx(5e-4)
    assert gw.parse_quantity("600 kHz", "frequency") == 6e5
    assert gw.parse_quantity("2.65 g/cm3", "density") == pytest.approx(2650.0)
    with pytest.raises(gw.UnitError, match="'7' needs a unit, e.g. '7 MPa'"):
        gw.parse_quantity("7", "pressure")  # a bare text is refused: floats are the SI route
    assert gw.parse_quantity("150 1/mm", "inverse_length") == pytest.approx(1.5e5)
    assert gw.parse_quantity("1.5 %", "dimensionless") == pytest.approx(0.015)
    assert gw.format_quantity(4e-4, "length") == "400 um"


def test_a_wrong_unit_is_a_value_error_listing_the_allowed_units():
    with pytest.raises(ValueError, match="MPa") as error:
        gw.parse_quantity("5 mm", "pressure")
    assert isinstance(error.value, gw.UnitError)
    with pytest.raises(ValueError, match="unknown dimension 'force'"):
        gw.parse_quantity("5 N", "force")


def test_column_names_in_si_carry_the_si_unit_and_the_factor():
    assert gw.si_name_and_factor("sigma_z_MPa") == ("sigma_z_Pa", 1e6)
    assert gw.si_name_and_factor("E_static_GPa") == ("E_static_Pa", 1e9)
    assert gw.si_name_and_factor("P_per_GPa") == ("P_per_Pa", pytest.approx(1e-9))
    assert gw.si_name_and_factor("inv_P_GPa@first-peak") == ("inv_P_Pa@first-peak", 1e9)
    for kept in ("eps_z", "Vp_m_s", "Vp_m_s@first-peak", "time_s", "stage", "eps_c_pz"):
        assert gw.si_name_and_factor(kept) == (kept, 1.0)


def test_tables_without_pandas_are_dicts_of_arrays():
    table = gw.tabulate({"a_MPa": np.array([1.0, 2.0])}, frame=False)
    assert isinstance(table, gw.Table)
    assert table.columns == ["a_MPa"] and table.rows == 2


def test_the_module_names_the_version_and_commit_the_command_line_prints(grainwave_binary):
    version = subprocess.run([str(grainwave_binary), "--version"], check=True,
                             capture_output=True, text=True).stdout.splitlines()[0]
    assert version == f"grainwave {gw.__version__} (commit {gw.git_commit()})"
