#!/usr/bin/python3
"""Figure 4: zero-shear relative viscosity against phi (the laws with phi_m = 0.65) for the
rotational (calibrated) and the standard (gammaS = 0) series, against Batchelor, Eilers,
Krieger-Dougherty and Bicerano. eta = -<p_yx>/gdot (the x-momentum flux across planes of
constant y, compute pressure/rot) from the Lees-Edwards runs, block standard errors; eta_r =
eta / eta(solvent, same integrator and step). Writes fig04.png and fig04.csv and prints each
point's deviation from Bicerano, each case's steady state (stress drift, the velocity
profile's linearity, the end state's Q6 and strings), and where a run has them:
  - five or more Pe at one (series, phi): a Cross fit, eta0_r with its error and the
    plateau test (fig04_flow_curves.csv and .png);
  - the stress decomposition by type pair and part (fig04_decomposition.csv);
  - every-step stresses at rest (Pe 0): the Green-Kubo viscosity (fig04_green_kubo.csv,
    .png), against the Lees-Edwards values.
main(..., zero_shear_dir=DIR) adds the zero-shear results of DIR's fig04_flow_curves.csv to
fig04.png."""

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))
from dpdrot import loop_times, ratio_error, read_csv  # noqa: E402
from dpdrot.stats import BlockStats, combine_replicas  # noqa: E402
from dpdrot.study import STRUCTURAL_TIME, structural_time  # noqa: E402
from dpdrot.figure import (Figure, arguments, legend_outside,  # noqa: E402
                           mark_clipped_error_bars, regime)
from dpdrot.params import ETA_S, R_COLLOID, R_HYDRO, R_HYDRO_SE  # noqa: E402
from dpdrot.rheology import (CRYSTALLISED, EMPIRICAL, PHI_M, bicerano, case_file,  # noqa: E402
                             crystallisation_onset, cross_fit, end_crystallinity, end_state,
                             green_kubo_viscosity, lees_edwards_cases,
                             shear_profile, steady_state_drift, stress_parts)

LABELS = {"rot": "DPD-ROT (rotation, calibrated set)", "std": "standard DPD (gammaS = 0)",
          "frozen": "colloid spins frozen (gammaS kept)",
          "colloid-std": "gammaS = 0 for the colloid pairs only"}
MARKERS = {"rot": "o", "std": "s", "frozen": "^", "colloid-std": "D"}
# the series whose solvent is another series' solvent (their solvent pairs are the
# rotational model's)
SOLVENT_SERIES = {"frozen": "rot", "colloid-std": "rot"}


def steady_state(fig, c, eta_s):
    """A case's steady state, printed and stored in c: the drift of eta_r between its first
    and last quarters, the velocity profile against the imposed line (its slope over the
    imposed, Hotelling's p of linearity, and the shear rate next to the periodic boundary
    over the core's: shear banding), and the end state's Q6 over random and the fractions
    of colloids in x- and z-strings."""
    c["drift"], c["drift_se"] = steady_state_drift(c["eta_series"] / eta_s)
    text = f"drift of eta_r (last - first quarter) {c['drift']:+.3f} +- {c['drift_se']:.3f}"
    band = shear_profile(c)
    c["rate"], c["rate_se"], c["p_linear"], c["band_core"], c["band_core_se"] = (
        (band.rate + (band.p_linear,) + band.ratio) if band else (np.nan,) * 5)
    if band:
        text += (f"; profile: slope {c['rate']:.3f} +- {c['rate_se']:.3f}, p(linear) "
                 f"{c['p_linear']:.2g}, band / core {c['band_core']:.2f} +- {c['band_core_se']:.2f}")
    end = end_state(c) if c["nc"] else None
    c["strings_x"], c["strings_z"], c["q6"] = end if end else (np.nan,) * 3
    if end:
        text += f"; end state: Q6 / random {c['q6']:.2f}, strings x {end[0]:.2f}, z {end[1]:.2f}"
    fig.say("  " + text)


