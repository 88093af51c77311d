#!/usr/bin/python3
"""Time step against error and cost: fix shardlow/rot (exact pair friction) against
fix mvv/rot (explicit, lambda 0.5) on the calibrated suspension, and the solvent
viscosity of shardlow/rot at large steps against the small-step value.

  /usr/bin/python3 bench/shardlow_dt.py [--time 4] [--L 10] [--phi 0.1] [--out DIR]

For each integrator and dt: the translational and rotational temperatures of solvent and
colloids (block averages), or the error that stopped the run; wall time per step and per
unit of simulated time. The cost ratio per step is measured separately, alternating the
two integrators (A B A B) at the same dt, median of 3. The viscosity is from reverse
Poiseuille flow (velocity profile) of the pure solvent. Writes shardlow_dt.csv and
shardlow_dt.png."""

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

from dpdrot import Build, LammpsError, block_average, parse_thermo, run_deck  # noqa: E402
from dpdrot.decks import GROUP_TEMPERATURES  # noqa: E402
from dpdrot.solvent import rpf  # noqa: E402

VARS = dict(potentials=REPO / "potentials", examples=REPO / "examples")
INTEGRATORS = {"mvv/rot": "fix 1 all mvv/rot\n",
               "shardlow/rot": "fix 0 all shardlow/rot\nfix 1 all mvv/rot\n"}
DTS = (0.0002, 0.0005, 0.001, 0.002, 0.005, 0.01)
TEMPS = ("c_ts", "c_rs", "c_tc", "c_rc")


def build_data(out, L, phi):
    out.mkdir(parents=True, exist_ok=True)
    run_deck(f"""include {REPO}/examples/common/suspension_init.lmp
variable L index {L}
variable phi index {phi}
include {REPO}/examples/common/suspension.lmp
write_data start.data nocoeff
""", out, variables=VARS)
    return out / "start.data"


def deck(data, integrator, dt, steps, equil, every):
    return f"""include {REPO}/examples/common/suspension_init.lmp
read_data {data}
include {REPO}/potentials/suspension.lmp
group sol type 1
group col type 2
{INTEGRATORS[integrator]}{GROUP_TEMPERATURES}thermo_style custom step c_ts c_rs c_tc c_rc
timestep {dt}
thermo {every}
run {equil}
run {steps}
"""


def timed(data, out, integrator, dt, steps, nprocs):
    start = time.perf_counter()
    proc = run_deck(deck(data, integrator, dt, steps, 0, steps), out, nprocs=nprocs)
    return time.perf_counter() - start, proc


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--time", type=float, default=4.0, help="time units per run")
    ap.add_argument("--L", type=float, default=10.0)
    ap.add_argument("--phi", type=float, default=0.1)
    ap.add_argument("--np", type=int, default=2)
    ap.add_argument("--out", default=str(REPO / "build/bench/shardlow_dt"))
    args = ap.parse_args()
    Build.find()
    out = Path(args.out)
    data = build_data(out / "data", args.L, args.phi)

    # cost per step, alternated
    steps = 500
    ratios = []
    for rep in range(3):
        t_mvv, _ = timed(data, out / "cost", "mvv/rot", 0.0002, steps, args.np)
        t_sh, _ = timed(data, out / "cost", "shardlow/rot", 0.0002, steps, args.np)
        ratios.append(t_sh / t_mvv)
    ratio = float(np.median(ratios))
    print(f"cost per step, shardlow/rot over mvv/rot (same dt, {steps} steps, median of 3): "
          f"{ratio:.2f} ({', '.join(f'{r:.2f}' for r in ratios)})", flush=True)

    rows = []
    for integrator in INTEGRATORS:
        for dt in DTS:
            nsteps = int(round(args.time / dt))
            equil = int(round(0.5 / dt))
            every = max(1, nsteps // 400)
            start = time.perf_counter()
            try:
                proc = run_deck(deck(data, integrator, dt, nsteps, equil, every),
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

    # solvent viscosity at large steps (reverse Poiseuille, L = 8, 60 time units)
    visc = []
    for integrator, dt in (("mvv/rot", 0.001), ("shardlow/rot", 0.002), ("shardlow/rot", 0.005),
                           ("shardlow/rot", 0.01)):
        fix = "mvv/rot" if integrator == "mvv/rot" else "shardlow/rot\nfix 1b all mvv/rot"
        _, _, eta, se = rpf(Build.find(), out / f"rpf_{integrator.replace('/', '_')}_{dt}", 8.0,
                            int(60 / dt), fix, 0.3, dt, nprocs=args.np)
        visc.append((integrator, dt, eta, se))
        print(f"solvent viscosity (RPF) {integrator:13s} dt {dt:<6g} {eta:.3f} +- {se:.3f}"
              + (f"  ({(eta / visc[0][2] - 1) * 100:+.1f} % of the mvv/rot dt 0.001 value)"
                 if visc[0] is not visc[-1] else ""), flush=True)

    with open(out / "shardlow_dt.csv", "w") as fh:
        fh.write("integrator,dt,status," + ",".join(f"{k[2:]},{k[2:]}_sem" for k in TEMPS)
                 + ",wall_per_time_unit\n")
        for r in rows:
            fh.write(",".join(str(v) for v in r) + "\n")
        fh.write("\nintegrator,dt,eta_rpf,eta_sem\n")
        fh.writelines(f"{a},{b},{c:.5g},{d:.3g}\n" for a, b, c, d in visc)
        fh.write(f"\ncost_ratio_per_step,{ratio:.4g}\n")

    fig, ax = plt.subplots(figsize=(5.5, 4))
    for integrator, marker in (("mvv/rot", "o"), ("shardlow/rot", "s")):
        sel = [r for r in rows if r[0] == integrator and r[2] == "ok"]
        err = [max(abs(r[3 + 2 * k] - 1) for k in range(4)) for r in sel]
        ax.loglog([r[-1] for r in sel], err, marker + "-", label=integrator)
        for r, e in zip(sel, err):
            ax.annotate(f"{r[1]:g}", (r[-1], e), fontsize=7)
    ax.axhline(0.01, color="k", ls=":", label="1 %")
    ax.set_xlabel("wall time per unit of simulated time (s)")
    ax.set_ylabel("max |kT - 1| over the four temperatures")
    ax.legend()
    ax.set_title("Run time against temperature error")
    fig.tight_layout()
    fig.savefig(out / "shardlow_dt.png", dpi=120)
    print(f"wrote {out / 'shardlow_dt.csv'} and {out / 'shardlow_dt.png'}")


if __name__ == "__main__":
    main()
