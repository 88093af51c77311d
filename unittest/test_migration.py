"""The reverse-Poiseuille example (Figs 9-11) in quick mode, with the checks a quick run can
make: the solvent's own parabola gives its viscosity, the halves are symmetric, the
colloids follow the solvent. Migration itself needs hundreds of
time units (the recorded full runs); the profile method and the volume-fraction and
folding analyses are tested on exact synthetic profiles in test_analysis.py."""

import numpy as np

from dpdrot import read_csv
from dpdrot.params import ETA_S, R_COLLOID

from conftest import run_example


def test_fig09_solvent_parabola_gives_eta_s(build, tmp_path):
    """W = 6, H = 8, accel 0.08, the solvent for 300 time units, the suspension for 60: the
    solvent's viscosity from its reverse-Poiseuille parabola within 5 % of the set's eta_s
    (six realizations, bench/realizations.py fig09, doc/migration.md: 3.607, SD 0.068
    between them, against 3.628, Ma 0.13; the band is 2.7 SD; the quoted SE, 0.036,
    underestimates the spread, as block errors of 5 time units do with the channel's
    slowest mode relaxing over about 5; at 60 time units the SD was 0.146 and 5 % failed
    one realization in five); the measured shear stress profile balances the body force; the
    suspension's halves are symmetric within the configuration's count fluctuations, its
    colloids follow the solvent within Faxen's lag, and its phi integrates to the bulk
    value."""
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
    # the halves' symmetry: the folded quarters of the colloid centres' counts agree
    # within the configuration's own count fluctuations (at most Poissonian; a 60 time-unit
    # run does not relax the structure, so the block noise is no measure of it)
    suspension = [k for k, phi in enumerate(data["phi"]) if float(phi) > 0][0]
    assert float(data["phi_symmetry_p"][suspension]) > 0.001, out
    # the colloids move with the solvent: their count-weighted slip over v_max is Faxen's
    # lag of a rigid sphere in the parabola, -(4/3) (R/H)^2 = -0.020 at H = 8, within 3 SE
    # (measured +0.001 +- 0.014; the same trajectory averaged with fix ave/chunk's norm
    # sample, which counts a sample without colloids in a slab as u = 0, gives -0.040: a
    # bias this quick run cannot resolve, so the deck's norm all is what prevents it). The
    # SE is at least the realization spread: five realizations (bench/realizations.py fig09
    # -n 5, 2026-12-18) gave -0.005 +- 0.007, SD 0.015, quoted errors 0.0044-0.016
    SLIP_REALIZATION_SD = 0.015
    slip, slip_se = float(data["slip"][suspension]), float(data["slip_se"][suspension])
    faxen = -4 / 3 * (R_COLLOID / 8.0) ** 2
    assert slip_se < 0.05 and abs(slip - faxen) < 3 * max(slip_se, SLIP_REALIZATION_SD), out
    phi = read_csv(tmp_path / "fig09.csv")
    assert np.isclose(np.mean(np.asarray(phi["phi_over_bulk"], dtype=float)), 1, atol=0.05), out


def test_fig09_migration_towards_the_centre(build, tmp_path):
    """The migration's direction in a short run: phi 0.26 in the quick box (W = 6, H = 8)
    at accel 0.23 (Pe about 11, Ma 0.17) for 150 time units, where the migration time is
    about 20: the centre/edge volume fraction ratio of the second half exceeds 1 beyond 3 SE
    (its error the larger of the block and autocorrelation errors; measured 1.35 +- 0.04),
    as in the recorded channels (doc/migration.md). A drive without migration, or one that
    pushed the colloids to the edges, fails."""
    import subprocess
    import sys
    from dpdrot import run_deck
    from dpdrot.decks import PATHS
    from conftest import REPO
    run_deck(REPO / "examples/fig09-migration/in.fig09", tmp_path, build=build,
             variables=dict(PATHS, mode="quick", phi=0.26, accel=0.23, time=150, equil=10),
             timeout=1800)
    out = subprocess.run([sys.executable, str(REPO / "examples/fig09-migration/analyze.py"),
                          str(tmp_path), "quick"], capture_output=True, text=True, check=True).stdout
    data = read_csv(tmp_path / "fig11.csv")
    ratio, se = float(data["centre_edge"][0]), float(data["centre_edge_se"][0])
    assert se < 0.1 and ratio - 1 > 3 * se, out
