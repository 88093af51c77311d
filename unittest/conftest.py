"""pytest setup: the DPD-ROT Python package and the build under test."""

import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "python"))

from dpdrot import Build, run_deck  # noqa: E402
from dpdrot.decks import mixture  # noqa: E402


@pytest.fixture(scope="session")
def build():
    return Build.find()


@pytest.fixture(scope="session")
def mixture_data(build, tmp_path_factory):
    """One serial run writes the starting state, so every variant starts identically
    (random insertion with overlap checks depends on the decomposition)."""
    path = tmp_path_factory.mktemp("mixture")
    run_deck(mixture(build.plugin) + "write_data mixture.data nocoeff\n", path)
    return path / "mixture.data"
