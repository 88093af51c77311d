"""The structure, calibration and viscosity examples' quick modes, with tests that can
fail: the colloid g(r) (Fig. 3), the single-colloid hydrodynamics of the calibrated set,
and the relative viscosity (Fig. 4). CSV columns are read by name; each tolerance states
the quick run's measured value and error it is derived from."""

import numpy as np

from dpdrot import read_csv
from dpdrot.params import ETA_S
from dpdrot.structure import carnahan_starling_contact

from conftest import run_example


def test_fig03_colloid_rdf(build, tmp_path):
    out = run_example("fig03-colloid-rdf", tmp_path)
    assert (tmp_path / "fig03.png").stat().st_size > 10000
    data = read_csv(tmp_path / "fig03.csv")
    phis = np.unique(data["phi"])
    assert len(phis) == 3
    peaks = []
    for phi in phis:
        keep = data["phi"] == phi
        x, g = data["r_over_R"][keep], data["g"][keep]
        assert g[x < 1.8].max() == 0.0           # colloids never overlap
        near = (x > 1.8) & (x < 2.6)
        peaks.append(g[near].max())
        # dispersed, not aggregated: the contact peak stays within a factor of the
        # hard-sphere value. Measured in the quick run (production step, 40 time units
        # from the disordered start) 1.47, 0.91, 0.78 of it at phi 0.1, 0.3, 0.5 (earlier
        # mvv runs of 4 time units: 2.02, 0.94, 0.79; a soft wall lowers it at high phi,
        # doc/calibration.md); the phi = 0.1 peak of 10 colloid pairs per frame is noisy
        # (7 % per 5 blocks of frames): the window holds every value measured
        ratio = g[near].max() / carnahan_starling_contact(phi)
        assert 0.7 < ratio < 2.7, (phi, ratio, out)
        # beyond the first shells the structure decays towards the ideal gas; measured
        # 1.05, 1.10 +- 0.01, 1.005 (at phi 0.3 the second shell still lies beyond r = 4 R)
        assert abs(g[x > 4.0].mean() - 1.0) < 0.15, (phi, out)
    assert peaks[2] > peaks[1], peaks       # the contact peak grows towards dense packing


def by_quantity(path):
    """{quantity: (value, standard error)} of calibration.csv (read by column name)."""
    data = read_csv(path)
    return {q: (v, 0.0 if np.isnan(e) else e)
            for q, v, e in zip(data["quantity"], data["value"], data["stderr"])}


def test_calibration_quick(build, tmp_path):
    """Single-colloid hydrodynamics with the calibrated set at its production step (fix
    shardlow/rot, dt_production; short runs: U = 0.3 for 120 time units, Omega = 1 for 60),
    eta_s by RPF over 100 time units; the step study at the same step (doc/calibration.md,
    "Hydrodynamics at the production step") gives drag 1.032 +- 0.019 and torque
    0.943 +- 0.021. Four realizations at a third of these lengths (bench/realizations.py
    calibration, doc/calibration.md "Realization spread"): drag 1.013 (SD 0.024, quoted
    errors 0.049-0.102), torque 0.914 (SD 0.039, quoted 0.024-0.068): the 10-block errors
    scatter by a factor 2-3 and twice in four exceeded the bounds below, which at three
    times the length are 1.8 times their expected values (the 99.9 % point of an error
    from 10 blocks)."""
    out = run_example("calibration", tmp_path)
    rows = by_quantity(tmp_path / "calibration.csv")
    drag, drag_se = rows["drag_ratio"]
    torque, torque_se = rows["torque_ratio"]
    # each against the step study's value, within 3 combined standard errors
    DRAG_RECORD, DRAG_RECORD_SE = 1.032, 0.019
    TORQUE_RECORD, TORQUE_RECORD_SE = 0.943, 0.021
    assert abs(drag - DRAG_RECORD) < 3 * np.hypot(drag_se, DRAG_RECORD_SE), out
    assert drag_se < 0.08, out
    assert abs(torque - TORQUE_RECORD) < 3 * np.hypot(torque_se, TORQUE_RECORD_SE), out
    assert torque_se < 0.05, out
    # the solvent viscosity: RPF and Lees-Edwards agree, and RPF is the eta_s the set states
    # within 3 of its realization spread: 8 realizations of this run (100 time units, L = 8,
    # dt 0.005) gave 3.623 +- 0.021, SD 0.058 against quoted errors of 0.027-0.070; at 20
    # time units the SD was 0.131 and the quoted errors half of it (doc/calibration.md)
    RPF_REALIZATION_SD = 0.058
    (rpf, rpf_se), (le, le_se) = rows["eta_s_rpf"], rows["eta_s_le"]
    assert abs(rpf - le) < 3 * np.hypot(rpf_se, le_se), out
    assert abs(rpf - ETA_S) < 3 * RPF_REALIZATION_SD, out
    assert rpf_se < 0.03 * ETA_S, out
    assert (tmp_path / "calibration.png").stat().st_size > 10000


def test_fig04_viscosity_quick(build, tmp_path):
    """Lees-Edwards viscosity of the calibrated suspension (L = 8, 100 time units per
    point, each series relative to its own solvent): with rotation eta_r rises with phi and
    lies near Bicerano at phi = 0.3; the standard-DPD suspension is more viscous than its
    solvent."""
    out = run_example("fig04-viscosity", tmp_path, nprocs="1")
    assert (tmp_path / "fig04.png").stat().st_size > 10000
    data = read_csv(tmp_path / "fig04.csv")
    rows = {}
    for k, series in enumerate(data["series"]):
        if data["main"][k] == 1:
            rows[(series, round(float(data["phi"][k]), 1))] = {
                name: column[k] for name, column in data.items() if name != "series"}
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
