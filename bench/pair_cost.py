#!/usr/bin/python3
"""Cost per step of dpd/rot against stock LAMMPS pair styles on the same solvent box
(density 3, rc = 1, atom_style sphere, same neighbor settings, fix nve/sphere).
Contenders run in alternation (A B C ... A B C ...) within one LAMMPS process, which
redefines the pair style before each run, so that all see the same machine state; each
contender's ratio to stock pair_style dpd in the same round is taken, and the median
over the rounds is reported.

  /usr/bin/python3 bench/pair_cost.py [--L 22] [--steps 500] [--repeats 7] [--no-noise]
      [--out DIR]"""

import argparse
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "python"))

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from dpdrot import Build, block_average, loop_times, parse_thermo, run_deck  # noqa: E402
from dpdrot.decks import (GROUP_TEMPERATURES, MIXTURE_PAIRS, mixture, solvent_box,  # noqa: E402
                          sorted_startup)

CONTENDERS = {
    "dpd": "pair_style dpd 1.0 1.0 2981\npair_coeff 1 1 25.0 4.5",
    "dpd/rot gS=0 s=1": "pair_style dpd/rot 1.0 1.0 2981\npair_coeff 1 1 25.0 4.5 0.0 1.0",
    "dpd/rot full s=1": "pair_style dpd/rot 1.0 1.0 2981\npair_coeff 1 1 25.0 4.5 4.5 1.0",
    "dpd/ext s=1": "pair_style dpd/ext 1.0 1.0 2981\npair_coeff 1 1 25.0 4.5 4.5 1.0 1.0",
    "dpd/rot full s=0.25": "pair_style dpd/rot 1.0 1.0 2981\npair_coeff 1 1 25.0 4.5 4.5 0.25",
    "dpd/ext s=0.25": "pair_style dpd/ext 1.0 1.0 2981\npair_coeff 1 1 25.0 4.5 4.5 0.25 0.25",
    "dpd/rot full s=1 uniform":
        "pair_style dpd/rot 1.0 1.0 2981 noise uniform\npair_coeff 1 1 25.0 4.5 4.5 1.0",
}


def deck(plugin, L, steps, repeats):
    """All rounds of all contenders in one deck; loop times come in that order."""
    text = solvent_box(plugin, L=L, seed=8191) + CONTENDERS["dpd"] + """
fix 1 all nve/sphere
timestep 0.005
""" + sorted_startup(200)
    for _ in range(repeats):
        for pair in CONTENDERS.values():
            text += f"{pair}\nthermo {steps}\nrun {steps}\n"
    return text


def noise_temperatures(build, out):
    """Translational and rotational kT with Gaussian and uniform noise: the solvent at dt
    0.005 (L = 8, 20 time units) and the mixture with the paper's frictions at dt 1e-4
    (L = 6, 8 colloids, 5 time units); block averages over 10 blocks."""
    lines = []
    for noise in ("gaussian", "uniform"):
        pair = f"pair_style dpd/rot 1.0 1.0 2981 noise {noise}\npair_coeff 1 1 25.0 4.5 4.5 0.25\n"
        th = parse_thermo(run_deck(solvent_box(build.plugin, L=8.0, seed=8191) + pair + """fix 1 all nve/sphere
compute rs all temp/sphere dof rotate
thermo_style custom step temp c_rs
timestep 0.005
run 400
thermo 20
run 4000
""", out / f"kT_solvent_{noise}").stdout)[-1]
        t, r = block_average(th["Temp"][1:], 10), block_average(th["c_rs"][1:], 10)
        lines.append(f"noise {noise:8s} solvent dt 0.005: kT {t}, spin kT {r}")
        pairs = MIXTURE_PAIRS.replace("34387\n", f"34387 noise {noise}\n", 1)
        th = parse_thermo(run_deck(mixture(pairs=pairs) + GROUP_TEMPERATURES + """fix 1 all nve/sphere
thermo_style custom step c_ts c_rs c_tc c_rc
timestep 0.0001
run 5000
thermo 100
run 50000
""", out / f"kT_mixture_{noise}").stdout)[-1]
        T = {k: block_average(th[k][1:], 10) for k in ("c_ts", "c_rs", "c_tc", "c_rc")}
        lines.append(f"noise {noise:8s} mixture dt 1e-4: " + ", ".join(
            f"{n} {T[k]}" for n, k in (("solvent", "c_ts"), ("solvent spin", "c_rs"),
                                       ("colloid", "c_tc"), ("colloid spin", "c_rc"))))
        print(lines[-2] + "\n" + lines[-1], flush=True)
    return lines


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--L", type=float, default=22.0)
    ap.add_argument("--steps", type=int, default=500)
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--no-noise", action="store_true", help="skip the noise-kind temperatures")
    ap.add_argument("--out", default=str(REPO / "build/bench/pair_cost"))
    args = ap.parse_args()
    build = Build.find()
    out = Path(args.out)
    proc = run_deck(deck(build.plugin, args.L, args.steps, args.repeats), out / "rounds")
    loops = loop_times(proc.stdout)[1:]
    names = list(CONTENDERS)
    rounds = np.array(loops).reshape(args.repeats, len(names))
    times = {name: rounds[:, k] for k, name in enumerate(names)}
    natoms = int(3 * args.L**3)
    rows = []
    print(f"{natoms} atoms, {args.steps} steps, {args.repeats} rounds in one process; "
          "ratios: median over rounds (quartiles)")
    for name, t in times.items():
        med = float(np.median(t))
        r = t / times["dpd"]
        rows.append((name, med, float(np.median(r)), med / (natoms * args.steps) * 1e9))
        print(f"  {name:26s} {med:8.3f} s   {rows[-1][2]:5.2f} x dpd "
              f"({np.percentile(r, 25):.2f}, {np.percentile(r, 75):.2f})   "
              f"{rows[-1][3]:6.1f} ns/atom-step")
    ratio = lambda a, b: float(np.median(times[a] / times[b]))
    print(f"  dpd/rot full / dpd/ext at s=1:    {ratio('dpd/rot full s=1', 'dpd/ext s=1'):.2f}")
    print(f"  dpd/rot full / dpd/ext at s=0.25: {ratio('dpd/rot full s=0.25', 'dpd/ext s=0.25'):.2f}")
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "pair_cost.csv", "w") as fh:
        fh.write("contender,median_loop_s,ratio_to_dpd,ns_per_atom_step\n")
        fh.writelines(f"{n},{m:.4f},{r:.3f},{p:.2f}\n" for n, m, r, p in rows)
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.barh([r[0] for r in rows], [r[2] for r in rows])
    ax.axvline(1.0, color="gray", ls=":")
    ax.set_xlabel("time per step / stock pair_style dpd")
    fig.tight_layout()
    fig.savefig(out / "pair_cost.png", dpi=110)
    print(f"wrote {out / 'pair_cost.csv'} and {out / 'pair_cost.png'}")
    if not args.no_noise:
        (out / "noise_kT.txt").write_text("\n".join(noise_temperatures(build, out)) + "\n")
        print(f"wrote {out / 'noise_kT.txt'}")


if __name__ == "__main__":
    main()
