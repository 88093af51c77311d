#!/usr/bin/python3
"""Which layers of an ordered string crystal carry the high-shear band (issue 38, Figure 8's
mechanism): the colloids of each crystal layer normal to the gradient (y) and the solvent's
shear rate across each gap between neighbouring layers, over a case's ordered stretch.

  /usr/bin/python3 examples/fig06-strings/band_layers.py [--out DIR] CASE_DIR FROM_TIME [CASE_DIR FROM_TIME ...]

CASE_DIR is a finished case of study.py (its colloid dump and solvent profile), FROM_TIME the
time from which it is ordered (study_analysis.py's ordering strain / gdot). Layers: the
occupied runs of a fine histogram of the colloids' y over the stretch (a crystal's layers
are separated by empty bins). A gap's rate: the difference of the block's solvent velocity,
interpolated at the two layers' y (the periodic profile continued across the Lees-Edwards
face by the jump gdot Ly), over their distance. Per block the rate of the gaps between the
sparser half of the layers (fewer colloids than the median) and that between the denser
half; their difference, over blocks merged into at least 4 time units' worth of strain
correlation (blocks of 50 time units in pairs, not tested for correlation), with its SE.
A gap is sparse when both its layers hold fewer colloids than the layers' median, dense
when both hold more. Since the band is one smooth wave in y, any two halves of the layers
may differ in rate; the pattern test is against the circular shifts of the occupancy over
the layers: the measured alignment's difference ranked among all of them (rank 1 of n:
the largest). The gap rates are of the solvent profile's slabs (one time unit of y each,
against a layer spacing of about 1.7), so neighbouring gaps are smoothed together.
Prints one line per layer and the verdict. Writes
fig08_layers.png / .csv into DIR (default .): per case, each layer's colloids and the rate
across the gap above it, against y."""

import re
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path[:0] = [str(HERE.parents[1] / "python"), str(HERE)]

from analyze import steps_of  # noqa: E402
from study_analysis import BLOCK  # noqa: E402  (in.fig06's profile blocks, time units)
from dpdrot import mean_sem, read_ave_chunk, read_dump_cells, read_dump_frames  # noqa: E402
from dpdrot.figure import Figure  # noqa: E402
from dpdrot.params import R_COLLOID  # noqa: E402
from dpdrot.readers import kept_outputs  # noqa: E402

FINE = 0.25         # histogram bin (a layer spans 2-3 of them; gaps are empty)
MERGE = 2           # consecutive profile blocks averaged into one sample


def layers_of(ys, ly):
    """(centres, colloids per frame) of the occupied runs of the y histogram (ys: frames,
    colloids), periodic in ly."""
    nbin = int(round(ly / FINE))
    width = ly / nbin
    hist = sum(np.histogram(np.mod(y, ly), bins=nbin, range=(0, ly))[0] for y in ys) / len(ys)
    occupied = hist > 0.5
    if occupied.all():
        raise ValueError("no empty bin of the y histogram over the stretch: no crystal layers "
                         "normal to the gradient that stay in place")
    order = np.roll(np.arange(nbin), -int(np.argmin(occupied)))
    runs, run = [], []
    for i in order:
        if occupied[i]:
            run.append(i)
        elif run:
            runs.append(run)
            run = []
    if run:
        runs.append(run)
    if max(len(r) for r in runs) * width > 2 * R_COLLOID:
        raise ValueError("an occupied run of the y histogram is wider than a diameter: the "
                         "layers are not resolved over the stretch")
    centres, counts = [], []
    for r in runs:
        # unwrap a run across the face before its mean
        idx = np.array(r, dtype=float)
        idx[idx < idx[0]] += nbin
        centres.append((np.average(idx + 0.5, weights=hist[r]) * width) % ly)
        counts.append(hist[r].sum())
    k = np.argsort(centres)
    return np.array(centres)[k], np.array(counts)[k]


def sparse_minus_dense(rates, counts):
    """Per sample, the mean rate of the gaps between two layers below the layers' median
    occupancy minus that between two above it (rates: samples, gaps; gap k from layer k to
    k + 1), or None when either set is empty."""
    following = np.roll(counts, -1)
    median = np.median(counts)
    sparse = (counts < median) & (following < median)
    dense = (counts > median) & (following > median)
    if not sparse.any() or not dense.any():
        return None
    return rates[:, sparse].mean(axis=1) - rates[:, dense].mean(axis=1)


def shift_rank(rates, counts):
    """(rank, n): the measured difference's place, largest first, among the n circular
    shifts of the occupancy over the layers (shifts with no sparse or dense gap left out)."""
    diffs = [d.mean() for d in (sparse_minus_dense(rates, np.roll(counts, k))
                                for k in range(len(counts))) if d is not None]
    measured = sparse_minus_dense(rates, counts).mean()
    return 1 + sum(d > measured for d in diffs), len(diffs)


def gap_rates(y_bins, u_blocks, centres, ly, gdot):
    """(blocks, layers) rate across the gap from each layer to the next (periodic)."""
    # the profile continued one period on each side: u(y + ly) = u(y) + gdot ly
    y = np.concatenate([y_bins - ly, y_bins, y_bins + ly])
    u = np.concatenate([u_blocks - gdot * ly, u_blocks, u_blocks + gdot * ly], axis=1)
    upper = np.append(centres[1:], centres[0] + ly)
    lo = np.array([np.interp(centres, y, b) for b in u])
    hi = np.array([np.interp(upper, y, b) for b in u])
    return (hi - lo) / (upper - centres)


