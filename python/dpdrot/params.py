"""The shipped parameter set, read from potentials/suspension.lmp (its one source), and
the solvent properties measured for it (doc/calibration.md).

Every Python script takes the colloid radius, masses, kT and eta_s from here instead of
retyping them."""

from __future__ import annotations

import math
import re
from functools import lru_cache
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
SHIPPED_SET = REPO / "potentials" / "suspension.lmp"

_VARIABLE = re.compile(r"^variable\s+(\w+)\s+(?:equal|index)\s+(\S+)\s*$")


@lru_cache(maxsize=None)
def shipped_variables(path: str | Path = SHIPPED_SET) -> dict[str, float]:
    """The numeric `variable NAME equal|index VALUE` lines of a parameter file."""
    values = {}
    for line in Path(path).read_text().splitlines():
        match = _VARIABLE.match(line.strip())
        if match:
            try:
                values[match.group(1)] = float(match.group(2))
            except ValueError:
                pass
    return values


def value(name: str, path: str | Path = SHIPPED_SET) -> float:
    """One variable of the shipped set; KeyError names what is missing."""
    table = shipped_variables(path)
    if name not in table:
        raise KeyError(f"{path} defines no variable {name}")
    return table[name]


KT = 1.0                                   # reduced units, T = 1 with boltz = 1
SOLVENT_DENSITY = 3.0
R_COLLOID = value("R_colloid")
R_SOLVENT = value("R_solvent")
M_COLLOID = value("m_colloid")
INERTIA_FACTOR = 0.4                       # I = 0.4 m R^2 (solid sphere), both fixes' default

# Solvent shear viscosity of the shipped set (reverse Poiseuille, doc/calibration.md) and of
# the standard set (gammaS = 0, doc/calibration.md "Viscosity against volume fraction").
ETA_S = 3.628
ETA_S_STANDARD = 1.651


def colloid_volume(radius: float = R_COLLOID) -> float:
    return 4.0 / 3.0 * math.pi * radius**3
