"""The suspension builder (examples/common/suspension.lmp) with the calibrated set."""

import numpy as np
import pytest

from dpdrot import LammpsError, parse_thermo, read_dump_box, read_dump_frames, run_deck
from dpdrot.decks import GROUP_TEMPERATURES, suspension
from dpdrot.params import colloid_volume, value
from dpdrot.structure import rdf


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
    assert abs(th["c_ts"][10:].mean() - 1) < 0.03 and abs(th["c_rs"][10:].mean() - 1) < 0.03
    x = read_dump_frames(tmp_path / "col.dump", ["x", "y", "z"])
    r, g = rdf(x, read_dump_box(tmp_path / "col.dump"), 3.0, 60)
    assert g[r < 1.7].max() == 0.0         # no colloid pair deep inside contact (1.96)


def test_builder_tilted_box_and_bad_input(build, tmp_path):
    out, th = build_and_run(tmp_path / "tilted", 0.3, 7.0, box="tilted", steps=500)
    assert np.isfinite(th["c_ts"]).all()
    with pytest.raises(LammpsError) as err:
        build_and_run(tmp_path / "bad", 0.3, 7.0, box="round", steps=10)
    assert "box = round" in str(err.value)
