#!/usr/bin/python3
"""Figures 9-11 with honest errors (issue 34, item 3): the reverse-Poiseuille cases of
in.fig09 from independent starts, and the channel width varied at the largest Pe.

  /usr/bin/python3 examples/fig09-migration/replica_study.py [workers] [out_dir] [tags]
  (workers 0: no runs; out_dir default $DPDROT_RUNS/fig09-replicas; tags: a comma-separated
  subset, e.g. phi0.26_a0.23_W12_s1)

Each case is one run of in.fig09 (mode full: H = 10, slabs of 0.5, blocks of 20 time units)
for one (phi, accel, W) in its own folder, resumable (dpdrot.runner.run_case), so the
study spans sessions. Start k is an independent build and noise (dpdrot.study.start_seeds).
The plan:

- phi 0.26, W = 8 (the recorded box) at accel 0.023, 0.07, 0.23 (Pe about 1.5, 5, 15):
  3 starts each, 3000 time units after 20, the recorded length (the centre/edge ratio's
  blocks settle within 1000);
- phi 0.26, W = 12 at accel 0.23 (the largest Pe): 2 starts, the box-width check;
- phi 0.5, W = 8 at accel 0.23 and 0.45 (Figure 12's Poiseuille series): 3 starts, three
  structural times R^2/(6 D_L) at rest (dpdrot.study.STRUCTURAL_TIME: 566, so 1700 time
  units; the channel's shear relaxes it faster, so this is the safe side).

The cheapest cases run first and the starts of a (phi, accel, W) together, so that a session
finishes whole states."""

import math
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1] / "python"))

from dpdrot.study import STRUCTURAL_TIME, run_plan, start_seeds  # noqa: E402

H, EQUIL = 10, 20
# (phi, accel, W, starts, time)
STATES = ([(0.26, accel, 8, 3, 3000) for accel in (0.023, 0.07, 0.23)]
          + [(0.26, 0.23, 12, 2, 3000)]
          + [(0.5, accel, 8, 3, 100 * math.ceil(3 * STRUCTURAL_TIME[0.5] / 100))
             for accel in (0.23, 0.45)])


def case(phi, accel, W, start, time):
    return dict(phi=phi, accel=accel, W=W, H=H, time=time, equil=EQUIL, start=start,
                **start_seeds(start))


def tag(c):
    return f"phi{c['phi']:g}_a{c['accel']:g}_W{c['W']:g}_s{c['start']}"


def plan():
    cases = [case(phi, accel, W, k, time) for phi, accel, W, n, time in STATES
             for k in range(1, n + 1)]
    # the cheapest first (box volume x time), the starts of a state together
    return sorted(cases, key=lambda c: (c["W"] ** 2 * c["time"], c["phi"], c["accel"], c["start"]))


def main(workers="2", out_dir=None, tags=None):
    run_plan(HERE / "in.fig09", plan(), tag, "the migration replica plan", "fig09-replicas",
             workers, out_dir, tags)


if __name__ == "__main__":
    main(*sys.argv[1:])
