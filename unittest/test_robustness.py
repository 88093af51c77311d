"""Extreme states: each runs correctly or stops with a clear ERROR; none passes NaN on."""

import numpy as np

from dpdrot import parse_thermo, run_deck
from dpdrot.decks import PROVISIONAL, mixture

PRE = """plugin load {plugin}
units lj
atom_style sphere
comm_modify vel yes
region box block 0 6 0 6 0 6
create_box 2 box
"""
# the overlapping colloids start 0.3 apart (contact 1.96) and end beyond 1.0; the point
# particles' kT after 500 steps within 20 % of 1 (a check of a sane state, not of
# equipartition: 648 particles, one sample)
OVERLAP_START_MAX, PUSHED_APART_MIN = 0.31, 1.0
POINT_PARTICLE_KT_TOL = 0.2


def finite_thermo(stdout):
    runs = parse_thermo(stdout)
    assert runs, stdout[-2000:]
    for run in runs:
        for key, values in run.items():
            assert np.all(np.isfinite(values)), (key, values)
    return runs[-1]


def test_particles_exactly_on_top_of_each_other(build, tmp_path):
    # r = 0 has no direction: the pair is skipped (as in stock dpd), the rest moves on
    deck = PRE.format(plugin=build.plugin) + f"""create_atoms 1 random 600 3 NULL
create_atoms 1 single 3.0 3.0 3.0
create_atoms 1 single 3.0 3.0 3.0
create_atoms 2 single 1.0 1.0 1.0
create_atoms 2 single 1.0 1.0 1.0
{PROVISIONAL}velocity all create 1.0 5 loop geom
fix 1 all mvv/rot
timestep 0.0001
thermo 50
run 200
"""
    th = finite_thermo(run_deck(deck, tmp_path).stdout)
    assert th["Temp"][-1] > 0.1


def test_overlapping_colloids(build, tmp_path):
    # two colloids 0.3 apart (contact is 1.96): the exponential law is finite, a at r = 0,
    # so they are pushed apart without a blow-up
    deck = PRE.format(plugin=build.plugin).replace("region", "atom_modify map array\nregion") + f"""create_atoms 2 single 2.0 3.0 3.0
create_atoms 2 single 2.3 3.0 3.0
{PROVISIONAL}fix 1 all mvv/rot
variable dist equal sqrt((x[2]-x[1])^2+(y[2]-y[1])^2+(z[2]-z[1])^2)
thermo_style custom step pe v_dist
timestep 0.001
thermo 100
run 3000
"""
    th = finite_thermo(run_deck(deck, tmp_path).stdout)
    assert th["v_dist"][0] < OVERLAP_START_MAX and th["v_dist"][-1] > PUSHED_APART_MIN


def test_zero_radius_particles_without_spin_integration(build, tmp_path):
    # point particles: lambda = 1/2, torques are computed but no spin is integrated
    deck = PRE.format(plugin=build.plugin) + """create_atoms 1 random 648 3 NULL
set type 1 diameter 0.0
set type 1 mass 1.0
velocity all create 1.0 5 loop geom
pair_style dpd/rot 1.0 1.0 9
pair_coeff * * 25 4.5 4.5 0.25
fix 1 all nve
timestep 0.005
thermo 100
run 500
"""
    th = finite_thermo(run_deck(deck, tmp_path).stdout)
    assert abs(th["Temp"][-1] - 1.0) < POINT_PARTICLE_KT_TOL


def test_blow_up_stops_with_clear_error(build, tmp_path):
    # the paper's colloid frictions at dt = 0.01, fifty times their stability limit
    deck = mixture(ncol=6) + """fix 1 all {integrator}
timestep 0.01
thermo 1
run 2000
"""
    for integrator in ("mvv/rot", "nve/sphere"):
        proc = run_deck(deck.replace("{integrator}", integrator), tmp_path / integrator.replace("/", "_"),
                        check=False, timeout=300)
        assert proc.returncode > 0, proc.stdout[-1500:]
        errors = [l for l in proc.stdout.splitlines() if l.startswith("ERROR")]
        assert errors, proc.stdout[-1500:]
        assert any(w in errors[0] for w in ("non-finite", "Lost atoms", "Out of range", "blown up")), errors[0]
        print(f"\nBLOWUP | {integrator} | {errors[0]}")
        # no NaN or inf reached the thermo output before the error
        for run in parse_thermo(proc.stdout):
            for values in run.values():
                assert np.all(np.isfinite(values))


def test_one_cutoff_wide_box_is_refused(build, tmp_path):
    deck = PRE.format(plugin=build.plugin).replace("block 0 6 0 6 0 6", "block 0 1 0 1 0 1") + """
create_atoms 1 random 3 3 NULL
pair_style dpd/rot 1.0 1.0 9
pair_coeff * * 25 4.5 4.5 0.25
run 0
"""
    proc = run_deck(deck, tmp_path, check=False)
    assert proc.returncode > 0
    assert "at least twice the cutoff" in proc.stdout
