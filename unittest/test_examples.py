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


def test_fig03_colloid_rdf(build, tmp_path):
    out = run_example("fig03-colloid-rdf", tmp_path)
    assert (tmp_path / "fig03.png").stat().st_size > 10000
    data = np.loadtxt(tmp_path / "fig03.csv", delimiter=",", skiprows=1)
    phis = np.unique(data[:, 0])
    assert len(phis) == 3
    from dpdrot.structure import carnahan_starling_contact
    peaks = []
    for phi in phis:
        x, g = data[data[:, 0] == phi, 1], data[data[:, 0] == phi, 2]
        assert g[x < 1.8].max() == 0.0           # colloids never overlap
        near = (x > 1.8) & (x < 2.6)
        peaks.append(g[near].max())
        # dispersed, not aggregated: the contact peak stays within a factor of the
        # hard-sphere value (measured 0.8-2.0 of it: a soft wall lowers the contact value
        # at high phi, a weak solvent-mediated attraction raises it at low phi;
        # doc/calibration.md); aggregation would put it far above
        ratio = g[near].max() / carnahan_starling_contact(phi)
        assert 0.5 < ratio < 3.0, (phi, ratio, out)
        # beyond the first shells the structure decays to the ideal gas
        assert abs(g[x > 4.0].mean() - 1.0) < 0.15, (phi, out)
    assert peaks[2] > peaks[1], peaks       # the contact peak grows towards dense packing


def test_calibration_quick(build, tmp_path):
    """Single-colloid hydrodynamics with the calibrated set (short runs, wide errors):
    drag within 5 % and torque within 10 % of Stokes's values for R = 0.98, beyond 3
    standard errors; no torque at all without shear friction; RPF and Lees-Edwards
    viscosities agree."""
    out = run_example("calibration", tmp_path)
    rows = {}
    for line in (tmp_path / "calibration.csv").read_text().splitlines()[1:]:
        q, rc, v, e = line.split(",")
        rows[q] = (float(v), float(e) if e else 0.0)
    drag, drag_se = rows["drag_ratio"]
    torque, torque_se = rows["torque_ratio"]
    assert abs(drag - 1) < 0.05 + 3 * drag_se, out
    assert abs(torque - 1) < 0.10 + 3 * torque_se, out
    assert drag_se < 0.15 and torque_se < 0.1
    assert rows["torque_standard"] == (0.0, 0.0)
    (rpf, rpf_se), (le, le_se) = rows["eta_s_rpf"], rows["eta_s_le"]
    assert abs(rpf - le) < 3 * np.hypot(rpf_se, le_se), out
    assert rows["D0"][0] > 0 and (tmp_path / "calibration.png").stat().st_size > 10000
