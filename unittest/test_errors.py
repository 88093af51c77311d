"""Malformed or contradictory input ends in a LAMMPS ERROR that names the problem,
never a crash, hang or silent NaN."""

import signal

import pytest

from dpdrot import run_deck

BOX = """units lj
atom_style {style}
{comm}
region box block 0 4 0 4 0 4
create_box 2 box
create_atoms 1 random 100 1 NULL
create_atoms 2 random 2 2 NULL
{mass}
"""

GOOD_STYLE = "pair_style dpd/rot 1.0 1.0 1"
GOOD_COEFFS = "pair_coeff * * 25 4.5 4.5 0.25"

# (name, atom style, comm line, pair_style, pair_coeff lines, expected text in ERROR)
CASES = [
    ("style_missing_args", "sphere", "comm_modify vel yes", "pair_style dpd/rot 1.0 1.0",
     GOOD_COEFFS, "Illegal pair_style dpd/rot command: missing argument"),
    ("style_bad_temperature", "sphere", "comm_modify vel yes", "pair_style dpd/rot hot 1.0 1",
     GOOD_COEFFS, "Expected floating point parameter instead of 'hot'"),
    ("style_negative_temperature", "sphere", "comm_modify vel yes",
     "pair_style dpd/rot -1.0 1.0 1", GOOD_COEFFS, "temperature -1.0 must be >= 0"),
    ("style_zero_cutoff", "sphere", "comm_modify vel yes", "pair_style dpd/rot 1.0 0.0 1",
     GOOD_COEFFS, "cutoff 0.0 must be > 0"),
    ("style_bad_seed", "sphere", "comm_modify vel yes", "pair_style dpd/rot 1.0 1.0 0",
     GOOD_COEFFS, "seed 0 must be a positive integer"),
    ("style_float_seed", "sphere", "comm_modify vel yes", "pair_style dpd/rot 1.0 1.0 1.5",
     GOOD_COEFFS, "Expected integer parameter instead of '1.5'"),
    ("style_unknown_keyword", "sphere", "comm_modify vel yes",
     "pair_style dpd/rot 1.0 1.0 1 colour blue", GOOD_COEFFS,
     "Unknown pair_style dpd/rot keyword: colour"),
    ("style_bad_noise", "sphere", "comm_modify vel yes",
     "pair_style dpd/rot 1.0 1.0 1 noise pink", GOOD_COEFFS, "noise kind pink"),
    ("style_noise_missing", "sphere", "comm_modify vel yes",
     "pair_style dpd/rot 1.0 1.0 1 noise", GOOD_COEFFS, "missing argument"),
    ("coeff_missing_args", "sphere", "comm_modify vel yes", GOOD_STYLE,
     "pair_coeff * * 25 4.5 4.5", "Illegal pair_coeff (dpd/rot) command: missing argument"),
    ("coeff_non_numeric", "sphere", "comm_modify vel yes", GOOD_STYLE,
     "pair_coeff * * 25 lots 4.5 0.25", "Expected floating point parameter instead of 'lots'"),
    ("coeff_negative_gammaC", "sphere", "comm_modify vel yes", GOOD_STYLE,
     "pair_coeff * * 25 -4.5 4.5 0.25", "gammaC -4.5 must be >= 0"),
    ("coeff_negative_gammaS", "sphere", "comm_modify vel yes", GOOD_STYLE,
     "pair_coeff * * 25 4.5 -1 0.25", "gammaS -1 must be >= 0"),
    ("coeff_zero_s", "sphere", "comm_modify vel yes", GOOD_STYLE,
     "pair_coeff * * 25 4.5 4.5 0", "envelope exponent s 0 must be > 0"),
    ("coeff_negative_s", "sphere", "comm_modify vel yes", GOOD_STYLE,
     "pair_coeff * * 25 4.5 4.5 -0.25", "envelope exponent s -0.25 must be > 0"),
    ("coeff_zero_cutoff", "sphere", "comm_modify vel yes", GOOD_STYLE,
     "pair_coeff * * 25 4.5 4.5 0.25 0", "cutoff 0 must be > 0"),
    ("coeff_zero_b", "sphere", "comm_modify vel yes", GOOD_STYLE,
     "pair_coeff * * 25 4.5 4.5 0.25 1.0 exp 0", "exp b 0 must be > 0"),
    ("coeff_missing_b", "sphere", "comm_modify vel yes", GOOD_STYLE,
     "pair_coeff * * 25 4.5 4.5 0.25 1.0 exp", "missing argument"),
    ("coeff_unknown_keyword", "sphere", "comm_modify vel yes", GOOD_STYLE,
     "pair_coeff * * 25 4.5 4.5 0.25 gauss 2", "Expected floating point parameter instead of 'gauss'"),
    ("coeff_unknown_keyword_after_cut", "sphere", "comm_modify vel yes", GOOD_STYLE,
     "pair_coeff * * 25 4.5 4.5 0.25 1.0 lin 2", "Unknown pair_coeff (dpd/rot) keyword: lin"),
    ("coeff_bad_type", "sphere", "comm_modify vel yes", GOOD_STYLE,
     "pair_coeff 1 3 25 4.5 4.5 0.25", "Numeric index 3 is out of bounds"),
    ("coeff_not_set", "sphere", "comm_modify vel yes", GOOD_STYLE,
     "pair_coeff 1 1 25 4.5 4.5 0.25\npair_coeff 2 2 25 4.5 4.5 0.25",
     "coefficients for types 1 2 are not set"),
    ("wrong_atom_style", "atomic", "comm_modify vel yes", GOOD_STYLE, GOOD_COEFFS,
     "requires per-atom radius, omega and torque"),
    ("no_ghost_velocity", "sphere", "", GOOD_STYLE, GOOD_COEFFS,
     "requires ghost atoms store velocity"),
    ("special_bonds_fraction", "sphere", "comm_modify vel yes\nspecial_bonds lj 0.0 0.5 1.0",
     GOOD_STYLE, GOOD_COEFFS, "special_bonds lj factors of 0 or 1 only"),
]


@pytest.mark.parametrize("case", CASES, ids=[c[0] for c in CASES])
def test_bad_input_gives_clear_error(build, tmp_path, case):
    name, style, comm, pair_style, pair_coeff, expected = case
    deck = (f"plugin load {build.plugin}\n" + BOX.format(style=style, comm=comm,
                                                           mass="mass * 1.0" if style == "atomic" else "")
            + f"{pair_style}\n{pair_coeff}\nrun 0\n")
    proc = run_deck(deck, tmp_path, check=False, timeout=60)
    errors = [l for l in proc.stdout.splitlines() if l.startswith("ERROR")]
    # an error exit, not a signal (crash) and not success
    assert proc.returncode not in (0, -signal.SIGSEGV, -signal.SIGABRT), proc.stdout[-2000:]
    assert proc.returncode > 0, proc.returncode
    assert errors, proc.stdout[-2000:]
    assert expected in errors[0], errors[0]
