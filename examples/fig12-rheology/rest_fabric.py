#!/usr/bin/python3
"""The colloids' contact fabric at rest (issue 39, item 1): whether the structure of a
resting suspension is anisotropic where its normal stresses are, per series of
rest_study.py, from each finished case's last frame (final_*.dump).

  /usr/bin/python3 examples/fig12-rheology/rest_fabric.py [study_dir]
  (default $DPDROT_RUNS/fig12-rest)

Per case: the colloid pairs within the first shell (r < BOND_CUT R, structure.shell_pairs),
their unit vectors n, and the fabric differences F_xx - F_yy and F_yy - F_zz of
F = <n n> over the pairs (0 for an isotropic structure; repulsive contacts along z push
p_zz up, so a fabric F_yy - F_zz < 0 goes with N2 = p_zz - p_yy > 0). Per series: the mean
over the builds with the builds' spread / sqrt(n) as its error, beside the series' N2 from
rest_stress.csv when the analysis (rest_study.py 0) has written it."""

import sys
from collections import defaultdict
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path[:0] = [str(HERE.parents[1] / "python"), str(HERE)]

from dpdrot import read_csv, read_dump_cells, read_dump_frames  # noqa: E402
from dpdrot.params import R_COLLOID  # noqa: E402
from dpdrot.stats import mean_sem  # noqa: E402
from dpdrot.structure import BOND_CUT, Cell, shell_pairs  # noqa: E402
from dpdrot.study import study_dir  # noqa: E402
from rest_study import plan, tag  # noqa: E402


def fabric(dump: Path):
    """(F_xx - F_yy, F_yy - F_zz, pairs) of the last frame of a dump."""
    x = read_dump_frames(dump, ["x", "y", "z"])[-1]
    cell = read_dump_cells(dump)[-1]
    _, _, d = shell_pairs(x, Cell.of(cell), BOND_CUT * R_COLLOID)
    n = d / np.linalg.norm(d, axis=1)[:, None]
    F = np.einsum("pa,pb->ab", n, n) / len(n)
    return F[0, 0] - F[1, 1], F[1, 1] - F[2, 2], len(n)


def main(out_dir=None):
    out = Path(out_dir or study_dir("fig12-rest"))
    series = defaultdict(list)
    for c in plan():
        folder = out / tag(c)
        dumps = sorted(folder.glob("final_*.dump"))
        if not (folder / "done").exists() or not dumps:
            continue
        series[(c["phi"], c["L"], c["dt"], c["cell"])].append(fabric(dumps[-1]))
    stress = {}
    if (out / "rest_stress.csv").exists():
        rows = read_csv(out / "rest_stress.csv")
        for r in zip(*(rows[k] for k in ("phi", "L", "dt", "cell", "N2"))):
            stress.setdefault((float(r[0]), float(r[1]), float(r[2]), r[3]), []).append(float(r[4]))
    print("contact fabric at rest (last frame of each build; errors: the builds' spread / sqrt(n)):")
    for key, values in sorted(series.items()):
        v = np.array(values)
        (xy, xy_se), (yz, yz_se) = mean_sem(v[:, 0]), mean_sem(v[:, 1])
        n2 = stress.get(tuple(float(k) if i < 3 else k for i, k in enumerate(key)))
        n2_text = f";  N2 {np.mean(n2):+.3f}" if n2 else ""
        print(f"  phi {key[0]:g} L {key[1]:g} dt {key[2]:g} {key[3]:<15} n {len(v):2d}: "
              f"F_xx-F_yy {xy:+.4f} +- {xy_se:.4f}  F_yy-F_zz {yz:+.4f} +- {yz_se:.4f}"
              f"  ({v[:, 2].mean():.0f} pairs per build){n2_text}")


if __name__ == "__main__":
    main(*sys.argv[1:])
