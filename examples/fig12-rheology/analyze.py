#!/usr/bin/python3
"""Figures 12-14 (Couette series): the relative viscosity against Pe at phi = 0.3 and 0.5
(fig12, with a Cross fit giving eta0_r), the normalised normal-stress coefficients
Psi1/Psi01 and Psi2/Psi02 against lambda0 gdot, lambda0 = Psi01 / (2 eta0_r eta_s) (fig13),
and N1, N2 in units of eta_s gdot against Pe (fig14). eta from p_yx, N1 = S_xx - S_yy and
N2 = S_yy - S_zz from the diagonal (dpdrot.rheology.lees_edwards_cases); eta_r = eta /
eta(solvent case of the run). Prints the paper's claims and Stokesian dynamics' signs
against the measured values; a sign or plateau is called only beyond 3 SE."""

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))
from dpdrot import BlockStats, combine_replicas, mean_sem, ratio_error, read_csv  # noqa: E402
from dpdrot.figure import (Figure, arguments, legend_outside,  # noqa: E402
                           mark_clipped_error_bars, regime)
from dpdrot.rheology import (CRYSTALLISED, bicerano, cross_fit, end_crystallinity,  # noqa: E402
                             end_state, lees_edwards_cases,
                             poiseuille_local_rheology, steady_state_drift, zero_shear_law)

from dpdrot.params import D0, ETA_S, R_COLLOID, SOLVENT_DENSITY  # noqa: E402

# the zero-shear plateau of the normal-stress coefficients: the points at or below this Pe
PE_PLATEAU = 1.0
MARKERS = {0.3: "o", 0.5: "s"}


def _or_nan(value):
    return np.nan if value is None else value


def sign_word(mean, se):
    if abs(mean) < 3 * se:
        return "undecided"
    return "> 0" if mean > 0 else "< 0"


def weighted_mean(values, errors):
    w = 1 / np.asarray(errors, dtype=float) ** 2
    return float(np.sum(w * values) / np.sum(w)), float(1 / np.sqrt(np.sum(w)))


def reduce(run):
    cases = lees_edwards_cases(run)
    solvent = [c for c in cases if c["nc"] == 0]
    if not solvent:
        raise SystemExit("fig12: no solvent case (phi = 0) in cases.txt")
    sol = solvent[0]
    rows = []
    for c in cases:
        if c["nc"] == 0 and c is not sol:
            continue
        c["eta_r"], c["eta_r_se"] = ((1.0, 0.0) if c is sol else
                                     ratio_error(c["eta"], c["eta_se"], sol["eta"], sol["eta_se"]))
        scale = sol["eta"] * c["gdot"]
        for k in ("N1", "N2"):
            c[k + "_r"], c[k + "_r_se"] = c[k].mean / scale, c[k].sem / scale
            c["Psi" + k[1]], c["Psi" + k[1] + "_se"] = (c[k].mean / c["gdot"] ** 2,
                                                       c[k].sem / c["gdot"] ** 2)
        c["phi_nominal"] = round(c["phi"], 1)
        c["drift"], c["drift_se"] = steady_state_drift(c["eta_series"] / sol["eta"])
        if c is not sol:
            rows.append(c)
    # replicas (independent builds of one phi, Pe, dt) combine into one point
    groups = {}
    for c in rows:
        groups.setdefault((c["phi_nominal"], c["Pe"], c["dt"]), []).append(c)
    rows = [reps[0] if len(reps) == 1 else merge_replicas(reps) for reps in groups.values()]
    rows.sort(key=lambda c: (c["phi_nominal"], c["dt"], c["Pe"]))
    return sol, rows


def merge_replicas(reps):
    """One case from independent replicas: each number's mean over them, with the error of
    stats.combine_replicas (the replicas' spread from three on, never below their own)."""
    merged = dict(reps[0], replicas=reps, time=sum(r["time"] for r in reps))
    for k in ("eta_r", "N1_r", "N2_r", "Psi1", "Psi2", "drift"):
        s = combine_replicas([BlockStats(r[k], r[k + "_se"], 1) for r in reps])
        merged[k], merged[k + "_se"] = s.mean, s.sem
    for k in ("t_sol", "t_col"):
        merged[k] = combine_replicas([r[k] for r in reps])
    return merged


