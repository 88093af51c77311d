"""The reverse-Poiseuille example (Figs 9-11) in quick mode, with the checks a quick run can
make: the solvent's own parabola gives its viscosity, the halves are symmetric, the
colloids follow the solvent. Migration itself needs hundreds of
time units (the recorded full runs); the profile method and the volume-fraction and
folding analyses are tested on exact synthetic profiles in test_analysis.py."""

import numpy as np

from dpdrot import read_csv
from dpdrot.flow import channel_halves
from dpdrot.params import ETA_S, R_COLLOID

from conftest import check_csv, check_figure, run_example

# the quick solvent's eta within 5 % of eta_s, 2.7 SD of six realizations (3.607, SD 0.068;
# doc/migration.md "Realization spread of the quick run"), its error below 3 % of eta_s;
# Ma below 0.3 (density changes of order Ma^2 below 10 %)
ETA_REL_TOL, ETA_SE_MAX_REL = 0.05, 0.03
MACH_MAX = 0.3
# the measured S_yx against the force balance: 3 SE, the error below 0.1 (the suspension's
# realizations quote 0.036 on average; doc/migration.md)
STRESS_SIGMAS, STRESS_BALANCE_SE_MAX = 3, 0.1
# the halves' symmetry p (realizations 0.83-0.99): a 0.1 % test
SYMMETRY_P_MIN = 0.001
# the colloid slip against Faxen's lag: 3 x the larger of its error and the realization SD
# (0.015 over five realizations, doc/migration.md "After the own neighbor list"); its error
# below 0.05
SLIP_SIGMAS, SLIP_REALIZATION_SD, SLIP_SE_MAX = 3, 0.015, 0.05
# the folded phi / bulk averages to 1 (the convolution conserves the volume): 5 % for the
# slabs' noise of a 60 time-unit run
PHI_MEAN_TOL = 0.05
# migration in 150 time units: centre/edge ratio above 1 by 3 SE, its error below 0.1 (the
# run's record: doc/migration.md, "Measurements behind the test tolerances")
MIGRATION_SIGMAS, CENTRE_EDGE_SE_MAX = 3, 0.1
# the layered channel's colloid profile against the solvent's: |z| below 4 in every slab
# (the largest of ten slabs over 60 seeds, doc/migration.md "Measurements behind the test
# tolerances"), resolved to 2 % of v_max; slabs holding half a colloid per sample or more
LAYERED_Z_MAX, LAYERED_SE_MAX, PRESENT_COUNT = 4, 0.02, 0.5


