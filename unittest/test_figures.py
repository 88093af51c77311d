"""The structure, calibration and viscosity examples' quick modes, with tests that can
fail: the colloid g(r) (Fig. 3), the single-colloid hydrodynamics of the calibrated set,
and the relative viscosity (Fig. 4). CSV columns are read by name; each tolerance states
the quick run's measured value and error it is derived from."""

import numpy as np

from dpdrot import read_csv
from dpdrot.params import ETA_S
from dpdrot.structure import carnahan_starling_contact

from conftest import check_figure, run_example

# Fig. 3 quick (doc/microstructure.md, "Measurements behind the test tolerances"): no pair
# inside 1.8 R (the cc wall); the contact peak (1.8-2.6 R) within the window of every
# quick-run value over Carnahan-Starling (0.78-2.02; phi 0.1's peak of 10 pairs a frame is
# noisy); g beyond 4 R within 0.15 of 1 (measured at most 0.10 off)
NO_PAIR_BELOW = 1.8
CONTACT_RATIO_RANGE = (0.7, 2.7)
FAR_G_TOL = 0.15
# the calibration quick run against the records: 3 combined SE; the error bounds 1.8 x the
# expected 10-block errors, 0.045 (drag) and 0.027 (torque), their 99.9 % point
# (doc/calibration.md, "Realization spread of the quick run")
RECORD_SIGMAS = 3
DRAG_SE_MAX, TORQUE_SE_MAX = 0.08, 0.05
# eta_s by RPF: 3 realization SDs of eta_s, 3 combined SE of Lees-Edwards; its error below
# 3 % of eta_s, above the largest of 8 realizations' (0.070; doc/calibration.md)
RPF_SIGMAS, RPF_SE_MAX_REL = 3, 0.03
# Fig. 4 quick: each eta_r resolved to 0.3 (the rise and the Bicerano window below lose
# their power beyond it); the rise and the std excess at 3 SE; Bicerano within 25 % beyond
# 3 SE at L = 8, 100 time units (the L = 10 runs of doc/calibration.md are within a few %)
ETA_R_SE_MAX = 0.3
ETA_R_SIGMAS = 3
BICERANO_REL_TOL = 0.25


def test_fig03_colloid_rdf(build, tmp_path):
    out = run_example("fig03-colloid-rdf", tmp_path)
    # phi 0.1, 0.3, 0.5 (in.fig03 quick), 100 bins each (analyze.py: 20 per R to 5 R)
    data = check_figure(tmp_path, "fig03", ["phi", "r_over_R", "g"], 3 * 100, series=("phi", 3))
    phis = np.unique(data["phi"])
    peaks = []
    for phi in phis:
        keep = data["phi"] == phi
        x, g = data["r_over_R"][keep], data["g"][keep]
        assert g[x < NO_PAIR_BELOW].max() == 0.0           # colloids never overlap
        near = (x > NO_PAIR_BELOW) & (x < 2.6)
        peaks.append(g[near].max())
        # dispersed, not aggregated: the contact peak stays within a factor of the
        # hard-sphere value (a soft wall lowers it at high phi)
        ratio = g[near].max() / carnahan_starling_contact(phi)
        assert CONTACT_RATIO_RANGE[0] < ratio < CONTACT_RATIO_RANGE[1], (phi, ratio, out)
        # beyond the first shells the structure decays towards the ideal gas (at phi 0.3
        # the second shell still lies beyond r = 4 R)
        assert abs(g[x > 4.0].mean() - 1.0) < FAR_G_TOL, (phi, out)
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
    # 12 quantities and, per step of the stability stage (3 in quick mode), stable and 4 kT
    check_figure(tmp_path, "calibration", ["quantity", "parameter", "value", "stderr"],
                 12 + 3 * 5)
    rows = by_quantity(tmp_path / "calibration.csv")
    drag, drag_se = rows["drag_ratio"]
    torque, torque_se = rows["torque_ratio"]
    # each against the step study's value, within 3 combined standard errors
    DRAG_RECORD, DRAG_RECORD_SE = 1.032, 0.019
    TORQUE_RECORD, TORQUE_RECORD_SE = 0.943, 0.021
    assert abs(drag - DRAG_RECORD) < RECORD_SIGMAS * np.hypot(drag_se, DRAG_RECORD_SE), out
    assert drag_se < DRAG_SE_MAX, out
    assert abs(torque - TORQUE_RECORD) < RECORD_SIGMAS * np.hypot(torque_se, TORQUE_RECORD_SE), out
    assert torque_se < TORQUE_SE_MAX, out
    # the solvent viscosity: RPF and Lees-Edwards agree, and RPF is the eta_s the set states
    # within 3 of its realization spread: 8 realizations of this run (100 time units, L = 8,
    # dt 0.005) spread by 0.058 (doc/calibration.md, "Realization spread after the own
    # neighbor list")
    RPF_REALIZATION_SD = 0.058
    (rpf, rpf_se), (le, le_se) = rows["eta_s_rpf"], rows["eta_s_le"]
    assert abs(rpf - le) < RPF_SIGMAS * np.hypot(rpf_se, le_se), out
    assert abs(rpf - ETA_S) < RPF_SIGMAS * RPF_REALIZATION_SD, out
    assert rpf_se < RPF_SE_MAX_REL * ETA_S, out


def test_fig04_viscosity_quick(build, tmp_path):
    """Lees-Edwards viscosity of the calibrated suspension (L = 8, 100 time units per
    point, each series relative to its own solvent): with rotation eta_r rises with phi and
    lies near Bicerano at phi = 0.3; the standard-DPD suspension is more viscous than its
    solvent."""
    out = run_example("fig04-viscosity", tmp_path, nprocs="1")
    # in.fig04 quick: rot phi 0, 0.1, 0.3 and std phi 0, 0.3 (the profile and order columns
    # are the full mode's)
    data = check_figure(tmp_path, "fig04", ["series", "phi", "Pe", "eta", "eta_se", "eta_r",
                                            "eta_r_se", "bicerano", "main"], 5,
                        series=("series", 2))
    rows = {}
    for k, series in enumerate(data["series"]):
        if data["main"][k] == 1:
            rows[(series, round(float(data["phi"][k]), 1))] = {
                name: column[k] for name, column in data.items() if name != "series"}
    rot1, rot3, std3 = rows[("rot", 0.1)], rows[("rot", 0.3)], rows[("std", 0.3)]
    # the runs resolve what the loose checks below test: a large error would widen the
    # Bicerano window and the rise; the standard series' check tightens with its own error
    for r in (rot1, rot3):
        assert r["eta_r_se"] < ETA_R_SE_MAX, out
    # rises with phi
    rise_se = np.hypot(rot1["eta_r_se"], rot3["eta_r_se"])
    assert rot3["eta_r"] - rot1["eta_r"] > ETA_R_SIGMAS * rise_se, out
    ref = rot3["bicerano"]
    assert abs(rot3["eta_r"] - ref) < BICERANO_REL_TOL * ref + ETA_R_SIGMAS * rot3["eta_r_se"], out
    assert std3["eta_r"] - 1 > ETA_R_SIGMAS * std3["eta_r_se"], out
