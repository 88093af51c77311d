"""pair_style dpd/rot inside LAMMPS: conservation laws, equilibrium temperatures,
reduction to stock LAMMPS styles, decomposition independence, restarts."""

import numpy as np
import pytest

from dpdrot import block_average, parse_thermo, read_last_dump, read_pair_table, run_deck
from dpdrot.decks import GROUP_TEMPERATURES, MIXTURE_PAIRS, dump_positions, mixture, solvent_box
from dpdrot.params import PROVISIONAL_SET, coefficients, solvent_pair

from conftest import check_angular_momentum

SOLVENT = solvent_pair(seed=34387)
# round-off: the total momentum over 1000 steps (of sqrt(N m kT) ~ 25); variants that sum
# the same pairs in another order (ranks, threads, newton) after 100 steps, in the
# thermodynamic output and the positions; the own neighbor list against LAMMPS's at run 0
# (relative); a restart or a data file read back, which repeats the same sums
MOMENTUM_TOL = 1e-10
REORDERED_TOL, REORDERED_POSITION_TOL = 1e-9, 1e-10
OWN_LIST_TOL = 1e-11
REPEATED_TOL = 1e-12
# equilibrium kT within 1 % beyond 3 SE; the errors that give the check its power: below
# 0.004 (solvent, 40 000 steps) and 0.006 (the mixture's subgroups, 250 000 steps)
KT_TOL, KT_SIGMAS = 0.01, 3
SOLVENT_KT_SE_MAX, MIXTURE_KT_SE_MAX = 0.004, 0.006
# pair_write's table against the law to round-off, and its energy's numerical derivative
# on a grid of 200 points to 0.1 % (central differences of a curved table)
TABLE_REL_TOL, TABLE_ABS_TOL = 1e-10, 1e-12
GRADIENT_TOL = 1e-3


def test_linear_momentum_conserved(build, tmp_path):
    deck = mixture() + """
variable px atom mass*vx
variable py atom mass*vy
variable pz atom mass*vz
compute p all reduce sum v_px v_py v_pz
fix 1 all nve/sphere
timestep 0.0002
thermo_style custom step c_p[1] c_p[2] c_p[3]
thermo_modify format float %.17g norm no
thermo 100
run 1000
"""
    th = parse_thermo(run_deck(deck, tmp_path).stdout)[-1]
    p = np.stack([th["c_p[1]"], th["c_p[2]"], th["c_p[3]"]], axis=1)
    # the momentum scale of the system: sqrt(N m kT) ~ 25
    drift = np.abs(p - p[0]).max()
    print(f"\nMEASURED linear momentum drift over 1000 steps: {drift:.2e}")
    assert drift < MOMENTUM_TOL, drift


def test_angular_momentum_conserved_in_open_cluster(build, tmp_path):
    check_angular_momentum(build, tmp_path, "nve/sphere")


def temperatures(build, deck, tmp_path, nblocks=10):
    th = parse_thermo(run_deck(deck, tmp_path).stdout)[-1]
    return {k: block_average(v[1:], nblocks) for k, v in th.items() if k.startswith("c_")}


def test_equilibrium_temperature_pure_solvent(build, tmp_path):
    # s = 0.25, gammaC = gammaS = 4.5, dt = 0.002: translational and rotational kT = 1
    deck = solvent_box(build.plugin, L=7.0) + SOLVENT + """
fix 1 all nve/sphere
compute tt all temp
compute tr all temp/sphere dof rotate
timestep 0.002
thermo 100
run 1000
thermo_style custom step c_tt c_tr
run 40000
"""
    T = temperatures(build, deck, tmp_path)
    print("\nMEASURED pure solvent dt=0.002:", {k: str(v) for k, v in T.items()})
    for key in ("c_tt", "c_tr"):
        stat = T[key]
        assert abs(stat.mean - 1.0) < KT_TOL + KT_SIGMAS * stat.sem, (key, str(stat))
        assert stat.sem < SOLVENT_KT_SE_MAX, (key, str(stat))


