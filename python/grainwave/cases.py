"""Cases and results folders (verification/case_runner.hpp, results/results_folder.hpp).

A case is what ``grainwave run`` takes (verification/cases/*.yaml, docs/case-keys.md): a dict,
a YAML text, or a path to a YAML file. Dimensional values carry units ("5 MPa"). Results are
read from the folder the run wrote: stages.csv, record.csv, summary.json, and for a suite
(``grainwave verify``) manifest.json, checks.json and one folder per case.
"""

import json
import math
import os
from pathlib import Path

from . import _core
from ._tables import tabulate, to_si


def _case_source(case):
    """(text, file, name) for the C++ reader: a file is read there, so that errors and imports
    are relative to it."""
    if isinstance(case, dict):
        return _core.case_yaml(case), "", "<dict>"
    if isinstance(case, os.PathLike):
        return "", os.fspath(case), ""
    if isinstance(case, str):
        if "\n" not in case and (case.endswith((".yaml", ".yml")) or os.path.isfile(case)):
            return "", case, ""
        return case, "", "<string>"
    raise TypeError(f"a case is a dict, a YAML text or a file path, not {type(case).__name__}")


def load_case(case):
    """Reads and checks a case without running it: {name, path_type, segments, probes, yaml}.
    A bad key is a ConfigError (a ValueError) naming file, line and key."""
    return _core.read_case(*_case_source(case))


def case_yaml(case):
    """The YAML text a dict stands for (what run() reads)."""
    return _core.case_yaml(case)


def run(case, out=None, *, cache="runs/specimens", threads=0, resume=False, max_steps=0,
        log=None):
    """Runs a case as ``grainwave run`` does and returns its Case (the results folder).

    out: the results folder (default runs/<case name>); cache: the specimen cache folder
    (the CLI's default); threads: engine threads (0: all cores); resume: continue from the
    folder's checkpoint; max_steps: every segment's step budget (0: the case's); log: a callable
    receiving the progress messages. A failed run raises SimulationFailure (a RuntimeError); its
    stages up to the failure and the checkpoint stay in the folder. Ctrl-C (KeyboardInterrupt),
    or an exception raised by log, stops the run at its next progress message (after a stage):
    the checkpoint of the last completed stage stays, and resume=True continues from it with the
    results of an uninterrupted run.
    """
    text, file, name = _case_source(case)
    folder = _core.run_case(text, file, name, "" if out is None else os.fspath(out),
                            os.fspath(cache), threads, resume, max_steps, log)
    return Case(folder)


def _nan_for_none(value):
    return math.nan if value is None else value


def read_table(file, si=True, frame=None):
    """A CSV table of numbers (stages.csv, record.csv, ratios.csv). si: scale MPa/GPa columns to
    Pa and rename them (sigma_z_MPa -> sigma_z_Pa); si=False keeps the file's columns."""
    columns = _core.read_stage_table(os.fspath(file))
    return tabulate(to_si(columns) if si else columns, frame)


class Case:
    """One case's results folder."""

    def __init__(self, folder):
        self.folder = Path(folder)
        if not self.folder.is_dir():
            raise FileNotFoundError(f"{self.folder}: no such results folder")

    @property
    def name(self):
        return self.folder.name

    @property
    def summary(self):
        """summary.json as a dict (SI unless a key names its unit)."""
        return json.loads(_core.read_summary(os.fspath(self.folder / "summary.json")))

    @property
    def stages(self):
        """stages.csv in SI: one row per stage."""
        return self.table("stages.csv")

    @property
    def record(self):
        """record.csv in SI: the stress-strain record the moduli are fitted on."""
        return self.table("record.csv")

    def table(self, name, si=True, frame=None):
        """Any numeric CSV table of the folder, e.g. 'ratios.csv' or 'traces/<file>.csv'."""
        return read_table(self.folder / name, si=si, frame=frame)

    def traces(self):
        """The probe trace files (traces/*.csv), sorted: read them with signals.read_traces."""
        return sorted((self.folder / "traces").glob("*.csv"))

    def __repr__(self):
        return f"Case('{self.folder}')"


class Suite:
    """A suite's results folder (``grainwave verify SUITE --out DIR``)."""

    def __init__(self, folder):
        self.folder = Path(folder)
        if not (self.folder / "checks.json").is_file():
            raise FileNotFoundError(f"{self.folder}: no checks.json (not a suite's results)")

    @property
    def manifest(self):
        with open(self.folder / "manifest.json", encoding="utf-8") as f:
            return json.load(f)

    def checks(self, frame=None):
        """One row per check: id, case, quantity, measured (NaN if not measured), expected,
        kind, tolerance, pass, expectation, gating, category, paragraph, detail, ..."""
        checks = json.loads(_core.read_checks(os.fspath(self.folder / "checks.json")))
        keys = [k for k in (checks[0] if checks else {}) if k not in ("deviation", "ensemble")]
        columns = {k: [c[k] for c in checks] for k in keys}
        if "measured" in columns:
            columns["measured"] = [_nan_for_none(v) for v in columns["measured"]]
        return tabulate(columns, frame)

    @property
    def cases(self):
        """{case name: Case} for every case folder with a stages table."""
        return {p.name: Case(p) for p in sorted(self.folder.iterdir())
                if (p / "stages.csv").is_file()}

    def __repr__(self):
        return f"Suite('{self.folder}')"
