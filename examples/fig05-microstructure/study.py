#!/usr/bin/python3
"""Figure 5 in the paper's box (issue 38, item 5): phi 0.4 at L = 20, so that the analysis'
6 x 6-diameter window holds no periodic image, at Pe 0.1 (a strain of 1), 1 and 20, three
independent builds each; the L = 10 record beside it shows whether the Pe 20 layering in y
is a box effect.

  /usr/bin/python3 examples/fig05-microstructure/study.py [workers] [out_dir] [tags] [L]
  (workers 0: no runs, only the analysis; out_dir default $DPDROT_RUNS/fig05-L<L>; tags: a
  comma-separated subset, e.g. Pe1_r2; L 20 by default, 10 for the box-size column: Pe 20
  with three builds, the same deck and analysis, so that the layering along y at L = 10
  and 20 is compared in one measure, analyze.py's density waves)

Each case is one run of in.fig05 (mode full with the case's variables) in its own folder,
resumable (dpdrot.runner.run_case). Start-up: 330 time units, more than three structural
times R^2/(6 D_L) at rest (96 at phi 0.4, dpdrot.study.STRUCTURAL_TIME) at Pe 0.1, where the
structure relaxes by diffusion, 100 at Pe 1, 20 at Pe 20 (the strain orders it within a
time unit); sampling: a strain of 1 at Pe 0.1 (643 time units), 3 at Pe 1, 150 time
units at Pe 20 (a strain of 47). Then analyze.py on every finished case."""

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path[:0] = [str(HERE.parents[1] / "python"), str(HERE)]

from analyze import main as analyze  # noqa: E402
from dpdrot.study import figure_study, study_dir  # noqa: E402

L, PHI = 20, 0.4
# (Pe, time, equil, every, replicas)
# three builds each: the error from the starts' spread (dpdrot.stats.combine_replicas)
# needs three, and the runs hold fewer than ten structural times
STATES = {20: [(0.1, 650, 330, 2, 3), (1, 200, 100, 1, 3), (20, 150, 20, 1, 3)],
          10: [(20, 150, 20, 1, 3)]}


def plan(box=L):
    return [dict(Pe=Pe, replica=k, time=time, equil=equil, every=every, L=box, phi=PHI)
            for Pe, time, equil, every, n in STATES[box] for k in range(1, n + 1)]


def tag(c):
    return f"Pe{c['Pe']:g}_r{c['replica']}"


def main(workers="2", out_dir=None, tags=None, box=str(L)):
    box = int(box)
    if box not in STATES:
        raise SystemExit(f"study: no Figure 5 plan at L = {box} (L {' or '.join(map(str, STATES))})")
    figure_study(HERE / "in.fig05", plan(box), Path(out_dir or study_dir(f"fig05-L{box}")), tag,
                 int(workers), analyze, tags=tags, what=f"the Figure 5 plan at L = {box}")


if __name__ == "__main__":
    main(*sys.argv[1:])