def test_fig09_solvent_parabola_gives_eta_s(build, tmp_path):
    """W = 6, H = 8, accel 0.08, the solvent for 300 time units, the suspension for 60: the
    solvent's viscosity from its reverse-Poiseuille parabola within 5 % of the set's eta_s
    (its quoted SE underestimates the realization spread: doc/migration.md, "Realization
    spread of the quick run"); the measured shear stress profile balances the body force; the
    suspension's halves are symmetric within the configuration's count fluctuations, its
    colloids follow the solvent within Faxen's lag, and its phi integrates to the bulk
    value."""
    out = run_example("fig09-migration", tmp_path, nprocs="1")
    # the solvent and phi 0.26 (in.fig09 quick); H = 8 in slabs of 0.5 folds into 8 bins
    # of s; phi(s) only for the suspension
    phi = check_figure(tmp_path, "fig09", ["phi", "accel", "Pe", "s_over_H", "phi_over_bulk",
                                           "se"], 8)
    check_figure(tmp_path, "fig10", ["phi", "accel", "s", "u_x", "se", "parabola", "n_solvent",
                                     "n_solvent_se", "u_colloid", "u_colloid_se"], 2 * 8,
                 series=("phi", 2))
    check_csv(tmp_path / "fig10_stress.csv", ["phi", "accel", "s", "S_yx", "S_yx_se",
                                              "S_yx_imposed", "N1", "N1_se", "N2", "N2_se"],
              2 * 8, series=("phi", 2))
    data = check_figure(tmp_path, "fig11", ["phi", "accel", "Pe", "centre_edge", "centre_edge_se",
                                            "bluntness", "Ma", "eta", "eta_se", "stress_balance",
                                            "stress_balance_se", "phi_symmetry",
                                            "phi_symmetry_p", "phi_contrasts_p", "slip",
                                            "slip_se"], 2, series=("phi", 2))
    solvent = [k for k, phi in enumerate(data["phi"]) if float(phi) == 0][0]
    eta, se = float(data["eta"][solvent]), float(data["eta_se"][solvent])
    assert se < ETA_SE_MAX_REL * ETA_S, out
    assert abs(eta - ETA_S) < ETA_REL_TOL * ETA_S, out
    assert float(data["Ma"][solvent]) < MACH_MAX, out
    # the momentum balance: the measured S_yx (compute stress/rot/atom summed per slab, the
    # pair, Shardlow and kinetic parts) carries exactly the force balance of the measured
    # mass density
    for k in range(len(data["phi"])):
        ratio, ratio_se = float(data["stress_balance"][k]), float(data["stress_balance_se"][k])
        assert ratio_se < STRESS_BALANCE_SE_MAX and abs(ratio - 1) < STRESS_SIGMAS * ratio_se, out
    # the halves' symmetry: the folded quarters of the colloid centres' counts agree
    # within the configuration's own count fluctuations (at most Poissonian; a 60 time-unit
    # run does not relax the structure, so the block noise is no measure of it)
    suspension = [k for k, phi in enumerate(data["phi"]) if float(phi) > 0][0]
    assert float(data["phi_symmetry_p"][suspension]) > SYMMETRY_P_MIN, out
    # the colloids move with the solvent: their count-weighted slip over v_max is Faxen's
    # lag of a rigid sphere in the parabola, -(4/3) (R/H)^2 = -0.020 at H = 8 (the deck's
    # norm all keeps a sample without colloids in a slab from counting as u = 0, a bias of
    # -0.04 this quick run cannot resolve: doc/migration.md, Figure 10)
    slip, slip_se = float(data["slip"][suspension]), float(data["slip_se"][suspension])
    faxen = -4 / 3 * (R_COLLOID / 8.0) ** 2
    assert slip_se < SLIP_SE_MAX, out
    assert abs(slip - faxen) < SLIP_SIGMAS * max(slip_se, SLIP_REALIZATION_SD), out
    mean_phi = np.mean(np.asarray(phi["phi_over_bulk"], dtype=float))
    assert np.isclose(mean_phi, 1, atol=PHI_MEAN_TOL), out


def test_fig09_migration_towards_the_centre(build, tmp_path):
    """The migration's direction in a short run: phi 0.26 in the quick box (W = 6, H = 8)
    at accel 0.23 (Pe about 11, Ma 0.17) for 150 time units, where the migration time is
    about 20: the centre/edge volume fraction ratio of the second half exceeds 1 beyond 3 SE
    (its error the larger of the block and autocorrelation errors), as in the recorded
    channels (doc/migration.md). A drive without migration, or one that pushed the
    colloids to the edges, fails."""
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
    assert se < CENTRE_EDGE_SE_MAX and ratio - 1 > MIGRATION_SIGMAS * se, out


# The colloid centres' mean count per sample in the 40 slabs of 0.5 of a phi 0.5, accel 0.45
# channel (in.fig09 full box, W 8, H 10; the second half of 600 time units: doc/migration.md,
# "Measurements behind the test tolerances"): layers about a diameter apart, the slabs
# between them holding a colloid in a few per cent of the samples, and the layers placed
# differently in the four half-channels
LAYERED_COUNTS = [1.48, 0.01, 3.03, 11.44, 0.52, 0.02, 7.01, 8.79, 0.18, 0.40, 11.76, 3.79,
                  0.05, 2.38, 11.13, 0.96, 0.15, 6.91, 5.57, 0.16, 1.03, 10.98, 1.11, 0.12,
                  4.85, 9.57, 0.08, 0.42, 11.90, 3.67, 0.01, 3.86, 11.68, 0.45, 0.09, 9.29,
                  4.61, 0.08, 0.89, 11.56]


