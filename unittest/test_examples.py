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


def potential_value(name, path=REPO / "potentials/suspension.lmp"):
    """The default of an index variable of the calibrated parameter set."""
    for line in path.read_text().splitlines():
        parts = line.split()
        if parts[:2] == ["variable", name] and parts[2] == "index":
            return float(parts[3])
    raise KeyError(name)


def run_example(name, tmp_path, mode="quick", nprocs="2", timeout=900):
    env = dict(os.environ, DPDROT_OUT=str(tmp_path))
    proc = subprocess.run(["bash", str(REPO / f"examples/{name}/run.sh"), mode, nprocs],
                          env=env, stdin=subprocess.DEVNULL, capture_output=True, text=True,
                          timeout=timeout)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    print(proc.stdout)
    return proc.stdout


def test_fig02_solvation(build, tmp_path):
    out = run_example("fig02-solvation", tmp_path)
    assert (tmp_path / "fig02.png").stat().st_size > 10000
    data = np.loadtxt(tmp_path / "fig02.csv", delimiter=",", skiprows=1)
    r, rho, err, rel = data.T
    far = (r > 3.0) & (r < 4.0)
    bulk, bulk_se = rho[far].mean(), rho[far].std(ddof=1) / np.sqrt(far.sum())
    # the solvent is at the set density far from the colloid (deletion left density 3)
    assert abs(bulk - 3.0) < 0.05 + 4 * bulk_se, out
    # impenetrable core, and a solvation layer denser than bulk by many standard errors
    assert rel[r < 0.6].max() < 0.01
    k = np.argmax(rho)
    assert rho[k] - bulk > 5 * np.hypot(err[k], bulk_se) and rho[k] > 1.1 * bulk
    # the half-bulk radius: at or inside the colloid radius (no depletion at contact),
    # beyond the solvent-free core the builder uses
    r_half = np.interp(0.5 * bulk, rho[r < r[k]], r[r < r[k]])
    assert potential_value("r_excl") - 0.05 < r_half <= 0.98 + 0.02, r_half
