"""Paths shared by the Python tests: the repository's shipped maneuvers and the package's
own copy of the command (the independent path the package is compared with)."""

import os
from pathlib import Path

import pytest

from tss_inverse._paths import COMMAND

ROOT = Path(__file__).resolve().parents[2]
MANEUVERS = sorted((ROOT / "data" / "maneuvers").glob("*.yaml"))
HOP = ROOT / "data" / "maneuvers" / "hurdle_hop.yaml"
SATURATION = ROOT / "examples" / "saturation"


@pytest.fixture(scope="session")
def command():
    assert COMMAND.exists(), f"{COMMAND}: the package has no command (scripts/setup installs it)"
    return os.fspath(COMMAND)
