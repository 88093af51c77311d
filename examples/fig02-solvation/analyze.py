#!/usr/bin/python3
"""Figure 2: solvent number density around one colloid (fix ave/chunk, spherical shells).
Writes fig02.png and fig02.csv and reports the core radius (half the bulk density), the
solvation layer (first peak) and the bulk density, against the paper's description: an
impenetrable sphere with a thin, denser surface layer."""

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))
from dpdrot import block_average, mean_sem, read_ave_chunk  # noqa: E402
from dpdrot.figure import Figure, arguments  # noqa: E402
from dpdrot.params import R_COLLOID, R_SOLVENT, SOLVENT_DENSITY  # noqa: E402

BULK_WINDOW = (3.0, 4.0)    # shells beyond the colloid's interaction range (rc_cs + R_solvent)


def profile(path):
    """Shell radii, mean density, its standard error over the outputs, every output."""
    _, names, data = read_ave_chunk(path)
    r = data[0, :, names.index("Coord1")]
    rho = data[:, :, names.index("density/number")]
    mean, err = mean_sem(rho, axis=0)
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
    fig = Figure(run, "fig02", "Figure 2: solvent density around one colloid")
    fig.compare("bulk density", bulk.mean, target=SOLVENT_DENSITY, se=bulk.sem)
    fig.say(f"half-bulk radius r_half = {r_half:.3f} (colloid R = {R_COLLOID}; solvent R = "
            f"{R_SOLVENT})")
    fig.say(f"solvation layer: peak {rho[k]:.2f} +- {err[k]:.2f} = {rho[k] / bulk.mean:.2f} x bulk"
            f" at r = {r[k]:.3f}")
    fig.say(f"largest density inside r < 0.6: {core:.4f} x bulk")
    verdict = "matches" if core < 0.01 and rho[k] > 1.1 * bulk.mean else "does NOT match"
    fig.say(f"paper: an impenetrable sphere with a thin denser solvation layer: {verdict}")

    ax = fig.axes()
    ax.errorbar(r, rho / bulk.mean, yerr=err / bulk.mean, lw=1, elinewidth=0.5)
    ax.axhline(1.0, color="grey", lw=0.5)
    ax.axvline(R_COLLOID, color="k", ls=":", lw=0.8, label=f"R = {R_COLLOID}")
    ax.set_xlabel("r (distance from the colloid centre)")
    ax.set_ylabel("solvent density / bulk")
    ax.set_title(f"Solvent around one colloid (cf. paper Fig. 2), {mode}")
    ax.legend()
    fig.save(["r", "density", "stderr", "density_over_bulk"],
             zip(r, rho, err, rho / bulk.mean), fmt=[".4f", ".5f", ".5f", ".5f"])
    return dict(bulk=bulk.mean, r_half=r_half, peak=rho[k] / bulk.mean, r_peak=r[k], core=core)


if __name__ == "__main__":
    main(*arguments())
