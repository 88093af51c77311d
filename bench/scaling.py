#!/usr/bin/python3
"""Scaling benchmarks: fused dpd/rot ... exp b against hybrid/overlay dpd/rot + exp/colloid
on a phi = 0.3 suspension; cost per atom-step from 3k to 400k atoms; 2 MPI ranks and
2 OpenMP threads against 1. Contenders alternate (A B A B ...) and medians are reported.
Fused and overlay, the sizes and styles, and the OpenMP thread counts alternate within one
LAMMPS process, so that the machine's state of the moment is shared; MPI rank counts need
a process each and alternate in adjacent pairs.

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
                          solvent_box, sorted_startup, suspension as build_suspension)
from dpdrot.params import pair_lines, solvent_pair  # noqa: E402

SOLVENT_PAIR = solvent_pair(seed=2981)


# the same interactions in one style and in two (calibrated set, potentials/suspension.lmp)
CALIBRATED_FUSED = pair_lines()
CALIBRATED_OVERLAY = overlay_pairs(CALIBRATED_FUSED)
# standard DPD (s = 1, no rotation) for the size series: how LAMMPS's own pair style scales
STOCK_PAIR = "pair_style dpd 1.0 1.0 2981\npair_coeff 1 1 25.0 4.5\n"


def solvent(plugin, L, steps, pair=SOLVENT_PAIR):
    """solvent box, L on a side or L = (Lx, Ly, Lz)"""
    dims = L if isinstance(L, tuple) else (L, L, L)
    return (solvent_box(plugin, dims=dims, seed=8191) + pair
            + f"fix 1 all nve/sphere\ntimestep 0.005\nthermo {steps}\n"
            + sorted_startup(100) + f"run {steps}\n")


def suspension(pairs, steps, L=12.0, phi=0.3, set_file="suspension.lmp"):
    """The builder's suspension of a set (the pair style replaced by pairs), then a short
    and a timed run with fix nve/sphere."""
    return build_suspension(L=L, phi=phi, set_file=set_file, pairs=pairs) + f"""fix 1 all nve/sphere
