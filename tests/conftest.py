"""Shared fixtures: the bundled seed aircraft and its four results, computed once."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

import aerotrim
from aerotrim.analyses.flaps import flaps
from aerotrim.analyses.neutral import neutral_point
from aerotrim.analyses.oei import oei

ROOT = Path(__file__).resolve().parents[1]
TWIN = ROOT / "aircraft" / "twin.toml"
DEG = math.pi / 180.0


@pytest.fixture(scope="session")
def twin():
    return aerotrim.load_aircraft(TWIN)


@pytest.fixture(scope="session")
def trim_result(twin):
    return aerotrim.trim(twin, speed=200 / 3.6)


@pytest.fixture(scope="session")
def np_result(twin):
    return neutral_point(twin)


@pytest.fixture(scope="session")
def flaps_result(twin):
    return flaps(twin)


@pytest.fixture(scope="session")
def oei_result(twin):
    return oei(twin, speed=190 / 3.6)


@pytest.fixture()
def twin_text():
    return TWIN.read_text(encoding="utf-8")