def low_pe_normal_stresses(low_pe_csv, eta_s):
    """Figure 4's paper-regime Couette points (fig04_low_pe.csv: L = 20, Pe 0.05-0.2, their
    starts combined) as Figures 13-14 read them: per phi, dicts of Pe, N1_r, N2_r (in eta_s
    gdot) and Psi1, Psi2 (N / gdot^2) with errors; {} without the file."""
    if not low_pe_csv or not Path(low_pe_csv).exists():
        return {}
    t = read_csv(low_pe_csv)
    out = {}
    for k in range(len(t["phi"])):
        if float(t["L"][k]) != 20 or not np.isfinite(float(t["N1"][k])):
            continue
        gdot = float(t["shear_rate"][k])
        row = dict(Pe=float(t["Pe"][k]), gdot=gdot, starts=int(float(t["starts"][k])))
        for n in ("N1", "N2"):
            mean, se = float(t[n][k]), float(t[n + "_se"][k])
            row[n + "_r"], row[n + "_r_se"] = mean / (eta_s * gdot), se / (eta_s * gdot)
            row["Psi" + n[1]], row["Psi" + n[1] + "_se"] = mean / gdot**2, se / gdot**2
        out.setdefault(round(float(t["phi_nominal"][k]), 1), []).append(row)
    return {phi: sorted(rows, key=lambda r: r["Pe"]) for phi, rows in out.items()}


def model_zero_shear_law(fig, low_pe_csv):
    """The model's own eta0_r(phi) for the superposition shift (rather than an empirical
    law): rheology.zero_shear_law fitted to Figure 4's paper-regime points that passed
    their plateau test (fig04_low_pe.csv of examples/fig04-viscosity/study.py low-pe);
    Bicerano's law, said so, when that file or two such points are missing."""
    if low_pe_csv and Path(low_pe_csv).exists():
        t = read_csv(low_pe_csv)
        keep = ((np.asarray(t["lowest_Pe"], dtype=float) == 1)
                & (np.asarray(t["plateau"], dtype=float) == 1))
        if keep.sum() >= 2:
            phi, eta, se = (np.asarray(t[k], dtype=float)[keep] for k in ("phi", "eta_r", "eta_r_se"))
            law, phi_m, phi_m_se, chi2 = zero_shear_law(phi, eta, se)
            fig.say(f"superposition shift: the model's own eta0_r(phi), Krieger-Dougherty fitted "
                    f"to {keep.sum()} plateau points of {low_pe_csv}: phi_m = {phi_m:.4f} +- "
                    f"{phi_m_se:.4f}, chi2/dof {chi2:.2f}")
            return law
    fig.say("superposition shift: Bicerano's eta0_r(phi) (no model zero-shear fit available: "
            "run examples/fig04-viscosity/study.py low-pe)")
    return bicerano


