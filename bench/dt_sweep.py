#!/usr/bin/python3
"""Time-step sweep for the paper's colloid frictions (gammaC_cs = 500, gammaS_cs = 1800,
solvent gamma = 4.5, s = 0.25): translational and rotational kT of solvent and colloids
for fix mvv/rot lambda 0.5, lambda 0.65 and fix nve/sphere. Reports, per integrator, the
largest dt whose four temperatures all lie within 1% of kT = 1.

  /usr/bin/python3 bench/dt_sweep.py [--time T] [--dts 5e-5,1e-4,...] [--out DIR]

Writes dt_sweep.csv and dt_sweep.png in DIR (default build/bench/dt_sweep)."""

import argparse
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "python"))

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from dpdrot.decks import GROUP_TEMPERATURES, mixture  # noqa: E402
from dpdrot import Build, block_average, parse_thermo, run_deck  # noqa: E402

INTEGRATORS = {"nve/sphere": "nve/sphere", "mvv lambda=0.5": "mvv/rot lambda 0.5",
               "mvv lambda=0.65": "mvv/rot lambda 0.65"}
QUANTITIES = ["c_ts", "c_rs", "c_tc", "c_rc"]
LABELS = {"c_ts": "solvent trans", "c_rs": "solvent rot", "c_tc": "colloid trans",
          "c_rc": "colloid rot"}


def deck(build, integrator, dt, sim_time):
    nsteps = int(round(sim_time / dt))
    every = max(1, int(round(0.01 / dt)))
    return mixture(L=7.0, ncol=26) + f"""
fix 1 all {integrator}
{GROUP_TEMPERATURES}timestep {dt}
thermo {every * 10}
run {int(round(0.5 / dt))}
thermo_style custom step c_ts c_rs c_tc c_rc
thermo {every}
run {nsteps}
"""


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--time", type=float, default=10.0, help="simulated time per run")
    ap.add_argument("--dts", default="5e-5,1e-4,2e-4,3e-4,5e-4")
    ap.add_argument("--out", default=str(REPO / "build/bench/dt_sweep"))
    args = ap.parse_args()
    build = Build.find()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    dts = [float(x) for x in args.dts.split(",")]
    rows = []
    for dt in dts:
        for name, integ in INTEGRATORS.items():
            run_dir = out / f"{name.replace(' ', '_').replace('/', '_')}_{dt:g}"
            proc = run_deck(deck(build, integ, dt, args.time), run_dir, check=False,
                            timeout=7200)
            if proc.returncode != 0:
                err = next((l for l in proc.stdout.splitlines() if "ERROR" in l), "failed")
                rows.append((name, dt, *[np.nan] * 8, err))
                print(f"{name:16s} dt={dt:g}: {err}", flush=True)
                continue
            th = parse_thermo(proc.stdout)[-1]
            stats = [block_average(th[q][1:], 10) for q in QUANTITIES]
            rows.append((name, dt, *[v for s in stats for v in (s.mean, s.sem)], "ok"))
            print(f"{name:16s} dt={dt:g}: " + "  ".join(
                f"{LABELS[q]} {s}" for q, s in zip(QUANTITIES, stats)), flush=True)

    header = "integrator,dt," + ",".join(f"{q}_mean,{q}_sem" for q in QUANTITIES) + ",status"
    with open(out / "dt_sweep.csv", "w") as fh:
        fh.write(header + "\n")
        for r in rows:
            fh.write(",".join(str(v) for v in r) + "\n")

    fig, axes = plt.subplots(1, 4, figsize=(16, 4), sharey=True)
    print("\nlargest dt with all four |kT - 1| < 1% (mean), per integrator:")
    for name in INTEGRATORS:
        sel = [r for r in rows if r[0] == name]
        ok = [r[1] for r in sel if r[-1] == "ok" and
              all(abs(r[2 + 2 * k] - 1.0) < 0.01 for k in range(4))]
        print(f"  {name:16s} {max(ok) if ok else 'none'}")
        for k, q in enumerate(QUANTITIES):
            d = np.array([r[1] for r in sel if r[-1] == "ok"])
            m = np.array([r[2 + 2 * k] for r in sel if r[-1] == "ok"])
            e = np.array([r[3 + 2 * k] for r in sel if r[-1] == "ok"])
            axes[k].errorbar(d, m, yerr=e, marker="o", capsize=3, label=name)
    for k, q in enumerate(QUANTITIES):
        axes[k].axhspan(0.99, 1.01, color="gray", alpha=0.2)
        axes[k].set_xscale("log")
        axes[k].set_xlabel("dt")
        axes[k].set_title(LABELS[q])
    axes[0].set_ylabel("kT")
    axes[0].legend()
    fig.tight_layout()
    fig.savefig(out / "dt_sweep.png", dpi=110)
    print(f"wrote {out / 'dt_sweep.csv'} and {out / 'dt_sweep.png'}")


if __name__ == "__main__":
    main()
