#!/usr/bin/python3
"""Figures 5-8's dense-state study in the paper's box (issue 38): ordering, banding and
melting at phi 0.64 and 0.6 against Pe, from disordered starts, several starts per state.

  /usr/bin/python3 examples/fig06-strings/study.py [workers] [out_dir] [tags]
  (workers 0: no runs; out_dir default $DPDROT_RUNS/fig06-study; tags: a comma-separated
  subset, e.g. rot_phi0.64_Pe1_L20_s1)

Each case is one run of in.fig06 (Lees-Edwards Couette flow from the disordered builder,
the colloids dumped against the strain, the solvent and colloid velocity profiles in
blocks of 50 time units) in its own folder, in segments of 200 time units that survive a
kill (dpdrot.runner.run_case), so the study spans sessions. Start k is an independent
build and noise (dpdrot.study.start_seeds: build_seed 5871 + 1000 (k - 1), seed 34387 +
1000 (k - 1); the deck ignores the variable start itself). Run length: a strain of STRAIN
(10 at Pe 0.1, 20 above), at least MIN_TIME time units; the dump interval gives at most
about FRAMES frames. The cheapest cases run first, so that a session finishes
whole states."""

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path[:0] = [str(HERE.parents[1] / "python"), str(HERE)]

from dpdrot.params import D0, R_COLLOID  # noqa: E402
from dpdrot.study import run_plan, start_seeds  # noqa: E402
from extended import EXTENDED, MIN_TIME, run_time  # noqa: E402,F401

FRAMES = 400
# (series, phi, Pe, L, starts): Figs 6-8 at L = 20 (2 starts), the box-size column at
# L = 10 (3 starts: the transition is stochastic), the standard model at L = 20, and
# "local crystallites above phi 0.5, long-range order only near 0.64": phi 0.5-0.64 at Pe 1
# and 25 in the paper's box (the Pe 1 states of 0.6 and 0.64 are above)
STATES = ([("rot", 0.64, Pe, 20, 2) for Pe in (0.1, 0.5, 1, 1.5, 5, 10, 20, 50)]
          + [("rot", 0.6, Pe, 20, 2) for Pe in (0.1, 1, 5)]
          + [("rot", 0.64, Pe, 10, 3) for Pe in (0.1, 0.5, 1, 1.5, 5, 10, 20, 50)]
          + [("std", 0.64, Pe, 20, 2) for Pe in (0.1, 1)]
          + [("rot", phi, 25, 20, 2) for phi in (0.5, 0.55, 0.6, 0.64)]
          + [("rot", phi, 1, 20, 2) for phi in (0.5, 0.55)])


def strain(Pe):
    return 10.0 if Pe < 0.5 else 20.0


def case(series, phi, Pe, L, start):
    gdot = Pe * D0 / R_COLLOID**2
    time = run_time(gdot, strain(Pe))
    # a divisor of the 50-unit profile blocks and the 200-unit segments: no block is cut;
    # the plan's strain sets it, so that an extended case keeps its frames' spacing
    every = next(e for e in (1, 2, 5, 10, 25, 50) if e >= time / FRAMES)
    c = dict(series=series, phi=phi, Pe=Pe, L=L, time=time, every=every, start=start,
             **start_seeds(start))
    if tag(c) in EXTENDED:
        c["time"] = run_time(gdot, EXTENDED[tag(c)])
    return c


def tag(c):
    return f"{c['series']}_phi{c['phi']:g}_Pe{c['Pe']:g}_L{c['L']:g}_s{c['start']}"


def plan():
    cases = [case(series, phi, Pe, L, k) for series, phi, Pe, L, n in STATES
             for k in range(1, n + 1)]
    # the cheapest first (L^3 x time), the starts of a state together
    return sorted(cases, key=lambda c: (c["L"] ** 3 * c["time"], c["start"]))


def main(workers="2", out_dir=None, tags=None):
    run_plan(HERE / "in.fig06", plan(), tag, "the dense-state plan", "fig06-study", workers,
             out_dir, tags, lambda c: f"{c['time']:g} time units, a frame every {c['every']}")


if __name__ == "__main__":
    main(*sys.argv[1:])
