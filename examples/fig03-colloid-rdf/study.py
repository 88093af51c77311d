#!/usr/bin/python3
"""Figure 3 in the paper's box and the colloids' diffusion against the box (issue 38,
item 6): in.fig03 at phi 0.1-0.6 for L = 20 (g(r) to 8 R, so that the third peak shows),
14 and 10, each phi sampled over at least three structural times R^2/(6 D_L); then D_L(L)
extrapolated to the unbounded suspension and set against the Yeh-Hummer correction.

  /usr/bin/python3 examples/fig03-colloid-rdf/study.py [workers] [out_dir] [tags]
  (workers 0: no runs, only the analysis; out_dir default $DPDROT_RUNS/fig03-boxes; tags:
  a comma-separated subset, e.g. phi0.6_L20)

Each case is one run of in.fig03 (mode full with the case's variables) in its own folder,
resumable (dpdrot.runner.run_case). Start-up: one structural time (the builder's
disordered start relaxes its contacts by diffusion), at least 20 time units; sampling: three
structural times, at least 200 time units, at most about 400 frames. The structural times
are dpdrot.study.STRUCTURAL_TIME (this study's own record of L = 10 and 14); a glass
(phi 0.6) runs the record's GLASS_REST_TIME after GLASS_REST_EQUIL, less than one of its
structural times; analyze.py flags a phi whose own sampled time falls short of three of
its measured ones.

The analysis writes, into out_dir: fig03.png / .csv (L = 20, g to 8 R) with
fig03_diffusion.csv, and fig03_boxes.png / .csv: D_L / D0 at each L, the linear fit in 1/L
(D_L = D_inf - b / L, weighted), and the Yeh-Hummer slope b = xi kT / (6 pi eta) for the
solvent's eta_s and for the suspension's eta0_r eta_s (Bicerano's eta0_r): which of the two
the measured slope follows is the finding."""

import math
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path[:0] = [str(HERE.parents[1] / "python"), str(HERE)]

from analyze import frame_time, long_time_diffusion, main as rdf_figure, sampled_time  # noqa: E402
from dpdrot.figure import Figure, legend_outside  # noqa: E402
from dpdrot.hydro import HASIMOTO_XI  # noqa: E402
from dpdrot.params import D0, ETA_S, KT, R_COLLOID  # noqa: E402
from dpdrot.rheology import CRYSTALLISED, bicerano, last_frame_crystallinity  # noqa: E402
from dpdrot.study import (GLASS_REST_EQUIL, GLASS_REST_TIME, STRUCTURAL_TIME,  # noqa: E402
                          figure_study, study_dir)

PHIS = (0.1, 0.2, 0.3, 0.4, 0.5, 0.6)
BOXES = (20, 14, 10)
MAX_FRAMES = 400


def case(phi, L):
    tau = STRUCTURAL_TIME[phi]
    if math.isinf(tau):     # a glass: the record's length, marked by the analysis
        time, equil = GLASS_REST_TIME, GLASS_REST_EQUIL
    else:
        time, equil = max(200, 50 * round(3 * tau / 50 + 0.5)), max(20, tau)
    every = next(e for e in (2, 5, 10, 25) if time / e <= MAX_FRAMES)
    return dict(phi=phi, L=L, time=time, equil=equil, every=every)


def plan():
    # the cheapest first (L^3 x time)
    return sorted((case(phi, L) for L in BOXES for phi in PHIS),
                  key=lambda c: c["L"] ** 3 * (c["time"] + c["equil"]))


def tag(c):
    return f"phi{c['phi']:g}_L{c['L']:g}"


