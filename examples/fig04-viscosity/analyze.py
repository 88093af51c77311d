#!/usr/bin/python3
"""Figure 4: zero-shear relative viscosity against phi/phi_m (phi_m = 0.65) for the
rotational (calibrated) and the standard (gammaS = 0) series, against Batchelor, Eilers,
Krieger-Dougherty and Bicerano. eta = -<p_yx>/gdot (the x-momentum flux across planes of
constant y, compute pressure/rot) from the Lees-Edwards runs, block standard errors; eta_r = eta / eta(solvent, same integrator and step). Writes fig04.png and
fig04.csv and prints each point's deviation from Bicerano."""

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))
from dpdrot import ratio_error  # noqa: E402
from dpdrot.figure import Figure, arguments  # noqa: E402
from dpdrot.params import R_COLLOID, R_HYDRO, R_HYDRO_SE  # noqa: E402
from dpdrot.rheology import EMPIRICAL, PHI_M, bicerano, lees_edwards_cases  # noqa: E402

LABELS = {"rot": "DPD-ROT (rotation, calibrated set)", "std": "standard DPD (gammaS = 0)",
          "frozen": "colloid spins frozen (gammaS kept)",
          "colloid-std": "gammaS = 0 for the colloid pairs only"}
MARKERS = {"rot": "o", "std": "s", "frozen": "^", "colloid-std": "D"}
# the series whose solvent is another series' solvent (their solvent pairs are the
# rotational model's)
SOLVENT_SERIES = {"frozen": "rot", "colloid-std": "rot"}


def main(run_dir=".", mode="quick"):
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
        rows.append(c)

    ax = fig.axes(figsize=(5.5, 4.2))
    x = np.linspace(0, 0.95 * PHI_M, 200)
    for (name, fn), ls in zip(EMPIRICAL.items(), ("-", "--", "-.", ":")):
        ax.semilogy(x / PHI_M, fn(x), "k" + ls, lw=1, label=name)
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
                ax.errorbar([c["phi"] / PHI_M for c in pts], [c["eta_r"] for c in pts],
                            yerr=[c["eta_r_se"] for c in pts], ms=5, capsize=2, **style)
    ax.set_xlabel("phi / phi_m")
    ax.set_ylabel("zero-shear relative viscosity")
    ax.set_title(f"Relative viscosity (cf. paper Fig. 4), L = {sol['L']:g}, {mode}")
    ax.legend(fontsize=7)
    columns = ["series", "phi", "phi_over_phim", "Pe", "shear_rate", "dt", "L", "time_units",
               "eta", "eta_se", "eta_r", "eta_r_se", "bicerano", "deviation", "main",
               "phi_hydro", "phi_hydro_se"]
    table = [(c["series"], 0, 0, c["Pe"], c["gdot"], c["dt"], c["L"], c["time"], c["eta"],
              c["eta_se"], 1, 0, 1, 0, 1, 0, 0) for c in solvent]
    table += [(c["series"], c["phi"], c["phi"] / PHI_M, c["Pe"], c["gdot"], c["dt"], c["L"],
               c["time"], c["eta"], c["eta_se"], c["eta_r"], c["eta_r_se"], c["bicerano"],
               c["dev"], int(c["main"]), c["phi_h"], c["phi_h_se"]) for c in rows]
    fig.save(columns, table, fmt=["s", ".5f", ".5f", "g", ".6g", "g", "g", "d", ".5g", ".3g",
                                  ".5g", ".3g", ".5g", ".4f", "d", ".5f", ".5f"])

    # the plateau and step checks: the same (series, phi) at two Pe or two steps
    for c in rows:
        for d in rows:
            same = c["series"] == d["series"] and abs(c["phi"] - d["phi"]) < 1e-3 and c is not d
            pe_pair = c["Pe"] < d["Pe"] and c["dt"] == d["dt"]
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
