#!/usr/bin/python3
"""Summarise the long run: atoms kept, temperatures in blocks of 10^4 steps, drift."""

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))
from dpdrot import parse_thermo  # noqa: E402


def main(*logs):
    rows = {}
    for log in logs:
        for run in parse_thermo(Path(log).read_text()):
            for k, step in enumerate(run["Step"]):
                rows[int(step)] = {key: v[k] for key, v in run.items()}    # resume overwrites
    steps = np.array(sorted(rows))
    get = lambda key: np.array([rows[s][key] for s in steps])
    atoms = get("Atoms")
    print(f"steps {steps[0]}..{steps[-1]}, atoms {int(atoms.min())}..{int(atoms.max())}"
          f" ({'none lost' if atoms.min() == atoms.max() else 'ATOMS LOST'})")
    print("block      kT(all, deform)  kT(colloids)  kT(spin)  -Pxy")
    blocks = []
    for lo in range(10000, int(steps[-1]), 10000):
        sel = (steps > lo) & (steps <= lo + 10000)
        if not sel.any():
            print(f"{lo:6d}+     (no thermo output: log incomplete)")
            continue
        vals = [get(k)[sel].mean() for k in ("c_td", "c_tdc", "v_trot", "c_p[4]")]
        blocks.append(vals)
        print(f"{lo:6d}+     {vals[0]:.4f}           {vals[1]:.4f}        {vals[2]:.4f}"
              f"    {-vals[3]:.4f}")
    b = np.array(blocks)
    slope = np.polyfit(np.arange(len(b)), b[:, 0], 1)[0]
    print(f"temperature drift per 10^4 steps: {slope:+.2e} (block-to-block spread "
          f"{b[:, 0].std(ddof=1):.1e})")
    ok = atoms.min() == atoms.max() and abs(slope) < 3 * b[:, 0].std(ddof=1) + 1e-3
    print("long run:", "OK" if ok else "PROBLEM")


if __name__ == "__main__":
    main(*sys.argv[1:])
