"""pytest setup: the DPD-ROT Python package and the build under test."""

import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "python"))

from dpdrot import Build  # noqa: E402


@pytest.fixture(scope="session")
def build():
    return Build.find()
