"""fix shardlow/rot/omp and fix mvv/rot/omp: the work items of each phase of the sweep, and
the integrator's atoms, on OpenMP threads. The work items of a phase share no atom and each
is swept in its fixed order, every item's share of the virial is summed in item order, and
the integrator moves each atom on its own, so the trajectory and the stress must be those of
fix shardlow/rot + fix mvv/rot bit for bit, for any number of threads, on one rank and on
two. (The pair style stays dpd/rot: dpd/rot/omp sums each atom's forces in thread order.)"""

import numpy as np
import pytest

from dpdrot import parse_thermo, run_deck
from dpdrot.decks import suspension

from conftest import REPO

STEPS = 30
TYPE_ROW = " ".join(f"c_pt[2][{k}]" for k in range(1, 37))    # colloid-solvent pairs
# Lees-Edwards shear (image velocities), the stress every 5 steps: the global virial, its
# antisymmetric part, the table per type pair and the per-atom stress summed per group
DECK = """{package}read_data {data}
include {repo}/potentials/suspension.lmp
group sol type 1
group col type 2
change_box all triclinic
fix d all deform 1 xy erate 0.5 remap v
fix s all shardlow/rot{omp}
fix 1 all mvv/rot{omp}
compute pr all pressure/rot thermo_temp
compute pt all pressure/rot/types
compute sr all stress/rot/atom NULL virial
compute scol col reduce sum c_sr[*]
thermo_style custom step c_pr[*] {type_row} c_scol[*]
thermo_modify format float %.17g norm no
thermo 5
timestep 0.005
run {steps}
write_dump all custom final.dump id x y z vx vy vz omegax omegay omegaz modify sort id format float %.17g
"""


@pytest.fixture(scope="module")
def start_data(build, tmp_path_factory):
    path = tmp_path_factory.mktemp("threads")
    run_deck(suspension(L=10, phi=0.2) + "write_data start.data nocoeff\n", path)
    return path / "start.data"


def run(tmp_path, data, label, nprocs, threads):
    package = "" if threads == 0 else f"package omp {threads}\n"
    omp = "" if threads == 0 else "/omp"
    deck = (f"include {REPO}/examples/common/suspension_init.lmp\n"
            + DECK.format(package=package, data=data, repo=REPO, omp=omp, steps=STEPS,
                           type_row=TYPE_ROW))
    out = tmp_path / label
    proc = run_deck(deck, out, nprocs=nprocs)
    thermo = parse_thermo(proc.stdout)[-1]
    stress = np.stack([v for k, v in thermo.items() if k != "Step"], axis=1)
    return np.loadtxt(out / "final.dump", skiprows=9), stress


@pytest.mark.parametrize("nprocs", [1, 2])
def test_threads_sweep_bitwise(build, tmp_path, start_data, nprocs):
    ref_atoms, ref_stress = run(tmp_path, start_data, "serial", nprocs, 0)
    assert np.isfinite(ref_stress).all() and np.abs(ref_stress).max() > 0.0
    for threads in (1, 2, 4):
        atoms, stress = run(tmp_path, start_data, f"{threads}_threads", nprocs, threads)
        # bitwise: a pair swept twice, missed, out of order or raced differs by 1e-3, a
        # virial summed in thread order by round-off; both fail here
        assert np.array_equal(atoms, ref_atoms), (threads, np.abs(atoms - ref_atoms).max())
        assert np.array_equal(stress, ref_stress), (threads, np.abs(stress - ref_stress).max())
