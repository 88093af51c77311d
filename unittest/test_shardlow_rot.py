"""fix shardlow/rot: exact pairwise friction and noise (Shardlow splitting) for dpd/rot.
The pair update's exactness (mode variances, momentum, angular momentum) is tested in
test_kernel.cpp; here the fix in LAMMPS: conservation, decomposition independence,
equipartition at time steps far beyond the explicit schemes' stability edge."""

import numpy as np
import pytest

from dpdrot import block_average, parse_thermo, run_deck
from dpdrot.decks import GROUP_TEMPERATURES, suspension

from conftest import REPO, check_angular_momentum


@pytest.fixture(scope="module")
def suspension_data(build, tmp_path_factory):
    """The calibrated suspension (phi = 0.2, L = 10) built once on one rank."""
    path = tmp_path_factory.mktemp("shardlow")
    run_deck(suspension(L=10, phi=0.2) + "write_data start.data nocoeff\n", path)
    return path / "start.data"


def suspension_deck(data, body):
    return f"""include {REPO}/examples/common/suspension_init.lmp
read_data {data}
include {REPO}/potentials/suspension.lmp
group sol type 1
group col type 2
fix s all shardlow/rot
{body}"""


def test_angular_momentum_conserved_in_open_cluster(build, tmp_path):
    # conservative forces (velocity Verlet) and every pair impulse conserve orbital + spin
    check_angular_momentum(build, tmp_path, "shardlow/rot\nfix 2 all nve/sphere")


# ranks, threads and newton settings against one rank, 20 steps: only the summation order of
# the conservative pair forces differs (round-off grown over the steps); a pair swept twice,
# missed or out of order would differ by ~1e-3. At rest the total momentum stays to that
# round-off too
DECOMPOSITION_TOL = 1e-10
# equipartition: each kT within 1 % beyond 3 SE; each error below 1.8 times its typical
# value over ten realizations (the 99.9 % point of a 10-block error; doc/benchmarks.md,
# "Realization spread of the equipartition test"): solvent 0.0011 and 0.0014, colloids
# 0.008 and 0.012 at dt 0.005 and 0.01
KT_TOL, KT_SIGMAS = 0.01, 3
SOLVENT_KT_SE_MAX = 0.003
COLLOID_KT_SE_MAX = {0.005: 0.0145, 0.01: 0.022}

SHEAR_FLOW = """change_box all triclinic
fix d all deform 1 xy erate 0.5 remap v
"""


@pytest.mark.parametrize("flow", ["rest", "sheared"])
def test_momentum_and_decomposition_independence(build, tmp_path, suspension_data, flow):
    # sheared: Lees-Edwards images move at +-5 (erate 0.5 x L 10) against thermal speeds
    # of ~1; on one rank every image's velocity offset comes from its image index, on
    # 1 x 2 x 1 ranks the images across y arrive by communication with the offset of the
    # comm (as LAMMPS's own), so a wrong offset would show as a difference of order 1
    body = (SHEAR_FLOW if flow == "sheared" else "") + """fix 1 all nve/sphere
variable px equal mass(all)*vcm(all,x)
variable py equal mass(all)*vcm(all,y)
variable pz equal mass(all)*vcm(all,z)
thermo_style custom step v_px v_py v_pz
thermo_modify format float %.17g
thermo 10
timestep 0.005
run 20
write_dump all custom final.dump id x y z vx vy vz omegax omegay omegaz modify sort id format float %.17g
"""
    deck = suspension_deck(suspension_data, body)
    runs = {}
    contenders = [("1 rank", 1, [], ""), ("1 rank, newton off", 1, [], "newton off\n"),
                  ("2 ranks", 2, [], ""), ("4 ranks", 4, [], ""),
                  ("2 threads", 1, ["-sf", "omp", "-pk", "omp", "2"], "")]
    if flow == "sheared":
        contenders = [("1 rank", 1, [], ""), ("1 x 2 x 1 ranks", 2, [], "processors 1 2 1\n"),
                      ("2 x 2 x 1 ranks", 4, [], "processors 2 2 1\n")]
    for label, nprocs, args, prefix in contenders:
        out = tmp_path / label.replace(" ", "_").replace(",", "")
        proc = run_deck(prefix + deck, out, nprocs=nprocs, args=args)
        th = parse_thermo(proc.stdout)[-1]
        p = np.stack([th["v_px"], th["v_py"], th["v_pz"]], axis=1)
        if flow == "rest":
            assert np.abs(p - p[0]).max() < DECOMPOSITION_TOL, (label, p)
        runs[label] = np.loadtxt(out / "final.dump", skiprows=9)
    ref = runs.pop("1 rank")
    for label, data in runs.items():
        diff = np.abs(data - ref).max()
        print(f"\nMEASURED shardlow/rot {flow}: max difference vs 1 rank after 20 steps, {label}: {diff:.2g}")
        # the same pair updates in the same order everywhere
        assert diff < DECOMPOSITION_TOL, (label, diff)


