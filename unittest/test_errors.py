"""Malformed or contradictory input, across every command of the package, ends in a
LAMMPS ERROR that names the problem: never a crash, a hang, or success.

Each case is (id, deck body, text the first ERROR line must contain). The body
follows a common preamble (plugin load, units lj) and is followed by "run 0"."""

import signal

import pytest

from dpdrot import run_deck
from dpdrot.params import INERTIA_FACTOR


def box(style="sphere", comm="comm_modify vel yes", L=4, extra=""):
    mass = "mass * 1.0" if style == "atomic" else ""
    return f"""atom_style {style}
{comm}
region box block 0 {L} 0 {L} 0 {L}
create_box 2 box
create_atoms 1 random 100 1 NULL
create_atoms 2 random 2 2 NULL
{mass}
{extra}
"""


SPHERE = box()
ROT = "pair_style dpd/rot 1.0 1.0 1\n"
ROT_COEFF = "pair_coeff * * 25 4.5 4.5 0.25\n"
EXP = "pair_style exp/colloid 1.5\n"
EXP_COEFF = "pair_coeff * * 30 3\n"
ROT_OK = SPHERE + ROT + ROT_COEFF

CASES = [
    # --- pair_style dpd/rot
    ("rot_style_missing_args", SPHERE + "pair_style dpd/rot 1.0 1.0\n" + ROT_COEFF,
     "Illegal pair_style dpd/rot command: missing argument"),
    ("rot_style_bad_temperature", SPHERE + "pair_style dpd/rot hot 1.0 1\n" + ROT_COEFF,
     "Expected floating point parameter instead of 'hot'"),
    ("rot_style_negative_temperature", SPHERE + "pair_style dpd/rot -1.0 1.0 1\n" + ROT_COEFF,
     "temperature -1.0 must be >= 0"),
    ("rot_style_zero_cutoff", SPHERE + "pair_style dpd/rot 1.0 0.0 1\n" + ROT_COEFF,
     "cutoff 0.0 must be > 0"),
    ("rot_style_zero_seed", SPHERE + "pair_style dpd/rot 1.0 1.0 0\n" + ROT_COEFF,
     "seed 0 must be a positive integer"),
    ("rot_style_negative_seed", SPHERE + "pair_style dpd/rot 1.0 1.0 -5\n" + ROT_COEFF,
     "seed -5 must be a positive integer"),
    ("rot_style_float_seed", SPHERE + "pair_style dpd/rot 1.0 1.0 1.5\n" + ROT_COEFF,
     "Expected integer parameter instead of '1.5'"),
    ("rot_style_unknown_keyword", SPHERE + "pair_style dpd/rot 1.0 1.0 1 colour blue\n" + ROT_COEFF,
     "Unknown pair_style dpd/rot keyword: colour"),
    ("rot_style_bad_noise", SPHERE + "pair_style dpd/rot 1.0 1.0 1 noise pink\n" + ROT_COEFF,
     "noise kind pink"),
    ("rot_style_bad_neigh", SPHERE + "pair_style dpd/rot 1.0 1.0 1 neigh fast\n" + ROT_COEFF,
     "neigh choice fast"),
    ("rot_style_neigh_missing", SPHERE + "pair_style dpd/rot 1.0 1.0 1 neigh\n" + ROT_COEFF,
     "Illegal pair_style dpd/rot neigh command: missing argument"),
    ("rot_own_list_overflow", SPHERE + ROT + ROT_COEFF + "neigh_modify one 2\n",
     "boost neigh_modify one"),
    # the threaded list: the overflow is reported after the threads, not an abort
    ("rot_omp_own_list_overflow", "package omp 2\n" + SPHERE
     + "pair_style dpd/rot/omp 1.0 1.0 1\n" + ROT_COEFF + "neigh_modify one 2\n",
     "boost neigh_modify one"),
    ("rot_style_noise_missing", SPHERE + "pair_style dpd/rot 1.0 1.0 1 noise\n" + ROT_COEFF,
     "missing argument"),
    ("rot_coeff_missing_args", SPHERE + ROT + "pair_coeff * * 25 4.5 4.5\n",
     "Illegal pair_coeff (dpd/rot) command: missing argument"),
    ("rot_coeff_non_numeric", SPHERE + ROT + "pair_coeff * * 25 lots 4.5 0.25\n",
     "Expected floating point parameter instead of 'lots'"),
    ("rot_coeff_negative_gammaC", SPHERE + ROT + "pair_coeff * * 25 -4.5 4.5 0.25\n",
     "gammaC -4.5 must be >= 0"),
    ("rot_coeff_negative_gammaS", SPHERE + ROT + "pair_coeff * * 25 4.5 -1 0.25\n",
     "gammaS -1 must be >= 0"),
    ("rot_coeff_zero_s", SPHERE + ROT + "pair_coeff * * 25 4.5 4.5 0\n",
     "envelope exponent s 0 must be > 0"),
    ("rot_coeff_negative_s", SPHERE + ROT + "pair_coeff * * 25 4.5 4.5 -0.25\n",
     "envelope exponent s -0.25 must be > 0"),
    ("rot_coeff_zero_cutoff", SPHERE + ROT + "pair_coeff * * 25 4.5 4.5 0.25 0\n",
     "cutoff 0 must be > 0"),
    ("rot_coeff_zero_b", SPHERE + ROT + "pair_coeff * * 25 4.5 4.5 0.25 1.0 exp 0\n",
     "exp b 0 must be > 0"),
    ("rot_coeff_missing_b", SPHERE + ROT + "pair_coeff * * 25 4.5 4.5 0.25 1.0 exp\n",
     "missing argument"),
    ("rot_coeff_word_for_cutoff", SPHERE + ROT + "pair_coeff * * 25 4.5 4.5 0.25 gauss 2\n",
     "Expected floating point parameter instead of 'gauss'"),
    ("rot_coeff_unknown_keyword", SPHERE + ROT + "pair_coeff * * 25 4.5 4.5 0.25 1.0 lin 2\n",
     "Unknown pair_coeff (dpd/rot) keyword: lin"),
    ("rot_coeff_bad_type", SPHERE + ROT + "pair_coeff 1 3 25 4.5 4.5 0.25\n",
     "Numeric index 3 is out of bounds"),
    ("rot_coeff_not_set", SPHERE + ROT + "pair_coeff 1 1 25 4.5 4.5 0.25\n"
     "pair_coeff 2 2 25 4.5 4.5 0.25\n", "coefficients for types 1 2 are not set"),
    ("rot_wrong_atom_style", box("atomic") + ROT + ROT_COEFF,
     "requires per-atom radius, omega and torque"),
    ("rot_no_ghost_velocity", box(comm="") + ROT + ROT_COEFF,
     "requires ghost atoms store velocity"),
    ("rot_special_bonds_fraction", box(comm="comm_modify vel yes\nspecial_bonds lj 0.0 0.5 1.0")
     + ROT + ROT_COEFF, "special_bonds lj factors of 0 or 1 only"),
    ("rot_box_narrower_than_two_cutoffs", box(L=1.5) + ROT + ROT_COEFF,
     "needs periodic box widths of at least twice the cutoff"),
    ("rot_read_restart_without_plugin", None, "Unrecognized pair style 'dpd/rot'"),
    # --- pair_style exp/colloid
    ("exp_style_missing_cutoff", SPHERE + "pair_style exp/colloid\n" + EXP_COEFF,
     "missing argument"),
    ("exp_style_zero_cutoff", SPHERE + "pair_style exp/colloid 0\n" + EXP_COEFF,
     "cutoff 0 must be > 0"),
    ("exp_style_negative_cutoff", SPHERE + "pair_style exp/colloid -1.5\n" + EXP_COEFF,
     "cutoff -1.5 must be > 0"),
    ("exp_style_non_numeric", SPHERE + "pair_style exp/colloid x\n" + EXP_COEFF,
     "Expected floating point parameter instead of 'x'"),
    ("exp_style_extra_word", SPHERE + "pair_style exp/colloid 1.5 2\n" + EXP_COEFF,
     "Unknown pair_style exp/colloid keyword: 2"),
    ("exp_coeff_missing_b", SPHERE + EXP + "pair_coeff * * 30\n", "missing argument"),
    ("exp_coeff_zero_b", SPHERE + EXP + "pair_coeff * * 30 0\n", "b 0 must be > 0"),
    ("exp_coeff_negative_b", SPHERE + EXP + "pair_coeff * * 30 -2\n", "b -2 must be > 0"),
    ("exp_coeff_non_numeric_a", SPHERE + EXP + "pair_coeff * * thirty 3\n",
     "instead of 'thirty'"),
    ("exp_coeff_zero_cutoff", SPHERE + EXP + "pair_coeff * * 30 3 0\n", "cutoff 0 must be > 0"),
    ("exp_coeff_extra_word", SPHERE + EXP + "pair_coeff * * 30 3 1.5 9\n",
     "Unknown pair_coeff (exp/colloid) keyword: 9"),
    ("exp_coeff_not_set", SPHERE + EXP + "pair_coeff 1 1 30 3\npair_coeff 2 2 30 3\n",
     "coefficients for types 1 2 are not set"),
    # --- fix mvv/rot
    ("mvv_wrong_atom_style", box("atomic") + "pair_style dpd 1.0 1.0 1\npair_coeff * * 25 4.5\n"
     "fix 1 all mvv/rot\n", "requires atom_style sphere"),
    ("mvv_lambda_zero", ROT_OK + "fix 1 all mvv/rot lambda 0\n", "lambda 0 must be in (0, 1]"),
    ("mvv_lambda_too_big", ROT_OK + "fix 1 all mvv/rot lambda 1.5\n",
     "lambda 1.5 must be in (0, 1]"),
    ("mvv_lambda_missing", ROT_OK + "fix 1 all mvv/rot lambda\n", "missing argument"),
    ("mvv_lambda_word", ROT_OK + "fix 1 all mvv/rot lambda half\n", "instead of 'half'"),
    ("mvv_inertia_zero", ROT_OK + "fix 1 all mvv/rot inertia 0\n",
     "inertia factor 0 must be > 0"),
    ("mvv_inertia_negative", ROT_OK + "fix 1 all mvv/rot inertia -0.4\n",
     "inertia factor -0.4 must be > 0"),
    ("mvv_unknown_keyword", ROT_OK + "fix 1 all mvv/rot spin on\n",
     "Unknown fix mvv/rot keyword: spin"),
    ("mvv_zero_radius_with_torques", box(extra="set group all diameter 0.0") + ROT + ROT_COEFF
     + "fix 1 all mvv/rot\n", "needs a positive radius for atom"),
    ("mvv_lambda_negative", ROT_OK + "fix 1 all mvv/rot lambda -0.65\n",
     "lambda -0.65 must be in (0, 1]"),
    ("mvv_group_missing", ROT_OK + "fix 1 colloids mvv/rot\n", "Could not find fix group ID"),
    ("mvv_nospin_missing", ROT_OK + "fix 1 all mvv/rot nospin\n",
     "Illegal fix mvv/rot nospin command: missing argument"),
    ("mvv_nospin_unknown_group", ROT_OK + "fix 1 all mvv/rot nospin colloids\n",
     "Fix mvv/rot nospin group colloids does not exist"),
    ("mvv_respa", ROT_OK + "run_style respa 2 2\nfix 1 all mvv/rot\n",
     "Fix mvv/rot does not support run_style respa"),
    # a runaway atom (0.5 per step against a skin of 0.3) stops the run, finite or not
    ("mvv_runaway_atom", ROT_OK + "fix 1 all mvv/rot\ngroup one id 1\nvelocity one set 500 0 0\n"
     "timestep 0.001\nrun 5\n", "per step, more than the neighbor skin 0.3"),
    # --- fix shardlow/rot
    ("shardlow_wrong_atom_style", box("atomic") + "pair_style dpd 1.0 1.0 1\n"
     "pair_coeff * * 25 4.5\nfix s all shardlow/rot\n", "requires atom_style sphere"),
    ("shardlow_without_dpd_rot", SPHERE + "pair_style dpd 1.0 1.0 1\npair_coeff * * 25 4.5\n"
     "fix s all shardlow/rot\nfix 1 all nve/sphere\n", "requires pair_style dpd/rot"),
    ("shardlow_after_integrator", ROT_OK + "fix 1 all nve/sphere\nfix s all shardlow/rot\n",
     "must be defined before the integrator fix 1"),
    ("shardlow_twice", ROT_OK + "group a type 1\nfix s all shardlow/rot\n"
     "fix t a shardlow/rot\nfix 1 all mvv/rot\n", "are both defined: use one fix shardlow/rot"),
    ("shardlow_unknown_keyword", ROT_OK + "fix s all shardlow/rot spin on\n",
     "Unknown fix shardlow/rot keyword: spin"),
    ("shardlow_inertia_zero", ROT_OK + "fix s all shardlow/rot inertia 0\n",
     "inertia factor must be > 0, got 0"),
    ("shardlow_inertia_missing", ROT_OK + "fix s all shardlow/rot inertia\n", "missing argument"),
    # one inertia factor: the integrators'; the keyword may only repeat it
    ("shardlow_inertia_mismatch_mvv", ROT_OK + "fix s all shardlow/rot inertia 0.5\n"
     "fix 1 all mvv/rot\n", "Fix shardlow/rot inertia 0.5 does not match the inertia factor "
     f"{INERTIA_FACTOR} of fix 1 (mvv/rot)"),
    ("shardlow_inertia_mismatch_nve_sphere", ROT_OK + "fix s all shardlow/rot inertia 0.5\n"
     "fix 1 all nve/sphere\n", f"inertia 0.5 does not match the inertia factor {INERTIA_FACTOR}"
     " of fix 1 (nve/sphere)"),
    ("shardlow_integrators_disagree", ROT_OK + "group a type 1\ngroup b type 2\n"
     "fix s all shardlow/rot\nfix 1 a mvv/rot inertia 0.5\nfix 2 b nve/sphere\n",
     f"fixes 1 and 2 integrate spins with different inertia factors 0.5 and {INERTIA_FACTOR}"),
    ("shardlow_nospin_missing", ROT_OK + "fix s all shardlow/rot nospin\n",
     "Illegal fix shardlow/rot nospin command: missing argument"),
    ("shardlow_nospin_unknown_group", ROT_OK + "fix s all shardlow/rot nospin colloids\n",
     "Fix shardlow/rot nospin group colloids does not exist"),
    # one set of frozen spins: the integrators'; the keyword may only repeat it
    ("shardlow_nospin_mismatch_mvv", ROT_OK + "group col type 2\nfix s all shardlow/rot nospin col\n"
     "fix 1 all mvv/rot\n", "Fix shardlow/rot nospin group col does not match the nospin group "
     "(none) of fix 1 (mvv/rot) at atom 101"),
    ("shardlow_nospin_other_group", ROT_OK + "group col type 2\ngroup sol type 1\n"
     "fix s all shardlow/rot nospin sol\nfix 1 all mvv/rot nospin col\n",
     "nospin group sol does not match the nospin group col of fix 1 (mvv/rot) at atom 1"),
    ("shardlow_nospin_nve_sphere", ROT_OK + "group col type 2\nfix s all shardlow/rot nospin col\n"
     "fix 1 all nve/sphere\n", "nospin group col does not match the nospin group (none) of fix "
     "1 (nve/sphere)"),
    ("shardlow_respa", ROT_OK + "run_style respa 2 2\nfix s all shardlow/rot\n"
     "fix 1 all nve/sphere\n", "Fix shardlow/rot does not support run_style respa"),
    ("shardlow_multi_neighbor_on_ranks", SPHERE + "pair_style dpd/rot 1.0 1.0 1 neigh lammps\n"
     + ROT_COEFF + "neighbor 0.3 multi\nfix s all shardlow/rot\nfix 1 all nve/sphere\n",
     "needs neighbor style bin", 2),
    ("shardlow_tiled_on_ranks", ROT_OK + "comm_style tiled\nfix s all shardlow/rot\n"
     "fix 1 all nve/sphere\n", "needs comm_style brick", 2),
    ("shardlow_box_too_small", box(L=2.5) + ROT + ROT_COEFF + "fix s all shardlow/rot\n"
     "fix 1 all nve/sphere\n", "at least 2 (cutoff + skin) = 2.6, found 2.5 along x"),
    # --- compute pressure/rot, stress/rot/atom
    ("pressure_rot_missing_args", ROT_OK + "compute p all pressure/rot\n",
     "Illegal compute pressure/rot command: missing argument"),
    ("pressure_rot_not_group_all", ROT_OK + "group one type 1\ncompute p one pressure/rot NULL virial\n",
     "Compute pressure/rot must use group all, not one"),
    ("pressure_rot_no_temperature", ROT_OK + "compute p all pressure/rot hot\n",
     "Could not find compute pressure/rot temperature compute ID hot"),
    ("pressure_rot_not_a_temperature", ROT_OK + "compute e all pe\ncompute p all pressure/rot e\n",
     "Compute pressure/rot: compute e does not compute temperature"),
    ("pressure_rot_null_temperature_with_ke", ROT_OK + "compute p all pressure/rot NULL\n",
     "with temperature NULL needs keywords that leave out the kinetic part"),
    ("pressure_rot_unknown_keyword", ROT_OK + "compute p all pressure/rot NULL stress\n",
     "Unknown compute pressure/rot keyword: stress"),
    ("stress_rot_atom_no_temperature", ROT_OK + "compute s all stress/rot/atom hot\n",
     "Could not find compute stress/rot/atom temperature compute ID hot"),
    ("stress_rot_atom_unknown_keyword", ROT_OK + "compute s all stress/rot/atom NULL spin\n",
     "Unknown compute stress/rot/atom keyword: spin"),
    ("stress_rot_atom_no_group", ROT_OK + "compute s nosuch stress/rot/atom NULL\n",
     "Could not find compute stress/rot/atom group ID nosuch"),
    # --- compute pressure/rot/types
    ("pressure_rot_types_argument", ROT_OK + "compute t all pressure/rot/types ke\n",
     "Compute pressure/rot/types takes no arguments after its style, got ke"),
    ("pressure_rot_types_not_group_all", ROT_OK + "group one type 1\n"
     "compute t one pressure/rot/types\n", "Compute pressure/rot/types must use group all, not one"),
    ("pressure_rot_types_without_dpd_rot", SPHERE + EXP + EXP_COEFF
     + "compute t all pressure/rot/types\nthermo_style custom step c_t[1][1]\nrun 0\n",
     "Compute pressure/rot/types needs pair style dpd/rot"),
]


