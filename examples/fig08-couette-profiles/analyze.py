#!/usr/bin/python3
"""Figure 8: Lees-Edwards Couette velocity profiles u_x(y) / (gdot L) against y / L of the
solvent and of the colloids, one panel per (phi, Pe). Writes fig08.png and fig08.csv and
prints per case and species:
  - linearity: the mean slope against the imposed 1, the lowest Fourier modes of u minus
    the imposed line and the probability that the profile is that line (Hotelling's test
    on the modes, dpdrot.flow.lees_edwards_banding);
  - shear bands: the rate of the slabs within one colloid diameter of the cell's periodic
    boundary (joined across it) over the rate of the core, with its error, for the whole
    run and for successive quarters (do bands form, and do they move?);
  - the colloids' order: the fraction of colloids in strings along x and the 6-fold order
    psi6 of the string lattice in (y, z) (dpdrot.structure), over the second half of the
    run, to label a case ordered or melted.
Errors come from the spread of the fix ave/chunk output blocks. The paper's claims: phi =
0.6 nonlinear, two high-shear bands at the walls and a low-shear core; phi = 0.64 ordered
nonlinear; after shear melting (Pe ~ 5) linear again. A Lees-Edwards cell has no walls:
the band test looks at its periodic boundary, where the paper's bands sit, and the
quarters say whether the profile's shape stays there."""

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))
from dpdrot import (chunk_profile, correlated_mean, mean_sem, lees_edwards_banding, read_ave_chunk,  # noqa: E402
                    read_ave_time, read_dump_cells, read_dump_frames)
from dpdrot.figure import Figure, arguments  # noqa: E402
from dpdrot.params import R_COLLOID  # noqa: E402
from dpdrot.structure import find_strings, hexatic_order  # noqa: E402

SPECIES = {"sol": "solvent", "col": "colloids"}
# slabs merged per colloid bin: a colloid profile in the deck's slabs has empty bins
COLLOID_MERGE = 4


def read_cases(run):
    cases = []
    for line in (run / "cases.txt").read_text().split("\n"):
        if line.strip():
            phi, phi_actual, Pe, gdot, dt, ly, tag = line.split()
            cases.append(dict(phi=float(phi_actual), Pe=float(Pe), gdot=float(gdot),
                              dt=float(dt), L=float(ly), tag=tag))
    return cases


def blocks(run, species, case, merge=1):
    """(y / L bin centres, u_x / (gdot L) per output block, counts per block), `merge`
    adjacent slabs pooled (count-weighted) per bin; blocks with an empty bin dropped."""
    _, names, data = read_ave_chunk(run / f"u{species}_{case['tag']}.dat")
    col = {n: k for k, n in enumerate(names)}
    nbins = data.shape[1] // merge
    y = data[0, :nbins * merge, col["Coord1"]].reshape(nbins, merge).mean(axis=1)
    counts = data[:, :nbins * merge, col["Ncount"]]
    momentum = (counts * data[:, :nbins * merge, col["vx"]]).reshape(-1, nbins, merge).sum(axis=2)
    counts = counts.reshape(-1, nbins, merge).sum(axis=2)
    filled = np.all(counts > 0, axis=1)
    return (y, momentum[filled] / counts[filled] / (case["gdot"] * case["L"]), counts[filled])