def test_equilibrium_temperature_colloid_mixture(build, tmp_path):
    # the paper's frictions (gammaC_cs = 500, gammaS_cs = 1800) need dt = 1e-4 for 1%;
    # subgroup temperatures count 3 dof per particle (momentum is conserved only in total)
    deck = mixture(L=7.0, ncol=26) + """
fix 1 all nve/sphere
""" + GROUP_TEMPERATURES + """timestep 0.0001
thermo 1000
run 5000
thermo_style custom step c_ts c_rs c_tc c_rc
thermo 100
run 250000
"""
    T = temperatures(build, deck, tmp_path)
    report = {k: str(v) for k, v in T.items()}
    print("\nMEASURED colloid mixture dt=1e-4:", report)
    for key, stat in T.items():
        assert abs(stat.mean - 1.0) < KT_TOL + KT_SIGMAS * stat.sem, report
        assert stat.sem < MIXTURE_KT_SE_MAX, report


def test_no_shear_friction_means_no_spin(build, tmp_path):
    # gammaS = 0: no torque reaches the particles, spins stay exactly zero
    deck = solvent_box(build.plugin, L=5.0) + """pair_style dpd/rot 1.0 1.0 1
pair_coeff 1 1 25.0 4.5 0.0 1.0
fix 1 all nve/sphere
compute tr all temp/sphere dof rotate
thermo_style custom step c_tr
thermo_modify format float %.17g norm no
timestep 0.01
thermo 100
run 500
"""
    th = parse_thermo(run_deck(deck, tmp_path).stdout)[-1]
    assert np.all(th["c_tr"] == 0.0)


def from_data(plugin, data, newton="on", skin=0.3):
    return f"""plugin load {plugin}
units lj
newton {newton}
atom_style sphere
comm_modify vel yes
read_data {data}
group sol type 1
group col type 2
{MIXTURE_PAIRS}neighbor {skin} bin
neigh_modify every 1 delay 0 check yes
fix 1 all nve/sphere
timestep 0.0002
thermo_style custom step temp pe press pxy
thermo_modify format float %.15g
thermo 50
"""


def final_state(build, deck, tmp_path, nprocs=1, args=None, with_thermo=False):
    proc = run_deck(deck + dump_positions("final.dump", 100) + "run 100\n", tmp_path,
                    nprocs=nprocs, args=args)
    state = read_last_dump(tmp_path / "final.dump")
    return (state, parse_thermo(proc.stdout)[-1]) if with_thermo else state


VARIANTS = {
    "mpi2": dict(nprocs=2),
    "mpi4_on_2_cores": dict(nprocs=4),
    "omp2": dict(args=["-sf", "omp", "-pk", "omp", "2"]),
    "newton_off": dict(newton="off"),
    "mpi2_newton_off": dict(nprocs=2, newton="off"),
    "mpi2_omp2": dict(nprocs=2, args=["-sf", "omp", "-pk", "omp", "2"]),
    "skin": dict(skin=0.6),
}


@pytest.mark.parametrize("variant", sorted(VARIANTS))
def test_trajectory_independent_of_decomposition(build, tmp_path, mixture_data, variant):
    opts = dict(VARIANTS[variant])
    nprocs = opts.pop("nprocs", 1)
    args = opts.pop("args", None)
    ref, ref_th = final_state(build, from_data(build.plugin, mixture_data), tmp_path / "ref",
                              with_thermo=True)
    got, got_th = final_state(build, from_data(build.plugin, mixture_data, **opts),
                              tmp_path / variant, nprocs=nprocs, args=args, with_thermo=True)
    # the same thermodynamic output
    for key in ("Temp", "PotEng", "Press", "Pxy"):
        assert np.allclose(got_th[key], ref_th[key], rtol=REORDERED_TOL, atol=REORDERED_TOL), key
    assert got.shape == ref.shape
    assert np.array_equal(got[:, 0], ref[:, 0])
    dx = np.abs(got[:, 1:4] - ref[:, 1:4]).max()
    print(f"\nMEASURED {variant}: max position difference after 100 steps {dx:.2e}")
    assert dx < REORDERED_POSITION_TOL, dx
    # and the particles did move (the comparison is not vacuous)
    assert np.abs(ref[:, 4:7]).max() > 0.1