@pytest.mark.parametrize("dt", [0.005, 0.01])
def test_equipartition_far_beyond_explicit_stability(build, tmp_path, suspension_data, dt):
    # explicit integrators with these frictions blow up beyond dt = 0.0003 (25-50x smaller)
    steps = int(round(15 / dt))
    body = f"""fix 1 all mvv/rot
{GROUP_TEMPERATURES}thermo_style custom step c_ts c_rs c_tc c_rc
thermo 10
timestep {dt}
run {steps}
"""
    th = parse_thermo(run_deck(suspension_deck(suspension_data, body), tmp_path,
                               nprocs=2).stdout)[-1]
    skip = len(th["Step"]) // 15                       # the first time unit
    T = {k: block_average(th[k][skip:], 10) for k in ("c_ts", "c_rs", "c_tc", "c_rc")}
    print(f"\nMEASURED shardlow/rot dt={dt}:", {k: str(v) for k, v in T.items()})
    for key, stat in T.items():
        assert abs(stat.mean - 1.0) < KT_TOL + KT_SIGMAS * stat.sem, (key, str(stat))
    # the power of the check
    assert T["c_ts"].sem < SOLVENT_KT_SE_MAX and T["c_tc"].sem < COLLOID_KT_SE_MAX[dt]


# The Lees-Edwards cell's path at zero tilt is the orthogonal box's: the same suspension made
# triclinic (change_box all triclinic) runs the same trajectory and tallies the same stress,
# to round-off amplified by the dynamics' chaos (1e-13 to 2e-13 after 20 steps, growing 1.2 x
# per step: doc/rheology.md, "Stresses at rest").
# A triclinic sweep in another order (cells or colours in lamda coordinates), a missed or
# doubled pair in the tilted cell lists, or a stress tally of its own would differ by orders
# of magnitude more. TRICLINIC_STEPS steps, TRICLINIC_TOL relative.
TRICLINIC_STEPS, TRICLINIC_TOL = 20, 1e-9


def test_triclinic_cell_at_zero_tilt_is_the_orthogonal_box(build, tmp_path):
    results = {}
    for tri in ("no", "yes"):
        deck = suspension(L=10.0, phi=0.5) + f"""
{'change_box all triclinic' if tri == 'yes' else ''}
include {REPO}/examples/common/integrator.lmp
compute p all pressure/rot thermo_temp
thermo_style custom step c_p[1] c_p[2] c_p[3] c_p[4] c_p[7]
thermo_modify format float %.17g
thermo {TRICLINIC_STEPS}
run {TRICLINIC_STEPS}
write_dump all custom final.dump id x y z vx vy vz modify sort id format float %.17g
"""
        run_deck(deck, tmp_path / tri)
        thermo = parse_thermo((tmp_path / tri / "log.lammps").read_text())[-1]
        atoms = np.loadtxt(tmp_path / tri / "final.dump", skiprows=9)
        results[tri] = (np.array([thermo[k][-1] for k in ("c_p[1]", "c_p[2]", "c_p[3]",
                                                          "c_p[4]", "c_p[7]")]), atoms)
    (p0, a0), (p1, a1) = results["no"], results["yes"]
    scale = np.abs(p0[:3]).max()
    assert np.abs(p1 - p0).max() < TRICLINIC_TOL * scale, (p0, p1)
    assert np.abs(a1[:, 1:4] - a0[:, 1:4]).max() < TRICLINIC_TOL * 10.0
    assert np.abs(a1[:, 4:] - a0[:, 4:]).max() < TRICLINIC_TOL * np.abs(a0[:, 4:]).max()