timestep 0.0001
thermo {steps}
run 100
run {steps}
"""


def spread(r, fmt=".2f"):
    """median of per-round ratios with their quartiles"""
    return (f"{np.median(r):{fmt}} (quartiles {np.percentile(r, 25):{fmt}}, "
            f"{np.percentile(r, 75):{fmt}})")


def loop_time(text):
    return loop_times(text)[-1]


def in_one_process(build, systems, contenders, rounds, out, args=None):
    """Alternate contenders within one LAMMPS process. systems maps a name to a solvent
    box size L; each is built, sorted and saved once. contenders maps a name to
    (system, commands before read_restart, pair style, steps); each round reads the
    system back (clear, read_restart) and runs every contender in turn, so all of them
    share the machine's state of the moment. Returns, per contender, the lists over the
    rounds of loop time, pair time and neighbor-list builds, and the atom counts."""
    out.mkdir(parents=True, exist_ok=True)
    text = ""
    for name, L in systems.items():
        text += (solvent(build.plugin, L, 0).replace("run 0\n", "")
                 + f"write_restart {out / f'{name}.restart'}\nclear\n")
    settings = ("comm_modify vel yes\nneighbor 0.3 bin\nneigh_modify every 1 delay 0 check yes\n"
                "fix 1 all nve/sphere\ntimestep 0.005\n")
    order = [c for _ in range(rounds) for c in contenders]
    for c in order:
        system, before, pair, steps = contenders[c]
        # clear unloads plugins, so each block loads it again
        text += (f"{before}plugin load {build.plugin}\nread_restart {out / f'{system}.restart'}\n"
                 f"{pair}{settings}thermo {steps}\nrun {steps}\nclear\n")
    screen = run_deck(text, out, args=args, timeout=3600).stdout
    skip = len(systems)       # the start-up runs
    loops = loop_times(screen)[skip:]
    pairs = [float(t) for t in re.findall(r"^Pair\s+\|\s+\S+\s+\|\s+(\S+)", screen, re.M)][skip:]
    counts = [int(c) for c in re.findall(r"for \d+ steps with (\d+) atoms", screen)][skip:]
    blds = [int(b) for b in re.findall(r"Neighbor list builds = (\d+)", screen)][skip:]
    res = {c: {"loop": [], "pair": [], "builds": []} for c in contenders}
    natoms = {}
    for c, t, tp, nat, nb in zip(order, loops, pairs, counts, blds):
        res[c]["loop"].append(t)
        res[c]["pair"].append(tp)
        res[c]["builds"].append(nb)
        natoms[c] = nat
    return {c: {k: np.array(v) for k, v in r.items()} for c, r in res.items()}, natoms


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--only", choices=("fused", "size", "shape", "parallel"),
                    help="one part only (shape runs only when asked for)")
    ap.add_argument("--out", default=str(REPO / "build/bench/scaling"))
    args = ap.parse_args()
    build = Build.find()
    out = Path(args.out)
    lines = []

    # fused and overlay alternate within one process (the pair style is redefined before
    # each run) on the same suspension; the median of the per-round ratios
    want = lambda part: args.only in (None, part)
    pair_sets = (("provisional set", "provisional.lmp", (MIXTURE_PAIRS, MIXTURE_PAIRS_OVERLAY)),
                 ("calibrated set", "suspension.lmp", (CALIBRATED_FUSED, CALIBRATED_OVERLAY)))
    for name, set_file, (fused, overlay) in pair_sets if want("fused") else ():
        steps, rounds = 1000, 2 * args.repeats + 1
        text = (suspension(fused, steps, set_file=set_file)
                + f"{overlay}run {steps}\n{fused}run {steps}\n" * rounds)
        loops = loop_times(run_deck(text, out / f"fused_{name.split()[0]}").stdout)
        loops = loops[-2 * rounds:]    # after the build, the warm-up and the first fused run
        t_over, t_fused = np.array(loops[0::2]), np.array(loops[1::2])
        ratio = t_over / t_fused
        lines.append(f"fused dpd/rot exp b vs hybrid/overlay, phi = 0.3, L = 12, {name}: "
                     f"{np.median(t_fused):.2f} s vs {np.median(t_over):.2f} s per {steps} steps -> "
                     f"{spread(ratio)}x faster, median of {rounds} rounds in one process")
        print(lines[-1], flush=True)

    # every size and both styles in one LAMMPS process: each size is built and sorted
    # once and saved; each round reads every size back (clear, read_restart) and runs it
    # with each style, so all contenders share the machine's state of the moment. The
    # same number of atom-steps (8e6) at every size; medians over the rounds. The
    # machine's speed drifts within seconds, so short blocks and many rounds.
    sizes = {"3k": 10.0, "24k": 20.0, "100k": 32.2, "400k": 51.1}
    steps = {"3k": 2700, "24k": 330, "100k": 80, "400k": 20}
    styles = {"dpd/rot": SOLVENT_PAIR, "stock dpd": STOCK_PAIR}
    per, pair_per, n = {}, {}, {}
    if want("size"):
        rounds = 2 * args.repeats + 1
        res, counts = in_one_process(
            build, sizes, {(st, k): (k, "", pair, steps[k]) for k in sizes
                           for st, pair in styles.items()}, rounds, out / "size")
        for st in styles:
            n = {k: counts[st, k] for k in sizes}
            work = {k: n[k] * steps[k] for k in sizes}
            per[st] = {k: float(np.median(res[st, k]["loop"])) / work[k] * 1e9 for k in sizes}
            pair_per[st] = {k: float(np.median(res[st, k]["pair"])) / work[k] * 1e9 for k in sizes}
            # the ratio to 3k within each round, then the median over the rounds
            rel = {k: float(np.median(res[st, k]["loop"] / res[st, "3k"]["loop"]
                                      * work["3k"] / work[k])) for k in sizes}
            prel = {k: float(np.median(res[st, k]["pair"] / res[st, "3k"]["pair"]
                                       * work["3k"] / work[k])) for k in sizes}
            lines.append(f"cost per atom-step ({st}; {rounds} rounds in one process): " + ", ".join(
                f"{k} ({n[k]} atoms) {per[st][k]:.0f} ns ({rel[k]:.2f})" for k in sizes))
            lines.append(f"  pair style alone ({st}): " + ", ".join(
                f"{k} {pair_per[st][k]:.0f} ns ({prel[k]:.2f})" for k in sizes))
            lines.append(f"  neighbor-list builds per 100 steps ({st}): " + ", ".join(
                f"{k} {100 * np.median(res[st, k]['builds']) / steps[k]:.1f}" for k in sizes))
            print("\n".join(lines[-3:]), flush=True)

    # the same 400k atoms in boxes of different cross-section: LAMMPS sorts atoms by bin
    # with z slowest, so a half-list neighbor lies up to ~3 bin planes (x-y cross-sections)
    # ahead in memory, and the cross-section sets how much of that window stays in cache
    if args.only == "shape":
        shapes = {"cube": (51.1, 51.1, 51.1), "rod": (25.55, 25.55, 204.4),
                  "slab": (102.2, 102.2, 12.775)}
        rounds = 2 * args.repeats + 1
        res, counts = in_one_process(
            build, shapes, {(st, k): (k, "", pair, 20) for k in shapes
                            for st, pair in styles.items()}, rounds, out / "shape")
        for st in styles:
            rel = {k: res[st, k]["pair"] / res[st, "cube"]["pair"] for k in shapes}
            lines.append(f"400k atoms, pair style alone ({st}; {rounds} rounds), time relative "
                         "to the cube: " + ", ".join(
                             f"{k} {'x'.join(f'{d:g}' for d in shapes[k])} {spread(rel[k], '.3f')}"
                             for k in shapes))
            print(lines[-1], flush=True)

    if want("parallel"):
        # OpenMP: 1 and 2 threads alternate within one process (package omp before each
        # read_restart); MPI: the rank count needs a new process, so 1 and 2 ranks run in
        # adjacent pairs and the median of the pairs' ratios is reported
        rounds = 2 * args.repeats + 1
        omp, _ = in_one_process(
            build, {"32k": 22.0}, {f"{t} omp": ("32k", f"package omp {t}\n", SOLVENT_PAIR, 300)
                                   for t in (1, 2)}, rounds, out / "parallel_omp", ["-sf", "omp"])
        omp_ratio = omp["1 omp"]["loop"] / omp["2 omp"]["loop"]
        omp_pair = omp["1 omp"]["pair"] / omp["2 omp"]["pair"]
        deck = solvent(build.plugin, 22.0, 300)
        mpi = np.array([[loop_time(run_deck(deck, out / f"parallel_mpi/{rep}_{p}", nprocs=p).stdout)
                         for p in (1, 2)] for rep in range(rounds)])
        mpi_ratio = mpi[:, 0] / mpi[:, 1]
        lines.append(f"32k atoms, dpd/rot, {rounds} rounds: 2 MPI ranks {spread(mpi_ratio)}x "
                     f"faster than 1; 2 OpenMP threads {spread(omp_ratio)}x faster than 1 "
                     f"(pair style alone {np.median(omp_pair):.2f}x)")
        print(lines[-1], flush=True)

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
