#!/usr/bin/python3
"""Neighbor-list rebuilds in fast Couette flow: fix reneighbor/shear against LAMMPS's own
check, the production step of Figure 6's deck (in.fig06, Lees-Edwards flow of the dense
suspension from the disordered builder).

  /usr/bin/python3 bench/reneighbor_shear.py [--phi 0.64] [--L 20] [--Pe 5 50]
      [--time 5] [--rounds 3] [--out DIR]

Per Pe one build runs 1 time unit into flow and writes its restart; every timed run starts
from it, --time time units, the two contenders alternated within each round. Prints the
time units per wall-clock second and the list builds per step of each, and the ratio of
the rates with quartiles. Writes reneighbor_shear-<stamp>.csv (the raw rounds) and the
printed summary."""

import argparse
import sys
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(REPO / "python"), str(REPO / "bench")]

from dpdrot import list_builds, loop_times, run_deck  # noqa: E402
from dpdrot.decks import PATHS  # noqa: E402
from dpdrot.params import value  # noqa: E402
from production import quartiles, write_results  # noqa: E402

DECK = REPO / "examples/fig06-strings/in.fig06"
CONTENDERS = ("shear", "check")     # -var reneighbor of examples/common/couette.lmp


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--phi", type=float, default=0.64)
    ap.add_argument("--L", type=float, default=20.0)
    ap.add_argument("--Pe", type=float, nargs="+", default=[5.0, 50.0])
    ap.add_argument("--time", type=float, default=5.0)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--out", default=str(REPO / "build/bench/reneighbor_shear"))
    args = ap.parse_args()
    out = Path(args.out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    common = dict(PATHS, mode="full", series="rot", phi=args.phi, L=args.L, every=1,
                  build_seed=5871, seed=34387, start=1)
    rows, lines = [], [f"in.fig06, phi {args.phi:g}, L {args.L:g}, {args.time:g} time units"
                       f" from one restart per Pe, {args.rounds} rounds: time units per"
                       " second median (quartiles), list builds per step"]
    for Pe in args.Pe:
        state = out / f"Pe{Pe:g}"
        run_deck(DECK, state, variables=dict(common, Pe=Pe, time=1 + args.time,
                                             restart_in="none", restart_out="start",
                                             segment_end=1), timeout=3600)
        rate = {c: [] for c in CONTENDERS}
        per_step = {c: [] for c in CONTENDERS}
        for r in range(args.rounds):
            for c in CONTENDERS:
                run = state / f"{c}-{r}"
                run.mkdir(exist_ok=True)
                # the deck's if tests take the restart's name, not a path
                (run / "start").unlink(missing_ok=True)
                (run / "start").symlink_to(state / "start")
                text = run_deck(DECK, run, variables=dict(
                    common, Pe=Pe, time=1 + args.time, reneighbor=c,
                    restart_in="start", restart_out="end",
                    segment_end=1 + args.time), timeout=3600).stdout
                steps = round(args.time / value("dt_production"))
                rate[c].append(args.time / loop_times(text)[-1])
                per_step[c].append(list_builds(text) / steps)
                rows.append((Pe, c, r, rate[c][-1], per_step[c][-1]))
        ratio = np.array(rate["shear"]) / np.array(rate["check"])
        lines.append(f"  Pe {Pe:g}: reneighbor/shear {quartiles(rate['shear'])}, builds/step"
                     f" {np.median(per_step['shear']):.3f}; LAMMPS check {quartiles(rate['check'])},"
                     f" builds/step {np.median(per_step['check']):.3f}; shear / check"
                     f" {quartiles(ratio)}")
    write_results(out, "reneighbor_shear", "summary", time.strftime("-%Y%m%d-%H%M%S"),
                  "\n".join(lines), "Pe,contender,round,time_units_per_s,builds_per_step", rows)


if __name__ == "__main__":
    main()
