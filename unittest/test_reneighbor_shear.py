"""fix reneighbor/shear: in fast Lees-Edwards flow its lists hold every pair within the
cutoff at every step (LAMMPS's pair energy equals a brute-force sum over the dumped
positions), while it rebuilds them less often than LAMMPS's own check; bad input stops
with an ERROR naming it."""

import numpy as np
import pytest

from dpdrot import (LammpsError, list_builds, parse_thermo, read_dump_cells, read_dump_frames,
                    run_deck)
from dpdrot.structure import pair_vectors

# a Lennard-Jones liquid (density 0.69 after the overlap test, T 1, rc 2.5, unshifted: a
# missed pair changes the energy by at least 4 (2.5^-12 - 2.5^-6) = -0.016) sheared in a
# box of 10 at erate 1 and 4: the box's corners move 0.05 and 0.2 per step, so LAMMPS's
# check rebuilds every third step and every step; the fix's shear term is 0.005 and 0.02
# x (2.5 + ...) per step. Measured builds in 300 steps: 54 against 150, 144 against 300.
# The energies catch a fix that reaches too far: with twice the allowed reach they are off
# by 1e-5 relative at erate 1, and without its shear term by 1e-5 at erate 4
RC, STEPS, ERATES = 2.5, 300, (1.0, 4.0)
ENERGY_TOL = 1e-9        # relative: round-off of a sum of about 2e4 pair terms is 1e-13
# the fix's builds at most this fraction of LAMMPS's (measured 0.36 and 0.48)
FEWER_BUILDS = {1.0: 0.5, 4.0: 0.6}


def deck(plugin, reneighbor, erate=4.0):
    lists = ("neigh_modify once yes\nfix rebuild all reneighbor/shear\n" if reneighbor
             else "neigh_modify every 1 delay 0 check yes\n")
    return f"""plugin load {plugin}
units lj
atom_style atomic
region box prism 0 10 0 10 0 10 0 0 0
create_box 1 box
create_atoms 1 random 800 4242 NULL overlap 0.95 maxtry 200
mass 1 1.0
pair_style lj/cut {RC}
pair_coeff 1 1 1.0 1.0
neighbor 0.3 bin
neigh_modify every 1 delay 0 check yes
timestep 0.005
velocity all create 1.0 87287 loop geom
fix relax all nve/limit 0.05
fix cool all langevin 1.0 1.0 0.5 9133
run 300
unfix relax
unfix cool
velocity all ramp vx 0.0 {10 * erate:g} y 0 10 sum yes
fix sllod all nvt/sllod temp 1.0 1.0 0.5
fix shear all deform 1 xy erate {erate:g} remap v
{lists}dump pos all custom 1 pos.dump id x y z
dump_modify pos sort id format float %.17g
thermo_style custom step evdwl
thermo_modify norm no format float %.17g
thermo 1
run {STEPS}
"""


def lj_energy(x, cell):
    r = np.linalg.norm(pair_vectors(x, cell, RC)[2], axis=1)
    return float(np.sum(4 * (r**-12 - r**-6)))


# (fix, erate, ranks): the fix also on two ranks, split along x, the flow direction, where
# atoms stream out of their sub-domains between builds (at erate 1: on two ranks the erate
# 4 liquid, another trajectory, meets an overlap that blows up at this dt, with LAMMPS's
# check too)
VARIANTS = [(fix, erate, 1) for erate in ERATES for fix in (True, False)] + [(True, 1.0, 2)]


def label(variant):
    fix, erate, ranks = variant
    return f"{'reneighbor-shear' if fix else 'lammps-check'}-erate{erate:g}-np{ranks}"


@pytest.fixture(scope="module")
def sheared(build, tmp_path_factory):
    """{(fix, erate): (screen output, folder)} of the sheared liquid with the fix and with
    LAMMPS's check."""
    runs = {}
    for variant in VARIANTS:
        path = tmp_path_factory.mktemp(label(variant))
        fix, erate, ranks = variant
        text = deck(build.plugin, fix, erate)
        if ranks > 1:
            text = text.replace("units lj\n", f"units lj\nprocessors {ranks} 1 1\n")
        runs[variant] = run_deck(text, path, nprocs=ranks).stdout, path
    return runs


@pytest.mark.parametrize("variant", VARIANTS, ids=label)
def test_every_pair_within_the_cutoff_at_every_step(sheared, variant):
    out, path = sheared[variant]
    energy = parse_thermo(out)[-1]["E_vdwl"]
    frames = read_dump_frames(path / "pos.dump", ["x", "y", "z"])
    cells = read_dump_cells(path / "pos.dump")
    assert len(frames) == STEPS + 1 == len(energy)
    assert energy.max() < 0.0                 # a liquid throughout, nothing blew up
    # the box sheared (to a strain of 1.5 or 6, flipping at each half box at erate 4: fix
    # deform's flips force their own rebuilds)
    assert max(abs(c.tilt[0]) for c in cells) > 1.0
    # fix deform tilts the box at the end of a step, after its forces and before its dump:
    # the energy of frame k was computed in the box of frame k - 1
    brute = np.array([lj_energy(x, cells[max(k - 1, 0)]) for k, x in enumerate(frames)])
    miss = np.abs(energy - brute) / np.abs(brute)
    assert miss.max() < ENERGY_TOL, (miss.max(), int(np.argmax(miss)))


@pytest.mark.parametrize("erate", ERATES)
def test_fewer_builds_than_lammps_check(sheared, erate):
    fix, check = (list_builds(sheared[fix, erate, 1][0]) for fix in (True, False))
    assert fix <= FEWER_BUILDS[erate] * check, (fix, check)


@pytest.mark.parametrize("change, message", [
    ("neigh_modify once yes\nfix rebuild all reneighbor/shear\n",
     None),
    ("fix rebuild all reneighbor/shear\n", "needs neigh_modify once yes"),
    ("neigh_modify once yes\nfix rebuild all reneighbor/shear 2\n", "unknown argument 2"),
    ("neigh_modify once yes\ngroup half id <= 400\nfix rebuild half reneighbor/shear\n",
     "group all"),
    ("neigh_modify once yes\nfix rebuild all reneighbor/shear\nfix again all reneighbor/shear\n",
     "More than one"),
    ("neigh_modify once yes\nchange_box all yz final 1.0\nfix rebuild all reneighbor/shear\n",
     "without yz tilt"),
    ("neigh_modify once yes\nfix rebuild all reneighbor/shear\nminimize 0 0 10 10\n",
     "cannot be used with minimize"),
])
def test_bad_input_stops_with_an_error(build, tmp_path, change, message):
    text = deck(build.plugin, False).replace("neigh_modify every 1 delay 0 check yes\ndump",
                                             change + "dump")
    text = text.replace(f"run {STEPS}\n", "run 5\n").replace("run 300\n", "run 5\n", 1)
    if message is None:
        run_deck(text, tmp_path)
        return
    with pytest.raises(LammpsError, match=message):
        run_deck(text, tmp_path)
