#!/usr/bin/python3
"""Two builds of the plugin against each other on bench/pair_cost.py's contenders: runs of
the old and the new build alternate (old, new, old, new, ...), each run one LAMMPS process
with every contender in rounds; a contender's new/old ratio is taken between the same
round of adjacent runs, raw and normalised by stock pair_style dpd of the same round (the
code both builds share, so its ratio shows the machine's noise). Medians and quartiles.

  /usr/bin/python3 bench/ab_builds.py OLD_BUILD NEW_BUILD [--runs 4] [--L 14] [--steps 300]
      [--repeats 5] [--out DIR]

A build directory is one with dpdrotplugin.so and env.sh (cmake's build/, or a copy)."""

import argparse
import os
import subprocess
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "python"))
sys.path.insert(0, str(REPO / "bench"))

from dpdrot.readers import loop_times  # noqa: E402
from pair_cost import CONTENDERS  # noqa: E402


def one_run(build, out, args):
    cmd = [sys.executable, str(REPO / "bench/pair_cost.py"), "--L", str(args.L), "--steps",
           str(args.steps), "--repeats", str(args.repeats), "--no-noise", "--out", str(out)]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL,
                   env=dict(os.environ, DPDROT_BUILD=str(Path(build).resolve())))
    loops = loop_times((out / "rounds" / "log.lammps").read_text())[1:]   # [0]: start-up
    return np.array(loops).reshape(args.repeats, len(CONTENDERS))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("old")
    ap.add_argument("new")
    ap.add_argument("--runs", type=int, default=4, help="runs of each build")
    ap.add_argument("--L", type=float, default=14.0)
    ap.add_argument("--steps", type=int, default=300)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--out", default=str(REPO / "build/bench/ab_builds"))
    args = ap.parse_args()
    out = Path(args.out)
    raw, norm = [], []
    for r in range(args.runs):
        t_old = one_run(args.old, out / f"old-{r}", args)
        t_new = one_run(args.new, out / f"new-{r}", args)
        raw.append(t_new / t_old)
        norm.append((t_new / t_new[:, :1]) / (t_old / t_old[:, :1]))
    raw, norm = np.concatenate(raw), np.concatenate(norm)
    q = lambda x: f"{np.median(x):.3f} ({np.percentile(x, 25):.3f}, {np.percentile(x, 75):.3f})"
    lines = [f"new/old over {args.runs} run pairs x {args.repeats} rounds "
             f"(L = {args.L:g}, {args.steps} steps): median (quartiles)",
             f"  {'contender':26s} {'loop time':24s} cost / stock dpd of the same round"]
    for k, name in enumerate(CONTENDERS):
        lines.append(f"  {name:26s} {q(raw[:, k]):24s} {'-' if k == 0 else q(norm[:, k])}")
    text = "\n".join(lines) + "\n"
    out.mkdir(parents=True, exist_ok=True)
    (out / "ab_builds.txt").write_text(text)
    print(text + f"wrote {out / 'ab_builds.txt'}")


if __name__ == "__main__":
    main()
