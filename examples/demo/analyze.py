#!/usr/bin/python3
"""Analyse the demo run: colloid g(r), solvent density around a colloid, temperatures.
Writes demo.png and demo.csv and prints the comparison with the expected behaviour."""

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))
from dpdrot import block_average, rdf, read_dump_box, read_dump_frames  # noqa: E402
from dpdrot.figure import Figure, arguments  # noqa: E402
from dpdrot.params import KT, R_COLLOID  # noqa: E402


def main(run_dir=".", mode="quick"):
    run = Path(run_dir)
    frames = read_dump_frames(run / "positions.dump", ["type", "x", "y", "z"])
    box = read_dump_box(run / "positions.dump")
    colloid = frames[0, :, 0] == 2
    xc, xs = frames[:, colloid, 1:], frames[:, ~colloid, 1:]
    r_max = min(4.0, 0.5 * box.min())
    r, g_cc = rdf(xc, box, r_max, 100)
    r2, g_cs = rdf(xc, box, 2.5, 100, frames_b=xs)
    temps = np.loadtxt(run / "temps.txt")
    names = ["solvent translational", "solvent rotational", "colloid translational",
             "colloid rotational"]
    stats = [block_average(temps[:, 1 + k], nblocks=5) for k in range(4)]

    fig = Figure(run, "demo", "DPD-ROT demo results")
    for name, s in zip(names, stats):
        fig.compare(f"kT {name:24s}", s.mean, target=KT, se=s.sem, fmt=".4f")
    inside = g_cs[r2 < 0.7]
    peak = np.argmax(g_cs)
    fig.say(f"solvent density inside r < 0.7 of a colloid: {inside.mean():.3f} of bulk"
            " (impenetrable sphere: ~0)")
    fig.say(f"solvation layer: density peak {g_cs[peak]:.2f} x bulk at r = {r2[peak]:.2f}")
    first = np.argmax(g_cc)
    gap = r[g_cc > 0.05][0] / R_COLLOID if np.any(g_cc > 0.05) else float("nan")
    fig.say(f"colloid g(r): no pairs below r/R = {gap:.2f}, first peak {g_cc[first]:.2f}"
            f" at r/R = {r[first] / R_COLLOID:.2f} (hard-sphere-like: peak near 2)")

    ax = fig.axes(2, figsize=(10, 4))
    ax[0].plot(r / R_COLLOID, g_cc, "o-", ms=3)
    ax[0].set_xlabel("r / R")
    ax[0].set_ylabel("g(r), colloid-colloid")
    ax[0].axvline(2.0, color="gray", ls=":", label="contact r = 2R")
    ax[0].legend()
    ax[1].plot(r2, g_cs, "o-", ms=3, color="C1")
    ax[1].set_xlabel("r from colloid centre")
    ax[1].set_ylabel("solvent density / bulk")
    ax[1].axhline(1.0, color="gray", ls=":")
    fig.fig.suptitle("DPD-ROT demo: colloidal suspension at equilibrium")
    fig.save(["r", "r_over_R", "g_colloid_colloid", "r_cs", "n_solvent_around_colloid_over_bulk"],
             zip(r, r / R_COLLOID, g_cc, r2, g_cs))


if __name__ == "__main__":
    main(*arguments())
