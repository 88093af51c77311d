"""The sheared-structure examples' quick modes (Figs 5-8), with checks that can fail. CSV
columns are read by name; each tolerance is a named constant with its derivation (the
quick runs' realization spread, doc/microstructure.md "Realization spread of the quick
runs"). The analyses themselves are tested on synthetic configurations with known answers
in test_structure.py (compressional-axis pairs, hexagonal strings, banded profiles)."""

import subprocess
import sys

import numpy as np

from dpdrot import rows_by

from conftest import REPO, check_csv, check_figure, run_example

# Fig. 5 at Pe 20: <sin 2 theta> (x,y) -0.068 (SD 0.005, quoted SE 0.008), 9 SE from the
# zero that symmetry fixes at rest, asserted at 3 SE; the (x,z), (y,z) moments scatter by
# 1.8 quoted SE, hence 5; compressional / extensional g 1.18 (SD 0.04, quoted 0.035), 4.8 SE
# expected, 2 asserted (0.3 % misses); the solvent heats by 1.3 % (its peculiar T)
SIN2_SIGN_SIGMAS = 3
ISOTROPY_SIGMAS = 5
COMPRESSIONAL_SIGMAS = 2
SHEAR_HEATING_MAX = 0.03
# Fig. 6 (phi 0.64, L = 8, Pe 5, 200 time units, strain 15.5): x-string fraction 0.04-0.27
# at the start, 0.59-0.83 over the last third (mean 0.76, SD 0.09); Q6 last third / start
# 1.8-4.0 (log mean 1.02, SD 0.28). The start below 0.4 (3.5 SD above its mean), the rise
# beyond 3 SE and at least 0.3 (3.6 SD below its mean), Q6 grown by 1.2 (3 SD of the log
# below its mean); no pair inside 1.6 R and a contact peak above 2
STRAIN_END = (15, 16)
START_FRACTION_MAX = 0.4
RISE_SIGMAS, RISE_MIN = 3, 0.3
Q6_GROWTH_MIN = 1.2
NO_PAIR_BELOW, ORDERED_PEAK_MIN = 1.6, 2
# Fig. 8: the dilute profile's slope and band / core rate at 1 within 4 SE, Hotelling's
# linearity not rejected at 0.1 %; the dense case's slope resolved to 5 % of the imposed
LINEAR_SIGMAS = 4
P_LINEAR_MIN = 1e-3
DENSE_SLOPE_SE_MAX = 0.05


def test_fig05_compressional_accumulation_grows_with_pe(build, tmp_path):
    """phi = 0.4, L = 8: Pe 0.25 (3 replicas of 40 time units) and Pe 20 (60 time units).
    The growth from Pe 0.25 to 20 (0.041, SD 0.022 between realizations) is beyond one
    quick run (the recorded full run resolves it); the quick run checks the sign at Pe 20,
    the compressional excess and the isotropy of the shear and neutral planes."""
    out = run_example("fig05-microstructure", tmp_path, nprocs="1")
    # two Pe, three planes; the images 24 x 24 bins (analyze.py's NBINS)
    check_figure(tmp_path, "fig05", ["Pe", "plane", "d1_over_2R", "d2_over_2R", "g"],
                 2 * 3 * 24**2, series=("Pe", 2))
    shell = check_csv(tmp_path / "fig05_shell.csv", ["Pe", "plane", "sin2", "sin2_se", "g_comp",
                                                    "g_comp_se", "g_ext", "g_ext_se", "T_sol",
                                                    "T_col"], 2 * 3, series=("plane", 3))
    rows = rows_by(shell, "Pe", "plane")
    pes = sorted({pe for pe, _ in rows})
    high = rows[(pes[-1], "xy")]
    # the sign: pairs accumulate along the compressional axis (symmetry fixes 0 at rest)
    assert high["sin2"] < -SIN2_SIGN_SIGMAS * high["sin2_se"], out
    # the shear and neutral planes stay isotropic (z -> -z symmetry), two-sided
    for pe in pes:
        for plane in ("xz", "yz"):
            r = rows[(pe, plane)]
            assert abs(r["sin2"]) < ISOTROPY_SIGMAS * r["sin2_se"], (pe, plane, out)
    # more pairs on the compressional side
    ratio = high["g_comp"] / high["g_ext"]
    ratio_se = ratio * np.hypot(high["g_comp_se"] / high["g_comp"],
                                high["g_ext_se"] / high["g_ext"])
    assert ratio - 1 > COMPRESSIONAL_SIGMAS * ratio_se, out
    assert abs(high["T_sol"] - 1) < SHEAR_HEATING_MAX, out
    # the density waves: at the lowest Pe the gradient and neutral directions agree (the
    # y - z asymmetry is of order Pe; measured +0.9 SE), two-sided
    layers = rows_by(check_csv(tmp_path / "fig05_layers.csv",
                               ["Pe", "L", "replicas", "n", "spacing_over_2R", "S_y", "S_y_se",
                                "S_z", "S_z_se"], 2), "Pe")
    low = layers[(pes[0],)]
    assert abs(low["S_y"] - low["S_z"]) < ISOTROPY_SIGMAS * np.hypot(low["S_y_se"], low["S_z_se"]), out


