"""Shared fixtures: the grainwave executable of the same build (for comparisons with the CLI)."""

import os
from pathlib import Path

import pytest

import grainwave


@pytest.fixture(scope="session")
def grainwave_binary():
    """The build's `grainwave` (GRAINWAVE_BINARY, which the ctest sets; else beside the module's
    build folder, build/<preset>/grainwave)."""
    path = Path(os.environ.get("GRAINWAVE_BINARY")
                or Path(grainwave.__file__).resolve().parents[2] / "grainwave")
    assert path.is_file(), f"no grainwave executable at {path}"
    return path
