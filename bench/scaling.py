#!/usr/bin/python3
"""Scaling benchmarks: fused dpd/rot ... exp b against hybrid/overlay dpd/rot + exp/colloid
on a phi = 0.3 suspension; cost per atom-step from 3k to 400k atoms; 2 MPI ranks and
2 OpenMP threads against 1. Contenders alternate (A B A B ...) and medians are reported;
fused and overlay alternate within one LAMMPS process.

  /usr/bin/python3 bench/scaling.py [--repeats 3] [--out DIR]"""

import argparse
import re
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "python"))

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from dpdrot import Build, loop_times, run_deck  # noqa: E402
from dpdrot.decks import (MIXTURE_PAIRS, MIXTURE_PAIRS_OVERLAY, overlay_pairs,  # noqa: E402
                          solvent_box, sorted_startup)

SOLVENT_PAIR = "pair_style dpd/rot 1.0 1.0 2981\npair_coeff 1 1 25.0 4.5 4.5 0.25\n"


# the same interactions in one style and in two (calibrated set, potentials/suspension.lmp)
CALIBRATED_FUSED = """pair_style dpd/rot 1.0 1.0 34387
pair_coeff 1 1 25.0 4.5 4.5 0.25 1.0
pair_coeff 1 2 350.0 500 1800 0.25 1.33 exp 3.0
pair_coeff 2 2 1500.0 0.045 0.045 0.25 2.05 exp 1.0
"""
CALIBRATED_OVERLAY = overlay_pairs(CALIBRATED_FUSED)
# standard DPD (s = 1, no rotation) for the size series: how LAMMPS's own pair style scales
STOCK_PAIR = "pair_style dpd 1.0 1.0 2981\npair_coeff 1 1 25.0 4.5\n"


def solvent(plugin, L, steps, pair=SOLVENT_PAIR):
    return (solvent_box(plugin, L=L, seed=8191) + pair
            + f"fix 1 all nve/sphere\ntimestep 0.005\nthermo {steps}\n"
            + sorted_startup(100) + f"run {steps}\n")


def suspension(plugin, pairs, steps, L=12.0, phi=0.3):
    ncol = int(round(phi * L**3 / (4 / 3 * np.pi * 0.98**3)))
    return f"""plugin load {plugin}
units lj
atom_style sphere
comm_modify vel yes
lattice sc {ncol / L**3}
region box block 0 {L} 0 {L} 0 {L} units box
create_box 2 box
create_atoms 2 random {ncol} 4711 NULL overlap 1.96 maxtry 5000
lattice none 1.0
create_atoms 1 random {int(3 * L**3)} 8117 NULL
group sol type 1
group col type 2
set type 1 diameter 0.54
set type 1 mass 1.0
set type 2 diameter 1.96
set type 2 mass 10.0
{pairs}neighbor 0.3 bin
neigh_modify every 1 delay 0 check yes
delete_atoms overlap 0.9 sol col
velocity all create 1.0 2357 loop geom
fix 1 all nve/sphere
timestep 0.0001
thermo {steps}
run 100
run {steps}
"""


def loop_time(text):
    return loop_times(text)[-1]


def natoms(text):
    return int(re.findall(r"for \d+ steps with (\d+) atoms", text)[-1])


def pair_time(text):
    """the Pair line of the last run's timing breakdown (average over ranks)"""
    return float(re.findall(r"^Pair\s+\|\s+\S+\s+\|\s+(\S+)", text, re.M)[-1])


def builds(text):
    return int(re.findall(r"Neighbor list builds = (\d+)", text)[-1])


def timed(build, deck, out, **kw):
    proc = run_deck(deck, out, **kw)
    return loop_time(proc.stdout), natoms(proc.stdout), pair_time(proc.stdout), builds(proc.stdout)