def decomposition(fig, rows):
    """The shear stress by type pair and part (cases run with -var decompose yes), in units
    of each case's solvent viscosity: each part's contribution to eta_r."""
    table = []
    for c in rows:
        parts = stress_parts(c)
        if parts is None:
            continue
        eta_s = c["eta_ref"]
        fig.say(f"decomposition {c['series']} phi {c['phi']:.3f} Pe {c['Pe']:g} "
                f"(contributions to eta_r = {c['eta_r']:.3f}, solvent eta_s {eta_s:.3f}):")
        total = 0.0
        for (pairs, part), st in parts.items():
            total += st.mean
            fig.say(f"  {pairs:2s} {part:26s} {st.mean / eta_s:+8.3f} +- {st.sem / eta_s:.3f}"
                    f"  ({100 * st.mean / c['eta']:+.1f} % of eta)")
            table.append((c["series"], c["phi"], c["Pe"], pairs, part, st.mean / eta_s,
                          st.sem / eta_s, st.mean / c["eta"]))
        fig.say(f"  sum {total / eta_s:.3f} (eta_r {c['eta_r']:.3f})")
    if table:
        columns = ["series", "phi", "Pe", "pairs", "part", "eta_r_part", "eta_r_part_se",
                   "fraction_of_eta"]
        with open(fig.run / "fig04_decomposition.csv", "w") as out:
            out.write(",".join(columns) + "\n")
            for r in table:
                out.write(f"{r[0]},{r[1]:.5f},{r[2]:g},{r[3]},{r[4]},{r[5]:.5g},{r[6]:.3g},"
                          f"{r[7]:.4f}\n")
    return table


def zero_shear(run, rows):
    """Cross fits of every (series, phi) with five or more Pe: eta0_r with its error, and
    whether the two lowest Pe agree (the plateau reached). fig04_flow_curves.csv and .png;
    returns the fits."""
    groups = {}
    for c in rows:
        groups.setdefault((c["series"], round(c["phi"], 2)), []).append(c)
    fits = []
    for (series, phi), pts in sorted(groups.items()):
        pts = sorted(pts, key=lambda c: c["Pe"])
        if len({c["Pe"] for c in pts}) < 5:
            continue
        pe, eta, se = (np.array([c[k] for c in pts]) for k in ("Pe", "eta_r", "eta_r_se"))
        params, errors = cross_fit(pe, eta, se)
        low = (eta[0] - eta[1]) / np.hypot(se[0], se[1])
        fits.append(dict(series=series, phi=phi, pts=pts, eta0=params[0], eta0_se=errors[0],
                         eta_inf=params[1], pe_c=params[2], m=params[3], low_diff_se=low,
                         plateau=abs(low) < 2, lowest=pts[0],
                         bicerano=float(bicerano(np.mean([c["phi"] for c in pts])))))
    if not fits:
        return fits
    fig = Figure(run, "fig04_flow_curves", "Figure 4 zero shear: eta_r against Pe, Cross fits")
    ax = fig.axes(figsize=(8, 4.2))
    for f in fits:
        x = np.array([c["Pe"] for c in f["pts"]])
        line = ax.errorbar(x, [c["eta_r"] for c in f["pts"]],
                           yerr=[c["eta_r_se"] for c in f["pts"]], fmt="o", ms=4, capsize=2,
                           label=f"{f['series']} phi {f['phi']:g}")
        grid = np.geomspace(x.min() / 4, x.max(), 100)
        law = f["eta_inf"] + (f["eta0"] - f["eta_inf"]) / (1 + (grid / f["pe_c"]) ** f["m"])
        ax.plot(grid, law, "-", color=line[0].get_color(), lw=1)
        ax.axhline(f["bicerano"], color=line[0].get_color(), ls=":", lw=1)
        fig.say(f"{f['series']} phi {f['phi']:g}: eta0_r = {f['eta0']:.3f} +- {f['eta0_se']:.3f} "
                f"(Cross: eta_inf {f['eta_inf']:.3f}, Pe_c {f['pe_c']:.3g}, m {f['m']:.2f}); "
                f"Bicerano {f['bicerano']:.3f} ({100 * (f['eta0'] / f['bicerano'] - 1):+.1f} %, "
                f"{(f['eta0'] - f['bicerano']) / f['eta0_se']:+.1f} SE); lowest two Pe differ "
                f"by {f['low_diff_se']:+.1f} SE: "
                + ("plateau reached" if f["plateau"] else
                   f"plateau NOT reached (eta0_r extrapolated; at least the Pe {f['lowest']['Pe']:g} "
                   f"value {f['lowest']['eta_r']:.3f} +- {f['lowest']['eta_r_se']:.3f})"))
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("Pe")
    ax.set_ylabel("eta_r")
    ax.set_title("Flow curves, Cross fits (dotted: Bicerano's zero shear): "
                 + regime([c for f in fits for c in f["pts"]]), fontsize=8)
    legend_outside(ax)
    columns = ["series", "phi", "eta0_r", "eta0_r_se", "eta_inf", "Pe_c", "m",
               "lowest_two_diff_se", "plateau", "bicerano", "n_points", "lowest_Pe",
               "lowest_Pe_eta_r", "lowest_Pe_eta_r_se"]
    fig.save(columns, [(f["series"], f["phi"], f["eta0"], f["eta0_se"], f["eta_inf"], f["pe_c"],
                        f["m"], f["low_diff_se"], int(f["plateau"]), f["bicerano"],
                        len(f["pts"]), f["lowest"]["Pe"], f["lowest"]["eta_r"],
                        f["lowest"]["eta_r_se"]) for f in fits],
             fmt=["s", "g", ".5g", ".3g", ".4g", ".4g", ".3g", ".2f", "d", ".5g", "d", "g",
                  ".5g", ".3g"])
    return fits


