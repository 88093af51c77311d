"""rheology.end_crystallinity and crystallisation_onset on dumps of known structure: Poisson
points (no solid-like colloid) and a jittered fcc crystal (solid throughout; the
thresholds of unittest/test_structure.py's local-crystallinity test)."""

import itertools
import math

import numpy as np

from dpdrot.params import R_COLLOID
from dpdrot.rheology import CRYSTALLISED, crystallisation_onset, end_crystallinity

# fcc with its nearest neighbours at 1.05 x 2R: the first shell inside the bond cut
# (structure.BOND_CUT x R), the second (the cubic cell's edge) outside it
CELL = 2 * R_COLLOID * 1.05 * math.sqrt(2)
CELLS = 4


def fcc(rng):
    base = np.array([[0, 0, 0], [0.5, 0.5, 0], [0.5, 0, 0.5], [0, 0.5, 0.5]])
    grid = np.array(list(itertools.product(range(CELLS), repeat=3)))
    x = (grid[:, None, :] + base[None]).reshape(-1, 3) * CELL
    return x + 0.03 * CELL * rng.normal(size=x.shape)


def write_dump(path, frames, steps):
    side = CELLS * CELL
    with open(path, "w") as fh:
        for step, x in zip(steps, frames):
            fh.write(f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n{len(x)}\n"
                     "ITEM: BOX BOUNDS pp pp pp\n" + f"0 {side}\n" * 3 + "ITEM: ATOMS id x y z\n")
            for i, (a, b, c) in enumerate(np.mod(x, side)):
                fh.write(f"{i + 1} {a} {b} {c}\n")


def test_onset_and_end_state_of_a_crystallising_dump(tmp_path):
    rng = np.random.default_rng(4)
    n, side = 4 * CELLS**3, CELLS * CELL
    poisson = [rng.uniform(0, side, size=(n, 3)) for _ in range(2)]
    case = {"path": tmp_path / "stress_rot_test.dat"}
    assert crystallisation_onset(case, 0.005) is None and end_crystallinity(case) is None
    write_dump(tmp_path / "colloids_rot_test.dump", poisson + [fcc(rng)], [1000, 2000, 3000])
    assert crystallisation_onset(case, 0.005) == 15.0
    # a resumed case's repeated frame supersedes the earlier one from its step on
    write_dump(tmp_path / "colloids_rot_test.dump", poisson + [fcc(rng), poisson[0]],
               [1000, 2000, 3000, 3000])
    assert math.isinf(crystallisation_onset(case, 0.005))
    write_dump(tmp_path / "final_rot_test.dump", [fcc(rng)], [3000])
    assert end_crystallinity(case) > 1 - CRYSTALLISED
    write_dump(tmp_path / "final_rot_test.dump", poisson[:1], [3000])
    assert end_crystallinity(case) < CRYSTALLISED
