#!/usr/bin/python3
"""Colloid hydrodynamics against the integrator and its time step.

  /usr/bin/python3 examples/calibration/step_study.py [quick|full] [workers] [out_dir]

For one colloid in an L = 8 box (the calibration's geometry) and each (integrator, dt) of
the study, two independent measurements of the translational and rotational friction:
  driven  : in.drag (U) and in.torque (Omega), force and torque from the momentum change
            of a heavy colloid (dpdrot.friction.driven_friction), Hasimoto's factor for
            the drag;
  GK      : in.diffusion with 4 free colloids (phi = 0.03), velocity and spin
            autocorrelations (dpdrot.friction.green_kubo), Yeh-Hummer and O(phi)
            hindrance corrections;
plus the linear response at the production step (three U, three Omega) and the standard
set (gammaS = 0) and the colloid-standard set (gammaS = 0 for the colloid pairs only) at the
production step. Each case runs in its own folder of out_dir and is
skipped when its output exists, so an interrupted study resumes. Writes step_study.csv
and step_study.png, and prints every friction over Stokes's value for R = R_colloid.
"""

from __future__ import annotations

import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
sys.path.insert(0, str(REPO / "python"))
sys.path.insert(0, str(HERE))

from calibrate import BOX, drag, free_colloids, torque  # noqa: E402
from dpdrot.figure import Figure  # noqa: E402
from dpdrot import Build  # noqa: E402
from dpdrot.hydro import HASIMOTO_XI, drag_radius, stokes_einstein_radius  # noqa: E402
from dpdrot.solvent import diffusion as solvent_diffusion  # noqa: E402
from dpdrot.hydro import hasimoto_factor  # noqa: E402
from dpdrot.params import ETA_S, ETA_S_STANDARD, R_COLLOID, SOLVENT_DENSITY, value  # noqa: E402

PRODUCTION = ("shardlow", value("dt_production"))
STEPS = [("mvv", 0.0002), ("shardlow", 0.0002), ("shardlow", 0.001), ("shardlow", 0.002),
         ("shardlow", 0.005), ("shardlow", 0.01)]

# run lengths in time units: (drag at U = 0.3, torque at Omega = 1, GK) per dt; the driven
# error is sqrt(2 kT zeta / T) / (zeta U), independent of dt; the GK error of D falls as
# 1 / sqrt(T)
# the readings of "standard DPD" at the production step: (set, its solvent's eta_s, label)
READINGS = {"std": ("suspension_standard.lmp", ETA_S_STANDARD, "standard"),
            "cstd": ("suspension_colloid_standard.lmp", ETA_S, "colloid_standard")}
MODES = {
    "quick": dict(steps=[PRODUCTION], drag=40, torque=20, gk=200, speeds=(), omegas=(),
                  standard=False),
    "full": dict(steps=STEPS, drag=160, torque=60, gk={0.0002: 100, 0.001: 200, 0.002: 400,
                                                      0.005: 1200, 0.01: 1200},
                 speeds=(0.15, 0.6), omegas=(0.5, 2.0), standard=True),
}


def case_dir(out, kind, integrator, dt, drive=None, set_name="rot"):
    return out / (f"{kind}_{set_name}_{integrator}_{dt:g}" + ("" if drive is None else f"_{drive:g}"))


def run_drag(out, integrator, dt, U, time, set_file="suspension.lmp", set_name="rot"):
    return drag(case_dir(out, "drag", integrator, dt, U, set_name), integrator, dt, U, time,
                set_file)


def run_torque(out, integrator, dt, omega, time):
    return torque(case_dir(out, "torque", integrator, dt, omega), integrator, dt, omega, time)


def run_free(out, integrator, dt, time, set_file="suspension.lmp", set_name="rot", eta=ETA_S):
    """(translational, rotational) Green-Kubo frictions."""
    return free_colloids(case_dir(out, "gk", integrator, dt, set_name=set_name), integrator,
                         dt, time, set_file, eta)[:2]


def solvent_stokes_einstein(out, boxes=(6, 8, 10, 12), dt=0.005):
    """Solvent self-diffusion in boxes of several sides (fix mvv/rot, 50 time units each):
    [(L, D, stderr)], and the fit D(L) = D0 - slope / L with its slope against Yeh-Hummer's
    xi kT / (6 pi eta_s)."""
    build = Build.find()
    series = []
    for L in boxes:   # each box's (D, stderr) is kept in its folder, so a rerun resumes
        path = out / f"solvent_D_L{L}"
        result = path / "diffusion.txt"
        if not (result.exists() and result.read_text().split()[0] == f"{dt:g}"):
            D, se = solvent_diffusion(build, path, L, "mvv/rot", dt)
            result.write_text(f"{dt:g} {D!r} {se!r}\n")
        series.append((L, *map(float, result.read_text().split()[1:])))
    L, D, se = np.array(series).T
    (slope, d0), cov = np.polyfit(1 / L, D, 1, w=1 / se, cov="unscaled")
    return series, d0, np.sqrt(cov[1, 1]), -slope, np.sqrt(cov[0, 0])


