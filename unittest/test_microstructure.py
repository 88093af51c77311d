"""The sheared-structure examples' quick modes (Figs 5-8), with checks that can fail. CSV
columns are read by name; each tolerance states the quick run's measured value and error
it is derived from. The analyses themselves are tested on synthetic configurations with
known answers in test_structure.py (compressional-axis pairs, hexagonal strings, banded
profiles)."""

import numpy as np

from dpdrot import read_csv, rows_by

from conftest import run_example


def test_fig05_compressional_accumulation_grows_with_pe(build, tmp_path):
    """phi = 0.4, L = 8: Pe 0.25 (3 replicas of 40 time units) and Pe 20 (60 time units).
    The margins come from six realizations of this quick run (bench/realizations.py fig05,
    doc/microstructure.md "Realization spread of the quick run"): <sin 2 theta> of the
    first-shell flow-plane pairs -0.027 (SD 0.019 between realizations, quoted SE 0.017)
    at Pe 0.25 and -0.068 (SD 0.005, quoted 0.008) at Pe 20, i.e. 9 SE from the zero that
    symmetry fixes at rest; compressional / extensional g at Pe 20 1.18 (SD 0.04, quoted
    0.035). The growth from Pe 0.25 to 20, 0.041 (SD 0.022), is beyond one quick run (the
    recorded full run resolves it); the shear and neutral planes' <sin 2 theta>
    scatter by 1.8 of their quoted SEs at Pe 20, hence 5 SE there."""
    out = run_example("fig05-microstructure", tmp_path, nprocs="1")
    assert (tmp_path / "fig05.png").stat().st_size > 10000
    rows = rows_by(read_csv(tmp_path / "fig05_shell.csv"), "Pe", "plane")
    pes = sorted({pe for pe, _ in rows})
    high = rows[(pes[-1], "xy")]
    # the sign: pairs accumulate along the compressional axis (symmetry fixes 0 at rest)
    assert high["sin2"] < -3 * high["sin2_se"], out
    # the shear and neutral planes stay isotropic (z -> -z symmetry), two-sided
    for pe in pes:
        for plane in ("xz", "yz"):
            r = rows[(pe, plane)]
            assert abs(r["sin2"]) < 5 * r["sin2_se"], (pe, plane, out)
    # more pairs on the compressional side: 4.8 SE expected, 2 asserted (0.3 % misses)
    ratio = high["g_comp"] / high["g_ext"]
    ratio_se = ratio * np.hypot(high["g_comp_se"] / high["g_comp"],
                                high["g_ext_se"] / high["g_ext"])
    assert ratio - 1 > 2 * ratio_se, out
    # the shear heats the solvent by 1.3 % at Pe 20 (its peculiar temperature)
    assert abs(high["T_sol"] - 1) < 0.03, out


def test_fig06_strings_form_from_the_disordered_start(build, tmp_path):
    """phi = 0.64, L = 8, Pe 5 for 200 time units (strain 15.5). The margins come from six
    realizations (bench/realizations.py fig06, doc/microstructure.md "Realization spread
    of the quick run"): 0.04-0.27 of the colloids in x-strings at the start, 0.59-0.83
    over the last third (mean 0.76, SD 0.09; 80 time units, strain 6, gave 0.15-0.66:
    the strings form near strain 6 at a strain that varies); Q6 over its start value
    1.8-4.0 (log mean 1.02, SD 0.28). The checks: the start is far from a string state
    (below 0.4, 3.5 SD above its mean), the end is a string state beyond 3 SE of the start and by at least 0.3 (3.6 SD below
    the mean), Q6 has grown by 1.2 (3 SD of the log below its mean); g(r) has no pair
    inside 1.6 R."""
    out = run_example("fig06-strings", tmp_path, nprocs="1")
    for name in ("fig06.png", "fig07.png", "fig06_strip.png"):
        assert (tmp_path / name).stat().st_size > 10000, name
    order = read_csv(tmp_path / "fig06.csv")
    strain = np.asarray(order["strain"], dtype=float)
    fraction = np.asarray(order["string_fraction"], dtype=float)
    q6 = np.asarray(order["q6_ratio"], dtype=float)
    assert strain[0] == 0 and 15 < strain[-1] < 16, out
    assert fraction[0] < 0.4, out
    last = slice(2 * len(fraction) // 3, None)
    # block errors of the last third: 5 blocks of frames
    blocks = np.array_split(fraction[last], 5)
    mean = np.mean([b.mean() for b in blocks])
    se = np.std([b.mean() for b in blocks], ddof=1) / np.sqrt(5)
    assert mean - fraction[0] > max(3 * se, 0.3), (mean, se, out)
    assert q6[last].mean() > 1.2 * q6[0], out
    g = read_csv(tmp_path / "fig07.csv")
    r, gr = (np.asarray(g[k], dtype=float) for k in ("r_over_R", "g"))
    assert gr[r < 1.6].max() == 0 and gr.max() > 2, out


def test_fig08_dilute_profile_is_linear(build, tmp_path):
    """L = 8, Pe 5: the dilute suspension (phi = 0.05, 100 time units in 20 blocks) has the
    imposed linear profile (slope 1 within 4 SE, Hotelling's test of its Fourier modes not
    rejecting, band / core rate 1 within 4 SE); the phi = 0.6 case is analysed (its
    numbers are the record's, doc/microstructure.md)."""
    out = run_example("fig08-couette-profiles", tmp_path, nprocs="1")
    assert (tmp_path / "fig08.png").stat().st_size > 10000
    rows = rows_by(read_csv(tmp_path / "fig08_linearity.csv"), "phi", "species")
    phis = sorted({phi for phi, _ in rows})
    dilute = rows[(phis[0], "sol")]
    assert abs(dilute["slope"] - 1) < 4 * dilute["slope_se"], out
    assert dilute["p_linear"] > 1e-3, out
    assert abs(dilute["band_core"] - 1) < 4 * dilute["band_core_se"], out
    dense = rows[(phis[-1], "sol")]
    assert np.isfinite(dense["slope"]) and dense["slope_se"] < 0.05, out