def test_restart_continues_exactly(build, tmp_path):
    base = mixture() + "fix 1 all nve/sphere\ntimestep 0.0002\nthermo 50\n"
    # reference: one process, run 100, write restart, run 100
    run_deck(base + "run 100\nwrite_restart state.restart\n" + dump_positions("final.dump", 100)
             + "run 100\n", tmp_path)
    ref = read_last_dump(tmp_path / "final.dump")
    # continuation: a new process reads the restart and runs the second half
    cont = f"""plugin load {build.plugin}
read_restart {tmp_path / 'state.restart'}
comm_modify vel yes
neighbor 0.3 bin
neigh_modify every 1 delay 0 check yes
fix 1 all nve/sphere
timestep 0.0002
""" + dump_positions("final.dump", 100) + "run 100\n"
    run_deck(cont, tmp_path / "cont")
    got = read_last_dump(tmp_path / "cont" / "final.dump")
    assert np.array_equal(got[:, 0], ref[:, 0])
    diff = np.abs(got[:, 1:] - ref[:, 1:]).max()
    print(f"\nMEASURED restart continuation (nve/sphere): max difference {diff:.2e}")
    assert diff < REPEATED_TOL


def test_write_data_round_trip(build, tmp_path):
    # pair coefficients written to a data file are read back and give the same energy
    deck = mixture() + """thermo_style custom step pe press
thermo_modify format float %.15g
run 0
write_data state.data pair ij
"""
    first = parse_thermo(run_deck(deck, tmp_path).stdout)[-1]
    text = (tmp_path / "state.data").read_text()
    assert "exp 3" in text and "PairIJ Coeffs" in text
    again = f"""plugin load {build.plugin}
units lj
atom_style sphere
comm_modify vel yes
pair_style dpd/rot 1.0 1.0 34387
read_data {tmp_path / 'state.data'}
thermo_style custom step pe press
thermo_modify format float %.15g
run 0
"""
    second = parse_thermo(run_deck(again, tmp_path / "again").stdout)[-1]
    assert first["PotEng"][0] == pytest.approx(second["PotEng"][0], rel=REPEATED_TOL)
    assert first["PotEng"][0] > 0.0


def test_pair_write_gives_conservative_force(build, tmp_path):
    cs = coefficients(PROVISIONAL_SET)[(1, 2)]
    a, b, rc = cs["a"], cs["b"], cs["rc"]
    deck = mixture() + f"pair_write 1 2 200 r 0.01 {rc} table.txt CS\n"
    run_deck(deck, tmp_path)
    r, e, f = read_pair_table(tmp_path / "table.txt", "CS")
    expect = a / (1 - np.exp(-b)) * (np.exp(-b * r / rc) - np.exp(-b))
    assert np.allclose(f, expect, rtol=TABLE_REL_TOL, atol=TABLE_ABS_TOL)
    assert np.allclose(-np.gradient(e, r)[2:-2], f[2:-2], rtol=GRADIENT_TOL, atol=GRADIENT_TOL * a)


@pytest.mark.parametrize("param", ["a", "gammaS"])
def test_fix_adapt_changes_coefficients(build, tmp_path, param):
    # fix adapt reaches the coefficients through extract() and reinit() rebuilds the
    # precomputed kernel tables: a -> 0 removes the energy, gammaS -> 0 the torques
    deck = mixture() + f"""variable zero equal 0.0
compute tq all property/atom tqx tqy tqz
compute tqmax all reduce max c_tq[1] c_tq[2] c_tq[3]
thermo_style custom step pe c_tqmax[1]
run 0
fix ad all adapt 1 pair dpd/rot {param} * * v_zero
run 0
"""
    runs = parse_thermo(run_deck(deck, tmp_path).stdout)
    before, after = runs[-2], runs[-1]    # the two run 0 after the build
    assert before["PotEng"][0] > 0.0 and before["c_tqmax[1]"][0] > 0.0
    if param == "a":
        assert after["PotEng"][0] == 0.0 and after["c_tqmax[1]"][0] > 0.0
    else:
        assert after["PotEng"][0] == before["PotEng"][0] and after["c_tqmax[1]"][0] == 0.0


