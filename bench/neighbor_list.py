#!/usr/bin/python3
"""pair_style dpd/rot's own per-type cell list (neigh own, the default) against LAMMPS's
list (neigh lammps) in the figure decks' production step (fix shardlow/rot + fix mvv/rot at
the set's dt_production), alternated within one LAMMPS process per round: the time per
step and the time of the pair forces plus the neighbor lists (LAMMPS's Pair + Neigh
sections: the own list is built inside Pair), for the shipped set's suspensions. Medians
and quartiles over the rounds; ratios between adjacent runs of the same state.

  /usr/bin/python3 bench/neighbor_list.py [--rounds 5] [--steps 2000] [--np 1]
      [--phi 0.3 0.5] [--L 10 20] [--out DIR]

States are the restarts of bench/production.py (built if missing, in the same folder).
Writes neighbor_list-<date>-<time>.csv and summary-<date>-<time>.txt into --out."""

import argparse
import re
import sys
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "python"))
sys.path.insert(0, str(REPO / "bench"))

from dpdrot import Build, loop_times, run_deck  # noqa: E402
from dpdrot.decks import PATHS  # noqa: E402
from production import (INIT, INTEGRATOR, build_states, quartiles, run_steps,  # noqa: E402
                        state_name, write_results)

CHOICES = ("own", "lammps")


def set_file(choice, out):
    """The shipped set with the neigh keyword on its pair_style line."""
    text = (REPO / "potentials/suspension.lmp").read_text()
    line = "pair_style dpd/rot ${T} 1.0 ${seed}"
    assert line in text, "the set's pair_style line changed"
    path = out / f"suspension_neigh_{choice}.lmp"
    path.write_text(text.replace(line, f"{line} neigh {choice}"))
    return path


def sections(text, name):
    """The average time of one section of LAMMPS's timer breakdown, every run in order."""
    return [float(t) for t in re.findall(rf"^{name}\s*\|\s*\S+\s*\|\s*([0-9.eE+-]+)", text, re.M)]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--steps", type=int, default=2000, help="timed steps at L = 10")
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--phi", type=float, nargs="+", default=[0.3, 0.5])
    ap.add_argument("--L", type=float, nargs="+", default=[10.0, 20.0])
    ap.add_argument("--out", default=str(REPO / "build/bench/production"))
    args = ap.parse_args()
    stamp = time.strftime("-%Y%m%d-%H%M%S")
    out = Path(args.out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    build = Build.find()
    states = [(phi, L) for L in args.L for phi in args.phi]
    build_states(build, states, out)
    sets = {c: set_file(c, out) for c in CHOICES}
    lines = []
    for phi, L in states:
        for r in range(args.rounds):
            for c in CHOICES:
                lines += ["clear", f"include {INIT}",
                          f"read_restart {out / (state_name(phi, L) + '.restart')}",
                          f"include {sets[c]}", f"include {INTEGRATOR}", "thermo 0",
                          "run 50", f"run {run_steps(args.steps, L)}"]
    text = run_deck("\n".join(lines) + "\n", out / f"neighbor_list{stamp}", nprocs=args.np,
                    variables=PATHS, build=build, timeout=7200).stdout
    shape = (len(states), args.rounds, len(CHOICES))
    steps = np.array([run_steps(args.steps, L) for _, L in states])[:, None, None]
    per_step = np.array(loop_times(text)[1::2]).reshape(shape) / steps
    lists = (np.array(sections(text, "Pair")[1::2]) + np.array(sections(text, "Neigh")[1::2]))
    lists = lists.reshape(shape) / steps
    summary = [f"per step (ms), own / lammps alternated in one process, {args.rounds} rounds, "
               f"{args.np} rank(s): median (quartiles)"]
    rows = []
    for s, (phi, L) in enumerate(states):
        own, lam = per_step[s, :, 0], per_step[s, :, 1]
        own_l, lam_l = lists[s, :, 0], lists[s, :, 1]
        summary.append(
            f"  phi {phi:g} L {L:g}: step own {quartiles(1e3 * own)}, lammps {quartiles(1e3 * lam)},"
            f" lammps/own {quartiles(lam / own)}; pair + lists own {quartiles(1e3 * own_l)},"
            f" lammps {quartiles(1e3 * lam_l)}")
        rows += [(phi, L, r, c, per_step[s, r, k], lists[s, r, k])
                 for r in range(args.rounds) for k, c in enumerate(CHOICES)]
    write_results(out, "neighbor_list", "summary-neighbor_list", stamp, "\n".join(summary),
                  "phi,L,round,neigh,s_per_step,pair_plus_neigh_s_per_step", rows)


if __name__ == "__main__":
    main()
