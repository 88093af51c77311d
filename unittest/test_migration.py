"""The reverse-Poiseuille example (Figs 9-11) in quick mode, with the check a quick run can
make: the solvent's own parabola gives its viscosity. Migration itself needs hundreds of
time units (the recorded full runs); the profile method and the volume-fraction and
folding analyses are tested on exact synthetic profiles in test_analysis.py."""

import numpy as np

from dpdrot import read_csv
from dpdrot.params import ETA_S

from conftest import run_example


def test_fig09_solvent_parabola_gives_eta_s(build, tmp_path):
    """W = 6, H = 8, accel 0.08, 60 time units: the solvent's viscosity from its reverse-
    Poiseuille parabola within 5 % of the set's eta_s (measured 3.50 +- 0.05 against
    3.628, Ma 0.13); the measured shear stress profile balances the body force; the
    suspension case is analysed (its phi integrates to the bulk
    value by construction; its profile is more blunt than the solvent's)."""
    out = run_example("fig09-migration", tmp_path, nprocs="1")
    for name in ("fig09.png", "fig10.png", "fig11.png"):
        assert (tmp_path / name).stat().st_size > 10000, name
    data = read_csv(tmp_path / "fig11.csv")
    solvent = [k for k, phi in enumerate(data["phi"]) if float(phi) == 0][0]
    eta, se = float(data["eta"][solvent]), float(data["eta_se"][solvent])
    assert se < 0.03 * ETA_S, out
    assert abs(eta - ETA_S) < 0.05 * ETA_S, out
    assert float(data["Ma"][solvent]) < 0.3, out
    # the momentum balance: the measured S_yx (compute stress/rot/atom summed per slab, the
    # pair, Shardlow and kinetic parts) carries exactly the force balance of the measured
    # mass density (measured 1.000 +- 0.059 for the solvent, 0.984 +- 0.037 for the
    # suspension); 3 SE
    for k in range(len(data["phi"])):
        ratio, ratio_se = float(data["stress_balance"][k]), float(data["stress_balance_se"][k])
        assert ratio_se < 0.1 and abs(ratio - 1) < 3 * ratio_se, out
    phi = read_csv(tmp_path / "fig09.csv")
    assert np.isclose(np.mean(np.asarray(phi["phi_over_bulk"], dtype=float)), 1, atol=0.05), out