def forces_after_run0(build, deck, tmp_path, nprocs=1):
    """Per-atom forces and torques (id-sorted) and the thermo row of a run 0."""
    proc = run_deck(deck + """
dump f all custom 1 forces.dump id fx fy fz tqx tqy tqz
dump_modify f sort id format float %.17g
thermo_style custom step pe press pxy pxz pyz
thermo_modify format float %.17g
run 0
""", tmp_path, nprocs=nprocs)
    return read_last_dump(tmp_path / "forces.dump"), parse_thermo(proc.stdout)[-1]


def with_lammps_list(text):
    """The mixture's pair style with LAMMPS's neighbor list (neigh lammps)."""
    style = "pair_style dpd/rot 1 1.0 34387"
    assert style in text
    return text.replace(style, style + " neigh lammps")


OWN_LIST_SCENES = {
    # the half stencil (orthogonal box), the tag-parity rules (tilted box), two ranks
    "orthogonal": ("", 1),
    "tilted": ("change_box all triclinic\nchange_box all xy final 2.1 xz final -1.3 remap\n", 1),
    "mpi2": ("", 2),
    "mpi2_tilted": ("change_box all triclinic\nchange_box all xy final 2.1 remap\n", 2),
}


@pytest.mark.parametrize("scene", sorted(OWN_LIST_SCENES))
def test_own_neighbor_list_matches_lammps_list(build, tmp_path, mixture_data, scene):
    """pair_style dpd/rot's own per-type cell list (the default) gives the forces, torques,
    energy and stress of LAMMPS's list (neigh lammps): every pair within range once.
    The full dynamics (friction and noise) at a step with velocities, so that a missing or
    doubled pair shows in every kind of term."""
    box, nprocs = OWN_LIST_SCENES[scene]
    deck = from_data(build.plugin, mixture_data) + box
    lammps = with_lammps_list(deck)
    own, own_th = forces_after_run0(build, deck, tmp_path / "own", nprocs)
    ref, ref_th = forces_after_run0(build, lammps, tmp_path / "lammps", nprocs)
    assert np.array_equal(own[:, 0], ref[:, 0])
    scale = np.abs(ref[:, 1:]).max()
    diff = np.abs(own[:, 1:] - ref[:, 1:]).max()
    print(f"\nMEASURED {scene}: largest force/torque difference {diff:.2e} of {scale:.2e}")
    # summation order only: round-off of the largest forces
    assert diff < OWN_LIST_TOL * scale, diff
    for key in ("PotEng", "Press", "Pxy", "Pxz", "Pyz"):
        assert np.allclose(own_th[key], ref_th[key], rtol=OWN_LIST_TOL, atol=OWN_LIST_TOL), key


def test_neigh_choice_across_runs(build, tmp_path, mixture_data):
    """Runs that keep LAMMPS's lists (the same requests as the run before) and runs that
    switch between the own list and LAMMPS's, under fix shardlow/rot: each continues."""
    lammps = with_lammps_list(MIXTURE_PAIRS)
    deck = from_data(build.plugin, mixture_data).replace("fix 1 all nve/sphere", "fix s all shardlow/rot\nfix 1 all mvv/rot")
    deck = deck.replace("timestep 0.0002", "timestep 0.005")
    deck += "run 20\n" + lammps + "run 20\nrun 20\n" + MIXTURE_PAIRS + "run 20\nrun 20\n" + lammps + "run 20\n"
    th = parse_thermo(run_deck(deck, tmp_path).stdout)
    assert len(th) == 6
    assert all(np.isfinite(t["Temp"]).all() for t in th)
