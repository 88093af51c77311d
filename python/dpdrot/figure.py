"""The examples' figure recipe: every examples/*/analyze.py reads its run directory, prints
a comparison with the paper, and writes figNN.png and figNN.csv (a header line, then one
row per point) through this module, with matplotlib on the Agg backend.

    fig = Figure(run_dir, "fig02", "Figure 2: solvent density around one colloid")
    fig.compare("bulk density", 3.01, target=3, se=0.01)
    ax = fig.axes()
    ...
    fig.save(["r", "density"], rows)"""

from __future__ import annotations

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def arguments(argv=None):
    """(run directory, mode) from an analyze.py command line: [run_dir] [quick|full]."""
    args = list(sys.argv[1:] if argv is None else argv)
    return Path(args[0] if args else "."), (args[1] if len(args) > 1 else "quick")


class Figure:
    """One figure of an example: its printed report, its PNG and its CSV."""

    def __init__(self, run_dir, name: str, title: str):
        self.run = Path(run_dir)
        self.name = name
        self.png = self.run / f"{name}.png"
        self.csv = self.run / f"{name}.csv"
        self.title = title
        self.fig = None
        print(title)

    def say(self, text: str):
        print(f"  {text}")

    def compare(self, label: str, measured: float, target=None, se=None, what="target",
                fmt=".3f"):
        """Print one measured value against its target (the paper, a theory): the value,
        its standard error and, with both, the deviation in standard errors."""
        text = f"{label}: {measured:{fmt}}"
        if se is not None:
            text += f" +- {se:.2g}"
        if target is not None:
            text += f" ({what} {target:{fmt}}"
            if se:
                text += f", {(measured - target) / se:+.1f} SE"
            text += ")"
        self.say(text)

    def axes(self, ncols: int = 1, figsize=(5, 4), suptitle=None, nrows: int = 1, **subplots):
        """The figure's axes (nrows x ncols, one row by default); further keywords go to
        plt.subplots."""
        self.fig, ax = plt.subplots(nrows, ncols, figsize=figsize, **subplots)
        if suptitle:
            self.fig.suptitle(suptitle)
        return ax

    def save(self, columns, rows, fmt=None):
        """Write the PNG (dpi 120) and the CSV: a header of column names, one row per
        point; fmt, if given, one format per column (e.g. ".5f"), else repr-like %g."""
        self.fig.tight_layout()
        self.fig.savefig(self.png, dpi=120)
        plt.close(self.fig)
        write_csv(self.csv, columns, rows, fmt)
        self.say(f"wrote {self.png} and {self.csv}")

    def table(self, suffix: str, columns, rows, fmt=None):
        """A second CSV of the figure, NAME_SUFFIX.csv (e.g. the numbers its images give)."""
        path = self.run / f"{self.name}_{suffix}.csv"
        write_csv(path, columns, rows, fmt)
        self.say(f"wrote {path}")
        return path


def write_csv(path, columns, rows, fmt=None):
    """A header of column names, one row per point; fmt, if given, one format per column
    (e.g. ".5f"), else repr-like %g; strings are written as they are."""
    fmt = fmt or [".10g"] * len(columns)
    with open(path, "w") as fh:
        fh.write(",".join(columns) + "\n")
        for row in rows:
            if len(row) != len(columns):
                raise ValueError(f"{path}: a row of {len(row)} values for {len(columns)} columns")
            fh.write(",".join(v if isinstance(v, str) else f"{v:{f}}"
                              for v, f in zip(row, fmt)) + "\n")
