"""The suspension builder (examples/common/suspension.lmp) with the calibrated set."""

import numpy as np
import pytest

from dpdrot import (LammpsError, mean_sem, parse_thermo, read_dump_box, read_dump_cells,
                    read_dump_frames, run_deck)
from dpdrot.decks import COLLOID_SNAPSHOT, GROUP_TEMPERATURES, suspension
from dpdrot.params import colloid_volume, value
from dpdrot.structure import disorder, rdf


def build_and_run(tmp_path, phi, L, box="ortho", steps=5000, nprocs=2):
    deck = suspension(L=L, phi=phi, box=box) + f"""{GROUP_TEMPERATURES}fix 1 all mvv/rot
timestep 0.0002
thermo_style custom step c_ts c_rs c_tc c_rc
thermo 100
run {steps}
dump d col custom {steps} col.dump id x y z
dump_modify d sort id
run 0
"""
    proc = run_deck(deck, tmp_path, nprocs=nprocs)
    return proc.stdout, parse_thermo(proc.stdout)[-2]


@pytest.mark.parametrize("phi", [0.1, 0.64])
def test_builder_reaches_phi_and_stays_stable(build, tmp_path, phi):
    out, th = build_and_run(tmp_path, phi, 8.0)
    line = next(l for l in out.splitlines() if l.startswith("suspension:"))
    nc = int(line.split()[1])
    assert nc == round(phi * 8.0**3 / colloid_volume())
    nsol = int(line.split(",")[2].split()[0])
    # solvent at density 3 outside the solvent-free cores (r_excl of the set)
    free = 8.0**3 - nc * colloid_volume(value("r_excl"))
    assert nsol == round(3 * free)
    for key in ("c_ts", "c_rs", "c_tc", "c_rc"):
        assert np.all(np.isfinite(th[key]))
    # solvent temperatures within 3 % over 1 time unit after the 0.4-unit start-up
    assert (abs(th["c_ts"][10:].mean() - 1) < START_KT_TOL
            and abs(th["c_rs"][10:].mean() - 1) < START_KT_TOL)
    x = read_dump_frames(tmp_path / "col.dump", ["x", "y", "z"])
    r, g = rdf(x, read_dump_box(tmp_path / "col.dump"), 3.0, 60)
    assert g[r < NO_PAIR_BELOW].max() == 0.0


def test_builder_tilted_box_and_bad_input(build, tmp_path):
    out, th = build_and_run(tmp_path / "tilted", 0.3, 7.0, box="tilted", steps=500)
    assert np.isfinite(th["c_ts"]).all()
    with pytest.raises(LammpsError) as err:
        build_and_run(tmp_path / "bad", 0.3, 7.0, box="round", steps=10)
    assert "box = round" in str(err.value)


# Q6 over its independent-bond value (dpdrot.structure.bond_order_random) of disordered
# states, measured on configurations other than those tested below (doc/structure.md,
# bench/builder_structure.py): at phi = 0.4 the equilibrium fluid (the colloids alone after
# 200 time units of Langevin dynamics, from the fcc-lattice and the disordered builder
# alike, 28 configurations); at phi = 0.64, where the equilibrium state is a crystal, the
# builder's start in a box of side 14 (2.7 x the colloids: box-wide order would grow with
# the box, the disordered value does not; 8 configurations). (mean, standard error)
DISORDERED_Q6 = {0.4: (1.66, 0.07), 0.64: (2.78, 0.12)}
FCC_Q6 = 0.575
# the builder's start against the disordered reference: Q6 / random below it by 3 combined
# SE (one-sided), every Q6 below a quarter of fcc's; the contact pairs isotropic within 3
# SE over the configurations; no pair inside 1.7 (U = 28 kT; closest over 16 builds 1.74)
DISORDER_SIGMAS = 3
FCC_FRACTION_MAX = 1 / 4
CLOSEST_PAIR_MIN = 1.7
# the builder's first time unit after its 0.4-unit start-up: solvent kT within 3 %; no
# colloid pair deep inside contact (1.96)
START_KT_TOL = 0.03
NO_PAIR_BELOW = 1.7


@pytest.mark.parametrize("phi, seeds", [(0.4, 8), (0.64, 6)])
def test_builder_start_is_disordered(build, tmp_path, phi, seeds):
    """Straight after the builder (L = 10, seeds 1..n): Q6 at its disordered value and far
    below fcc, the contact pairs isotropic, no deep overlap. The fcc-lattice builder this
    replaced fails (doc/structure.md): at phi = 0.4 Q6 / random 2.31 +- 0.19, the 15-75
    degree share 1.175 +- 0.054, <cos 4 theta> -0.149 +- 0.024 (its lattice's diagonals);
    at phi = 0.64 <cos 4 theta> -0.055 +- 0.016."""
    frames, boxes = [], []
    for seed in range(1, seeds + 1):
        run_deck(suspension(L=10.0, phi=phi, build_seed=seed) + COLLOID_SNAPSHOT,
                 tmp_path / f"seed{seed}", nprocs=1)
        frames.append(read_dump_frames(tmp_path / f"seed{seed}/col.dump", ["x", "y", "z"])[0])
        boxes.append(read_dump_cells(tmp_path / f"seed{seed}/col.dump")[0])
    d = disorder(frames, boxes)
    print(f"\nMEASURED builder start at phi = {phi}: {d}")
    # no more bond order than the disordered reference (one-sided: a fresh compression
    # lies between the independent-bond value, 1, and the equilibrium fluid; measured
    # 1.50 +- 0.09 at phi = 0.4 over 16 builds)
    q, q_se = mean_sem(d.q6_ratio)
    ref, ref_se = DISORDERED_Q6[phi]
    assert q < ref + DISORDER_SIGMAS * np.hypot(q_se, ref_se), (q, q_se)
    assert d.q6.max() < FCC_FRACTION_MAX * FCC_Q6, d.q6
    # isotropic contacts, errors over the configurations: the (x, y) 15-75 degree sector
    # holds its isotropic share, and no 4-fold (lattice) pattern in any plane
    share, share_se = d.flow_plane.over_frames("share")
    assert abs(share - 1) < DISORDER_SIGMAS * share_se, (share, share_se)
    cos4, cos4_se = d.all_planes.over_frames("cos4")
    assert abs(cos4) < DISORDER_SIGMAS * cos4_se, (cos4, cos4_se)
    # no pair inside 1.7 (U = 28 kT); at phi = 0.64 the set's colloids (Barker-Henderson
    # diameter 2.03 R) are beyond random close packing, so contacts inside 2R are expected
    # (measured 1.5 per colloid, closest 1.74 over 16 builds; doc/structure.md)
    assert d.min_distance > CLOSEST_PAIR_MIN, d.min_distance