def stokes_drag(eta=ETA_S):
    return 6 * np.pi * eta * R_COLLOID


def stokes_torque(eta=ETA_S):
    return 8 * np.pi * eta * R_COLLOID**3


def main(mode="quick", workers="2", out_dir=None):
    m = MODES[mode]
    out = Path(out_dir or REPO / f"build/examples/step-study-{mode}")
    out.mkdir(parents=True, exist_ok=True)
    K = hasimoto_factor(R_COLLOID, BOX)
    gk_time = m["gk"] if isinstance(m["gk"], dict) else {dt: m["gk"] for _, dt in m["steps"]}
    cases = []   # (key, function, arguments); the longest runs (time / dt) start first
    for integrator, dt in m["steps"]:
        cases += [(("gk", integrator, dt), run_free, (out, integrator, dt, gk_time[dt])),
                  (("drag", integrator, dt, 0.3), run_drag, (out, integrator, dt, 0.3, m["drag"])),
                  (("torque", integrator, dt, 1.0), run_torque,
                   (out, integrator, dt, 1.0, m["torque"]))]
    for U in m["speeds"]:   # the same relative error at every speed
        cases.append((("drag", *PRODUCTION, U), run_drag,
                      (out, *PRODUCTION, U, m["drag"] * max(1.0, (0.3 / U) ** 2))))
    for omega in m["omegas"]:
        cases.append((("torque", *PRODUCTION, omega), run_torque,
                      (out, *PRODUCTION, omega, m["torque"] * max(1.0, (1 / omega) ** 2))))
    if m["standard"]:
        for name, (set_file, eta, _) in READINGS.items():
            cases += [((name, "drag"), run_drag, (out, *PRODUCTION, 0.3, m["drag"], set_file,
                                                  name)),
                      ((name, "gk"), run_free, (out, *PRODUCTION, gk_time[PRODUCTION[1]],
                                                set_file, name, eta))]
    # arguments are (out, integrator, dt, [drive,] time, ...): steps = time / dt
    cases.sort(key=lambda c: -c[2][3 if c[1] is run_free else 4] / c[2][2])
    with ThreadPoolExecutor(int(workers)) as pool:
        jobs = {key: pool.submit(fn, *args) for key, fn, args in cases}
        if m["standard"]:
            jobs[("solvent",)] = pool.submit(solvent_stokes_einstein, out)
        results = {key: job.result() for key, job in jobs.items()}

    rows = []   # (quantity, integrator, dt, method, drive, ratio, stderr, Reynolds)

    def add(quantity, integrator, dt, method, drive, stats, ref, reynolds):
        rows.append((quantity, integrator, dt, method, drive, stats.mean / ref, stats.sem / ref,
                     reynolds))

    for key, res in results.items():
        if key[0] == "gk":
            trans, rot = res
            add("drag", key[1], key[2], "GK", "", trans, stokes_drag(), "")
            add("torque", key[1], key[2], "GK", "", rot, stokes_torque(), "")
        elif key[0] == "drag":
            add("drag", key[1], key[2], "driven", key[3], res, stokes_drag() * K,
                SOLVENT_DENSITY * key[3] * R_COLLOID / ETA_S)
        elif key[0] == "torque":
            add("torque", key[1], key[2], "driven", key[3], res, stokes_torque(),
                SOLVENT_DENSITY * key[3] * R_COLLOID**2 / ETA_S)
        elif key[0] in READINGS and key[1] == "drag":
            _, eta, label = READINGS[key[0]]
            add(f"drag_{label}", *PRODUCTION, "driven", 0.3, res, stokes_drag(eta) * K,
                SOLVENT_DENSITY * 0.3 * R_COLLOID / eta)
        elif key[0] in READINGS and key[1] == "gk":
            _, eta, label = READINGS[key[0]]
            add(f"drag_{label}", *PRODUCTION, "GK", "", res[0], stokes_drag(eta), "")
            if np.isfinite(res[1].mean):
                add(f"torque_{label}", *PRODUCTION, "GK", "", res[1], stokes_torque(eta), "")
            else:
                print(f"{label} set: the colloid spins never change (no torque reaches them)")
        elif key[0] == "solvent":
            series, d0, d0_se, slope, slope_se = res
            for L, D, se in series:
                rows.append(("solvent_D", "mvv", 0.005, "MSD", L, D, se, ""))
            yh = HASIMOTO_XI / (6 * np.pi * ETA_S)
            rows.append(("solvent_D_slope_over_yeh_hummer", "mvv", 0.005, "fit", "",
                         slope / yh, slope_se / yh, ""))
            r_se = stokes_einstein_radius(d0, ETA_S)
            rows.append(("solvent_R_SE", "mvv", 0.005, "fit D0", "", r_se, r_se * d0_se / d0, ""))
            for L, D, se in series:   # the box value corrected alone, as for the colloid
                r = stokes_einstein_radius(D + yh / L, ETA_S)
                rows.append(("solvent_R_SE_yeh_hummer", "mvv", 0.005, "MSD", L, r, r * se / D, ""))
    report(rows, out, mode)


