"""The structure and calibration examples' quick modes, with tests that can fail: the
colloid g(r) (Fig. 3) and the single-colloid hydrodynamics of the calibrated set."""

import numpy as np

from test_examples import run_example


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


def test_fig04_viscosity_quick(build, tmp_path):
    """Lees-Edwards viscosity of the calibrated suspension (L = 8, 100 time units per
    point, each series relative to its own solvent): with rotation eta_r rises with phi and
    lies near Bicerano at phi = 0.3; the standard-DPD suspension is more viscous than its
    solvent."""
    out = run_example("fig04-viscosity", tmp_path, nprocs="1")
    assert (tmp_path / "fig04.png").stat().st_size > 10000
    names = ("series,phi,phi_over_phim,Pe,shear_rate,dt,L,time_units,eta,eta_se,eta_r,"
             "eta_r_se,bicerano,deviation,main").split(",")
    rows = {}
    for line in (tmp_path / "fig04.csv").read_text().splitlines()[1:]:
        f = dict(zip(names, line.split(",")))
        rows[(f["series"], round(float(f["phi"]), 1))] = {k: float(v) for k, v in f.items()
                                                          if k != "series"}
    rot1, rot3, std3 = rows[("rot", 0.1)], rows[("rot", 0.3)], rows[("std", 0.3)]
    # the runs resolve what the loose checks below test: a large error would widen the
    # Bicerano window and the rise; the standard series' check tightens with its own error
    for r in (rot1, rot3):
        assert r["eta_r_se"] < 0.3, out
    # rises with phi
    assert rot3["eta_r"] - rot1["eta_r"] > 3 * np.hypot(rot1["eta_r_se"], rot3["eta_r_se"]), out
    # Bicerano within 25 % beyond 3 standard errors (L = 8, 100 time units; the L = 10 runs
    # of doc/calibration.md are within a few per cent)
    ref = rot3["bicerano"]
    assert abs(rot3["eta_r"] - ref) < 0.25 * ref + 3 * rot3["eta_r_se"], out
    assert std3["eta_r"] - 1 > 3 * std3["eta_r_se"], out
