"""The shipped parameter set, read from potentials/suspension.lmp (its one source), and
the solvent properties measured for it (stated in that file, doc/calibration.md).

Every Python script takes the colloid radius, masses, kT, eta_s and the pair coefficients
from here instead of retyping them."""

from __future__ import annotations

import math
import re
from functools import lru_cache
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
SHIPPED_SET = REPO / "potentials" / "suspension.lmp"
STANDARD_SET = REPO / "potentials" / "suspension_standard.lmp"
# gammaS = 0 for the colloid pairs only (the solvent keeps its rotational friction)
COLLOID_STANDARD_SET = REPO / "potentials" / "suspension_colloid_standard.lmp"
# the provisional (pre-calibration) set that the tests and the benchmark records use
PROVISIONAL_SET = REPO / "potentials" / "provisional.lmp"

_VARIABLE = re.compile(r"^variable\s+(\w+)\s+(?:equal|index)\s+(\S+)\s*$")


def _commands(path: str | Path):
    """The commands of a LAMMPS parameter file, comments stripped, blank lines dropped, and
    `include ${potentials}/NAME` followed (potentials: the file's own folder)."""
    path = Path(path)
    for line in path.read_text().splitlines():
        line = line.split("#")[0].strip()
        if line.startswith("include"):
            yield from _commands(line.split()[1].replace("${potentials}", str(path.parent)))
        elif line:
            yield line


@lru_cache(maxsize=None)
def shipped_variables(path: str | Path = SHIPPED_SET) -> dict[str, float]:
    """The numeric `variable NAME equal|index VALUE` lines of a parameter file (the first
    definition of a name wins, as for LAMMPS's index variables)."""
    values = {}
    for line in _commands(path):
        match = _VARIABLE.match(line)
        if match and match.group(1) not in values:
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


def _expand(word: str, table: dict[str, float]) -> str:
    """A word of a LAMMPS command with ${name} and $(expression of v_name) evaluated."""
    word = re.sub(r"\$\{(\w+)\}", lambda m: f"{table[m.group(1)]:.15g}", word)

    def immediate(m):
        expr = re.sub(r"v_(\w+)", lambda v: repr(table[v.group(1)]), m.group(1))
        if not re.fullmatch(r"[0-9eE.+\-*/() ]+", expr):
            raise ValueError(f"cannot evaluate $({m.group(1)})")
        return f"{eval(expr):.15g}"          # arithmetic on numbers only (checked above)
    return re.sub(r"\$\((.+)\)", immediate, word)


def pair_lines(path: str | Path = SHIPPED_SET, seed: int | None = None,
               **overrides: float) -> str:
    """The pair_style and pair_coeff lines of a parameter file with its variables
    substituted (e.g. shear=0 for standard DPD), as a fused dpd/rot set that a deck can use
    directly or turn into hybrid/overlay with decks.overlay_pairs."""
    table = dict(shipped_variables(path), **overrides)
    if seed is not None:
        table["seed"] = seed
    out = []
    for line in _commands(path):
        if line.startswith(("pair_style", "pair_coeff")):
            out.append(" ".join(_expand(w, table) for w in line.split()))
    if not out:
        raise ValueError(f"{path} has no pair_style line")
    return "\n".join(out) + "\n"


def solvent_pair(seed: int = 2981, path: str | Path = SHIPPED_SET) -> str:
    """pair_style dpd/rot and the solvent-solvent (1 1) coefficients of a set alone."""
    lines = pair_lines(path, seed=seed).splitlines()
    return "\n".join(l for l in lines if l.startswith("pair_style")
                     or l.split()[1:3] == ["1", "1"]) + "\n"


def coefficients(path: str | Path = SHIPPED_SET) -> dict[tuple[int, int], dict]:
    """{(i, j): dict(a, gammaC, gammaS, s, rc, b)} of the pair_coeff lines of a parameter
    file or a write_coeff file (b None for the linear law; rc the pair_style's global
    cutoff where a line gives none)."""
    table = shipped_variables(path)
    cutoff, out = None, {}
    for line in _commands(path):
        w = [_expand(word, table) for word in line.split()]
        if w[0] == "pair_style":
            cutoff = float(w[2])
        elif w[0] == "pair_coeff":
            k = w.index("exp") if "exp" in w else len(w)
            nums = [float(x) for x in w[3:k]]
            out[(int(w[1]), int(w[2]))] = dict(
                a=nums[0], gammaC=nums[1], gammaS=nums[2], s=nums[3],
                rc=nums[4] if len(nums) > 4 else cutoff,
                b=float(w[k + 1]) if k < len(w) else None)
    return out


KT = value("T")                            # reduced units: kT = T with boltz = 1
SOLVENT_DENSITY = 3.0
R_COLLOID = value("R_colloid")
R_SOLVENT = value("R_solvent")
M_COLLOID = value("m_colloid")
INERTIA_FACTOR = 0.4                       # I = 0.4 m R^2 (solid sphere), both fixes' default

# Solvent shear viscosity of the shipped set (reverse Poiseuille, doc/calibration.md) and of
# the standard set (gammaS = 0, doc/calibration.md "Viscosity against volume fraction"),
# as potentials/suspension.lmp states them.
ETA_S = value("eta_s")
ETA_S_STANDARD = value("eta_s_standard")
# the colloid's measured hydrodynamic (drag) radius at the production step and its error
R_HYDRO, R_HYDRO_SE = value("R_hydro"), value("R_hydro_se")
# the colloid's Stokes-Einstein diffusion coefficient, the Brownian scale of Pe = gdot R^2 / D0
# (examples/common/couette.lmp computes the same from the set)
D0 = KT / (6 * math.pi * ETA_S * R_COLLOID)


def colloid_volume(radius: float = R_COLLOID) -> float:
    return 4.0 / 3.0 * math.pi * radius**3