def poiseuille_series(fig, ax, rpf_dir, couette, eta0=bicerano):
    """Figure 12's Poiseuille series from the recorded reverse-Poiseuille profiles of
    Figures 9-11 (their CSVs in rpf_dir: fig09.csv phi(s), fig10.csv u_x(s), fig10_stress.csv
    N1(s), N2(s), fig11.csv the cases and the solvent's viscosity): per channel, the local
    eta_r against the local Pe (direct) and shifted onto phi_ref, the Couette volume
    fraction nearest the channel's bulk phi (rheology.superposition_shift with the zero-shear
    law eta0: Bicerano's, or the model's own from model_zero_shear_law); the shifted points' mean deviation from that Couette curve (log-log
    interpolation, inside its Pe range); the local N1, N2 / (eta_s gdot) and the shifted
    coefficients Psi a_phi^2 in Brownian units (Psi D0 / (eta_s R^2) = N_r / Pe) at
    Pe / a_phi. couette maps each Couette phi to its points. Returns the rows of
    fig12_poiseuille.csv."""
    rpf = Path(rpf_dir)
    f9, f10, f11 = (read_csv(rpf / f"fig{n}.csv") for n in ("09", "10", "11"))
    stress = read_csv(rpf / "fig10_stress.csv") if (rpf / "fig10_stress.csv").exists() else None
    cases = [(float(p), float(a)) for p, a in zip(f11["phi"], f11["accel"])]
    solvent = [float(e) for (p, _), e in zip(cases, f11["eta"]) if p == 0]
    eta_s = solvent[0] if solvent else ETA_S
    fig.say(f"Poiseuille series from {rpf}: eta_s {eta_s:.3f} (the channel's solvent)")
    out, deviations = [], {}
    for phi, accel in cases:
        if phi == 0:
            continue
        phi_ref = min(couette, key=lambda f: abs(f - phi))
        c_pe = np.log([c["Pe"] for c in couette[phi_ref]])
        c_eta = np.log([c["eta_r"] for c in couette[phi_ref]])

        def pick(table, column):
            keep = ((np.abs(np.asarray(table["phi"], dtype=float) - phi) < 1e-3)
                    & (np.asarray(table["accel"], dtype=float) == accel))
            return np.asarray(table[column], dtype=float)[keep]

        s, u, u_se = pick(f10, "s"), pick(f10, "u_x"), pick(f10, "se")
        half = s.max() + 0.5 * np.mean(np.diff(s))
        phi_s = phi * np.interp(s, pick(f9, "s_over_H") * 2 * half, pick(f9, "phi_over_bulk"))
        law = eta0
        if max(phi_s.max(), phi_ref) >= getattr(eta0, "phi_m", np.inf):
            # the fitted law diverges inside this channel's range: it cannot shift it
            fig.say(f"phi {phi:g}, accel {accel:g}: the model's zero-shear law diverges at "
                    f"phi_m {eta0.phi_m:.3f}, within the channel's phi (up to {phi_s.max():.3f}) "
                    "or its Couette phi; this channel is shifted with Bicerano's law")
            law = bicerano
        loc = poiseuille_local_rheology(s, u, u_se, phi_s, half, SOLVENT_DENSITY, accel, eta_s,
                                        D0, R_COLLOID, margin=half / 4, phi_ref=phi_ref,
                                        eta0=law)
        normal = {}
        for k in ("N1", "N2"):
            if stress is None:
                normal[k] = (np.full(loc["s"].size, np.nan),) * 2
                continue
            scale = eta_s * loc["rate"]
            normal[k] = tuple(np.interp(loc["s"], pick(stress, "s"), pick(stress, col)) / scale
                              for col in (k, k + "_se"))
        a2 = loc["a_phi"] ** 2
        psi = {k: (normal[k][0] / loc["Pe"] * a2, normal[k][1] / loc["Pe"] * a2)
               for k in normal}
        label = f"RPF phi {phi:.2f}, accel {accel:g}"
        ax.errorbar(loc["Pe"], loc["eta_r"], yerr=loc["eta_r_se"], fmt="v", mfc="none", ms=4,
                    capsize=1, label=f"{label} (direct)")
        ax.errorbar(loc["Pe_shifted"], loc["eta_r_shifted"], yerr=loc["eta_r_shifted_se"],
                    fmt="^", ms=4, capsize=1, label=f"{label} (shifted to phi {phi_ref:g})")
        inside = (np.log(loc["Pe_shifted"]) >= c_pe.min()) & (np.log(loc["Pe_shifted"]) <= c_pe.max())
        if inside.any():
            ref = np.exp(np.interp(np.log(loc["Pe_shifted"][inside]), c_pe, c_eta))
            deviations.setdefault(phi_ref, []).extend(loc["eta_r_shifted"][inside] / ref - 1)
        fig.say(f"{label}: local Pe {loc['Pe'].min():.2g}-{loc['Pe'].max():.2g}, phi "
                f"{loc['phi'].min():.3f}-{loc['phi'].max():.3f}, eta_r "
                f"{loc['eta_r'].min():.2f}-{loc['eta_r'].max():.2f}; a_phi onto phi {phi_ref:g} "
                f"{loc['a_phi'].min():.2f}-{loc['a_phi'].max():.2f}; N1/(eta_s gdot) mean "
                f"{np.nanmean(normal['N1'][0]):+.2f}, N2/(eta_s gdot) mean "
                f"{np.nanmean(normal['N2'][0]):+.2f}")
        out += [(phi, phi_ref, accel, *vals) for vals in
                zip(loc["s"], loc["phi"], loc["Pe"], loc["eta_r"], loc["eta_r_se"],
                    loc["a_phi"], loc["Pe_shifted"], loc["eta_r_shifted"],
                    loc["eta_r_shifted_se"], *normal["N1"], *normal["N2"], *psi["N1"],
                    *psi["N2"])]
    for phi_ref, dev in sorted(deviations.items()):
        mean, se = mean_sem(dev) if len(dev) > 1 else (dev[0], np.nan)
        fig.say(f"paper: the superposed Poiseuille points continue the Couette ones: mean "
                f"deviation from the Couette phi {phi_ref:g} curve {100 * mean:+.1f} % +- "
                f"{100 * se:.1f} % ({len(dev)} points, neighbours correlated)")
    return out


