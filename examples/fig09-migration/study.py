#!/usr/bin/python3
"""Figures 9-11's recorded runs: the full-mode cases of in.fig09, one LAMMPS process each
in its own folder, then analyze.py on every finished case.

  /usr/bin/python3 examples/fig09-migration/study.py [workers] [out_dir] [time]
  (workers 0: no runs, only the analysis; out_dir default build/examples/fig09-study;
  time: the suspensions' length in time units, default the deck's)

A case resumes from its restart file (written every 500 time units): rerunning with a
larger time continues every case where it stopped, so a long study spans sessions. A case
counts as finished for its time (the `done` marker holds the variables)."""

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path[:0] = [str(HERE.parents[1] / "python"), str(HERE)]

from analyze import main as analyze  # noqa: E402
from dpdrot.study import deck_cases, figure_study  # noqa: E402


def tag(c):
    return f"phi{c['phi']}_a{c['accel']}"


def main(workers="2", out_dir=None, time=None):
    cases = deck_cases(HERE / "in.fig09", "full")
    for c in cases:
        if time is not None and float(c["phi"]) > 0:
            c["time"] = time
    cases.sort(key=lambda c: -float(c["time"]))       # the suspensions first
    figure_study(HERE / "in.fig09", cases,
                 Path(out_dir or HERE.parents[1] / "build/examples/fig09-study"), tag,
                 int(workers), analyze)


if __name__ == "__main__":
    main(*sys.argv[1:])