def restart_without_plugin_deck(build, tmp_path):
    """A restart written with dpd/rot, read by a LAMMPS that did not load the plugin."""
    run_deck(f"plugin load {build.plugin}\nunits lj\n" + ROT_OK
             + "run 0\nwrite_restart state.restart\n", tmp_path / "write")
    return f"read_restart {tmp_path / 'write' / 'state.restart'}\n"


@pytest.mark.parametrize("case", CASES, ids=[c[0] for c in CASES])
def test_bad_input_gives_clear_error(build, tmp_path, case):
    name, body, expected, *nprocs = case
    if body is None:
        deck = "units lj\n" + restart_without_plugin_deck(build, tmp_path)
    else:
        deck = f"plugin load {build.plugin}\nunits lj\n" + body
    proc = run_deck(deck + "run 0\n", tmp_path / "run", check=False, timeout=60,
                    nprocs=nprocs[0] if nprocs else 1)
    errors = [l for l in proc.stdout.splitlines() if l.startswith("ERROR")]
    # an error exit, not a signal (crash) and not success
    assert proc.returncode > 0, (proc.returncode, proc.stdout[-2000:])
    assert proc.returncode not in (-signal.SIGSEGV, -signal.SIGABRT)
    assert errors, proc.stdout[-2000:]
    assert expected in errors[0], errors[0]
    print(f"\nERRORTABLE | {name} | {errors[0]}")