def analyse(folder, t_from):
    folder = Path(folder)
    series, phi, phi_actual, pe, gdot, dt, ly, tag = (folder / "cases.txt").read_text().split()
    gdot, dt, ly = float(gdot), float(dt), float(ly)
    dump = folder / f"colloids_{tag}.dump"
    frames, cells = read_dump_frames(dump, ["y"]), read_dump_cells(dump)
    steps = steps_of(dump)
    steps = steps[kept_outputs(steps)]
    keep = steps * dt >= t_from
    ys = [f[:, 0] - c.lo[1] for f, c, k in zip(frames, cells, keep) if k]
    if not ys:
        raise ValueError(f"no frame from t = {t_from:g} (the run ends at {steps[-1] * dt:g})")
    centres, counts = layers_of(ys, ly)
    psteps, cols, data = read_ave_chunk(folder / f"usol_{tag}.dat")
    # a block is stamped at its end: the first kept one begins at t_from or later
    pkeep = np.asarray(psteps) * dt - BLOCK >= t_from - 1e-9
    y_bins = data[0, :, cols.index("Coord1")] * ly
    u = data[pkeep][:, :, cols.index("vx")]
    n = len(u) // MERGE * MERGE
    u = u[:n].reshape(-1, MERGE, u.shape[1]).mean(axis=1)
    if len(u) < 2:
        raise ValueError(f"{len(u)} profile samples of {MERGE} blocks from t = {t_from:g}: "
                         "fewer than two")
    rates = gap_rates(y_bins, u, centres, ly, gdot)
    print(f"{folder.name}: {len(ys)} frames, {len(u)} samples of {MERGE} blocks from t = {t_from:g}")
    for c, m, r in zip(centres, counts, rates.mean(axis=0)):
        print(f"  layer at y = {c:5.2f}: {m:6.1f} colloids; gap to the next: rate {r / gdot:.2f} gdot")
    result = dict(case=folder.name, ly=ly, centres=centres, counts=counts,
                  rate=rates.mean(axis=0) / gdot,
                  rate_se=rates.std(axis=0, ddof=1) / np.sqrt(len(rates)) / gdot,
                  diff=np.nan, diff_se=np.nan)
    diff = sparse_minus_dense(rates, counts)
    if diff is None:
        print("  no gap between two layers on the same side of the median occupancy")
        return result
    mean, se = mean_sem(diff)
    rank, shifts = shift_rank(rates, counts)
    print(f"  gaps between sparser layers (below the median {np.median(counts):.1f} colloids) "
          f"minus between denser: {mean / gdot:+.2f} +- {se / gdot:.2f} gdot "
          f"({abs(mean) / se:.1f} SE of the block noise); the occupancy's alignment ranks "
          f"{rank} of its {shifts} circular shifts")
    return dict(result, diff=mean / gdot, diff_se=se / gdot, rank=rank, shifts=shifts)


def figure(out, results):
    """fig08_layers.png / .csv: a panel per case, its layers' colloids (bars) and the rate
    across each gap (points at the gap's middle, on the right axis)."""
    fig = Figure(out, "fig08_layers", "Figure 8's mechanism: the crystal's layers and the "
                 "rate across their gaps")
    axes = np.atleast_1d(fig.axes(ncols=len(results), figsize=(4.2 * len(results), 3.6),
                                  squeeze=False)[0])
    rows = []
    for ax, r in zip(axes, results):
        c, ly = r["centres"], r["ly"]
        middle = (c + np.diff(np.append(c, c[0] + ly)) / 2) % ly
        ax.bar(c, r["counts"], width=0.6, color="C0")
        ax.set_ylim(r["counts"].min() - 4, r["counts"].max() + 2)
        ax.set_xlabel("y (layer; gap midpoint)")
        ax.set_ylabel("colloids in the layer", color="C0")
        twin = ax.twinx()
        twin.errorbar(middle, r["rate"], yerr=r["rate_se"], fmt="o", color="C3", ms=4, capsize=2)
        twin.axhline(1.0, color="C3", lw=0.5, ls=":")
        twin.set_ylabel("rate across the gap / gdot", color="C3")
        ax.set_title(f"{r['case']}\nsparse - dense gaps {r['diff']:+.2f} +- {r['diff_se']:.2f} "
                     f"gdot, shift rank {r.get('rank', '-')}/{r.get('shifts', '-')}", fontsize=8)
        rows += [(r["case"], y, m, g, rate, se) for y, m, g, rate, se in
                 zip(c, r["counts"], middle, r["rate"], r["rate_se"])]
    fig.save(["case", "layer_y", "colloids", "gap_y", "gap_rate_over_gdot", "gap_rate_se"],
             rows, fmt=["s", ".3f", ".2f", ".3f", ".4f", ".4f"])


def main(argv):
    out = Path(".")
    if argv[:1] == ["--out"]:
        out, argv = Path(argv[1]), argv[2:]
    if len(argv) < 2 or len(argv) % 2:
        raise SystemExit(__doc__)
    results = []
    for folder, t_from in zip(argv[::2], argv[1::2]):
        try:
            results.append(analyse(folder, float(t_from)))
        except ValueError as e:     # e.g. layers that drift or lie oblique to y
            print(f"{Path(folder).name}: {e}")
    if results:
        figure(out, results)


if __name__ == "__main__":
    main(sys.argv[1:])
