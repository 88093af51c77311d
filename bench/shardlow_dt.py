#!/usr/bin/python3
"""Run time against error: the time step of each integrator against the error in the
translational and rotational temperatures of solvent and colloids and in the solvent
viscosity, and the wall time per unit of simulated time.

  /usr/bin/python3 bench/shardlow_dt.py [--setup calibrated|planning] [--phi 0.3] [--L 10]
      [--time 4] [--integrators nve/sphere,mvv/rot,mvv/rot-0.65,shardlow/rot] [--np 1]
      [--no-viscosity] [--cost-only] [--out DIR]

Setups: `calibrated` is the suspension of potentials/suspension.lmp built by
examples/common/suspension.lmp at --phi; `planning` is the mixture the shardlow/rot issue was
planned on (10 colloids in a 10^3 box, R = 0.98, m = 10, cs repulsion a = 30, b = 3, rc =
1.6; the paper's frictions). For each integrator and dt: the four temperatures (block
averages) or the error that stopped the run, and the wall time per time unit. The cost per
step of shardlow/rot against mvv/rot is measured at the same dt (same neighbor-list
rebuilds), alternating them in blocks within one process (A B A B), median ratio. The viscosity is that
of the pure solvent from reverse Poiseuille flow (L = 8, 60 time units) against mvv/rot at
dt = 0.0005. Writes shardlow_dt.csv and shardlow_dt.png."""

import argparse
import sys
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "python"))

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from dpdrot import Build, LammpsError, block_average, loop_times, parse_thermo, run_deck  # noqa: E402
from dpdrot.decks import GROUP_TEMPERATURES, MIXTURE_PAIRS, mixture, suspension  # noqa: E402
from dpdrot.solvent import rpf  # noqa: E402

INTEGRATORS = {"nve/sphere": "fix 1 all nve/sphere\n",
               "mvv/rot": "fix 1 all mvv/rot\n",
               "mvv/rot-0.65": "fix 1 all mvv/rot lambda 0.65\n",
               "shardlow/rot": "fix 0 all shardlow/rot\nfix 1 all mvv/rot\n"}
# the same integrators as the style part of "fix 1 all <style>" (solvent.rpf)
RPF_FIX = {"nve/sphere": "nve/sphere", "mvv/rot": "mvv/rot", "mvv/rot-0.65": "mvv/rot lambda 0.65",
           "shardlow/rot": "shardlow/rot\nfix 1b all mvv/rot"}
DTS = (0.0002, 0.0005, 0.001, 0.002, 0.005, 0.01)
TEMPS = ("c_ts", "c_rs", "c_tc", "c_rc")
VISC_DTS = (0.001, 0.002, 0.005)


def build_data(build, out, setup, L, phi):
    out.mkdir(parents=True, exist_ok=True)
    if setup == "calibrated":
        run_deck(suspension(L=L, phi=phi) + "write_data start.data nocoeff\n", out)
    else:
        run_deck(mixture(L=L, ncol=10) + "write_data start.data nocoeff\n", out)
    return out / "start.data"


def pairs(setup):
    return (f"include {REPO}/potentials/suspension.lmp\n" if setup == "calibrated"
            else MIXTURE_PAIRS)


def deck(data, setup, integrator, dt, steps, equil, every):
    return f"""include {REPO}/examples/common/suspension_init.lmp
read_data {data}
{pairs(setup)}group sol type 1
group col type 2
{INTEGRATORS[integrator]}{GROUP_TEMPERATURES}thermo_style custom step c_ts c_rs c_tc c_rc
timestep {dt}
thermo {every}
run {equil}
run {steps}
"""


COST_BLOCKS, COST_STEPS = 8, 1000