# Green-Kubo windows (time units): past the decay of the solvent's stress correlation, and
# for the suspension past the colloids' structural relaxation (R^2 / D0 = 64; at phi 0.4
# and 0.5 one, two and three structural times, dpdrot.study.STRUCTURAL_TIME)
GK_WINDOWS = {0.0: (1, 2, 5), 0.3: (5, 20, 50),
              **{phi: tuple(k * STRUCTURAL_TIME[phi] for k in (1, 2, 3)) for phi in (0.4, 0.5)}}


def green_kubo_main(run_dir=".", le_dir=None):
    """The Green-Kubo viscosity of every case at rest (Pe 0, -var every_step yes) in
    run_dir/cases.txt, at the windows of GK_WINDOWS: the solvent against the set's eta_s,
    the suspensions as eta_r = eta_GK / eta_s against the Lees-Edwards eta_r of the same
    series and phi in le_dir/fig04.csv when given. Writes fig04_green_kubo.png and .csv."""
    run = Path(run_dir)
    fig = Figure(run, "fig04_green_kubo", "Figure 4 check: Green-Kubo viscosity at rest")
    le = read_csv(Path(le_dir) / "fig04.csv") if le_dir and (Path(le_dir) / "fig04.csv").exists() else None
    results, curves = [], []
    starts = {}
    for line in (run / "cases.txt").read_text().splitlines():
        if not line.strip():
            continue
        series, phi, phi_actual, Pe, gdot, dt, L, nc, name = line.split()
        steps = case_file({"path": run / name}, "steps")
        if steps.exists():
            data, sample = np.loadtxt(steps, comments="#"), float(dt)
        else:
            # the stress file's one-time-unit means: the integral of their autocorrelation
            # (half weight at lag 0) is the every-step one at windows beyond a time unit
            data, sample = np.loadtxt(run / name, comments="#"), 1.0
        # from three structural times after the build on (a start-up planned with a shorter
        # table is completed here), so that no start carries its build
        p = data[data[:, 0] * float(dt) >= 3 * structural_time(float(phi)), 1:10]
        solid = end_crystallinity({"path": run / name}) if int(nc) else None
        if solid is not None:
            fig.say(f"{name}: solid-like colloids at the end {solid:.3f}"
                    + (" (crystallised: not the fluid's eta)" if solid > CRYSTALLISED else ""))
        if round(float(phi), 1) not in GK_WINDOWS:
            raise SystemExit(f"fig04 Green-Kubo: no windows for phi {phi} (GK_WINDOWS: "
                             f"{', '.join(map(str, GK_WINDOWS))})")
        for w in GK_WINDOWS[round(float(phi), 1)]:
            eta, lags, running = green_kubo_viscosity(p, float(L) ** 3, sample, w)
            starts.setdefault((series, round(float(phi), 2), w), []).append(
                dict(series=series, phi=float(phi_actual), phi_nominal=float(phi), window=w,
                     eta=eta, time=p.shape[0] * sample, solid=solid or 0.0))
        curves.append((series, float(phi), lags, running))
    # independent starts of one state: their mean, the error from their spread (never below
    # the runs' own) when three or more
    results = [dict(runs[0], eta=combine_replicas([r["eta"] for r in runs]),
                    phi=float(np.mean([r["phi"] for r in runs])), starts=len(runs),
                    time=sum(r["time"] for r in runs),
                    solid=max(r["solid"] for r in runs))
               for runs in starts.values()]
    rows = []
    for r in results:
        text = (f"{r['series']} phi {r['phi']:.3f}, window {r['window']:g} ({r['starts']} "
                f"start(s), {r['time']:.0f} time units, {r['eta'].nblocks} blocks): eta_GK = "
                f"{r['eta'].mean:.3f} +- "
                f"{r['eta'].sem:.3f}")
        if r["solid"] > CRYSTALLISED:
            text += (f" [a start crystallised (solid-like {r['solid']:.2f}): a crystal's "
                     "frozen stress, not the fluid's eta]")
        eta_r = eta_r_se = np.nan
        if r["phi_nominal"] == 0:
            text += f"; Lees-Edwards/RPF eta_s {ETA_S:.3f} ({(r['eta'].mean - ETA_S) / r['eta'].sem:+.1f} SE)"
        else:
            # relative to the set's eta_s (reverse Poiseuille, 0.4 %), which the solvent's
            # Green-Kubo value above checks within its own, larger error
            eta_r, eta_r_se = r["eta"].mean / ETA_S, r["eta"].sem / ETA_S
            text += f"; eta_r = eta_GK / eta_s = {eta_r:.3f} +- {eta_r_se:.3f}"
            if le is not None:
                match = [k for k, (s_, ph) in enumerate(zip(le["series"], le["phi"]))
                         if s_ == r["series"] and abs(float(ph) - r["phi"]) < 0.01]
                for k in match:
                    d = eta_r - float(le["eta_r"][k])
                    dse = np.hypot(eta_r_se, float(le["eta_r_se"][k]))
                    text += (f"; Lees-Edwards at Pe {float(le['Pe'][k]):g}: {float(le['eta_r'][k]):.3f} "
                             f"+- {float(le['eta_r_se'][k]):.3f} (difference {d / dse:+.1f} SE)")
        fig.say(text)
        rows.append((r["series"], r["phi"], r["window"], r["time"], r["eta"].mean, r["eta"].sem,
                     r["eta"].nblocks, eta_r, eta_r_se, r["starts"], r["solid"]))
    ax = fig.axes(figsize=(5, 4))
    for series, phi, lags, running in curves:
        ax.plot(lags, running, label=f"{series} phi {phi:g}")
    ax.axhline(ETA_S, color="k", ls=":", lw=1, label="eta_s (RPF)")
    ax.set_xscale("log")
    ax.set_xlabel("window t (time units)")
    ax.set_ylabel("V/(10 kT) int_0^t <P(0):P(t)> dt")
    ax.legend(fontsize=7)
    fig.save(["series", "phi", "window", "time_units", "eta", "eta_se", "nblocks", "eta_r",
              "eta_r_se", "starts", "max_solid_like"], rows,
             fmt=["s", ".5f", "g", ".0f", ".5g", ".3g", "d", ".5g", ".3g", "d", ".3f"])
    return rows


