"""Tables of named columns: numpy arrays, or a pandas DataFrame when pandas is installed.

The CSV files keep stresses in MPa and moduli in GPa, the unit in the column name
(``sigma_z_MPa``, ``E_static_GPa``, ``P_per_GPa``). Read in SI, every such column is scaled to
the SI unit and renamed after it (``sigma_z_Pa``, ``E_static_Pa``, ``P_per_Pa``); the factors
come from the project's unit parser, so they are the ones case files use.
"""

from . import _core

try:
    import pandas as _pandas
except ImportError:  # pandas is optional: tables are then dicts of numpy arrays
    _pandas = None


class Table(dict):
    """Columns by name, each a numpy array (or a list, for text columns), in file order."""

    @property
    def columns(self):
        return list(self.keys())

    @property
    def rows(self):
        return len(next(iter(self.values()))) if self else 0

    def to_frame(self):
        """The table as a pandas DataFrame (needs pandas)."""
        if _pandas is None:
            raise ImportError("to_frame() needs pandas (Debian package python3-pandas)")
        return _pandas.DataFrame(dict(self))


def has_pandas():
    return _pandas is not None


def tabulate(columns, frame=None):
    """A DataFrame if `frame` is true (None: when pandas is installed), else a Table."""
    table = Table(columns)
    if frame is None:
        frame = has_pandas()
    return table.to_frame() if frame else table


def _unit_factors():
    """{symbol: (factor to SI, SI symbol)} for the units that can end a column name."""
    factors = {}
    for dimension in _core.dimensions():
        si = _core.si_unit(dimension)
        for symbol in filter(None, _core.unit_symbols(dimension).split(", ")):
            if symbol.isalpha() and symbol != si:
                factors[symbol] = (_core.parse_quantity("1 " + symbol, dimension), si)
    return factors


_FACTORS = _unit_factors()


def si_name_and_factor(name):
    """('sigma_z_Pa', 1e6) for 'sigma_z_MPa'; a name without a non-SI unit keeps factor 1.

    A unit after '_per_' divides (P_per_GPa -> P_per_Pa, 1e-9); a picker's suffix after '@'
    (Vp_m_s@first-peak) is kept.
    """
    base, at, picker = name.partition("@")
    head, _, unit = base.rpartition("_")
    if not head or unit not in _FACTORS:
        return name, 1.0
    factor, si = _FACTORS[unit]
    if head.endswith("_per"):
        factor = 1.0 / factor
    return head + "_" + si + at + picker, factor


def to_si(columns):
    """The columns with every non-SI unit column scaled and renamed (see si_name_and_factor)."""
    out = {}
    for name, values in columns.items():
        si_name, factor = si_name_and_factor(name)
        out[si_name] = values * factor if factor != 1.0 else values
    return out