def box_series(out, cases):
    """D_L / D0 against 1/L per phi: the weighted line D_inf - b / L and b against the
    Yeh-Hummer slopes of the solvent and of the suspension. fig03_boxes.png and .csv."""
    fig = Figure(out, "fig03_boxes", "Colloid long-time self-diffusion against the box")
    ax = fig.axes(figsize=(5.5, 4.2))
    rows = []
    for k, phi in enumerate(PHIS):
        pts = []
        for L in BOXES:
            dump = out / tag(dict(phi=phi, L=L)) / f"colloids_phi{phi:g}.dump"
            if (dump.parent / "done").exists() and dump.exists():
                d, se = long_time_diffusion(dump, frame_time(dump))
                # a crystallising sample's D_L is not the fluid's (phi 0.5 crystallises at
                # rest within 1000-2900 time units at L = 10, doc/calibration.md)
                solid = last_frame_crystallinity(dump)
                if solid > CRYSTALLISED:
                    fig.say(f"phi {phi:g}, L = {L:g}: {solid:.2f} of the colloids solid-like at "
                            "the end: crystallising, D_L not the fluid's")
                pts.append((L, d, se, sampled_time(dump), solid))
        if not pts:
            continue
        L, d, se, sampled, solid = (np.array(v, dtype=float) for v in zip(*pts))
        colour = f"C{k}"
        ax.errorbar(1 / L, d / D0, yerr=se / D0, fmt="o", color=colour, capsize=2,
                    label=f"phi {phi:g}")
        slopes = {"solvent": HASIMOTO_XI * KT / (6 * np.pi * ETA_S),
                  "suspension": HASIMOTO_XI * KT / (6 * np.pi * ETA_S * float(bicerano(phi)))}
        d_inf = d_inf_se = b = b_se = np.nan
        # caged in some box (R^2 / (6 D_L) beyond the time sampled): no diffusion to fit
        caged = bool(np.any((d <= 0) | (R_COLLOID**2 / (6 * np.abs(d)) > sampled)))
        if len(pts) >= 2 and not caged:
            (slope, d_inf), cov = np.polyfit(1 / L, d, 1, w=1 / se, cov="unscaled")
            d_inf_se, b, b_se = np.sqrt(cov[1, 1]), -slope, np.sqrt(cov[0, 0])
            grid = np.linspace(0, 1 / L.min(), 20)
            ax.plot(grid, (d_inf - b * grid) / D0, "-", color=colour, lw=1)
            fig.say(f"phi {phi:g}: D_L/D0 at L = " + ", ".join(
                f"{l:g}: {x / D0:.4f} +- {e / D0:.4f}" for l, x, e in zip(L, d, se)) +
                f"; D_inf/D0 = {d_inf / D0:.4f} +- {d_inf_se / D0:.4f}, slope b/D0 = "
                f"{b / D0:.3f} +- {b_se / D0:.3f} against Yeh-Hummer {slopes['solvent'] / D0:.3f}"
                f" (eta_s, {(b - slopes['solvent']) / b_se:+.1f} SE) and "
                f"{slopes['suspension'] / D0:.3f} (eta0_r eta_s, "
                f"{(b - slopes['suspension']) / b_se:+.1f} SE)")
        for l, x, e, t, sl in zip(L, d, se, sampled, solid):
            tau = R_COLLOID**2 / (6 * x)
            if tau > t:
                fig.say(f"phi {phi:g}, L = {l:g}: R^2 / (6 D_L) = {tau:.0f} exceeds the "
                        f"{t:.0f} time units sampled: caged over the run (a glass), D_L an "
                        "upper bound")
            rows.append((phi, l, t, x / D0, e / D0,
                         (x + slopes["solvent"] / l) / D0, (x + slopes["suspension"] / l) / D0,
                         d_inf / D0, d_inf_se / D0, b / D0, b_se / D0,
                         slopes["solvent"] / D0, slopes["suspension"] / D0, sl))
    ax.set_xlabel("1 / L")
    ax.set_ylabel("D_L / D0")
    ax.set_title("Long-time self-diffusion against the box, lines: D_inf - b/L", fontsize=9)
    ax.set_xlim(0, None)
    legend_outside(ax)
    fig.save(["phi", "L", "sampled_time", "D_L_over_D0", "D_L_over_D0_se", "yeh_hummer_solvent",
              "yeh_hummer_suspension", "D_inf_over_D0", "D_inf_over_D0_se", "slope_over_D0",
              "slope_over_D0_se", "yh_slope_solvent_over_D0", "yh_slope_suspension_over_D0",
              "solid_like_end"],
             rows)
    return rows


def analyze(out, mode="full"):
    l20 = [out / tag(dict(phi=phi, L=20)) / f"colloids_phi{phi:g}.dump" for phi in PHIS]
    l20 = [p for p in l20 if (p.parent / "done").exists()]
    if l20:
        rdf_figure(out, mode, dumps=l20, r_max_R=8.0)
    return box_series(out, plan())


def main(workers="2", out_dir=None, tags=None):
    figure_study(HERE / "in.fig03", plan(), Path(out_dir or study_dir("fig03-boxes")), tag,
                 int(workers), analyze, tags=tags, what="the Figure 3 plan")


if __name__ == "__main__":
    main(*sys.argv[1:])