def matched_verdict(run_dir, rows, std_d0_ratio):
    """The pre-registered verdict on "standard DPD fails for phi >= 0.2" at matched Peclet
    (doc/calibration.md, "Standard DPD at matched Peclet", written before the runs): per
    phi at L = 10, std at the deck's Pe = std_d0_ratio x the rotational Pe against rot at
    that rotational Pe, both relative to their own solvents. Reproduced if at each of phi
    0.3, 0.4, 0.5 std lies below rot by more than 3 SE and more than 15 %; not reproduced
    if at each of phi 0.2, 0.3, 0.4 it lies within 2 SE or within 10 %; partly otherwise.
    L = 20 std points are printed as the box-size column, outside the verdict. Writes
    fig04_matched.csv; returns the verdict."""
    fig = Figure(Path(run_dir), "fig04_matched", "Standard DPD at matched Peclet")
    table, compare = [], {}
    for c in rows:
        if c["series"] != "rot" or c["L"] != 10:
            continue
        phi = round(c["phi"], 1)
        for d in rows:
            if (d["series"] == "std" and round(d["phi"], 1) == phi
                    and abs(d["Pe"] - round(c["Pe"] * std_d0_ratio, 2)) < 1e-6):
                diff = d["eta_r"] - c["eta_r"]
                se = float(np.hypot(d["eta_r_se"], c["eta_r_se"]))
                rel = diff / c["eta_r"]
                if d["L"] == 10:
                    compare[phi] = (diff, se, rel)
                fig.say(f"phi {phi:g}: rot eta_r {c['eta_r']:.3f} +- {c['eta_r_se']:.3f} (Pe "
                        f"{c['Pe']:g}); std L = {d['L']:g} {d['eta_r']:.3f} +- {d['eta_r_se']:.3f} "
                        f"(deck Pe {d['Pe']:g}, its own Pe {d['Pe'] / std_d0_ratio:.3g}): "
                        f"std - rot {diff:+.3f} +- {se:.3f} ({diff / se:+.1f} SE, {100 * rel:+.1f} %)"
                        + ("" if d["L"] == 10 else "  [box-size column, not in the verdict]"))
                table.append((phi, c["Pe"], d["Pe"], d["L"], c["eta_r"], c["eta_r_se"],
                              d["eta_r"], d["eta_r_se"], diff, se, rel))
    below = [compare[phi][0] < -3 * compare[phi][1] and compare[phi][2] < -0.15
             if phi in compare else False for phi in (0.3, 0.4, 0.5)]
    close = [abs(compare[phi][0]) < 2 * compare[phi][1] or abs(compare[phi][2]) < 0.10
             if phi in compare else False for phi in (0.2, 0.3, 0.4)]
    missing = [phi for phi in (0.2, 0.3, 0.4, 0.5) if phi not in compare]
    verdict = ("undecided (missing phi " + ", ".join(f"{m:g}" for m in missing) + ")"
               if missing else "reproduced" if all(below) else
               "not reproduced" if all(close) else "partly")
    fig.say(f"pre-registered verdict on the paper's claim at matched Pe: {verdict}")
    fig.table("verdict", ["phi", "Pe_rot", "Pe_std_deck", "L", "eta_r_rot", "eta_r_rot_se",
                          "eta_r_std", "eta_r_std_se", "std_minus_rot", "difference_se",
                          "relative"], table)
    return verdict


