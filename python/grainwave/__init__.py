"""grainwave: bonded-DEM workbench for rock physics (Li & Fjær 2012), from Python.

    import grainwave as gw
    case = gw.run({...} or "case.yaml", out="runs/my-case")   # as `grainwave run`
    case.stages            # stages.csv in SI (DataFrame with pandas, else dict of arrays)
    gw.emt("hertz-mindlin", "10 MPa", porosity=0.36, coordination=9,
           grain_shear="44 GPa", grain_poisson=0.08)
    gw.fjaer("triaxial", "5 MPa", "1%")
    gw.travel_times(receiver, dt="10 ns", source=source, distance="20 mm")

Quantities: plain numbers are SI; texts carry units ("5 MPa") and go through the project's
unit parser (parse_quantity). Results are SI, the unit in each column's name. Errors in the
input are ValueErrors (ConfigError, UnitError, TraceFileError, SphereFileError) with the
C++ message, naming file, line and key where there is one.
"""

from ._core import (ConfigError, FolderInUse, SimulationFailure, SphereFileError,
                    TraceFileError, UnitError, __version__, format_quantity, git_commit,
                    parse_quantity)
from ._tables import Table, has_pandas, si_name_and_factor, tabulate
from .cases import Case, Suite, case_yaml, load_case, read_table, run
from .models import FjaerRun, emt, emt_models, fjaer
from .signals import (cross_correlation_delay, noise_rms, pick, pick_file, picker_names,
                      read_traces, travel_times, wavelet)


__all__ = [
    "Case", "ConfigError", "FjaerRun", "FolderInUse", "SimulationFailure", "SphereFileError",
    "Suite", "Table", "TraceFileError", "UnitError", "case_yaml", "cross_correlation_delay",
    "emt", "emt_models", "fjaer", "format_quantity", "git_commit", "has_pandas", "load_case",
    "noise_rms", "parse_quantity", "pick", "pick_file", "picker_names", "read_table",
    "read_traces", "run", "si_name_and_factor", "tabulate", "travel_times", "wavelet",
]
