#!/usr/bin/python3
"""Figure 1: conservative forces F/a vs r/rc from the pair_write tables.
Writes fig01.png and fig01.csv; checks each table against eq (5) / eq (12)."""

import re
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))
import matplotlib  # noqa: E402

from dpdrot import read_pair_table  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

REPO = Path(__file__).resolve().parents[2]


def pair_coeffs(potential_file):
    """{(i, j): (a, rc, b or None)} from the pair_coeff lines of a write_coeff file."""
    out = {}
    for line in Path(potential_file).read_text().splitlines():
        parts = line.split("#")[0].split()
        if len(parts) >= 7 and parts[0] == "pair_coeff":
            i, j, a = int(parts[1]), int(parts[2]), float(parts[3])
            rc = float(parts[7]) if len(parts) > 7 and parts[7] != "exp" else 1.0
            b = float(parts[parts.index("exp") + 1]) if "exp" in parts else None
            out[(i, j)] = (a, rc, b)
    return out


def main(run_dir=".", mode="quick"):
    run = Path(run_dir)
    coeffs = pair_coeffs(run / "coefficients.lmp")
    fig, ax = plt.subplots(figsize=(5, 4))
    rows = []
    print("Figure 1: conservative forces (pair_write) against the analytic laws")
    for name, key, label in (("ss", (1, 1), "solvent-solvent (linear)"),
                             ("cs", (1, 2), "colloid-solvent (exponential)"),
                             ("cc", (2, 2), "colloid-colloid (exponential)")):
        r, _, f = read_pair_table(run / f"forces_{name}.table", name.upper())
        a, rc, b = coeffs[key]
        x = r / rc
        law = (1 - x) if b is None else (np.exp(-b * x) - np.exp(-b)) / (1 - np.exp(-b))
        err = np.abs(f / a - law).max()
        print(f"  {name}: a = {a:g}, rc = {rc:g}, b = {b}: max |F/a - law| = {err:.2e}"
              f"  (F/a at contact {f[0] / a:.3f}, analytic 1)")
        if err > 1e-8:
            raise SystemExit(f"{name} force table deviates from its law by {err}")
        ax.plot(x, f / a, label=label)
        rows += [(name, xi, fi) for xi, fi in zip(x, f / a)]
    ax.set_xlabel("r / rc")
    ax.set_ylabel("F / a")
    ax.legend()
    ax.set_title("Conservative forces (cf. paper Fig. 1)")
    fig.tight_layout()
    fig.savefig(run / "fig01.png", dpi=120)
    with open(run / "fig01.csv", "w") as fh:
        fh.write("pair,r_over_rc,F_over_a\n")
        fh.writelines(f"{n},{x:.6g},{f:.10g}\n" for n, x, f in rows)
    print(f"  the exponential laws are steeper near contact than the linear one, as in the paper;"
          f" wrote {run / 'fig01.png'}, {run / 'fig01.csv'}")


if __name__ == "__main__":
    main(*sys.argv[1:])