def run_core_seconds(case):
    """The LAMMPS loop time of a case's runs (its folder's log.lammps, every segment; wall
    time of one rank, so core-seconds on a shared machine), 0 without a log."""
    log = Path(case["path"]).parent / "log.lammps"
    return sum(loop_times(log.read_text())) if log.exists() else 0.0


def low_pe_points(cases):
    """The paper-regime study's points from its Lees-Edwards cases: the starts of each (L,
    phi, Pe) combined (dpdrot.stats.combine_replicas), eta_r against the rotational solvent,
    and for each (L, phi) the plateau test: the two lowest Pe agree within 2 SE (the point
    is the lowest Pe's value, else it is a lower bound of eta0_r). Returns (points, states)."""
    solvent = [c for c in cases if c["nc"] == 0]
    if not solvent:
        raise SystemExit("fig04 low-pe: no solvent case (phi = 0) in cases.txt")
    sol = solvent[0]
    groups = {}
    for c in cases:
        if c["nc"]:
            groups.setdefault((c["L"], round(c["phi"], 1), c["Pe"]), []).append(c)
    points = []
    for (L, phi_nominal, Pe), runs in sorted(groups.items()):
        eta = combine_replicas([BlockStats(c["eta"], c["eta_se"], 1) for c in runs])
        eta_r, eta_r_se = ratio_error(eta.mean, eta.sem, sol["eta"], sol["eta_se"])
        # the same runs' normal stress differences (Figures 13-14 at the paper's low rates)
        normal = {k: (combine_replicas([c[k] for c in runs]) if all(c[k] for c in runs)
                      else BlockStats(np.nan, np.nan, 0)) for k in ("N1", "N2")}
        points.append(dict(L=L, phi_nominal=phi_nominal, Pe=Pe, starts=len(runs),
                           gdot=runs[0]["gdot"], N1=normal["N1"], N2=normal["N2"],
                           core_hours=sum(run_core_seconds(c) for c in runs) / 3600,
                           solid=max(end_crystallinity(c) or 0.0 for c in runs),
                           onset=min((t for t in (crystallisation_onset(c, c.get("dt", np.nan))
                                                  for c in runs) if t is not None),
                                     default=np.nan),
                           phi=float(np.mean([c["phi"] for c in runs])), eta_r=eta_r,
                           eta_r_se=eta_r_se, time=sum(c["time"] for c in runs),
                           spread=(float(np.std([c["eta"] for c in runs], ddof=1)) / sol["eta"]
                                   if len(runs) > 1 else np.nan)))
    states = []
    for L, phi_nominal in sorted({(q["L"], q["phi_nominal"]) for q in points}):
        pts = sorted((q for q in points if q["L"] == L and q["phi_nominal"] == phi_nominal),
                     key=lambda q: q["Pe"])
        low = pts[0]
        diff = ((low["eta_r"] - pts[1]["eta_r"]) / np.hypot(low["eta_r_se"], pts[1]["eta_r_se"])
                if len(pts) > 1 else np.nan)
        # no second Pe (the box-size column): no plateau test, plateau None
        states.append(dict(low, next_Pe=pts[1]["Pe"] if len(pts) > 1 else np.nan,
                           low_diff_se=diff, plateau=bool(abs(diff) < 2) if len(pts) > 1 else None,
                           bicerano=float(bicerano(low["phi"]))))
    return points, states