def write_layered_channel(folder, seed=2010, blocks=30, drift_per_block=-0.18):
    """The fix ave/chunk files of in.fig09 (sol_<tag>.dat, col_<tag>.dat, `norm all`) and
    cases.txt for a synthetic phi 0.5 channel whose colloids move exactly with the solvent:
    u = v(y) + d_b + noise, v the reverse-Poiseuille parabola of v_max 1 (W 8, H 10, slabs
    of 0.5, blocks of 20 time units: 4000 steps of 0.005, 400 samples), d_b the box's
    drift, growing by drift_per_block (-0.18: the measured -5.5 after 600 time units; the
    net body force is accel times the halves' mass difference), the colloid counts of
    LAYERED_COUNTS (20 effectively independent samples per block: a sparse slab is empty
    for whole blocks, and fix ave/chunk then writes u_x = 0 and density 0). The channel's
    flow amplitude fluctuates by 1 % per block, the same for both species. Returns the
    mean colloid count per sample of each folded slab."""
    rng = np.random.default_rng(seed)
    W, H, dy, dt, samples = 8.0, 10.0, 0.5, 0.005, 20
    y = (np.arange(40) + 0.5) * dy
    sign, s = channel_halves(y, 2 * H)
    v = sign * 4.0 * s * (H - s) / H**2
    lam = np.array(LAYERED_COUNTS)
    volume = W * W * dy
    head = ("# Chunk-averaged data for fix {} and group {}\n"
            "# Timestep Number-of-chunks Total-count\n"
            "# Chunk Coord1 Ncount density/number vx\n")
    sol, col = [head.format("psol", "sol")], [head.format("pcol", "col")]
    for b in range(blocks):
        step = (b + 1) * 4000 + 2000        # the profiles begin after 20 time units
        flow = (1 + 0.01 * rng.standard_normal()) * v + drift_per_block * b
        n_sol = 1.65 + 0.03 * rng.standard_normal(40)
        u_sol = flow + 0.01 * rng.standard_normal(40)
        hits = rng.poisson(lam * samples)
        count = hits / samples
        # the colloids' thermal speed sqrt(kT / m_colloid) = 0.29 over the samples that hit
        noise = 0.29 * rng.standard_normal(40) / np.sqrt(np.maximum(hits, 1))
        u_col = np.where(hits > 0, flow + noise, 0.0)
        sol.append(f"{step} 40 {n_sol.sum() * volume:.6g}\n" + "".join(
            f"  {k + 1} {y[k]:g} {n_sol[k] * volume:.6g} {n_sol[k]:.6g} {u_sol[k]:.6g}\n"
            for k in range(40)))
        col.append(f"{step} 40 {count.sum():.6g}\n" + "".join(
            f"  {k + 1} {y[k]:g} {count[k]:.6g} {count[k] / volume:.6g} {u_col[k]:.6g}\n"
            for k in range(40)))
    tag = "phi0.5_a0.45"
    (folder / f"sol_{tag}.dat").write_text("".join(sol))
    (folder / f"col_{tag}.dat").write_text("".join(col))
    (folder / "cases.txt").write_text(f"0.5 0.49897 0.45 {dt} {W:g} {H:g} {tag}\n")
    from dpdrot import fold_halves
    return fold_halves(y, lam, 2 * H, +1)[1]


def test_fig10_colloid_velocity_in_layered_drifting_channel(tmp_path):
    """Figure 10's colloid velocity profile where the colloids form layers and the box
    drifts (issue 34, item 4; the recorded channel's numbers: doc/migration.md, Figure 10).
    fix ave/chunk writes u_x = 0 for a slab without colloids in a block, and the analysis
    folded those zeros in as velocities, after removing the colloids' own slab mean as the
    box's drift: an empty slab entered as minus the drift, which grows to several v_max
    over a run; each slab of each block is now counted by its colloids, in the solvent's
    frame. Synthetic fix ave/chunk files of
    such a channel, with colloids that move exactly with the solvent
    (write_layered_channel), through analyze.py: the folded colloid profile lies within 4 SE
    of the solvent's in every slab where colloids are present, and resolves it (SE below 2 %
    of v_max)."""
    import subprocess
    import sys
    from conftest import REPO
    counts = write_layered_channel(tmp_path)
    out = subprocess.run([sys.executable, str(REPO / "examples/fig09-migration/analyze.py"),
                          str(tmp_path), "full"], capture_output=True, text=True, check=True).stdout
    data = read_csv(tmp_path / "fig10.csv")
    present = counts > PRESENT_COUNT
    assert present.sum() >= 8, counts
    u, u_se = data["u_colloid"][present], data["u_colloid_se"][present]
    v, v_se = data["u_x"][present], data["se"][present]
    z = (u - v) / np.hypot(u_se, v_se)
    table = "\n".join(f"s {s:.2f}: colloid {a:+.4f} +- {ae:.4f}, solvent {b:+.4f} +- {be:.4f}"
                      f" ({zz:+.1f} SE)" for s, a, ae, b, be, zz in
                      zip(data["s"][present], u, u_se, v, v_se, z))
    print(table)
    assert np.all(np.isfinite(z)), table + out
    assert np.all(np.abs(z) < LAYERED_Z_MAX), table + out
    assert np.all(u_se < LAYERED_SE_MAX), table + out
