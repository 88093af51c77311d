#!/usr/bin/python3
"""Calibration and hydrodynamic validation of the colloid model.

  /usr/bin/python3 examples/calibration/calibrate.py [quick|full] [nprocs] [out_dir]

Measures, for the parameter set potentials/suspension.lmp:
  1. the solvent viscosity eta_s by reverse Poiseuille flow (velocity profile) and by
     Lees-Edwards shear (-P_xy / rate), at the suspension time step;
  2. the rotational friction of one colloid held turning at Omega (in.torque), for a
     scan of the colloid-solvent cutoff rc_cs, giving R_rot from 8 pi eta_s R^3;
  3. the translational friction of one colloid dragged at speed U (in.drag) for the same
     scan, giving R_drag from 6 pi eta_s R U with Hasimoto's periodic-box factor;
  4. the torque with gammaS = 0 (suspension_standard.lmp), which must vanish;
  5. the colloid self-diffusion D0 in a dilute suspension (in.diffusion), corrected to
     an unbounded fluid (Yeh-Hummer, plus the O(phi) hindrance), and R_SE = kT/(6 pi eta_s D0);
  6. time-step stability: a phi = 0.3 suspension at dt = 0.0002-0.0005, its four
     temperatures or the error that stopped it.
The rc_cs that gives R_drag = 0.98 is interpolated from the scan (R_drag is the
translational Stokes radius, the quantity R_SE measures through Einstein's relation).
Writes calibration.csv and calibration.png into out_dir and prints the comparison.
Quick mode: the set's rc_cs only and short runs (a smoke test of every stage, about two
minutes on 2 cores); full mode: the scan and the long runs (about 40 minutes).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "python"))

import matplotlib  # noqa: E402

from dpdrot import Build, block_average, diffusion_coefficient, msd_multi_origin  # noqa: E402
from dpdrot import LammpsError, parse_thermo, read_dump_frames, run_deck  # noqa: E402
from dpdrot.hydro import (drag_radius, hasimoto_factor, stokes_einstein_radius,  # noqa: E402
                          torque_radius, unbounded_diffusion)
from dpdrot.runner import read_ave_time  # noqa: E402
from dpdrot.solvent import lees_edwards_run, rpf  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = Path(__file__).resolve().parent
R_TARGET = 0.98
DT = 0.0002                      # the suspension time step of every figure deck
BOX = 8.0                        # side of the one-colloid boxes (torque, drag)
DILUTE_HINDRANCE = 2.10          # long-time self-diffusion D = D0 (1 - 2.10 phi) (Batchelor)

MODES = {
    # rc_cs scan; run lengths in steps (dt = 0.0002); solvent-viscosity run in time units
    "quick": dict(rc_scan=None, torque_steps=30000, drag_steps=50000, drag_speeds=(0.6,),
                  diff_L=10, diff_phi=0.03, diff_steps=10000, solvent_time=20, solvent_L=8,
                  solvent_dt=0.005, stab_dts=(0.0002, 0.0005), stab_time=1.0),
    "full": dict(rc_scan=(1.28, 1.33, 1.38), torque_steps=100000, drag_steps=300000,
                 drag_speeds=(0.6,), diff_L=12, diff_phi=0.02, diff_steps=500000,
                 solvent_time=100, solvent_L=10, solvent_dt=0.001,
                 stab_dts=(0.0002, 0.0003, 0.0004, 0.0005), stab_time=5.0),
}


def set_rc_cs():
    for line in (REPO / "potentials/suspension.lmp").read_text().splitlines():
        parts = line.split()
        if parts[:2] == ["variable", "rc_cs"]:
            return float(parts[3])
    raise RuntimeError("potentials/suspension.lmp defines no rc_cs")


def run(deck, out, nprocs, **variables):
    variables = {"potentials": REPO / "potentials", "examples": REPO / "examples", **variables}
    return run_deck(HERE / deck, out, nprocs=nprocs, variables=variables, timeout=4 * 3600)


def mean_series(path, nblocks=5):
    _, data = read_ave_time(path)
    return block_average(data[:, 1], nblocks=nblocks)


def solvent_viscosity(build, out, m, nprocs):
    """eta_s by RPF and LE (spins free) at the solvent time step of the mode."""
    dt, L = m["solvent_dt"], m["solvent_L"]
    steps = int(m["solvent_time"] / dt)
    _, _, eta_rpf, se_rpf = rpf(build, out / "solvent_rpf", L, steps, "mvv/rot", 0.3, dt,
                                nprocs=nprocs)
    eta_le, se_le = lees_edwards_run(build, out / "solvent_le", L, steps, "mvv/rot", 0.5, dt,
                                     nprocs=nprocs)
    return eta_rpf, se_rpf, eta_le, se_le


def torque(out, m, nprocs, rc, omega=1.0, set_file="suspension.lmp"):
    run("in.torque", out, nprocs, L=BOX, rc_cs=rc, Omega=omega, nrun=m["torque_steps"], set=set_file)
    return mean_series(out / "torque.dat")


def drag(out, m, nprocs, rc, speed):
    run("in.drag", out, nprocs, L=BOX, rc_cs=rc, U=speed, nrun=m["drag_steps"])
    return mean_series(out / "force.dat")


def diffusion(out, m, nprocs):
    """(D measured in the periodic box, its standard error over colloids, phi, L)."""
    L, phi = m["diff_L"], m["diff_phi"]
    run("in.diffusion", out, nprocs, L=L, phi=phi, nrun=m["diff_steps"])
    x = read_dump_frames(out / "colloids.dump", ["xu", "yu", "zu"])
    frame_time = 500 * DT
    max_lag = len(x) // 3
    lags, msd = msd_multi_origin(x, max_lag)
    t = lags * frame_time
    per_colloid = np.array([diffusion_coefficient(t, msd[:, k], fit_from=t[-1] / 3)
                            for k in range(msd.shape[1])])
    n_col = msd.shape[1]
    phi_actual = n_col * 4 / 3 * np.pi * R_TARGET**3 / L**3
    return (per_colloid.mean(), per_colloid.std(ddof=1) / np.sqrt(n_col), phi_actual, L,
            t, msd.mean(axis=1))


def stability(out, m, nprocs):
    """[(dt, {temperature: BlockStats} or the ERROR line)] for a phi = 0.3 suspension."""
    results = []
    for dt in m["stab_dts"]:
        try:
            proc = run("in.diffusion", out / f"dt{dt}", nprocs, L=8, phi=0.3, dt=dt,
                       equil=int(round(0.5 / dt)), nrun=int(round(m["stab_time"] / dt)))
        except LammpsError as err:
            results.append((dt, str(err)))
            continue
        th = parse_thermo(proc.stdout)[-1]
        results.append((dt, {k: block_average(th[k], 5) for k in ("c_ts", "c_rs", "c_tc", "c_rc")}))
    return results


def main(mode="quick", nprocs="2", out_dir=None):
    m = MODES[mode]
    nprocs = int(nprocs)
    out = Path(out_dir or REPO / f"build/examples/calibration-{mode}")
    out.mkdir(parents=True, exist_ok=True)
    build = Build.find()
    rows = []

    eta_rpf, se_rpf, eta_le, se_le = solvent_viscosity(build, out, m, nprocs)
    eta = eta_rpf
    print(f"solvent viscosity: RPF (profile) {eta_rpf:.3f} +- {se_rpf:.3f}; "
          f"Lees-Edwards (-P_xy/rate) {eta_le:.3f} +- {se_le:.3f}; "
          f"difference {(eta_le - eta_rpf) / np.hypot(se_rpf, se_le):+.1f} SE")
    rows += [("eta_s_rpf", "", eta_rpf, se_rpf), ("eta_s_le", "", eta_le, se_le)]

    rc_set = set_rc_cs()
    scan = m["rc_scan"] or (rc_set,)
    radii = []
    for rc in scan:
        tq = torque(out / f"torque_rc{rc}", m, nprocs, rc)
        r_rot = torque_radius(-tq.mean, eta)
        r_rot_se = r_rot * tq.sem / abs(tq.mean) / 3
        ratio_t = -tq.mean / (8 * np.pi * eta * R_TARGET**3)
        print(f"rc_cs = {rc}: torque {tq}  -> R_rot {r_rot:.3f} +- {r_rot_se:.3f};"
              f" torque / 8 pi eta (0.98)^3 Omega = {ratio_t:.3f} +- {ratio_t * tq.sem / abs(tq.mean):.3f}")
        rows += [("R_rot", rc, r_rot, r_rot_se), ("torque_ratio", rc, ratio_t,
                                                   ratio_t * tq.sem / abs(tq.mean))]
        for U in m["drag_speeds"]:
            f = drag(out / f"drag_rc{rc}_U{U}", m, nprocs, rc, U)
            zeta, zeta_se = -f.mean / U, f.sem / U
            r_drag = drag_radius(zeta, eta, box=BOX)
            r_drag_se = r_drag * zeta_se / zeta        # K(R) makes this an upper bound
            ratio_d = zeta / (6 * np.pi * eta * R_TARGET * hasimoto_factor(R_TARGET, BOX))
            print(f"rc_cs = {rc}: drag at U = {U}: friction {zeta:.1f} +- {zeta_se:.1f} -> "
                  f"R_drag {r_drag:.3f} +- {r_drag_se:.3f}; drag / 6 pi eta 0.98 U K = "
                  f"{ratio_d:.3f} +- {ratio_d * zeta_se / zeta:.3f}")
            rows += [("R_drag", rc, r_drag, r_drag_se),
                     ("drag_ratio", rc, ratio_d, ratio_d * zeta_se / zeta)]
            radii.append((rc, r_rot, r_rot_se, r_drag, r_drag_se))

    std = torque(out / "torque_standard", dict(m, torque_steps=10000), nprocs, rc_set,
                 set_file="suspension_standard.lmp")
    print(f"standard DPD (gammaS = 0): torque on the turning colloid {std.mean:.3g}"
          f" +- {std.sem:.2g} (no shear friction, no torque)")
    rows.append(("torque_standard", rc_set, std.mean, std.sem))

    D, D_se, phi, L, t, msd = diffusion(out / "diffusion", m, nprocs)
    D_corr = unbounded_diffusion(D, eta, L) / (1 - DILUTE_HINDRANCE * phi)
    D_corr_se = D_se / (1 - DILUTE_HINDRANCE * phi)
    r_se = stokes_einstein_radius(D_corr, eta)
    r_se_err = r_se * np.hypot(D_corr_se / D_corr, se_rpf / eta)
    print(f"colloid self-diffusion (phi = {phi:.3f}, L = {L}): D_box {D:.5f} +- {D_se:.5f};"
          f" D0 (Yeh-Hummer, /(1 - 2.1 phi)) {D_corr:.5f} +- {D_corr_se:.5f};"
          f" R_SE = kT / (6 pi eta_s D0) = {r_se:.3f} +- {r_se_err:.3f} (target {R_TARGET})")
    rows += [("D_box", rc_set, D, D_se), ("D0", rc_set, D_corr, D_corr_se),
             ("R_SE", rc_set, r_se, r_se_err)]

    names = dict(c_ts="solvent", c_rs="solvent spin", c_tc="colloid", c_rc="colloid spin")
    for dt, res in stability(out, m, nprocs):
        if isinstance(res, str):
            print(f"dt = {dt}: phi = 0.3 suspension stopped: {res}")
            rows.append(("stable", dt, 0, ""))
            continue
        # finite but far from kT = 1 is a blow-up too (a thermal explosion can stay finite)
        ok = all(abs(v.mean - 1) < 0.05 for v in res.values())
        print(f"dt = {dt}: phi = 0.3 suspension kT " +
              ", ".join(f"{names[k]} {v}" for k, v in res.items()) +
              ("" if ok else "  -> UNSTABLE (|kT - 1| > 5 %)"))
        rows.append(("stable", dt, int(ok), ""))
        rows += [(f"kT_{names[k].replace(' ', '_')}", dt, v.mean, v.sem) for k, v in res.items()]

    radii = np.array(radii)
    if len(radii) > 1:
        slope, icpt = np.polyfit(radii[:, 0], radii[:, 3], 1, w=1 / radii[:, 4])
        rc_pick = (R_TARGET - icpt) / slope
        print(f"R_drag(rc_cs) = {icpt:.3f} + {slope:.3f} rc_cs: R_drag = {R_TARGET} at "
              f"rc_cs = {rc_pick:.3f} (the set uses {rc_set})")
        rows.append(("rc_cs_for_R_0.98", "", rc_pick, ""))

    with open(out / "calibration.csv", "w") as fh:
        fh.write("quantity,parameter,value,stderr\n")   # parameter: rc_cs, or dt for kT rows
        fh.writelines(f"{q},{rc},{v:.6g},{e if e == '' else f'{e:.3g}'}\n"
                      for q, rc, v, e in rows)
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(9, 3.6))
    ax1.errorbar(radii[:, 0], radii[:, 1], radii[:, 2], fmt="o-", label="R_rot (torque)")
    ax1.errorbar(radii[:, 0], radii[:, 3], radii[:, 4], fmt="s-", label="R_drag (Hasimoto)")
    ax1.axhline(R_TARGET, color="k", ls=":", label="0.98")
    ax1.set_xlabel("rc_cs")
    ax1.set_ylabel("hydrodynamic radius")
    ax1.legend()
    ax2.plot(t, msd, label=f"colloids, phi = {phi:.3f}")
    ax2.plot(t, 6 * D * t, "--", label=f"6 D t, D = {D:.4f}")
    ax2.set_xlabel("t")
    ax2.set_ylabel("MSD")
    ax2.legend()
    fig.suptitle(f"Colloid calibration ({mode})")
    fig.tight_layout()
    fig.savefig(out / "calibration.png", dpi=120)
    print(f"wrote {out / 'calibration.csv'} and {out / 'calibration.png'}")


if __name__ == "__main__":
    main(*sys.argv[1:])
