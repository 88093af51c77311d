#!/usr/bin/python3
"""The paper's movie (Supporting Information): the disorder-to-strings transition at
phi = 0.64 as an animated GIF, the colloids seen along the flow (x) frame by frame, those
in x-strings coloured by string (analyze.along_flow).

  /usr/bin/python3 examples/fig06-strings/animate.py CASE_DIR OUT.gif [frames] [fps]

CASE_DIR is one finished in.fig06 case (a study folder, e.g.
$DPDROT_RUNS/fig06-study/rot_phi0.64_Pe5_L20_s2); frames (default 40) are picked evenly
in strain from the start to the end."""

import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path[:0] = [str(HERE.parents[1] / "python"), str(HERE)]

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.animation import FuncAnimation, PillowWriter  # noqa: E402

from analyze import along_flow, read_cases, steps_of  # noqa: E402
from dpdrot import read_dump_cells, read_dump_frames  # noqa: E402


def main(case_dir, out_gif, nframes="40", fps="6"):
    run = Path(case_dir)
    case = read_cases(run)[0]
    dump = run / f"colloids_{case['tag']}.dump"
    frames = read_dump_frames(dump, ["x", "y", "z"])
    cells = read_dump_cells(dump)
    steps = steps_of(dump)
    strain = case["gdot"] * case["dt"] * (steps - steps[0])
    picks = np.linspace(0, len(frames) - 1, int(nframes)).round().astype(int)
    fig, ax = plt.subplots(figsize=(4.2, 4.5))
    fig.subplots_adjust(left=0.16, bottom=0.12)

    def draw(k):
        ax.clear()
        along_flow(ax, frames[picks[k]], cells[picks[k]], strain[picks[k]], size=6)
        fig.suptitle(f"{case['series']} phi {case['phi']:.2f}, Pe {case['Pe']:g}, L = "
                     f"{case['L']:g}: seen along the flow", fontsize=9)

    FuncAnimation(fig, draw, frames=len(picks)).save(out_gif, writer=PillowWriter(fps=int(fps)),
                                                     dpi=72)
    plt.close(fig)
    print(f"wrote {out_gif}: {len(picks)} frames, strain 0 to {strain[-1]:.1f}, "
          f"{Path(out_gif).stat().st_size / 1e6:.2f} MB")


if __name__ == "__main__":
    main(*sys.argv[1:])