POISEUILLE_COLUMNS = ["phi_bulk", "phi_ref", "accel", "s", "phi", "Pe", "eta_r", "eta_r_se",
                      "a_phi", "Pe_shifted", "eta_r_shifted", "eta_r_shifted_se", "N1_r",
                      "N1_r_se", "N2_r", "N2_r_se", "Psi1_shifted", "Psi1_shifted_se",
                      "Psi2_shifted", "Psi2_shifted_se"]


def main(run_dir=".", mode="quick", rpf_dir=None, low_pe_csv=None):
    run = Path(run_dir)
    sol, rows = reduce(run)
    # each (phi, Pe) at its smallest step (the step checks at high Pe are the better
    # points); the other steps are compared with it below
    best = {}
    for c in rows:
        key = (c["phi_nominal"], c["Pe"])
        if key not in best or c["dt"] < best[key]["dt"]:
            best[key] = c
    main_rows = sorted(best.values(), key=lambda c: (c["phi_nominal"], c["Pe"]))
    phis = sorted({c["phi_nominal"] for c in rows})

    # fig12: shear thinning
    fig = Figure(run, "fig12", "Figure 12: relative viscosity against Pe (Lees-Edwards Couette)")
    fig.say(f"solvent eta_s = {sol['eta']:.3f} +- {sol['eta_se']:.3f} (Pe {sol['Pe']:g}, "
            f"{sol['time']} time units); a Newtonian fluid: N1/(eta_s gdot) = "
            f"{sol['N1_r']:+.3f} +- {sol['N1_r_se']:.3f}, N2/(eta_s gdot) = {sol['N2_r']:+.3f} +- "
            f"{sol['N2_r_se']:.3f} (0 expected); kT {sol['t_sol']}")
    ax = fig.axes(figsize=(9.5, 4.6))
    plateau = {}
    for phi in phis:
        pts = [c for c in main_rows if c["phi_nominal"] == phi]
        for c in pts:
            drift, drift_se = c["drift"], c["drift_se"]
            if "replicas" in c:
                reps = c["replicas"]
                own = np.sqrt(sum(r["eta_r_se"] ** 2 for r in reps)) / len(reps)
                fig.say(f"phi {c['phi']:.3f} Pe {c['Pe']:g}: {len(reps)} independent builds: "
                        "eta_r " + ", ".join(f"{r['eta_r']:.2f}" for r in reps) +
                        f"; N1/(eta_s gdot) " + ", ".join(f"{r['N1_r']:+.2f}" for r in reps) +
                        f"; N2/(eta_s gdot) " + ", ".join(f"{r['N2_r']:+.2f}" for r in reps) +
                        f"; eta_r spread SE {np.std([r['eta_r'] for r in reps], ddof=1) / np.sqrt(len(reps)):.2f}"
                        f" against the runs' own {own:.2f}")
            fig.say(f"phi {c['phi']:.3f} Pe {c['Pe']:g}: eta_r drift, last quarter - first: "
                    f"{drift:+.2f} +- {drift_se:.2f} ({drift / drift_se:+.1f} SE)" +
                    (" NOT STEADY" if abs(drift) > 3 * drift_se else ""))
            c["end"] = end_state(c)
            c["solid"] = end_crystallinity(c)
            if c["end"] is not None:
                fig.say(f"phi {c['phi']:.3f} Pe {c['Pe']:g}: end state: x-strings "
                        f"{c['end'][0]:.2f} of the colloids (z-strings {c['end'][1]:.2f}), "
                        f"Q6 / random {c['end'][2]:.1f}, solid-like {c['solid']:.3f}"
                        + (" (crystallised: not the fluid's viscosity)"
                           if c["solid"] > CRYSTALLISED else ""))
            fig.say(f"phi {c['phi']:.3f} Pe {c['Pe']:g} (gdot {c['gdot']:.4g}, gdot dt "
                    f"{c['gdot'] * c['dt']:.2g}, {c['time']} t.u.): eta_r = {c['eta_r']:.3f} +- "
                    f"{c['eta_r_se']:.3f}; N1/(eta_s gdot) = {c['N1_r']:+.2f} +- {c['N1_r_se']:.2f}, "
                    f"N2/(eta_s gdot) = {c['N2_r']:+.2f} +- {c['N2_r_se']:.2f}; kT solvent "
                    f"{c['t_sol']}, colloid {c['t_col']}")
        pe = np.array([c["Pe"] for c in pts])
        eta = np.array([c["eta_r"] for c in pts])
        se = np.array([c["eta_r_se"] for c in pts])
        ax.errorbar(pe, eta, yerr=se, fmt=MARKERS.get(phi, "^"), ms=5, capsize=2,
                    label=f"phi = {phi:g}")
        ax.axhline(float(bicerano(phi)), ls=":", color="grey", lw=1)
        first, last = pts[0], pts[-1]
        drop = first["eta_r"] - last["eta_r"]
        drop_se = np.hypot(first["eta_r_se"], last["eta_r_se"])
        fig.say(f"phi {phi:g}: eta_r falls by {drop:.3f} +- {drop_se:.3f} ({drop / drop_se:+.1f} SE) "
                f"from Pe {first['Pe']:g} to {last['Pe']:g}, a factor "
                f"{first['eta_r'] / last['eta_r']:.2f}; Bicerano's zero-shear value {float(bicerano(phi)):.3f}")
        # the plateau is reached when the two lowest Pe agree within 2 SE
        reached = True
        if len(pts) >= 2:
            d = first["eta_r"] - pts[1]["eta_r"]
            dse = np.hypot(first["eta_r_se"], pts[1]["eta_r_se"])
            reached = abs(d) < 2 * dse
            fig.say(f"phi {phi:g}: low-Pe plateau test Pe {first['Pe']:g} vs {pts[1]['Pe']:g}: "
                    f"difference {d:+.3f} +- {dse:.3f} ({d / dse:+.1f} SE): plateau "
                    + ("reached" if reached else "NOT reached"))
        fit = cross_fit(pe, eta, se)
        if fit is not None:
            (eta0, eta_inf, pe_c, m), (d0, dinf, dpc, dm) = fit
            x = np.geomspace(pe.min(), pe.max(), 100)
            ax.semilogx(x, eta_inf + (eta0 - eta_inf) / (1 + (x / pe_c) ** m), "-", lw=0.8,
                        color="k")
            fig.say(f"phi {phi:g}: Cross fit eta_inf {eta_inf:.3f} +- {dinf:.3f}, Pe_c {pe_c:.3g} "
                    f"+- {dpc:.2g}, m {m:.2f} +- {dm:.2f}")
            if reached:
                plateau[phi] = (eta0, d0)
                fig.compare(f"phi {phi:g}: Cross fit eta0_r", eta0, float(bicerano(phi)), d0,
                            what="Bicerano")
            else:
                fig.say(f"phi {phi:g}: no zero-shear plateau within the data (the Cross fit's "
                        f"eta0_r {eta0:.1f} +- {d0:.1f} is an extrapolation): eta0_r >= "
                        f"{first['eta_r']:.2f} +- {first['eta_r_se']:.2f}, the lowest-Pe value "
                        f"(Bicerano {float(bicerano(phi)):.3f})")
        if phi not in plateau:
            # lambda0 then uses the lowest-Pe viscosity (a lower bound of eta0)
            plateau[phi] = (first["eta_r"], first["eta_r_se"])
    for c in rows:
        twins = [d for d in rows if d is not c and d["phi_nominal"] == c["phi_nominal"]
                 and d["Pe"] == c["Pe"] and d["dt"] > c["dt"]]
        for d in twins:
            diff, dse = c["eta_r"] - d["eta_r"], np.hypot(c["eta_r_se"], d["eta_r_se"])
            n1 = c["N1_r"] - d["N1_r"], np.hypot(c["N1_r_se"], d["N1_r_se"])
            fig.say(f"step check phi {c['phi_nominal']:g} Pe {c['Pe']:g}: dt {c['dt']:g} -> eta_r "
                    f"{c['eta_r']:.3f}, dt {d['dt']:g} -> {d['eta_r']:.3f} ({diff / dse:+.1f} SE); "
                    f"N1/(eta_s gdot) difference {n1[0]:+.2f} +- {n1[1]:.2f}; kT solvent "
                    f"{c['t_sol']} vs {d['t_sol']}")
    poiseuille = []
    if rpf_dir and (Path(rpf_dir) / "fig11.csv").exists():
        couette = {phi: [c for c in main_rows if c["phi_nominal"] == phi] for phi in phis}
        poiseuille = poiseuille_series(fig, ax, rpf_dir, couette,
                                       model_zero_shear_law(fig, low_pe_csv))
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("Pe")
    ax.set_ylabel("relative viscosity eta_r")
    ax.set_title(f"Shear thinning (cf. paper Fig. 12), {mode}: {regime(rows)}; dotted: "
                 "Bicerano", fontsize=8)
    # the range of the values (an unresolved error bar near a channel's centreline would
    # otherwise set it)
    values = [c["eta_r"] for c in rows] + [r[POISEUILLE_COLUMNS.index(k)] for r in poiseuille
                                           for k in ("eta_r", "eta_r_shifted")]
    ax.set_ylim(0.7 * min(values), 1.5 * max(values))
    mark_clipped_error_bars(ax)
    legend_outside(ax, fontsize=6)
    fig.say("paper: strong shear thinning with a low-Pe plateau at phi ~ 0.5, slight "
            "thinning at phi ~ 0.3")
    columns = ["phi", "Pe", "shear_rate", "dt", "time_units", "eta_r", "eta_r_se", "N1_r",
               "N1_r_se", "N2_r", "N2_r_se", "Psi1", "Psi1_se", "Psi2", "Psi2_se", "T_sol",
               "T_col", "drift", "drift_se", "x_strings", "z_strings", "q6_ratio", "solid_like"]
    table = [(0.0, sol["Pe"], sol["gdot"], sol["dt"], sol["time"], 1.0, 0.0, sol["N1_r"],
              sol["N1_r_se"], sol["N2_r"], sol["N2_r_se"], sol["Psi1"], sol["Psi1_se"],
              sol["Psi2"], sol["Psi2_se"], sol["t_sol"].mean, 0.0, 0.0, 0.0, *[np.nan] * 4)]
    table += [(c["phi"], c["Pe"], c["gdot"], c["dt"], c["time"], c["eta_r"], c["eta_r_se"],
              c["N1_r"], c["N1_r_se"], c["N2_r"], c["N2_r_se"], c["Psi1"], c["Psi1_se"],
              c["Psi2"], c["Psi2_se"], c["t_sol"].mean, c["t_col"].mean,
              c["drift"], c["drift_se"], *(end_state(c) or [np.nan] * 3),
              _or_nan(c["solid"] if "solid" in c else end_crystallinity(c))) for c in rows]
    fig.save(columns, table)
    if poiseuille:
        fig.table("poiseuille", POISEUILLE_COLUMNS, poiseuille)

    # fig13: the normal-stress coefficients and their zero-shear plateaus. A plateau Psi0 is
    # defined when the points at Pe <= PE_PLATEAU agree with one value (chi-squared p >=
    # 0.01) that differs from 0 beyond 3 SE; the normalised Psi/Psi0 against lambda0 gdot
    # (lambda0 = Psi10 / (2 eta0_r eta_s)) needs both plateaus of a phi. Otherwise the
    # coefficients are shown in Brownian units, Psi D0 / (eta_s R^2) = N / (eta_s gdot Pe),
    # against Pe, and the plateau reported undefined.
    from scipy.stats import chi2
    fig = Figure(run, "fig13", "Figure 13: normal-stress coefficients and their plateaus")
    axes = fig.axes(ncols=2, figsize=(12.5, 3.8))
    table13 = []
    paper_box = low_pe_normal_stresses(low_pe_csv, sol["eta"])
    for phi in phis:
        pts = [c for c in main_rows if c["phi_nominal"] == phi]
        # the plateau from the paper's regime (L = 20, Pe <= 0.2) where it has run
        low = paper_box.get(phi) or [c for c in pts if c["Pe"] <= PE_PLATEAU]
        if phi in paper_box:
            fig.say(f"phi {phi:g}: the Psi plateau from Figure 4's L = 20 runs at Pe "
                    + ", ".join(f"{r['Pe']:g}" for r in low))
        psi0 = {}
        for k in ("1", "2"):
            if len(low) == 0:
                fig.say(f"phi {phi:g}: Psi{k}0 undefined (no point at Pe <= {PE_PLATEAU:g})")
                continue
            values = np.array([c["Psi" + k] for c in low])
            errors = np.array([c["Psi" + k + "_se"] for c in low])
            mean, se = weighted_mean(values, errors)
            p = (float(chi2.sf(np.sum(((values - mean) / errors) ** 2), len(low) - 1))
                 if len(low) > 1 else 1.0)
            nonzero, flat = abs(mean) >= 3 * se, p >= 0.01
            top = max(c["Pe"] for c in low)
            fig.say(f"phi {phi:g}: Psi{k} at Pe <= {top:g} ({len(low)} points): weighted "
                    f"mean {mean:.4g} +- {se:.2g} ({mean / se:+.1f} SE), agreement p = {p:.2g}: "
                    + ("plateau defined" if nonzero and flat else "plateau UNDEFINED (" +
                       ("the points disagree: no plateau" if not flat else
                        "not distinct from 0 within the noise") + ")"))
            if nonzero and flat:
                psi0[k] = (mean, se)
        for k, ax in zip(("1", "2"), axes):
            y = np.array([c["N" + k + "_r"] / c["Pe"] for c in pts])
            yse = np.array([c["N" + k + "_r_se"] / c["Pe"] for c in pts])
            ax.errorbar([c["Pe"] for c in pts], y, yerr=yse, fmt=MARKERS.get(phi, "^"), ms=5,
                        capsize=2, label=f"phi = {phi:g}")
            table13 += [(phi, int(k), c["Pe"], yi, si) for c, yi, si in zip(pts, y, yse)]
            if phi in paper_box:
                rows20 = paper_box[phi]
                y20 = np.array([r["N" + k + "_r"] / r["Pe"] for r in rows20])
                s20 = np.array([r["N" + k + "_r_se"] / r["Pe"] for r in rows20])
                ax.errorbar([r["Pe"] for r in rows20], y20, yerr=s20,
                            fmt=MARKERS.get(phi, "^"), mfc="none", ms=6, capsize=2,
                            color=ax.containers[-1].lines[0].get_color(),
                            label=f"phi = {phi:g}, L = 20 (Figure 4's low-Pe runs)")
                table13 += [(phi, int(k), r["Pe"], yi, si) for r, yi, si in zip(rows20, y20, s20)]
        if len(psi0) == 2:
            lam0 = psi0["1"][0] / (2 * plateau[phi][0] * sol["eta"])
            for k in ("1", "2"):
                ratio = ", ".join(f"{lam0 * c['gdot']:.3g}: {c['Psi' + k] / psi0[k][0]:.3f}"
                                  for c in pts)
                fig.say(f"phi {phi:g}: lambda0 = {lam0:.4g}; Psi{k}/Psi{k}0 at lambda0 gdot "
                        f"{ratio}")
        elif low:
            fig.say(f"phi {phi:g}: Psi/Psi0 against lambda0 gdot undefined (a plateau is "
                    "undefined); the coefficients are shown in Brownian units")
    # the Poiseuille channels' local coefficients, shifted onto their Couette phi
    # (Psi a_phi^2 at Pe / a_phi)
    channels = sorted({(r[0], r[2]) for r in poiseuille})
    col = {name: k for k, name in enumerate(POISEUILLE_COLUMNS)}
    for phi_bulk, accel in channels:
        pts = [r for r in poiseuille if (r[0], r[2]) == (phi_bulk, accel)]
        for k, ax in zip(("1", "2"), axes):
            ax.errorbar([r[col["Pe_shifted"]] for r in pts],
                        [r[col[f"Psi{k}_shifted"]] for r in pts],
                        yerr=[r[col[f"Psi{k}_shifted_se"]] for r in pts], fmt="^", mfc="none",
                        ms=4, capsize=1, label=f"RPF phi {phi_bulk:.2f}, accel {accel:g} "
                        f"(Psi a_phi^2, shifted to phi {pts[0][1]:g})")
            values = np.array([r[col[f"Psi{k}_shifted"]] for r in pts])
            errors = np.array([r[col[f"Psi{k}_shifted_se"]] for r in pts])
            if np.all(np.isfinite(errors)) and len(pts):
                mean, se = weighted_mean(values, errors)
                fig.say(f"RPF phi {phi_bulk:.2f}, accel {accel:g}: shifted Psi{k} a_phi^2 "
                        f"(Brownian units), weighted mean over the channel {mean:+.4g} +- "
                        f"{se:.2g} ({mean / se:+.1f} SE; neighbours correlated)")
    for k, ax in zip(("1", "2"), axes):
        ax.set_xscale("log")
        ax.set_yscale("symlog", linthresh=0.1)
        ax.axhline(0, color="grey", lw=0.8)
        ax.set_xlabel("Pe")
        ax.set_ylabel(f"Psi{k} D0 / (eta_s R^2) = N{k} / (eta_s gdot Pe)")
        ax.set_title(f"Psi{k} (cf. paper Fig. 13), {mode}: {regime(main_rows)}", fontsize=8)
        mark_clipped_error_bars(ax)
    if axes[-1].has_data():
        legend_outside(axes[-1], fontsize=7)
    fig.say("paper: Psi1/Psi01 and Psi2/Psi02 fall from a low-rate plateau with lambda0 gdot")
    fig.save(["phi", "coefficient", "Pe", "psi_brownian", "psi_brownian_se"], table13)

    # fig14: the normal stress differences in units of eta_s gdot
    fig = Figure(run, "fig14", "Figure 14: normal stress differences against Pe")
    axes = fig.axes(ncols=2, figsize=(11, 3.8))
    for phi in phis:
        pts = [c for c in main_rows if c["phi_nominal"] == phi]
        for k, ax in zip(("1", "2"), axes):
            ax.errorbar([c["Pe"] for c in pts], [c[f"N{k}_r"] for c in pts],
                        yerr=[c[f"N{k}_r_se"] for c in pts], fmt=MARKERS.get(phi, "^"), ms=5,
                        capsize=2, label=f"phi = {phi:g}")
            if phi in paper_box:
                rows20 = paper_box[phi]
                ax.errorbar([r["Pe"] for r in rows20], [r[f"N{k}_r"] for r in rows20],
                            yerr=[r[f"N{k}_r_se"] for r in rows20], fmt=MARKERS.get(phi, "^"),
                            mfc="none", ms=6, capsize=2,
                            color=ax.containers[-1].lines[0].get_color(),
                            label=f"phi = {phi:g}, L = 20 (Figure 4's low-Pe runs)")
            signs = ", ".join(f"Pe {c['Pe']:g}: {sign_word(c[f'N{k}_r'], c[f'N{k}_r_se'])}"
                              for c in pts)
            fig.say(f"phi {phi:g}: sign of N{k}: {signs}")
    for k, ax in zip(("1", "2"), axes):
        ax.set_xscale("log")
        ax.axhline(0, color="grey", lw=0.8)
        ax.set_xlabel("Pe")
        ax.set_ylabel(f"N{k} / (eta_s gdot)")
        ax.set_title(f"N{k} (cf. paper Fig. 14), {mode}: {regime(main_rows)}", fontsize=8)
    legend_outside(axes[-1], fontsize=8)
    fig.say("Stokesian dynamics (Foss & Brady 2000): N2 < 0 at every Pe, N1 > 0 for Pe < 10 "
            "and changing sign above; both small against eta_s gdot at low Pe")
    fig.save(["phi", "Pe", "N1_r", "N1_r_se", "N2_r", "N2_r_se"],
             [(c["phi"], c["Pe"], c["N1_r"], c["N1_r_se"], c["N2_r"], c["N2_r_se"])
              for c in main_rows])
    return sol, rows


if __name__ == "__main__":
    # optional third argument: a folder with the reverse-Poiseuille CSVs of Figures 9-11
    main(*arguments(), *sys.argv[3:5])
