"""The contract between fix shardlow/rot and pair_style dpd/rot: while the fix is defined
the pair style computes the conservative forces only, after unfix it computes the full
forces again, and the fix moves the spins with the integrator's inertia factor."""

import numpy as np

from dpdrot import block_average, parse_thermo, run_deck
from dpdrot.params import INERTIA_FACTOR

# the conservative forces under the fix against those of a run without friction: the same
# sum, to round-off
FORCE_REL_TOL = 1e-12
# set by hand: the friction and noise change the forces by at least 10 % of their scale
FRICTION_FORCE_MIN = 0.1
# the spins' kT under another inertia factor: resolved to 0.005 (3000 steps), within 4 SE
OTHER_INERTIA = 0.5
SPIN_KT_SE_MAX, SPIN_KT_SIGMAS = 0.005, 4


def solvent(plugin, L=6, shear=4.5):
    return f"""plugin load {plugin}
units lj
atom_style sphere
comm_modify vel yes
region box block 0 {L} 0 {L} 0 {L}
create_box 1 box
create_atoms 1 random {3 * L**3} 8191 NULL
set type 1 diameter 0.54
set type 1 mass 1.0
velocity all create 1.0 4928 loop geom
neighbor 0.3 bin
neigh_modify every 1 delay 0 check yes
pair_style dpd/rot 1.0 1.0 34387
pair_coeff 1 1 25.0 4.5 {shear} 0.25
"""


FORCES = "write_dump all custom {name} id fx fy fz tqx tqy tqz modify sort id format float %.17g\n"


def forces(path):
    return np.loadtxt(path, skiprows=9)


def test_conservative_only_while_fixed_full_after_unfix(build, tmp_path):
    # forces of one state and timestep (run 0), so the counter-based noise is the same
    base = solvent(build.plugin) + "fix 1 all nve/sphere\ntimestep 0.01\nrun 20\nrun 0\n"
    run_deck(base + FORCES.format(name="full.dump")
             + "unfix 1\nfix 0 all shardlow/rot\nfix 1 all nve/sphere\nrun 0\n"
             + FORCES.format(name="fixed.dump")
             + "unfix 0\nrun 0\n" + FORCES.format(name="unfixed.dump")
             + "pair_coeff 1 1 25.0 0.0 0.0 0.25\nrun 0\n" + FORCES.format(name="cons.dump"),
             tmp_path)
    full, fixed, unfixed, cons = (forces(tmp_path / f"{n}.dump")
                                  for n in ("full", "fixed", "unfixed", "cons"))
    # under the fix: the conservative forces, no torque
    scale = np.abs(cons[:, 1:4]).max()
    assert np.abs(fixed[:, 1:4] - cons[:, 1:4]).max() < FORCE_REL_TOL * scale
    assert np.abs(fixed[:, 4:]).max() == 0.0
    # after unfix: the full forces again, bit for bit
    assert np.array_equal(unfixed, full)
    assert np.abs(full[:, 1:4] - cons[:, 1:4]).max() > FRICTION_FORCE_MIN * scale
    assert np.abs(full[:, 4:]).max() > 0.0


def test_spins_take_the_integrators_inertia_factor(build, tmp_path):
    # under shardlow/rot the pair style exerts no torque: only the fix moves the spins, so
    # their equipartition <k m R^2 w^2> = kT shows the factor k it uses. compute
    # temp/sphere assumes the solid sphere's INERTIA_FACTOR and reads INERTIA_FACTOR / k T
    # (kT = 1).
    expected = INERTIA_FACTOR / OTHER_INERTIA
    deck = solvent(build.plugin) + f"""fix 0 all shardlow/rot
fix 1 all mvv/rot inertia {OTHER_INERTIA}
compute rot all temp/sphere dof rotate
thermo_style custom step temp c_rot
timestep 0.01
run 200
thermo 10
run 3000
"""
    th = parse_thermo(run_deck(deck, tmp_path).stdout)[-1]
    rot = block_average(th["c_rot"][1:], 10)
    print(f"\nMEASURED shardlow/rot under mvv/rot inertia {OTHER_INERTIA}: temp/sphere {rot}"
          f" (expect {expected:.3g})")
    assert rot.sem < SPIN_KT_SE_MAX
    assert abs(rot.mean - expected) < SPIN_KT_SIGMAS * rot.sem, str(rot)