def radius(quantity, ratio):
    """Hydrodynamic radius of a friction ratio to Stokes's value for R_COLLOID: R_drag with
    Hasimoto's factor (the driven drag's box), R_rot = R (ratio)^(1/3)."""
    if quantity == "drag":
        return drag_radius(ratio * 6 * np.pi * ETA_S * R_COLLOID * hasimoto_factor(R_COLLOID, BOX),
                           ETA_S, BOX)
    return R_COLLOID * ratio ** (1 / 3)


def step_trend(rows, quantity, drive):
    """Weighted straight line ratio(dt) = r0 + c dt through the shardlow/rot points of both
    methods at the reference drive: ((r0, se), (c, se)), or None with fewer than 3 steps.
    (A pair whose tangential mode relaxes within a step, k dt >> 1, transmits a friction
    m / dt instead of gamma f^2, a loss that grows in proportion to dt.)"""
    sel = [r for r in rows if r[0] == quantity and r[1] == "shardlow" and r[4] in ("", drive)]
    if len({r[2] for r in sel}) < 3:
        return None
    dt, y, e = (np.array(v, dtype=float) for v in zip(*[(r[2], r[5], r[6]) for r in sel]))
    (c, r0), cov = np.polyfit(dt, y, 1, w=1 / e, cov="unscaled")
    return (r0, np.sqrt(cov[1, 1])), (c, np.sqrt(cov[0, 0]))


def report(rows, out, mode):
    fig = Figure(out, "step_study", f"Colloid friction against the time step ({mode})")
    print(f"frictions over Stokes's value for R = {R_COLLOID} (drag: 6 pi eta R, driven with Hasimoto's"
          " K; torque: 8 pi eta R^3); standard set against its own eta_s (stick = 1,"
          " slip drag = 2/3)")
    for q, integ, dt, meth, drive, r, e, re in sorted(rows, key=lambda r: (r[0], r[1], r[2])):
        extra = (f" at {drive:g}" if drive != "" else "") + (f", Re {re:.2f}" if re != "" else "")
        print(f"  {q:16s} {integ:9s} dt {dt:<7g} {meth:6s}{extra}: {r:.3f} +- {e:.3f}")
    for q, drive in (("drag", 0.3), ("torque", 1.0)):
        trend = step_trend(rows, q, drive)
        if trend is None:
            continue
        (r0, r0_se), (c, c_se) = trend
        small = [r for r in rows if r[0] == q and r[2] == 0.0002 and r[4] in ("", drive)]
        print(f"{q}: weighted fit over shardlow/rot, both methods: ratio(dt) = {r0:.3f} +- "
              f"{r0_se:.3f} + ({c:.1f} +- {c_se:.1f}) dt; small-step points (dt 0.0002): " +
              ", ".join(f"{r[1]} {r[3]} {r[5]:.3f} +- {r[6]:.3f}" for r in small))
        for dt in sorted({r[2] for r in rows if r[1] == "shardlow"}):
            dev, dev_se = c * dt / r0, c_se * dt / r0
            r_dev = radius(q, r0 + c * dt) / radius(q, r0) - 1
            print(f"    dt {dt:<7g}: friction {100 * dev:+.1f} +- {100 * dev_se:.1f} %, "
                  f"hydrodynamic radius {100 * r_dev:+.1f} +- {100 * abs(r_dev * dev_se / dev):.1f} %"
                  " from its dt -> 0 value")
    axes = fig.axes(2, figsize=(9, 3.6), suptitle=fig.title, sharey=True)
    for ax, q in zip(axes, ("drag", "torque")):
        for meth, marker in (("driven", "o"), ("GK", "s")):
            sel = [r for r in rows if r[0] == q and r[3] == meth and r[1] == "shardlow"
                   and r[4] in ("", 0.3, 1.0)]
            if sel:
                dts, vals, errs = zip(*[(r[2], r[5], r[6]) for r in sorted(sel, key=lambda r: r[2])])
                ax.errorbar(dts, vals, errs, fmt=marker + "-", label=f"shardlow/rot, {meth}")
            sel = [r for r in rows if r[0] == q and r[3] == meth and r[1] == "mvv"]
            for r in sel:
                ax.errorbar([r[2]], [r[5]], [r[6]], fmt=marker, color="k", mfc="none",
                            label=f"mvv/rot, {meth}")
        ax.axhline(1.0, color="k", ls=":")
        ax.set_xscale("log")
        ax.set_xlabel("time step")
        ax.set_title(q)
        ax.legend(fontsize=7)
    axes[0].set_ylabel(f"friction / Stokes (R = {R_COLLOID})")
    fig.save(["quantity", "integrator", "dt", "method", "drive", "value", "stderr", "reynolds"],
             [(q, integ, f"{dt:g}", meth, str(drive), f"{r:.5f}", f"{e:.5f}",
               "" if re == "" else f"{re:.3f}") for q, integ, dt, meth, drive, r, e, re in rows])


if __name__ == "__main__":
    main(*sys.argv[1:])