def test_fig06_strings_form_from_the_disordered_start(build, tmp_path):
    """phi = 0.64, L = 8, Pe 5 for 200 time units (strain 15.5): the start is far from a
    string state, the end is one, Q6 has grown; g(r) has no pair inside 1.6 R."""
    out = run_example("fig06-strings", tmp_path, nprocs="1")
    assert (tmp_path / "fig06_strip.png").exists()
    # one case; a frame every time unit from 0 to 200 (in.fig06 quick); g(r) in 100 bins
    order = check_figure(tmp_path, "fig06", ["series", "Pe", "strain", "string_fraction",
                                             "psi6_global", "psi6_local", "q6_ratio"], 201,
                         series=("series", 1))
    g = check_figure(tmp_path, "fig07", ["series", "Pe", "r_over_R", "g"], 100)
    strain = np.asarray(order["strain"], dtype=float)
    fraction = np.asarray(order["string_fraction"], dtype=float)
    q6 = np.asarray(order["q6_ratio"], dtype=float)
    assert strain[0] == 0 and STRAIN_END[0] < strain[-1] < STRAIN_END[1], out
    assert fraction[0] < START_FRACTION_MAX, out
    last = slice(2 * len(fraction) // 3, None)
    # block errors of the last third: 5 blocks of frames
    blocks = np.array_split(fraction[last], 5)
    mean = np.mean([b.mean() for b in blocks])
    se = np.std([b.mean() for b in blocks], ddof=1) / np.sqrt(5)
    assert mean - fraction[0] > max(RISE_SIGMAS * se, RISE_MIN), (mean, se, out)
    assert q6[last].mean() > Q6_GROWTH_MIN * q6[0], out
    r, gr = (np.asarray(g[k], dtype=float) for k in ("r_over_R", "g"))
    assert gr[r < NO_PAIR_BELOW].max() == 0 and gr.max() > ORDERED_PEAK_MIN, out
    # the movie of the transition from the same run: one frame per pick, start and end differ
    from PIL import Image, ImageChops
    subprocess.run([sys.executable, str(REPO / "examples/fig06-strings/animate.py"), str(tmp_path),
                    str(tmp_path / "movie.gif"), "4"], check=True, capture_output=True)
    movie = Image.open(tmp_path / "movie.gif")
    assert movie.n_frames == 4
    first = movie.convert("RGB")
    movie.seek(3)
    assert ImageChops.difference(first, movie.convert("RGB")).getbbox() is not None


def test_fig08_dilute_profile_is_linear(build, tmp_path):
    """L = 8, Pe 5: the dilute suspension (phi = 0.05, 100 time units in 20 blocks) has the
    imposed linear profile (slope, Hotelling's test of its Fourier modes, band / core
    rate); the phi = 0.6 case is analysed (its numbers are the record's,
    doc/microstructure.md)."""
    out = run_example("fig08-couette-profiles", tmp_path, nprocs="1")
    # phi 0.05 and 0.6, each the solvent's 16 bins and the colloids' 4 (analyze.py merges 4)
    check_figure(tmp_path, "fig08", ["phi", "Pe", "species", "y_over_L", "u_over_gdotL", "se"],
                 2 * (16 + 4), series=("species", 2))
    linearity = check_csv(tmp_path / "fig08_linearity.csv",
                          ["phi", "Pe", "species", "slope", "slope_se", "p_linear", "band_core",
                           "band_core_se", "string_fraction"], 2 * 2, series=("phi", 2))
    rows = rows_by(linearity, "phi", "species")
    phis = sorted({phi for phi, _ in rows})
    dilute = rows[(phis[0], "sol")]
    assert abs(dilute["slope"] - 1) < LINEAR_SIGMAS * dilute["slope_se"], out
    assert dilute["p_linear"] > P_LINEAR_MIN, out
    assert abs(dilute["band_core"] - 1) < LINEAR_SIGMAS * dilute["band_core_se"], out
    dense = rows[(phis[-1], "sol")]
    assert np.isfinite(dense["slope"]) and dense["slope_se"] < DENSE_SLOPE_SE_MAX, out