def cost_ratio(data, setup, nprocs, out):
    """Cost per step of shardlow/rot over mvv/rot at the same dt: the two alternate in
    blocks within one LAMMPS process (the pair style follows the fixes at each run's
    init), so both see the same machine and state; each block pair gives a ratio of
    loop times, and the median of the ratios is returned with all of them. Blocks are
    long enough that the sweep list built at each run's first step costs what the
    neighbor rebuilds of a long run cost."""
    block = f"""unfix 1
fix 1 all mvv/rot
run {COST_STEPS}
unfix 1
fix 0 all shardlow/rot
fix 1 all mvv/rot
run {COST_STEPS}
unfix 0
"""
    text = deck(data, setup, "mvv/rot", 0.0002, COST_STEPS, 0, COST_STEPS)
    proc = run_deck(text + block * COST_BLOCKS, out, nprocs=nprocs)
    loops = loop_times(proc.stdout)[2:]    # after the warm-up runs of the deck
    ratios = np.array(loops[1::2]) / np.array(loops[0::2])
    return float(np.median(ratios)), ratios


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--setup", choices=("calibrated", "planning"), default="calibrated")
    ap.add_argument("--time", type=float, default=4.0, help="time units per run")
    ap.add_argument("--L", type=float, default=10.0)
    ap.add_argument("--phi", type=float, default=0.3)
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--integrators", default=",".join(INTEGRATORS))
    ap.add_argument("--no-viscosity", action="store_true")
    ap.add_argument("--cost-only", action="store_true", help="only the cost ratio per step")
    ap.add_argument("--out", default=str(REPO / "build/bench/shardlow_dt"))
    args = ap.parse_args()
    build = Build.find()
    chosen = args.integrators.split(",")
    out = Path(args.out) / args.setup
    data = build_data(build, out / "data", args.setup, args.L, args.phi)
    print(f"setup {args.setup} (L = {args.L:g}" + (f", phi = {args.phi:g}" if args.setup ==
          "calibrated" else ", 10 colloids") + f"), {args.np} rank(s)", flush=True)

    ratio, ratios = cost_ratio(data, args.setup, args.np, out / "cost")
    print(f"cost per step, shardlow/rot over mvv/rot (dt 0.0002 for both, {COST_BLOCKS} "
          f"alternated blocks of {COST_STEPS} steps in one process, median): {ratio:.3f} "
          f"(quartiles {np.percentile(ratios, 25):.3f}, {np.percentile(ratios, 75):.3f})",
          flush=True)
    if args.cost_only:
        return

    rows = []
    for integrator in chosen:
        for dt in DTS:
            nsteps = int(round(args.time / dt))
            equil = int(round(0.5 / dt))
            every = max(1, nsteps // 400)
            start = time.perf_counter()
            try:
                proc = run_deck(deck(data, args.setup, integrator, dt, nsteps, equil, every),
                                out / f"{integrator.replace('/', '_')}_{dt}", nprocs=args.np)
            except LammpsError as err:
                print(f"{integrator:13s} dt {dt:<7g} stopped: {err}", flush=True)
                rows.append((integrator, dt, "blow-up", *([np.nan] * 9)))
                continue
            wall = time.perf_counter() - start
            th = parse_thermo(proc.stdout)[-1]
            T = {k: block_average(th[k][1:], 10) for k in TEMPS}
            worst = max(abs(T[k].mean - 1) for k in TEMPS)
            per_time = wall / (args.time + 0.5)
            print(f"{integrator:13s} dt {dt:<7g} " + "  ".join(f"{k[2:]} {T[k]}" for k in TEMPS)
                  + f"  max|kT-1| {worst:.4f}  wall/time unit {per_time:.1f} s", flush=True)
            rows.append((integrator, dt, "ok", *[v for k in TEMPS for v in (T[k].mean, T[k].sem)],
                         per_time))

    visc = []
    if not args.no_viscosity:
        ref = rpf(build, out / "rpf_ref", 8.0, int(60 / 0.0005), "mvv/rot", 0.3, 0.0005,
                  nprocs=args.np)[2:]
        print(f"solvent viscosity (RPF, L = 8, 60 time units) mvv/rot dt 0.0005 (reference): "
              f"{ref[0]:.3f} +- {ref[1]:.3f}", flush=True)
        for integrator in chosen:
            fix = RPF_FIX[integrator]
            for dt in VISC_DTS:
                try:
                    _, _, eta, se = rpf(build, out / f"rpf_{integrator.replace('/', '_')}_{dt}",
                                        8.0, int(60 / dt), fix, 0.3, dt, nprocs=args.np)
                except LammpsError as err:
                    print(f"solvent viscosity {integrator:13s} dt {dt:<6g} stopped: {err}", flush=True)
                    continue
                dev = eta / ref[0] - 1
                visc.append((integrator, dt, eta, se, dev))
                print(f"solvent viscosity {integrator:13s} dt {dt:<6g} {eta:.3f} +- {se:.3f} "
                      f"({100 * dev:+.1f} % of the reference)", flush=True)

    with open(out / "shardlow_dt.csv", "w") as fh:
        fh.write("integrator,dt,status," + ",".join(f"{k[2:]},{k[2:]}_sem" for k in TEMPS)
                 + ",wall_per_time_unit\n")
        for r in rows:
            fh.write(",".join(str(v) for v in r) + "\n")
        fh.write("\nintegrator,dt,eta_rpf,eta_sem,deviation\n")
        fh.writelines(f"{a},{b},{c:.5g},{d:.3g},{e:.4f}\n" for a, b, c, d, e in visc)
        fh.write(f"\ncost_ratio_per_step_same_dt,{ratio:.4g}\n")

    fig, ax = plt.subplots(figsize=(5.5, 4))
    for integrator, marker in zip(chosen, "o^vs"):
        # thermal explosions that stayed finite are left out with the stopped runs
        sel = [r for r in rows if r[0] == integrator and r[2] == "ok"
               and max(abs(r[3 + 2 * k] - 1) for k in range(4)) < 0.5]
        err = [max(abs(r[3 + 2 * k] - 1) for k in range(4)) for r in sel]
        ax.loglog([r[-1] for r in sel], err, marker + "-", label=integrator)
        for r, e in zip(sel, err):
            ax.annotate(f"{r[1]:g}", (r[-1], e), fontsize=7)
    ax.axhline(0.01, color="k", ls=":", label="1 %")
    ax.set_xlabel("wall time per unit of simulated time (s)")
    ax.set_ylabel("max |kT - 1| over the four temperatures")
    ax.legend(fontsize=8)
    ax.set_title(f"Run time against temperature error ({args.setup})")
    fig.tight_layout()
    fig.savefig(out / "shardlow_dt.png", dpi=120)

    # the cheapest setting that holds 1 % in every kT (within two standard errors: the
    # colloid temperatures of short runs carry ~1 % noise) and 3 % in the solvent viscosity
    good_eta = {(i, d) for i, d, _, _, e in visc if abs(e) < 0.03}
    ok = [r for r in rows if r[2] == "ok"
          and all(abs(r[3 + 2 * k] - 1) - 2 * r[4 + 2 * k] < 0.01 for k in range(4))
          and (args.no_viscosity or any((r[0], d) in good_eta for d in VISC_DTS if d >= r[1]))]
    if ok:
        best = min(ok, key=lambda r: r[-1])
        print(f"cheapest setting within 1 % in kT (2 SE) and 3 % in eta (at that or a larger "
              f"step): {best[0]} dt {best[1]:g}, {best[-1]:.1f} s per time unit")
    print(f"wrote {out / 'shardlow_dt.csv'} and {out / 'shardlow_dt.png'}")


if __name__ == "__main__":
    main()
