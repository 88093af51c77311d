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