def low_pe_main(run_dir="."):
    """Figure 4 in the paper's regime (study.py low-pe): eta0_r against phi (the paper's
    axis) at the lowest Pe of each (L, phi), filled where the plateau test passes and open
    (a lower bound) where it does not, the paper's box and L = 10 as two series, against
    the empirical laws. Writes fig04_low_pe.png and .csv (every (L, phi, Pe) point)."""
    run = Path(run_dir)
    points, states = low_pe_points(lees_edwards_cases(run))
    fig = Figure(run, "fig04_low_pe", "Figure 4 in the paper's regime: eta0_r at Pe <= 0.1")
    for st in states:
        verdict = {True: "plateau reached", False: "plateau NOT reached: a lower bound of eta0_r",
                   None: "no second Pe at this L: no plateau test"}[st["plateau"]]
        fig.say(f"L = {st['L']:g}, phi {st['phi']:.3f}: Pe {st['Pe']:g}, {st['starts']} start(s), "
                f"{st['time']} time units, {st['core_hours']:.2f} core-hours: eta_r = "
                f"{st['eta_r']:.3f} +- {st['eta_r_se']:.3f}; "
                f"Bicerano {st['bicerano']:.3f} ({100 * (st['eta_r'] / st['bicerano'] - 1):+.1f} %, "
                f"{(st['eta_r'] - st['bicerano']) / st['eta_r_se']:+.1f} SE); "
                + (f"against Pe {st['next_Pe']:g}: {st['low_diff_se']:+.1f} SE, {verdict}"
                   if st["plateau"] is not None else verdict)
                + f"; end solid-like colloids up to {st['solid']:.3f}"
                + (f", the first start to crystallise at t = {st['onset']:.0f}"
                   if np.isfinite(st["onset"]) else "")
                + (" (a start crystallised: not the fluid's eta0)" if st["solid"] > CRYSTALLISED
                   else ""))
    ax = fig.axes(figsize=(8, 4.2))
    x = np.linspace(0, 0.62, 200)
    for (name, fn), ls in zip(EMPIRICAL.items(), ("-", "--", "-.", ":")):
        ax.semilogy(x, fn(x), color="0.4", ls=ls, lw=1, label=name)
    for L, colour in ((20, "C0"), (10, "C3")):
        for plateau, marker, what in ((True, "o", "plateau"), (False, "^", "lower bound"),
                                      (None, "s", "Pe 0.1, no plateau test")):
            sel = [st for st in states if st["L"] == L and st["plateau"] is plateau]
            if sel:
                ax.errorbar([st["phi"] for st in sel], [st["eta_r"] for st in sel],
                            yerr=[st["eta_r_se"] for st in sel], fmt=marker, color=colour,
                            mfc=colour if plateau else "none", ms=6, capsize=2,
                            label=f"DPD-ROT, L = {L:g}: {what}")
    ax.set_xlabel("phi")
    ax.set_ylabel("eta0_r")
    ax.set_title("Zero-shear viscosity (paper Fig. 4): " + regime(points) + "; open: no plateau",
                 fontsize=8)
    mark_clipped_error_bars(ax)
    legend_outside(ax)
    for q in points:
        fig.say(f"L = {q['L']:g}, phi {q['phi']:.3f}, Pe {q['Pe']:g}: N1 = {q['N1'].mean:+.4f} +- "
                f"{q['N1'].sem:.4f}, N2 = {q['N2'].mean:+.4f} +- {q['N2'].sem:.4f} "
                f"(Psi1 = N1 / gdot^2 = {q['N1'].mean / q['gdot']**2:.4g} +- "
                f"{q['N1'].sem / q['gdot']**2:.3g})")
    columns = ["L", "phi", "phi_nominal", "Pe", "starts", "time_units", "eta_r", "eta_r_se",
               "start_spread", "lowest_Pe", "plateau_diff_se", "plateau", "bicerano",
               "shear_rate", "N1", "N1_se", "N2", "N2_se", "core_hours", "max_solid_like"]
    rows = []
    for q in points:
        st = next(st for st in states if st["L"] == q["L"] and st["phi_nominal"] == q["phi_nominal"])
        lowest = st["Pe"] == q["Pe"]
        rows.append((q["L"], q["phi"], q["phi_nominal"], q["Pe"], q["starts"], q["time"],
                     q["eta_r"], q["eta_r_se"], q["spread"], int(lowest),
                     st["low_diff_se"] if lowest else np.nan,
                     int(st["plateau"]) if lowest and st["plateau"] is not None else -1,
                     float(bicerano(q["phi"])), q["gdot"], q["N1"].mean, q["N1"].sem,
                     q["N2"].mean, q["N2"].sem, q["core_hours"], q["solid"]))
    fig.save(columns, rows, fmt=["g", ".5f", "g", "g", "d", "d", ".5g", ".3g", ".3g", "d",
                                 ".2f", "d", ".5g", ".6g", ".5g", ".3g", ".5g", ".3g", ".3f",
                                 ".3f"])
    return points, states