def alternate(build, contenders, repeats, out, details=None):
    """median loop times and the sizes; with details (a dict), also the median pair
    times and neighbor-list builds of each contender"""
    times = {k: [] for k in contenders}
    pairs = {k: [] for k in contenders}
    nbuild = {k: [] for k in contenders}
    sizes = {}
    for rep in range(repeats):
        for name, (deck, kw) in contenders.items():
            t, n, tp, nb = timed(build, deck, out / f"{rep}_{re.sub(r'[^a-z0-9]+', '_', name)}", **kw)
            times[name].append(t)
            pairs[name].append(tp)
            nbuild[name].append(nb)
            sizes[name] = n
    if details is not None:
        details.update({k: (float(np.median(pairs[k])), int(np.median(nbuild[k]))) for k in contenders})
    return {k: float(np.median(v)) for k, v in times.items()}, sizes


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--only", choices=("fused", "size", "parallel"), help="one part only")
    ap.add_argument("--out", default=str(REPO / "build/bench/scaling"))
    args = ap.parse_args()
    build = Build.find()
    out = Path(args.out)
    lines = []

    # fused and overlay alternate within one process (the pair style is redefined before
    # each run) on the same suspension; the median of the per-round ratios
    want = lambda part: args.only in (None, part)
    pair_sets = (("provisional set", (MIXTURE_PAIRS, MIXTURE_PAIRS_OVERLAY)),
                 ("calibrated set", (CALIBRATED_FUSED, CALIBRATED_OVERLAY)))
    for name, (fused, overlay) in pair_sets if want("fused") else ():
        steps, rounds = 1000, 2 * args.repeats + 1
        text = (suspension(build.plugin, fused, steps)
                + f"{overlay}run {steps}\n{fused}run {steps}\n" * rounds)
        loops = loop_times(run_deck(text, out / f"fused_{name.split()[0]}").stdout)
        loops = loops[2:]    # after the deck's warm-up and first fused run
        t_over, t_fused = np.array(loops[0::2]), np.array(loops[1::2])
        ratio = t_over / t_fused
        lines.append(f"fused dpd/rot exp b vs hybrid/overlay, phi = 0.3, L = 12, {name}: "
                     f"{np.median(t_fused):.2f} s vs {np.median(t_over):.2f} s per {steps} steps -> "
                     f"{np.median(ratio):.2f}x faster (median of {rounds} rounds in one process; "
                     f"quartiles {np.percentile(ratio, 25):.2f}, {np.percentile(ratio, 75):.2f})")
        print(lines[-1], flush=True)

    # the same number of atom-steps (8e6) at every size, after 100 steps of start-up
    sizes = {"3k": 10.0, "24k": 20.0, "100k": 32.2, "400k": 51.1}
    steps = {"3k": 2700, "24k": 330, "100k": 80, "400k": 20}
    per, n = {}, {}
    pair_per = {}
    for style, pair in (("dpd/rot", SOLVENT_PAIR), ("stock dpd", STOCK_PAIR)) if want("size") else ():
        details = {}
        med, n = alternate(build, {k: (solvent(build.plugin, L, steps[k], pair), {})
                                   for k, L in sizes.items()}, args.repeats,
                           out / f"size_{style.replace(' ', '_').replace('/', '_')}", details)
        per[style] = {k: med[k] / (n[k] * steps[k]) * 1e9 for k in sizes}
        pair_per[style] = {k: details[k][0] / (n[k] * steps[k]) * 1e9 for k in sizes}
        base, pbase = per[style]["3k"], pair_per[style]["3k"]
        lines.append(f"cost per atom-step ({style}): " + ", ".join(
            f"{k} ({n[k]} atoms) {per[style][k]:.0f} ns ({per[style][k] / base:.2f})" for k in sizes))
        lines.append(f"  pair style alone ({style}): " + ", ".join(
            f"{k} {pair_per[style][k]:.0f} ns ({pair_per[style][k] / pbase:.2f})" for k in sizes))
        lines.append(f"  neighbor-list builds per 100 steps ({style}): " + ", ".join(
            f"{k} {100 * details[k][1] / steps[k]:.1f}" for k in sizes))
        print("\n".join(lines[-3:]), flush=True)

    deck = solvent(build.plugin, 22.0, 300)
    med, _ = {}, None
    if want("parallel"):
        med, _ = alternate(
            build, {"1 rank": (deck, {}), "2 ranks": (deck, {"nprocs": 2}),
                    "1 thread omp": (deck, {"args": ["-sf", "omp", "-pk", "omp", "1"]}),
                    "2 threads omp": (deck, {"args": ["-sf", "omp", "-pk", "omp", "2"]})},
            args.repeats, out / "parallel")
        lines.append(f"32k atoms: 2 MPI ranks {med['1 rank'] / med['2 ranks']:.2f}x faster than 1; "
                     f"2 OpenMP threads {med['1 thread omp'] / med['2 threads omp']:.2f}x faster than 1")

    out.mkdir(parents=True, exist_ok=True)
    (out / f"scaling{'_' + args.only if args.only else ''}.txt").write_text("\n".join(lines) + "\n")
    if per:
        with open(out / "scaling.csv", "w") as fh:
            fh.write("pair_style,size,atoms,ns_per_atom_step,pair_ns_per_atom_step\n")
            fh.writelines(f"{st},{k},{n[k]},{per[st][k]:.2f},{pair_per[st][k]:.2f}\n"
                          for st in per for k in sizes)
        fig, ax = plt.subplots(figsize=(5, 4))
        for st in per:
            ax.semilogx([n[k] for k in sizes], [per[st][k] for k in sizes], "o-", label=f"{st}, step")
            ax.semilogx([n[k] for k in sizes], [pair_per[st][k] for k in sizes], "s--",
                        label=f"{st}, pair style")
        ax.legend()
        ax.set_xlabel("atoms")
        ax.set_ylabel("ns per atom-step")
        ax.set_ylim(0, None)
        fig.tight_layout()
        fig.savefig(out / "scaling.png", dpi=110)
    print("\n".join(lines))
    print(f"wrote {out}/scaling{'_' + args.only if args.only else ''}.txt"
          + (", scaling.csv and scaling.png" if per else ""))


if __name__ == "__main__":
    main()