def order(run, case):
    """(string fraction, global psi6) of the colloids over the second half of the run."""
    dump = run / f"colloids_{case['tag']}.dump"
    frames = read_dump_frames(dump, ["x", "y", "z"])
    boxes = read_dump_cells(dump)
    fraction, psi6 = [], []
    for x, cell in list(zip(frames, boxes))[len(frames) // 2:]:
        strings = find_strings(x, cell)
        fraction.append(strings.fraction)
        if len(strings.centres) >= 7:
            psi6.append(hexatic_order(strings.centres, strings.plane_cell)[0])
    return np.mean(fraction), (np.mean(psi6) if psi6 else np.nan)


def main(run_dir=".", mode="quick"):
    run = Path(run_dir)
    cases = read_cases(run)
    fig = Figure(run, "fig08", "Figure 8: Lees-Edwards velocity profiles (linearity and "
                 "shear bands against the paper's claims)")
    axes = fig.axes(ncols=len(cases), figsize=(3.6 * len(cases), 3.6), squeeze=False)[0]
    rows, summary = [], []
    for ax, c in zip(axes, cases):
        fraction, psi6 = order(run, c) if c["phi"] > 0 else (np.nan, np.nan)
        names, temps = read_ave_time(run / f"temps_{c['tag']}.dat")
        fig.say(f"phi = {c['phi']:.3f}, Pe = {c['Pe']:g} (gdot {c['gdot']:.4g}, L {c['L']:g}):"
                f" T_sol {correlated_mean(temps[:, names.index('c_tsol')])}, T_col"
                f" {correlated_mean(temps[:, names.index('c_tcol')])};"
                f" colloids in strings {fraction:.2f}, string-lattice psi6 {psi6:.2f}")
        edge = 2 * R_COLLOID / c["L"]
        for species in SPECIES if c["phi"] > 0 else ["sol"]:
            y, u, counts = blocks(run, species, c, COLLOID_MERGE if species == "col" else 1)
            prof = chunk_profile(y, u, counts)
            band = lees_edwards_banding(y, u, 1.0, 1.0, edge)
            c[species] = band
            quarters = [lees_edwards_banding(y, u[q], 1.0, 1.0, edge).ratio
                        for q in np.array_split(np.arange(len(u)), 4) if len(q) >= 6]
            # the quarters as four independent runs: their spread is the error when the
            # structure (and a band) changes more slowly than a block
            c[species + "_quarters"] = (mean_sem([r for r, _ in quarters]) if len(quarters) == 4
                                        else (np.nan, np.nan))
            modes = ", ".join(f"{a:+.4f} +- {e:.4f}" for a, e in band.modes[:2])
            fig.say(f"  {SPECIES[species]:9s}: slope {band.rate[0]:.3f} +- {band.rate[1]:.3f}"
                    f" (imposed 1); lowest mode of u - line (sin, cos) {modes}, linear p ="
                    f" {band.p_linear:.2g}; band/core rate {band.ratio[0]:.2f} +-"
                    f" {band.ratio[1]:.2f} (band {band.band[0]:.3f}, core {band.core[0]:.3f});"
                    f" by quarter " + ", ".join(f"{r:.2f} +- {e:.2f}" for r, e in quarters)
                    + f" ({len(u)} blocks)")
            summary.append((c["phi"], c["Pe"], species, *band.rate, band.p_linear, *band.ratio,
                            fraction))
            ax.errorbar(prof.y, prof.u, yerr=prof.se, fmt="o-" if species == "sol" else "s",
                        ms=3, lw=1, label=SPECIES[species])
            rows += [(c["phi"], c["Pe"], species, y, u, s)
                     for y, u, s in zip(prof.y, prof.u, prof.se)]
        ax.plot([0, 1], [0, 1], "k--", lw=0.8, label="linear")
        ax.set_xlabel("y / L")
        ax.set_ylabel("u_x / (gdot L)")
        ax.set_title(f"phi = {c['phi']:.2f}, Pe = {c['Pe']:g}", fontsize=9)
        ax.legend(fontsize=7)
    claims(fig, cases)
    fig.table("linearity", ["phi", "Pe", "species", "slope", "slope_se", "p_linear",
                            "band_core", "band_core_se", "string_fraction"], summary,
              fmt=[".4f", "g", "s", ".4f", ".4f", ".3g", ".4f", ".4f", ".3f"])
    fig.save(["phi", "Pe", "species", "y_over_L", "u_over_gdotL", "se"], rows,
             fmt=[".4f", "g", "s", ".4f", ".5f", ".5f"])
    return cases


def claims(fig, cases):
    for c in cases:
        band = c["sol"]
        se = np.nanmax([band.ratio[1], c["sol_quarters"][1]])
        banded = band.ratio[0] - 1 > 3 * se
        linear = band.p_linear > 1e-3 and not banded
        verdict = ("linear within error" if linear else
                   "high-shear band at the periodic boundary" if banded else
                   "nonlinear, no band at the boundary")
        fig.say(f"phi = {c['phi']:.2f}, Pe = {c['Pe']:g}: solvent profile {verdict}"
                f" (band/core {band.ratio[0]:.2f} +- {se:.2f}, the larger of the blocks' and the"
                f" quarters' errors; p_linear"
                f" {band.p_linear:.2g})")
    fig.say("paper: phi = 0.6 banded (nonlinear), 0.64 ordered nonlinear, melted (Pe ~ 5)"
            " linear")


if __name__ == "__main__":
    main(*arguments())
