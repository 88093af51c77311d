#!/usr/bin/python3
"""Figure 2: solvent number density around one colloid (fix ave/chunk, spherical shells).
Writes fig02.png and fig02.csv and reports the core radius (half the bulk density), the
solvation layer (first peak) and the bulk density, against the paper's description: an
impenetrable sphere with a thin, denser surface layer."""

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))
import matplotlib  # noqa: E402

from dpdrot import block_average  # noqa: E402
from dpdrot.runner import read_ave_chunk  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

BULK_WINDOW = (3.0, 4.0)    # shells beyond the colloid's interaction range (rc_cs = 1.4)


def profile(path):
    _, names, data = read_ave_chunk(path)
    r = data[0, :, names.index("Coord1")]
    rho = data[:, :, names.index("density/number")]
    mean = rho.mean(0)
    err = rho.std(0, ddof=1) / np.sqrt(len(rho))
    return r, mean, err, rho


def main(run_dir=".", mode="quick"):
    run = Path(run_dir)
    r, rho, err, frames = profile(run / "density.dat")
    bulk_frames = frames[:, (r > BULK_WINDOW[0]) & (r < BULK_WINDOW[1])].mean(1)
    bulk = block_average(bulk_frames, nblocks=5)
    first = np.argmax(rho > 0.5 * bulk.mean)
    r_half = np.interp(0.5 * bulk.mean, rho[first - 1:first + 1], r[first - 1:first + 1])
    k = np.argmax(rho)
    core = rho[r < 0.6].max() / bulk.mean
    print("Figure 2: solvent density around one colloid")
    print(f"  bulk density {bulk.mean:.3f} +- {bulk.sem:.3f} (target 3)")
    print(f"  half-bulk radius r_half = {r_half:.3f} (colloid R = 0.98; solvent R = 0.27)")
    print(f"  solvation layer: peak {rho[k]:.2f} +- {err[k]:.2f} = {rho[k] / bulk.mean:.2f} x bulk"
          f" at r = {r[k]:.3f}")
    print(f"  largest density inside r < 0.6: {core:.4f} x bulk")
    verdict = "matches" if core < 0.01 and rho[k] > 1.1 * bulk.mean else "does NOT match"
    print(f"  paper: an impenetrable sphere with a thin denser solvation layer: {verdict}")

    fig, ax = plt.subplots(figsize=(5, 4))
    ax.errorbar(r, rho / bulk.mean, yerr=err / bulk.mean, lw=1, elinewidth=0.5)
    ax.axhline(1.0, color="grey", lw=0.5)
    ax.axvline(0.98, color="k", ls=":", lw=0.8, label="R = 0.98")
    ax.set_xlabel("r (distance from the colloid centre)")
    ax.set_ylabel("solvent density / bulk")
    ax.set_title(f"Solvent around one colloid (cf. paper Fig. 2), {mode}")
    ax.legend()
    fig.tight_layout()
    fig.savefig(run / "fig02.png", dpi=120)
    with open(run / "fig02.csv", "w") as fh:
        fh.write("r,density,stderr,density_over_bulk\n")
        fh.writelines(f"{a:.4f},{b:.5f},{c:.5f},{b / bulk.mean:.5f}\n"
                      for a, b, c in zip(r, rho, err))
    return dict(bulk=bulk.mean, r_half=r_half, peak=rho[k] / bulk.mean, r_peak=r[k], core=core)


if __name__ == "__main__":
    main(*sys.argv[1:])
