"""dpd/rot reduces to independent codes: stock LAMMPS pair styles.

- gammaS = 0, s = 1:            pair_style dpd     (same a, gamma)
- spins held at zero (fix nve): pair_style dpd/ext (gamma_par = gammaC, gamma_perp = gammaS,
                                s_par = s_perp = s)

Trajectories differ (different random streams), so the comparison is statistical:
solvent self-diffusion D from the MSD (standard error from 8 independent particle
groups) and viscosity from Lees-Edwards shear, eta = -<P_xy>/rate (standard error
from block averages). Both codes report the same stress component, so the
comparison is like for like. Agreement within 3.5 combined standard errors."""

import numpy as np
import pytest

from dpdrot import lees_edwards_viscosity, parse_thermo, read_dump_frames, run_deck
from dpdrot.decks import lees_edwards, solvent_box
from dpdrot.stats import group_diffusion

L = 7.0
NGROUPS = 8
RATE = 2.0
DT = 0.01
FRAME = 25    # steps between MSD frames
# two independent estimates: 3.5 combined SE, 5e-4 two-sided false alarms each, ~0.2 % for
# the four comparisons
SIGMAS = 3.5
# set by hand: SEs below 3 % of D and 5 % of eta, so that the test resolves ~15 % in D
# (3.5 sqrt(2) 3 %) and ~25 % in eta
D_SE_MAX_REL, ETA_SE_MAX_REL = 0.03, 0.05


def header(plugin, shear):
    return solvent_box(plugin, L=L, seed=8191, shear_rate=RATE if shear else None)


def measure(build, tmp_path, pair, integrator):
    """(D, D_sem, eta, eta_sem) for one pair setup."""
    equil = header(build.plugin, False) + pair + f"""fix 1 all {integrator}
timestep {DT}
run 500
dump u all custom {FRAME} traj.dump id xu yu zu
dump_modify u sort id
run 5000
"""
    run_deck(equil, tmp_path / "equil")
    x = read_dump_frames(tmp_path / "equil" / "traj.dump", ["xu", "yu", "zu"])
    # particle groups by id stride are statistically independent samples of D
    D, D_sem = group_diffusion(x, FRAME * DT, max_lag=80, fit_from=5.0, ngroups=NGROUPS)

    shear = header(build.plugin, True) + pair + lees_edwards(integrator, RATE, DT, 1000, 20000)
    th = parse_thermo(run_deck(shear, tmp_path / "shear").stdout)[-1]
    eta, eta_sem = lees_edwards_viscosity(th["c_p[4]"][1:], RATE)
    return D, D_sem, eta, eta_sem


CASES = {
    "gammaS0_vs_dpd": (
        "pair_style dpd/rot 1.0 1.0 2981\npair_coeff 1 1 25.0 4.5 0.0 1.0\n",
        "pair_style dpd 1.0 1.0 2981\npair_coeff 1 1 25.0 4.5\n",
        "nve/sphere"),
    "frozen_spin_vs_dpd_ext": (
        "pair_style dpd/rot 1.0 1.0 2981\npair_coeff 1 1 25.0 4.5 4.5 0.25\n",
        "pair_style dpd/ext 1.0 1.0 2981\npair_coeff 1 1 25.0 4.5 4.5 0.25 0.25\n",
        "nve"),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_reduces_to_stock_lammps(build, tmp_path, case):
    ours, stock, integrator = CASES[case]
    a = measure(build, tmp_path / "dpdrot", ours, integrator)
    b = measure(build, tmp_path / "stock", stock, integrator)
    report = (f"{case}: D {a[0]:.4f}+-{a[1]:.4f} vs {b[0]:.4f}+-{b[1]:.4f}; "
              f"eta {a[2]:.4f}+-{a[3]:.4f} vs {b[2]:.4f}+-{b[3]:.4f}")
    print("\nMEASURED " + report)
    assert abs(a[0] - b[0]) < SIGMAS * np.hypot(a[1], b[1]), report
    assert abs(a[2] - b[2]) < SIGMAS * np.hypot(a[3], b[3]), report
    # the error bars are tight enough for the comparison to mean something
    assert a[1] < D_SE_MAX_REL * a[0] and a[3] < ETA_SE_MAX_REL * a[2], report
