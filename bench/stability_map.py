#!/usr/bin/python3
"""Stability map of an integrator over dt x gammaS_cs x inertia factor k (I = k m R^2):
the explicit fix mvv/rot (lambda 0.5) or fix shardlow/rot (with mvv/rot for the
conservative forces, over a wider range of dt). Which runs stay finite with all of solvent
and colloid translational and spin kT within 5% of 1, which drift, which blow up (and that
a blow-up ends in an ERROR, never in silent NaN).

  /usr/bin/python3 bench/stability_map.py [--integrator mvv/rot|shardlow/rot] [--time 2]
      [--out DIR]"""

import argparse
import itertools
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "python"))

from dpdrot import Build, parse_thermo, run_deck  # noqa: E402
from dpdrot.decks import MIXTURE_PAIRS, mixture  # noqa: E402
from dpdrot.params import INERTIA_FACTOR  # noqa: E402

DTS = {"mvv/rot": [1e-4, 2e-4, 3e-4, 5e-4],
       "shardlow/rot": [1e-4, 2e-4, 5e-4, 1e-3, 2e-3, 5e-3]}
GAMMAS = [450.0, 900.0, 1800.0]
INERTIA = [0.1, INERTIA_FACTOR, 1.0]      # about the solid sphere's, both fixes' default


def deck(build, integrator, dt, gammaS, k, sim_time):
    # the provisional set with the colloid-solvent gammaS replaced
    cs = next(l for l in MIXTURE_PAIRS.splitlines() if l.startswith("pair_coeff 1 2 "))
    w = cs.split()
    pairs = MIXTURE_PAIRS.replace(cs, " ".join(w[:5] + [f"{gammaS:g}"] + w[6:]))
    every = max(1, int(round(0.01 / dt)))
    return mixture(L=7.0, ncol=26, pairs=pairs) + f"""
{"fix 0 all shardlow/rot inertia " + str(k) if integrator == "shardlow/rot" else ""}
fix 1 all mvv/rot inertia {k}
compute ts sol temp
compute_modify ts extra/dof 0
compute tc col temp
compute_modify tc extra/dof 0
compute w all property/atom omegax omegay omegaz
variable espin atom {k}*mass*radius*radius*(c_w[1]^2+c_w[2]^2+c_w[3]^2)
compute rs sol reduce sum v_espin
compute rc col reduce sum v_espin
variable trs equal c_rs/(3*count(sol))
variable trc equal c_rc/(3*count(col))
thermo_style custom step c_ts v_trs c_tc v_trc
thermo_modify norm no
timestep {dt}
thermo {every}
run {int(round(sim_time / dt))}
"""


def plot(csv_path, png_path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    lines = Path(csv_path).read_text().splitlines()[1:]
    colours = {"stable": "tab:green", "finite": "tab:orange", "blow-up": "tab:red"}
    fig, axes = plt.subplots(1, len(INERTIA), figsize=(4 * len(INERTIA), 3.5), sharey=True)
    for ax, k in zip(axes, INERTIA):
        for line in lines:
            dt, g, kk, state = line.split(",")[:4]
            if float(kk) != k:
                continue
            ax.scatter(float(dt), float(g), s=120, c=colours[state.split(";")[0].split()[0]])
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("dt")
        ax.set_title(f"I = {k} m R^2")
    axes[0].set_ylabel("gammaS_cs")
    for name, c in colours.items():
        axes[-1].scatter([], [], c=c, label=name)
    axes[-1].legend(loc="lower left", fontsize=8)
    fig.tight_layout()
    fig.savefig(png_path, dpi=110)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--integrator", choices=tuple(DTS), default="mvv/rot")
    ap.add_argument("--time", type=float, default=2.0)
    ap.add_argument("--out", default=None, help="default build/bench/stability_map[_shardlow]")
    ap.add_argument("--plot-only", action="store_true", help="redraw the PNG from the CSV")
    args = ap.parse_args()
    suffix = "_shardlow" if args.integrator == "shardlow/rot" else ""
    out = Path(args.out or REPO / f"build/bench/stability_map{suffix}")
    if args.plot_only:
        plot(out / "stability_map.csv", out / "stability_map.png")
        return
    build = Build.find()
    rows = []
    for dt, g, k in itertools.product(DTS[args.integrator], GAMMAS, INERTIA):
        proc = run_deck(deck(build, args.integrator, dt, g, k, args.time),
                        out / f"dt{dt:g}_g{g:g}_k{k:g}",
                        check=False, timeout=3600)
        runs = parse_thermo(proc.stdout)
        finite = all(np.all(np.isfinite(v)) for r in runs for v in r.values())
        if proc.returncode != 0:
            err = next((l for l in proc.stdout.splitlines() if l.startswith("ERROR")), "")
            state, temps = ("blow-up; " + (err.split("(")[0].strip() or "no ERROR line")), []
        else:
            th = runs[-1]
            half = len(th["Step"]) // 2    # second half of the run
            temps = [float(np.mean(th[c][half:])) for c in ("c_ts", "v_trs", "c_tc", "v_trc")]
            ok = all(abs(t - 1) < 0.05 for t in temps)
            state = "stable" if ok else "finite; |kT-1| > 5%"
        rows.append((dt, g, k, state, finite, temps))
        print(f"dt {dt:g}  gammaS_cs {g:6g}  k {k:3g}: {state}"
              + (f"  kT {' '.join(f'{t:.3f}' for t in temps)}" if temps else "")
              + ("" if finite else "  NaN IN OUTPUT"), flush=True)
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "stability_map.csv", "w") as fh:
        fh.write("dt,gammaS_cs,inertia,state,finite_output,kT_sol,kT_sol_spin,kT_col,kT_col_spin\n")
        for dt, g, k, state, finite, temps in rows:
            t = ",".join(f"{x:.4f}" for x in temps) if temps else ",,,"
            fh.write(f"{dt:g},{g:g},{k:g},{state},{finite},{t}\n")
    plot(out / "stability_map.csv", out / "stability_map.png")
    print(f"wrote {out / 'stability_map.csv'} and {out / 'stability_map.png'}")


if __name__ == "__main__":
    main()
