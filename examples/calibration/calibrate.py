#!/usr/bin/python3
"""Calibration and hydrodynamic validation of the colloid model.

  /usr/bin/python3 examples/calibration/calibrate.py [quick|full] [nprocs] [out_dir]
                                                    [integrator] [dt] [-var name value ...]
(nprocs: MPI ranks of the solvent runs; the one-colloid runs use one rank; dt "default":
the integrator's; -var: LAMMPS variables of the colloid decks, e.g. -var seed 4711
-var build_seed 917 for another realization)

Measures, for the parameter set potentials/suspension.lmp, with the colloid runs at the
given integrator and step (default: the production step of the set, dt_production with
fix shardlow/rot; "mvv 0.0002" repeats the original calibration):
  1. the solvent viscosity eta_s by reverse Poiseuille flow (velocity profile) and by
     Lees-Edwards shear (-P_xy / rate), at the solvent step of the mode;
  2. the rotational friction of one colloid turning at Omega (in.torque), for a scan of
     the colloid-solvent cutoff rc_cs, giving R_rot from 8 pi eta_s R^3;
  3. the translational friction of one colloid dragged at speed U (in.drag) for the same
     scan, giving R_drag from 6 pi eta_s R U with Hasimoto's periodic-box factor;
  4. the torque with gammaS = 0 (suspension_standard.lmp), which must vanish;
  5. free colloids in a dilute suspension (in.diffusion): D0 from the velocity
     autocorrelation (Yeh-Hummer and O(phi) hindrance corrections), R_SE = kT/(6 pi eta_s
     D0), and the rotational friction from the spin autocorrelation;
  6. time-step stability: a phi = 0.3 suspension at steps around the chosen one, its four
     temperatures or the error that stopped it.
Force and torque on a driven colloid come from the momentum change of a heavy colloid
(dpdrot.friction), so they include the impulses of fix shardlow/rot.
The rc_cs that gives R_drag = R_colloid is interpolated from the scan (R_drag is the
translational Stokes radius, the quantity R_SE measures through Einstein's relation).
Writes calibration.csv and calibration.png into out_dir and prints the comparison.
Quick mode: the set's rc_cs only and short runs (a smoke test of every stage, about two
minutes on 2 cores); full mode: the scan and the long runs. The single-colloid runners
(drag, torque, free_colloids) are shared with step_study.py.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "python"))

from dpdrot.figure import Figure  # noqa: E402
from dpdrot import Build, LammpsError, block_average, parse_thermo, run_deck  # noqa: E402
from dpdrot import read_dump_frames  # noqa: E402
from dpdrot.friction import (colloid_inertia, driven_friction, green_kubo,  # noqa: E402
                             rotational_friction_gk, translational_friction_gk)
from dpdrot.hydro import (drag_radius, hasimoto_factor, stokes_einstein_radius,  # noqa: E402
                          torque_radius)
from dpdrot.params import ETA_S, R_COLLOID, value  # noqa: E402
from dpdrot.runner import read_ave_time, run_resumable  # noqa: E402
from dpdrot.solvent import lees_edwards_run, rpf  # noqa: E402

HERE = Path(__file__).resolve().parent
BOX = 8.0                 # side of the one-colloid boxes (torque, drag)
SAMPLE = 0.1              # time between momentum samples of a driven colloid
GK_SAMPLE = 0.01          # time between frames of the free colloids (the spin first decays in 0.03)
WINDOW_TRANSLATION = 15.0  # beyond the box's slowest shear mode, 1 / (nu (2 pi / L)^2) = 1.4
WINDOW_ROTATION = 2.0    # the colloid turns with its bound solvent shell: a slow spin mode (0.3)
PRODUCTION = ("shardlow", value("dt_production"))

MODES = {
    # rc_cs scan; run lengths in time units (the driven error sqrt(2 kT zeta / T) / (zeta U)
    # does not depend on the step); solvent runs at their own step
    # quick: long enough that the 10-block errors of the driven runs stay below the test's
    # bounds in every realization, and the solvent's RPF viscosity scatters by 1.6 % between
    # realizations (doc/calibration.md, "Realization spread")
    "quick": dict(rc_scan=None, torque_time=60, drag_time=120, drag_speed=0.3, gk_L=8,
                  gk_phi=0.03, gk_time=200, solvent_time=100, solvent_L=8, solvent_dt=0.005,
                  stab_time=1.0),
    "full": dict(rc_scan=(1.28, 1.33, 1.38), torque_time=60, drag_time=160, drag_speed=0.3,
                 gk_L=8, gk_phi=0.03, gk_time=1800, solvent_time=100, solvent_L=10,
                 solvent_dt=0.001, stab_time=5.0),
}
STABILITY_STEPS = {"mvv": (0.0002, 0.0003, 0.0004, 0.0005),
                   "shardlow": (0.005, 0.01, 0.02)}


DECK_VARIABLES = {}    # -var of the command line: every colloid deck gets them


def run(deck, path, nprocs=1, **variables):
    """A deck of this folder, resumable (dpdrot.runner.run_resumable)."""
    return run_resumable(HERE / deck, path, nprocs, **variables, **DECK_VARIABLES)


def colloid_mass(path):
    """The (heavy) colloid mass the deck printed."""
    for line in (path / "log.lammps").read_text().splitlines():
        if line.startswith("colloid mass"):
            return float(line.split()[2])
    raise RuntimeError(f"{path}/log.lammps prints no colloid mass")


def with_rc(variables, rc):
    return variables if rc is None else dict(variables, rc_cs=rc)


def drag(path, integrator, dt, U, time, set_file="suspension.lmp", rc=None, nprocs=1):
    """Translational friction -F/U of a colloid dragged at U (BlockStats, box BOX)."""
    run("in.drag", path, nprocs, **with_rc(dict(L=BOX, U=U, dt=dt, integrator=integrator,
                                                 time=time, sample=SAMPLE, set=set_file), rc))
    _, data = read_ave_time(path / "velocity.dat")
    return driven_friction(data[:, 1], SAMPLE, colloid_mass(path), U)


def torque(path, integrator, dt, omega, time, set_file="suspension.lmp", rc=None, nprocs=1):
    """Rotational friction -T/Omega of a colloid turning at Omega (BlockStats)."""
    run("in.torque", path, nprocs, **with_rc(dict(L=BOX, Omega=omega, dt=dt,
                                                   integrator=integrator, time=time,
                                                   sample=SAMPLE, set=set_file), rc))
    _, data = read_ave_time(path / "spin.dat")
    return driven_friction(data[:, 1], SAMPLE, colloid_inertia(colloid_mass(path), R_COLLOID),
                           omega)


def free_colloids(path, integrator, dt, time, set_file="suspension.lmp", eta=ETA_S, L=BOX,
                  phi=0.03, nprocs=1):
    """Green-Kubo frictions of free colloids: (translational, rotational) BlockStats of the
    unbounded single-sphere values, the periodic-box D, and (t, MSD) for the plot."""
    sample = max(GK_SAMPLE, dt)
    run("in.diffusion", path, nprocs, L=L, phi=phi, dt=dt, integrator=integrator, time=time,
        sample=sample, set=set_file)
    # velocities and spins averaged over each frame interval: their correlation sums to the
    # Green-Kubo integral exactly, where instantaneous samples every 0.01 would miss part of
    # the first decay (the colloid against its bound solvent shell, faster than 0.01) and
    # overestimate D and D_r by several per cent
    frames = read_dump_frames(path / "colloids.dump",
                              ["xu", "yu", "zu"] + [f"f_mean[{k}]" for k in range(1, 7)])
    phi_actual = frames.shape[1] * 4 / 3 * np.pi * R_COLLOID**3 / L**3
    d_box, _, _ = green_kubo(frames[:, :, 3:6], sample, WINDOW_TRANSLATION)
    d_rot, _, _ = green_kubo(frames[:, :, 6:], sample, WINDOW_ROTATION)
    lags = np.unique(np.geomspace(1, len(frames) // 3, 40).astype(int))
    msd = [((frames[k:, :, :3] - frames[:-k, :, :3]) ** 2).sum(axis=2).mean() for k in lags]
    return (translational_friction_gk(d_box, eta, L, phi_actual),
            rotational_friction_gk(d_rot, phi_actual), d_box, (lags * sample, np.array(msd)))


def solvent_viscosity(build, out, m, nprocs):
    """eta_s by RPF and LE (spins free) at the solvent time step of the mode."""
    dt, L = m["solvent_dt"], m["solvent_L"]
    steps = int(m["solvent_time"] / dt)
    _, _, eta_rpf, se_rpf = rpf(build, out / "solvent_rpf", L, steps, "mvv/rot", 0.3, dt,
                                nprocs=nprocs)
    eta_le, se_le = lees_edwards_run(build, out / "solvent_le", L, steps, "mvv/rot", 0.5, dt,
                                     nprocs=nprocs)
    return eta_rpf, se_rpf, eta_le, se_le


def stability(out, m, integrator, nprocs):
    """[(dt, {temperature: BlockStats} or the ERROR line)] for a phi = 0.3 suspension."""
    results = []
    for dt in STABILITY_STEPS[integrator]:
        try:
            proc = run_deck(HERE / "in.diffusion", out / f"stability_dt{dt}", nprocs=nprocs,
                            variables=dict(potentials=REPO / "potentials",
                                           examples=REPO / "examples", L=8, phi=0.3, dt=dt,
                                           integrator=integrator, equil=0.5,
                                           time=m["stab_time"], sample=m["stab_time"],
                                           thermo_every=max(1, round(m["stab_time"] / dt / 50))))
        except LammpsError as err:
            results.append((dt, str(err)))
            continue
        th = parse_thermo(proc.stdout)[-1]
        results.append((dt, {k: block_average(th[k], 5) for k in ("c_ts", "c_rs", "c_tc", "c_rc")}))
    return results


def ratio_row(name, rc, stats, reference):
    return (name, rc, stats.mean / reference, stats.sem / reference)


def main(mode="quick", nprocs="2", out_dir=None, integrator=PRODUCTION[0], dt=None, *lammps):
    m = MODES[mode]
    nprocs = int(nprocs)
    dt = float(dt) if dt not in (None, "default") else (
        PRODUCTION[1] if integrator == "shardlow" else 0.0002)
    if len(lammps) % 3 or any(flag != "-var" for flag in lammps[::3]):
        raise SystemExit(f"calibrate.py: expected -var name value triples, got {' '.join(lammps)}")
    DECK_VARIABLES.update(zip(lammps[1::3], lammps[2::3]))
    out = Path(out_dir or REPO / f"build/examples/calibration-{mode}")
    out.mkdir(parents=True, exist_ok=True)
    build = Build.find()
    # the small colloid boxes run on one rank: fix shardlow/rot's sweep communicates per
    # colour, and on two ranks an L = 8 box ran 13 times slower than on one
    print(f"colloid runs: fix {integrator}/rot at dt = {dt}, one rank")
    rows = [("dt", integrator, dt, "")]

    eta_rpf, se_rpf, eta_le, se_le = solvent_viscosity(build, out, m, nprocs)
    eta = eta_rpf
    print(f"solvent viscosity: RPF (profile) {eta_rpf:.3f} +- {se_rpf:.3f}; "
          f"Lees-Edwards (-P_xy/rate) {eta_le:.3f} +- {se_le:.3f}; "
          f"difference {(eta_le - eta_rpf) / np.hypot(se_rpf, se_le):+.1f} SE")
    rows += [("eta_s_rpf", "", eta_rpf, se_rpf), ("eta_s_le", "", eta_le, se_le)]

    rc_set = value("rc_cs")
    K = hasimoto_factor(R_COLLOID, BOX)
    stokes_t, stokes_d = 8 * np.pi * eta * R_COLLOID**3, 6 * np.pi * eta * R_COLLOID * K
    U = m["drag_speed"]
    radii = []
    for rc in m["rc_scan"] or (rc_set,):
        zr = torque(out / f"torque_rc{rc}", integrator, dt, 1.0, m["torque_time"], rc=rc)
        r_rot = torque_radius(zr.mean, eta)
        r_rot_se = r_rot * zr.sem / zr.mean / 3
        zd = drag(out / f"drag_rc{rc}_U{U}", integrator, dt, U, m["drag_time"], rc=rc)
        r_drag = drag_radius(zd.mean, eta, box=BOX)
        r_drag_se = r_drag * zd.sem / zd.mean        # K(R) makes this an upper bound
        print(f"rc_cs = {rc}: rotational friction {zr} -> R_rot {r_rot:.3f} +- {r_rot_se:.3f},"
              f" over 8 pi eta R^3 {zr.mean / stokes_t:.3f} +- {zr.sem / stokes_t:.3f};"
              f" drag at U = {U}: friction {zd} -> R_drag {r_drag:.3f} +- {r_drag_se:.3f},"
              f" over 6 pi eta R K {zd.mean / stokes_d:.3f} +- {zd.sem / stokes_d:.3f}")
        rows += [("R_rot", rc, r_rot, r_rot_se), ratio_row("torque_ratio", rc, zr, stokes_t),
                 ("R_drag", rc, r_drag, r_drag_se), ratio_row("drag_ratio", rc, zd, stokes_d)]
        radii.append((rc, r_rot, r_rot_se, r_drag, r_drag_se))

    std = torque(out / "torque_standard", integrator, dt, 1.0, 2.0,
                 set_file="suspension_standard.lmp")
    print(f"standard DPD (gammaS = 0): rotational friction of the turning colloid {std}"
          " (no shear friction, no torque)")
    rows.append(("torque_standard", rc_set, std.mean, std.sem))

    zt, zr, d_box, (t, msd) = free_colloids(out / "free_colloids", integrator, dt, m["gk_time"],
                                            L=m["gk_L"], phi=m["gk_phi"])
    r_se = stokes_einstein_radius(1 / zt.mean, eta)
    r_se_err = r_se * np.hypot(zt.sem / zt.mean, se_rpf / eta)
    print(f"free colloids (Green-Kubo, L = {m['gk_L']}): D_box {d_box}; D0 (Yeh-Hummer,"
          f" hindrance) {1 / zt.mean:.5f}; R_SE = kT / (6 pi eta_s D0) = {r_se:.3f} +-"
          f" {r_se_err:.3f} (target {R_COLLOID}); rotational friction over 8 pi eta R^3"
          f" {zr.mean / stokes_t:.3f} +- {zr.sem / stokes_t:.3f}")
    rows += [("D_box", rc_set, d_box.mean, d_box.sem),
             ("D0", rc_set, 1 / zt.mean, zt.sem / zt.mean**2), ("R_SE", rc_set, r_se, r_se_err),
             ratio_row("torque_ratio_gk", rc_set, zr, stokes_t)]

    names = dict(c_ts="solvent", c_rs="solvent spin", c_tc="colloid", c_rc="colloid spin")
    for step, res in stability(out, m, integrator, 1):
        if isinstance(res, str):
            print(f"dt = {step}: phi = 0.3 suspension stopped: {res}")
            rows.append(("stable", step, 0, ""))
            continue
        # finite but far from kT = 1 is a blow-up too (a thermal explosion can stay finite)
        ok = all(abs(v.mean - 1) < 0.05 for v in res.values())
        print(f"dt = {step}: phi = 0.3 suspension kT " +
              ", ".join(f"{names[k]} {v}" for k, v in res.items()) +
              ("" if ok else "  -> UNSTABLE (|kT - 1| > 5 %)"))
        rows.append(("stable", step, int(ok), ""))
        rows += [(f"kT_{names[k].replace(' ', '_')}", step, v.mean, v.sem) for k, v in res.items()]

    radii = np.array(radii)
    if len(radii) > 1:
        slope, icpt = np.polyfit(radii[:, 0], radii[:, 3], 1, w=1 / radii[:, 4])
        rc_pick = (R_COLLOID - icpt) / slope
        print(f"R_drag(rc_cs) = {icpt:.3f} + {slope:.3f} rc_cs: R_drag = {R_COLLOID} at "
              f"rc_cs = {rc_pick:.3f} (the set uses {rc_set})")
        rows.append(("rc_cs_for_R_target", "", rc_pick, ""))

    fig = Figure(out, "calibration", f"Colloid calibration ({mode}, {integrator} dt = {dt})")
    ax1, ax2 = fig.axes(2, figsize=(9, 3.6), suptitle=fig.title)
    ax1.errorbar(radii[:, 0], radii[:, 1], radii[:, 2], fmt="o-", label="R_rot (torque)")
    ax1.errorbar(radii[:, 0], radii[:, 3], radii[:, 4], fmt="s-", label="R_drag (Hasimoto)")
    ax1.axhline(R_COLLOID, color="k", ls=":", label=f"{R_COLLOID}")
    ax1.set_xlabel("rc_cs")
    ax1.set_ylabel("hydrodynamic radius")
    ax1.legend()
    ax2.loglog(t, msd, label=f"colloids, phi = {m['gk_phi']}")
    ax2.loglog(t, 6 * d_box.mean * t, "--", label=f"6 D t, D (GK) = {d_box.mean:.4f}")
    ax2.set_xlabel("t")
    ax2.set_ylabel("MSD")
    ax2.legend()
    # parameter: rc_cs, or dt for the stability rows, or the integrator for the dt row
    fig.save(["quantity", "parameter", "value", "stderr"],
             [(q, str(rc), f"{v:.6g}", e if e == "" else f"{e:.3g}") for q, rc, v, e in rows])


if __name__ == "__main__":
    main(*sys.argv[1:])