def main(run_dir=".", mode="quick", zero_shear_dir=None):
    run = Path(run_dir)
    cases = lees_edwards_cases(run)
    solvent = [c for c in cases if c["nc"] == 0]
    if not solvent:
        raise SystemExit("fig04: no solvent case (phi = 0) in cases.txt")
    # each suspension is divided by the solvent of its own series (gammaS = 0 changes the
    # solvent too) and step, else of its series
    solvent_of = {}
    for c in reversed(solvent):
        solvent_of[(c["series"], c["dt"])] = solvent_of[c["series"]] = c
    sol = solvent[0]
    fig = Figure(run, "fig04", f"Figure 4: Lees-Edwards viscosity, L = {sol['L']:g}")
    for c in solvent:
        fig.say(f"{c['series']} solvent eta_s = {c['eta']:.3f} +- {c['eta_se']:.3f} (dt {c['dt']:g}, "
              f"gdot {c['gdot']:.3g}, {c['time']} time units, kT {c['t_sol']})")
    rows = []
    for c in cases:
        if c["nc"] == 0:
            continue
        own = SOLVENT_SERIES.get(c["series"], c["series"])
        ref_sol = solvent_of.get((own, c["dt"]), solvent_of.get(own))
        if ref_sol is None:
            raise SystemExit(f"fig04: no solvent case of series {c['series']}")
        c["eta_r"], c["eta_r_se"] = ratio_error(c["eta"], c["eta_se"], ref_sol["eta"],
                                                ref_sol["eta_se"])
        # the volume fraction of the measured hydrodynamic radius (the drag radius)
        c["phi_h"] = c["phi"] * (R_HYDRO / R_COLLOID) ** 3
        c["phi_h_se"] = 3 * c["phi_h"] * R_HYDRO_SE / R_HYDRO
        ref = float(bicerano(c["phi"]))
        c["bicerano"] = ref
        c["dev"] = c["eta_r"] / ref - 1
        fig.say(f"{c['series']} phi = {c['phi']:.3f} (phi/phi_m {c['phi'] / PHI_M:.3f}; "
              f"hydrodynamic {c['phi_h']:.3f} +- {c['phi_h_se']:.3f}) "
              f"Pe {c['Pe']:g} dt {c['dt']:g}: eta_r = {c['eta_r']:.3f} +- {c['eta_r_se']:.3f}; "
              f"Bicerano {ref:.3f} ({100 * c['dev']:+.1f} %, "
              f"{(c['eta_r'] - ref) / c['eta_r_se']:+.1f} SE); kT solvent {c['t_sol']}, "
              f"colloid {c['t_col']}" +
              ("" if c["asym"] is None else
               f"; (p_xy - p_yx)/gdot = {c['asym'].mean / c['gdot']:.3f} +- "
               f"{c['asym'].sem / c['gdot']:.3f}"))
        c["eta_ref"] = ref_sol["eta"]
        steady_state(fig, c, ref_sol["eta"])
        rows.append(c)

    ax = fig.axes(figsize=(8.5, 4.2))
    x = np.linspace(0, 0.95 * PHI_M, 200)
    for (name, fn), ls in zip(EMPIRICAL.items(), ("-", "--", "-.", ":")):
        ax.semilogy(x, fn(x), "k" + ls, lw=1, label=name)
    # the first case of each (series, phi) is its point; later ones check Pe or dt
    seen = set()
    for c in rows:
        key = (c["series"], round(c["phi"], 3))
        c["main"] = key not in seen
        seen.add(key)
    for series, marker in MARKERS.items():
        for main, style in ((True, dict(fmt=marker, label=LABELS[series])),
                            (False, dict(fmt=marker, mfc="none", label=f"{series}: Pe / dt checks"))):
            pts = [c for c in rows if c["series"] == series and c["main"] == main]
            if pts:
                ax.errorbar([c["phi"] for c in pts], [c["eta_r"] for c in pts],
                            yerr=[c["eta_r_se"] for c in pts], ms=5, capsize=2, **style)
    if zero_shear_dir and (Path(zero_shear_dir) / "fig04_flow_curves.csv").exists():
        # eta0_r where the flow curve reaches its plateau, else the lowest Pe's value as a
        # lower bound
        fits = read_csv(Path(zero_shear_dir) / "fig04_flow_curves.csv")
        phi = np.asarray(fits["phi"], dtype=float)
        plateau = np.asarray(fits["plateau"], dtype=float) == 1
        for sel, x, y, e, style in (
                (plateau, phi, fits["eta0_r"], fits["eta0_r_se"],
                 dict(fmt="*", ms=10, label="rot: eta0_r, Cross fit (plateau reached)")),
                (~plateau, phi, fits["lowest_Pe_eta_r"], fits["lowest_Pe_eta_r_se"],
                 dict(fmt="^", ms=7, mfc="none", label="rot: lower bound (Pe 0.25; no plateau)"))):
            if sel.any():
                ax.errorbar(x[sel], np.asarray(y, dtype=float)[sel],
                            yerr=np.asarray(e, dtype=float)[sel], capsize=2, color="k", **style)
    ax.set_xlabel("phi (the paper's axis; the laws with phi_m = 0.65)")
    ax.set_ylabel("relative viscosity (at the Pe of fig04.csv)")
    ax.set_title(f"Relative viscosity (cf. paper Fig. 4), {mode}: {regime(rows)}", fontsize=8)
    mark_clipped_error_bars(ax)
    legend_outside(ax)
    columns = ["series", "phi", "phi_over_phim", "Pe", "shear_rate", "dt", "L", "time_units",
               "eta", "eta_se", "eta_r", "eta_r_se", "bicerano", "deviation", "main",
               "phi_hydro", "phi_hydro_se", "drift", "drift_se", "profile_slope",
               "profile_slope_se", "p_linear", "band_core", "band_core_se", "q6_over_random",
               "strings_x"]
    table = [(c["series"], 0, 0, c["Pe"], c["gdot"], c["dt"], c["L"], c["time"], c["eta"],
              c["eta_se"], 1, 0, 1, 0, 1, 0, 0) + (np.nan,) * 9 for c in solvent]
    table += [(c["series"], c["phi"], c["phi"] / PHI_M, c["Pe"], c["gdot"], c["dt"], c["L"],
               c["time"], c["eta"], c["eta_se"], c["eta_r"], c["eta_r_se"], c["bicerano"],
               c["dev"], int(c["main"]), c["phi_h"], c["phi_h_se"], c["drift"], c["drift_se"],
               c["rate"], c["rate_se"], c["p_linear"], c["band_core"], c["band_core_se"], c["q6"],
               c["strings_x"]) for c in rows]
    fig.save(columns, table, fmt=["s", ".5f", ".5f", "g", ".6g", "g", "g", "d", ".5g", ".3g",
                                  ".5g", ".3g", ".5g", ".4f", "d", ".5f", ".5f", ".4f", ".3g",
                                  ".4f", ".3g", ".3g", ".3g", ".3g", ".3g", ".3g"])
    zero_shear(run, rows)
    decomposition(fig, rows)

    # the plateau and step checks: the same (series, phi) at two neighbouring Pe, or at
    # two steps
    for c in rows:
        for d in rows:
            same = c["series"] == d["series"] and abs(c["phi"] - d["phi"]) < 1e-3 and c is not d
            higher = [e["Pe"] for e in rows if e["series"] == c["series"] and e["dt"] == c["dt"]
                      and abs(e["phi"] - c["phi"]) < 1e-3 and e["Pe"] > c["Pe"]]
            pe_pair = c["dt"] == d["dt"] and bool(higher) and d["Pe"] == min(higher)
            dt_pair = c["Pe"] == d["Pe"] and c["dt"] < d["dt"]
            if same and (pe_pair or dt_pair):
                what = "Pe" if pe_pair else "dt"
                diff = c["eta_r"] - d["eta_r"]
                se = np.hypot(c["eta_r_se"], d["eta_r_se"])
                fig.say(f"check {what}: {c['series']} phi {c['phi']:.3f}: "
                      f"{what} {c[what]:g} -> {c['eta_r']:.3f}, {what} {d[what]:g} -> "
                      f"{d['eta_r']:.3f}: difference {diff:+.3f} +- {se:.3f} ({diff / se:+.1f} SE)")
    fig.say("paper: with rotation eta_r follows the empirical curves up to phi ~ 0.6; "
            "without it (gammaS = 0) it is wrong from phi ~ 0.2")
    return sol, rows


if __name__ == "__main__":
    main(*arguments())
