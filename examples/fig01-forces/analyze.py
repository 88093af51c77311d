#!/usr/bin/python3
"""Figure 1: conservative forces F/a vs r/rc from the pair_write tables.
Writes fig01.png and fig01.csv; checks each table against eq (5) / eq (12)."""

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))
from dpdrot import read_pair_table  # noqa: E402
from dpdrot.figure import Figure, arguments  # noqa: E402
from dpdrot.params import coefficients  # noqa: E402


def main(run_dir=".", mode="quick"):
    run = Path(run_dir)
    # the coefficients as LAMMPS held them (write_coeff), read like a parameter file
    coeffs = coefficients(run / "coefficients.lmp")
    fig = Figure(run, "fig01", "Figure 1: conservative forces (pair_write) against the analytic laws")
    ax = fig.axes()
    rows = []
    for name, key, label in (("ss", (1, 1), "solvent-solvent (linear)"),
                             ("cs", (1, 2), "colloid-solvent (exponential)"),
                             ("cc", (2, 2), "colloid-colloid (exponential)")):
        r, _, f = read_pair_table(run / f"forces_{name}.table", name.upper())
        a, rc, b = coeffs[key]["a"], coeffs[key]["rc"], coeffs[key]["b"]
        x = r / rc
        law = (1 - x) if b is None else (np.exp(-b * x) - np.exp(-b)) / (1 - np.exp(-b))
        err = np.abs(f / a - law).max()
        fig.say(f"{name}: a = {a:g}, rc = {rc:g}, b = {b}: max |F/a - law| = {err:.2e}"
                f"  (F/a at contact {f[0] / a:.3f}, analytic 1)")
        if err > 1e-8:
            raise SystemExit(f"{name} force table deviates from its law by {err}")
        ax.plot(x, f / a, label=label)
        rows += [(name, xi, fi) for xi, fi in zip(x, f / a)]
    ax.set_xlabel("r / rc")
    ax.set_ylabel("F / a")
    ax.legend()
    ax.set_title("Conservative forces (cf. paper Fig. 1)")
    fig.say("the exponential laws are steeper near contact than the linear one, as in the paper")
    fig.save(["pair", "r_over_rc", "F_over_a"], rows, fmt=["s", ".10g", ".10g"])


if __name__ == "__main__":
    main(*arguments())
