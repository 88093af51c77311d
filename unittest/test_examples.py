"""Every example's quick mode runs and its analysis produces a plot and a CSV."""

import os
import subprocess
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]


def test_demo_quick(build, tmp_path):
    env = dict(os.environ, DPDROT_OUT=str(tmp_path), DPDROT_BUILD=str(build.path))
    proc = subprocess.run(["bash", str(REPO / "examples/demo/run.sh"), "quick", "2"], env=env,
                          stdin=subprocess.DEVNULL, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "DPD-ROT demo results" in proc.stdout
    assert (tmp_path / "demo.png").stat().st_size > 10000
    data = np.loadtxt(tmp_path / "demo.csv", delimiter=",", skiprows=1)
    r_over_R, g_cc = data[:, 1], data[:, 2]
    # colloids never overlap: no pairs well inside contact (r = 2R)
    assert g_cc[r_over_R < 1.8].max() == 0.0
    assert g_cc.max() > 1.0


def test_fig01_forces(build, tmp_path):
    env = dict(os.environ, DPDROT_OUT=str(tmp_path), DPDROT_BUILD=str(build.path))
    proc = subprocess.run(["bash", str(REPO / "examples/fig01-forces/run.sh"), "quick"], env=env,
                          stdin=subprocess.DEVNULL, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert (tmp_path / "fig01.png").stat().st_size > 10000
    rows = [l.split(",") for l in (tmp_path / "fig01.csv").read_text().splitlines()[1:]]
    by_pair = {}
    for name, x, f in rows:
        by_pair.setdefault(name, []).append((float(x), float(f)))
    for name in ("ss", "cs", "cc"):
        x, f = np.array(by_pair[name]).T
        assert abs(f[0] - 1.0) < 0.01 and abs(f[-1]) < 1e-9    # F/a = 1 at 0, 0 at rc
    # the exponential laws fall faster than the linear one at mid range
    mid = lambda name: np.interp(0.3, *np.array(by_pair[name]).T)
    assert mid("cs") < mid("ss") and mid("cc") < mid("ss")
