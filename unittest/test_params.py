"""The parameter files in potentials/ and dpdrot.params, which reads them for Python: the
shipped set's header states no values (so it cannot drift from them), and what params
reads is what LAMMPS reads."""

import re

import numpy as np
import pytest

from dpdrot import parse_thermo, run_deck
from dpdrot import params
from dpdrot.params import COLLOID_STANDARD_SET, PROVISIONAL_SET, SHIPPED_SET, STANDARD_SET

# a claim of a value: "name = 1.2", "a = 600", "rc 1.32"-like numbers after '=' or ':'
CLAIM = re.compile(r"[=:]\s*[-+]?\d")
# write_coeff and thermo print %.15g, read back: round-off of 15 digits (5e-15), with room
ROUND_OFF = 1e-12


@pytest.mark.parametrize("path", [SHIPPED_SET, STANDARD_SET, COLLOID_STANDARD_SET, PROVISIONAL_SET],
                         ids=lambda p: p.name)
def test_comment_lines_state_no_values(path):
    # values and their sources stand on the command lines; a comment-only line that said
    # "a_cs = 600" could drift from the line that sets it (as the old header did)
    for n, line in enumerate(path.read_text().splitlines(), 1):
        if line.lstrip().startswith("#"):
            assert not CLAIM.search(line), f"{path.name}:{n} states a value: {line}"


def test_every_value_line_names_its_source():
    # in the shipped set every variable but the switches says where it comes from
    for line in SHIPPED_SET.read_text().splitlines():
        if line.startswith("variable") and line.split()[1] not in ("seed", "shear",
                                                                   "shear_colloid"):
            assert re.search(r"#\s*(published|calibrated|conventional|measured|solvent|the same)",
                             line), line


def test_params_reads_the_shipped_values():
    # the module constants are the file's values, not copies of them
    table = params.shipped_variables()
    assert params.R_COLLOID == table["R_colloid"] and params.M_COLLOID == table["m_colloid"]
    assert params.KT == table["T"] and params.ETA_S == table["eta_s"]
    assert params.ETA_S_STANDARD == table["eta_s_standard"]
    # override semantics of index variables: the first definition wins
    assert params.value("shear", STANDARD_SET) == 0.0
    assert params.value("shear_colloid", COLLOID_STANDARD_SET) == 0.0
    assert params.colloid_volume() == pytest.approx(4 / 3 * np.pi * params.R_COLLOID**3)


def test_pair_lines_substitute_every_variable():
    for path in (SHIPPED_SET, PROVISIONAL_SET):
        text = params.pair_lines(path)
        assert "$" not in text and "v_" not in text
    standard = params.coefficients(STANDARD_SET)
    assert standard and all(c["gammaS"] == 0.0 for c in standard.values())
    # colloid-standard: the solvent pair keeps its shear friction, the colloid pairs lose it
    shipped, colloid_std = params.coefficients(), params.coefficients(COLLOID_STANDARD_SET)
    assert set(colloid_std) == set(shipped)
    for pair, c in colloid_std.items():
        assert c["gammaS"] == (shipped[pair]["gammaS"] if 2 not in pair else 0.0)
        assert c["gammaC"] == shipped[pair]["gammaC"] and c["a"] == shipped[pair]["a"]
    assert params.pair_lines(seed=99).splitlines()[0].split()[-1] == "99"


def test_lammps_reads_what_params_reads(build, tmp_path):
    # write_coeff gives the coefficients as LAMMPS holds them after including each set;
    # print gives the variables: both must equal what dpdrot.params parsed
    for path in (SHIPPED_SET, STANDARD_SET, COLLOID_STANDARD_SET, PROVISIONAL_SET):
        out = tmp_path / path.stem
        proc = run_deck(f"""plugin load {build.plugin}
units lj
atom_style sphere
atom_modify map array
comm_modify vel yes
region box block 0 10 0 10 0 10
create_box 2 box
create_atoms 1 single 1 1 1
create_atoms 2 single 5 5 5
variable potentials index {path.parent}
include {path}
write_coeff coefficients.lmp
variable rmax equal radius[2]
variable mass2 equal mass[2]
thermo_style custom step v_R_colloid v_rmax v_mass2
thermo_modify format float %.15g
run 0
""", out)
        got = params.coefficients(out / "coefficients.lmp")
        want = params.coefficients(path)
        assert set(got) == set(want)
        for key in want:
            for name, v in want[key].items():
                assert got[key][name] == pytest.approx(v, rel=ROUND_OFF), (path.name, key, name)
        th = parse_thermo(proc.stdout)[-1]
        assert th["v_rmax"][0] == pytest.approx(params.value("R_colloid", path), rel=ROUND_OFF)
        assert th["v_mass2"][0] == pytest.approx(params.value("m_colloid", path), rel=ROUND_OFF)


def test_structural_times_are_the_recorded_ones():
    """dpdrot.study.STRUCTURAL_TIME, which the studies' lengths and windows read, is the
    longest R^2 / (6 D_L) over the boxes of Figure 3's record (doc/figures/fig03_boxes.csv),
    each to a time unit, and inf exactly where the colloids stayed caged: where that time
    exceeds the time sampled in some box."""
    import math
    from conftest import REPO
    from dpdrot import read_csv
    from dpdrot.params import D0, R_COLLOID
    from dpdrot.study import STRUCTURAL_TIME, structural_time
    t = read_csv(REPO / "doc" / "figures" / "fig03_boxes.csv")
    recorded, caged = {}, set()
    for p, sampled, x in zip(t["phi"], t["sampled_time"], t["D_L_over_D0"]):
        phi, tau = round(float(p), 1), R_COLLOID**2 / (6 * D0 * float(x))
        recorded[phi] = max(recorded.get(phi, 0.0), tau)
        if tau > float(sampled):
            caged.add(phi)
    assert set(recorded) == set(STRUCTURAL_TIME)
    assert caged == {phi for phi, tau in STRUCTURAL_TIME.items() if math.isinf(tau)}
    for phi, tau in STRUCTURAL_TIME.items():
        if phi not in caged:
            assert abs(tau - recorded[phi]) <= 1.0, (phi, tau, recorded[phi])
    assert structural_time(0.0) == 0.0 and structural_time(0.499) == STRUCTURAL_TIME[0.5]
    # a glass under shear: a strain of one
    assert structural_time(0.6, shear_rate=0.01) == pytest.approx(100.0)
    assert math.isinf(structural_time(0.6))
