"""dpdrot.structure and the flow profiles on synthetic configurations with known answers:
the Steinhardt Q6 of fcc and of random points, isotropic and anisotropic contact pairs,
plane pair distributions, strings on a hexagonal lattice, and linear and banded velocity
profiles; orthogonal and sheared (tilted) periodic boxes."""

import itertools

import numpy as np
import pytest

from dpdrot import (chunk_profile, lees_edwards_banding, read_dump_cells, shear_rate_profile,
                    velocity_profile)
from dpdrot.params import R_COLLOID as R
from dpdrot.structure import (Cell, bond_order, bond_order_random, contact_angles,
                              find_strings, hexatic_order, layer_structure,
                              local_crystallinity, pair_vectors,
                              plane_pair_distribution, sector_pair_density,
                              shell_moment)

FCC_Q6 = 0.5745      # Steinhardt, Nelson & Ronchetti, PRB 28 (1983) 784
FCC_Q6_TOL = 1e-4    # the value's quoted digits
# local crystallinity (ten Wolde et al.): an fcc crystal jittered by 3 % of its cell (a
# Lindemann ratio of 7 %) is solid throughout (measured 1.0; 0.986 at 5 %, 0.006 at 10 %,
# molten); Poisson points have none (measured 0 in 500); half crystal, half Poisson points:
# the crystal half solid but for its faces (0.90 measured; at least 0.8), the random half
# not (at most 2 %), one crystallite, while the global Q6 / random stays far above 1
JITTERED_SOLID_MIN, RANDOM_SOLID_MAX, HALF_SOLID_MIN = 0.98, 0.02, 0.8
# density waves: random positions have S(k) exponentially distributed with mean 1, so 400
# frames' mean has SE 0.05 at each n (4 SE over the 8 n's); five layers of 500 points
# jittered by 0.05 of their spacing: S = N exp(-(2 pi 0.05)^2) = 453 at n = 5, within 5 %
LAYER_SIGMAS, LAYER_REL_TOL = 4, 0.05
# statistical checks on synthetic data with known answers: 3 SE for one comparison (0.3 %
# false alarms), 4 SE where a test makes many at once (sectors and planes, a profile's
# bins), 5 SE for the plotted profile's 24 bins with a correlated mode; chi-squared at its
# 99.9 % point (31.3 for 11 degrees of freedom, 32.9 for 12)
SIGMAS, MANY_SIGMAS, PROFILE_SIGMAS = 3, 4, 5
CHI2_999 = {11: 31.3, 12: 32.9}
# exact identities to round-off (image shifts are whole numbers; g = 1 has no moment)
ROUNDOFF = 1e-12
IMAGE_SHIFT_TOL = 1e-9
# Q6 of random points: the spread over 60 configurations against bond_order_random's
# within 25 % (the SD of 60 samples scatters by 9 %); its mean quoted to 3 digits, 0.981
Q6_SPREAD_REL_TOL, Q6_RANDOM_MEAN_REL_TOL = 0.25, 1e-3
# the injected compressional pairs' first-shell moment of g(x, y): measured -0.12, within
# +-0.02 of 0 for the random points alone (4 seeds): below -0.06, half the signal and 3
# times the random spread; g at 1 far away within 0.03 (8 frames)
COMPRESSIONAL_MOMENT_MAX, FAR_G_TOL = -0.06, 0.03
# strings: a jittered hexagonal lattice has psi6 near 1 (above 0.95); random colloids put
# few in strings (below 0.3); 200 random centres give global psi6 of order 1 / sqrt(200)
# and local 0.3-0.4 (hexatic_order): below 0.15 and 0.6
LATTICE_PSI6_MIN, RANDOM_STRING_FRACTION_MAX = 0.95, 0.3
RANDOM_PSI6_GLOBAL_MAX, RANDOM_PSI6_LOCAL_MAX = 0.15, 0.6
# Hotelling's test: false alarms at 1e-3 in 200 linear draws, at most 3 (expected 0.2); a
# banded profile rejected far beyond (p < 1e-6), its band / core ratio 10 above 5
ALARM_P, MAX_ALARMS, BANDED_P_MAX, BANDED_RATIO_MIN = 1e-3, 3, 1e-6, 5


def fcc(cells, a):
    base = np.array([[0, 0, 0], [0.5, 0.5, 0], [0.5, 0, 0.5], [0, 0.5, 0.5]])
    grid = np.array(list(itertools.product(range(cells), repeat=3)))
    return ((grid[:, None, :] + base[None]).reshape(-1, 3)) * a


def random_in(cell, n, rng):
    """n uniform points in a (possibly tilted) cell."""
    return np.asarray(cell.lo) + rng.uniform(size=(n, 3)) @ cell.h.T


def test_pairs_match_brute_force_in_a_tilted_box_with_a_large_cutoff():
    rng = np.random.default_rng(11)
    cell = Cell((4.0, 5.0, 4.5), tilt=(1.7, -0.6, 0.9), lo=(-1.0, 2.0, 0.5))
    x = random_in(cell, 12, rng)
    r_max = 4.0                         # beyond half the box: several images of a pair
    i, j, d = pair_vectors(x, cell, r_max)
    found = sorted(np.round(np.linalg.norm(d, axis=1), 9))
    brute = []
    for a, b in itertools.combinations_with_replacement(range(len(x)), 2):
        for n in itertools.product(range(-3, 4), repeat=3):
            if a == b and n <= (0, 0, 0):
                continue                # the pair with the image -n is the same pair
            r = np.linalg.norm(x[b] + cell.h @ np.array(n) - x[a])
            if r < r_max:
                brute.append(round(r, 9))
    assert found == sorted(brute)
    # the vectors are those of real images: x_i + d is a lattice translate of x_j
    s = np.linalg.solve(cell.h, (x[i] + d - x[j]).T)
    assert np.allclose(s, np.round(s), atol=IMAGE_SHIFT_TOL)


def test_rdf_in_a_tilted_cell_matches_the_orthogonal_one():
    """The same points, once in an orthogonal box and once in a sheared cell made of the
    same lattice of images (the tilt a whole box length): identical g(r)."""
    from dpdrot.structure import rdf
    rng = np.random.default_rng(31)
    box = (9.0, 8.0, 10.0)
    frames = [rng.uniform(size=(300, 3)) * box for _ in range(3)]
    r, g = rdf(frames, box, 3.9, 30)
    r2, g2 = rdf(frames, Cell(box, tilt=(9.0, 0.0, 0.0)), 3.9, 30)
    assert np.allclose(r, r2) and np.allclose(g, g2)
    with pytest.raises(ValueError):
        rdf(frames, Cell(box), 3.9, 30, frames_b=frames)


def test_q6_of_fcc_in_orthogonal_and_tilted_boxes():
    a = 2.0
    x = fcc(4, a)
    q, bonds = bond_order(x, [4 * a] * 3, 0.85 * a)
    assert q == pytest.approx(FCC_Q6, abs=FCC_Q6_TOL) and bonds == 6 * len(x)
    # the same crystal is periodic in a box tilted by one lattice vector (a, 0, 0): the
    # bonds across the tilted faces are found and Q6 is unchanged
    q, bonds = bond_order(x, Cell((4 * a,) * 3, tilt=(a, 0.0, 0.0)), 0.85 * a)
    assert q == pytest.approx(FCC_Q6, abs=FCC_Q6_TOL) and bonds == 6 * len(x)


def test_q6_of_random_points_is_the_independent_bond_value():
    """Poisson points: Q6 sqrt(bonds) averages 0.981 with a spread of 0.194
    (bond_order_random); measured over 60 configurations of 400 points."""
    rng = np.random.default_rng(12)
    box = np.array([10.0, 10.0, 10.0])
    scaled, spread = [], []
    for _ in range(60):
        q, bonds = bond_order(rng.uniform(0, 10, size=(400, 3)), box, 2.0)
        mean, sd = bond_order_random(bonds)
        scaled.append(q / mean)
        spread.append(sd / mean)
    se = np.std(scaled, ddof=1) / np.sqrt(len(scaled))
    assert abs(np.mean(scaled) - 1.0) < SIGMAS * se, (np.mean(scaled), se)
    assert np.std(scaled, ddof=1) == pytest.approx(np.mean(spread), rel=Q6_SPREAD_REL_TOL)
    assert bond_order_random(1000)[0] == pytest.approx(0.981 / np.sqrt(1000),
                                                       rel=Q6_RANDOM_MEAN_REL_TOL)


def test_local_crystallinity_finds_a_crystallite_among_disorder():
    rng = np.random.default_rng(3)
    a = 2.0
    x = fcc(6, a) + 0.03 * a * rng.normal(size=(864, 3))
    for box in ([6 * a] * 3, Cell((6 * a,) * 3, tilt=(a, 0.0, 0.0))):
        whole = local_crystallinity(x, box, 0.85 * a)
        assert whole.solid_fraction >= JITTERED_SOLID_MIN and whole.crystallites == 1
        assert whole.largest_fraction >= JITTERED_SOLID_MIN
    poisson = local_crystallinity(rng.uniform(0, 6 * a, size=(864, 3)), [6 * a] * 3, 0.85 * a)
    assert poisson.solid_fraction <= RANDOM_SOLID_MAX and poisson.crystallites == 0
    right = x[:, 0] >= 3 * a
    x[right] = rng.uniform(0, 6 * a, size=(right.sum(), 3)) * [0.5, 1, 1] + [3 * a, 0, 0]
    half = local_crystallinity(x, [6 * a] * 3, 0.85 * a)
    assert half.solid[~right].mean() >= HALF_SOLID_MIN
    assert half.solid[right].mean() <= RANDOM_SOLID_MAX
    assert half.crystallites == 1 and half.largest == half.solid.sum()


def test_layer_structure_of_random_points_and_of_layers_in_a_sheared_cell():
    rng = np.random.default_rng(5)
    x = rng.uniform(0, 10, size=(400, 100, 3))
    for axis in (1, 2):
        s = layer_structure(x, [10.0] * 3, axis, 8)
        assert np.all(np.abs(s.mean(axis=0) - 1) < LAYER_SIGMAS * s.std(axis=0, ddof=1) / 20)
    # five layers normal to y, spacing 2, in a cell tilted along the flow: still lattice
    # planes, so the wave at n = 5 sees them and z sees none
    x = rng.uniform(0, 10, size=(20, 500, 3))
    x[:, :, 1] = (2.0 * rng.integers(0, 5, size=(20, 500)) + 0.1 * rng.normal(size=(20, 500))) % 10
    cell = Cell((10.0,) * 3, tilt=(3.0, 0.0, 0.0))
    s_y, s_z = layer_structure(x, cell, 1, 8).mean(axis=0), layer_structure(x, cell, 2, 8).mean(axis=0)
    assert s_y[4] == pytest.approx(500 * np.exp(-(2 * np.pi * 0.05) ** 2), rel=LAYER_REL_TOL)
    assert np.argmax(s_y) == 4 and s_z.max() < 3
    with pytest.raises(ValueError, match="not periodic"):
        layer_structure(x, cell, 0, 8)


def test_contact_pairs_of_random_points_are_isotropic():
    rng = np.random.default_rng(13)
    cell = Cell((12.0, 12.0, 12.0), tilt=(4.0, 0.0, 0.0))       # sheared box
    frames = [random_in(cell, 600, rng) for _ in range(10)]
    stats = contact_angles(frames, cell, plane=("xy", "xz", "yz"))
    assert stats.pairs > 3000
    assert abs(stats.share - 1) < SIGMAS * stats.share_se
    assert (abs(stats.sin2[0]) < SIGMAS * stats.sin2[1]
            and abs(stats.cos4[0]) < SIGMAS * stats.cos4[1])
    # a uniform histogram: chi-squared of 12 bins within its 99.9 % range (11 dof)
    expected = stats.pairs / len(stats.counts)
    assert np.sum((stats.counts - expected) ** 2 / expected) < CHI2_999[11]
    # an fcc lattice aligned with the box: in-plane contacts on its diagonals only
    lattice = contact_angles([fcc(4, 2.9)], [4 * 2.9] * 3)
    assert lattice.cos4[0] == pytest.approx(-1.0) and lattice.share == pytest.approx(1.5)


def sheared_with_compressional_pairs(rng, n=500, pairs=120, cell=None):
    """Random points in a sheared box, plus partners at contact (2.05 R) along the
    compressional axis of u_x = rate * y (135 degrees in the flow plane)."""
    x = random_in(cell, n, rng)
    axis = np.array([-1.0, 1.0, 0.0]) / np.sqrt(2)
    partners = x[:pairs] + 2.05 * R * axis + rng.normal(scale=0.05, size=(pairs, 3))
    return np.concatenate([x, partners])


def test_compressional_axis_pairs_give_a_negative_sin2theta():
    rng = np.random.default_rng(14)
    cell = Cell((14.0, 14.0, 14.0), tilt=(5.0, 0.0, 0.0))
    frames = [sheared_with_compressional_pairs(rng, cell=cell) for _ in range(8)]
    flow = contact_angles(frames, cell, plane="xy")
    assert flow.sin2[0] < -SIGMAS * flow.sin2[1]
    assert flow.share < 1 - SIGMAS * flow.share_se          # the extensional quadrant depleted
    for plane in ("xz", "yz"):                          # the pairs lie in the flow plane
        other = contact_angles(frames, cell, plane=plane)
        assert abs(other.sin2[0]) < SIGMAS * other.sin2[1], plane
    # the same sign from the first shell of g(x, y); a window wider than half the box
    # (periodic images, through the tilt) keeps g at 1 far away
    c, g = plane_pair_distribution(frames, cell, "xy", R, 3 * 2 * R, 36)
    assert shell_moment(c, g, 1.8 * R, 2.3 * R) < COMPRESSIONAL_MOMENT_MAX
    far = np.hypot(*np.meshgrid(c, c, indexing="ij")) > 3 * R
    assert g[far].mean() == pytest.approx(1.0, abs=FAR_G_TOL)
    assert shell_moment(c, np.ones_like(g), 1.8 * R, 2.3 * R) == pytest.approx(0, abs=ROUNDOFF)


def test_sector_pair_density_is_one_for_random_points_and_sees_the_compressional_pairs():
    """Poisson points: g = 1 in every sector and plane within its counting error (the
    normalisation is exact); the injected compressional-axis pairs raise g in (90, 180)
    of the flow plane and leave (0, 90) at the random value."""
    rng = np.random.default_rng(21)
    cell = Cell((14.0, 14.0, 14.0), tilt=(4.0, 0.0, 0.0))
    n = 400
    frames = [random_in(cell, n, rng) for _ in range(40)]
    for plane in ("xy", "xz", "yz"):
        for sector in ((0.0, 90.0), (90.0, 180.0), (0.0, 180.0)):
            g = sector_pair_density(frames, cell, plane=plane, sector=sector)
            # counting error of one frame's mean: 1 / sqrt(ideal count)
            expected = (n * (n - 1) / cell.volume * (sector[1] - sector[0]) / 360
                        * 2 * np.pi * R**3 * (2.5**2 - 1.8**2))
            se = 1 / np.sqrt(expected * len(frames))
            assert abs(g.mean() - 1) < MANY_SIGMAS * se, (plane, sector, g.mean(), se)
    # 500 random points and 120 partners at 2.05 R along 135 degrees: the quadrant's
    # ideal count is (620 * 619 / V) / 4 * 2 pi R^3 (2.5^2 - 1.8^2), and g there exceeds 1
    # by the injected pairs over it
    frames = [sheared_with_compressional_pairs(rng, cell=cell) for _ in range(20)]
    ideal = 620 * 619 / cell.volume / 4 * 2 * np.pi * R**3 * (2.5**2 - 1.8**2)
    comp = sector_pair_density(frames, cell, sector=(90.0, 180.0))
    ext = sector_pair_density(frames, cell, sector=(0.0, 90.0))
    se = 1 / np.sqrt(ideal * len(frames))
    assert abs(comp.mean() - (1 + 120 / ideal)) < MANY_SIGMAS * se, (comp.mean(), 1 + 120 / ideal)
    assert abs(ext.mean() - 1) < MANY_SIGMAS * se, ext.mean()
    with pytest.raises(ValueError):
        sector_pair_density(frames, cell, shell=(0.5, 2.0))


def hexagonal_strings(rng, spacing=2.0, per_string=5, a=2.4, nrow=4, tilt=0.0, noise=0.03):
    """Strings along x (per_string colloids at `spacing`) on a hexagonal (y, z) lattice of
    side a, nrow x nrow strings: every colloid in a string, psi6 = 1 without noise."""
    ly, lz = nrow * a, nrow * a * np.sqrt(3) / 2
    cell = Cell((per_string * spacing, ly, lz), tilt=(tilt, 0.0, 0.0))
    sites = [((i + 0.5 * (j % 2)) * a, j * a * np.sqrt(3) / 2)
             for i in range(nrow) for j in range(nrow)]
    x = np.array([(k * spacing, y, z) for y, z in sites for k in range(per_string)])
    return x + rng.normal(scale=noise, size=x.shape), cell, len(sites)


@pytest.mark.parametrize("tilt", [0.0, 3.1])
def test_hexagonal_strings_along_x(tilt):
    rng = np.random.default_rng(15)
    x, cell, nstrings = hexagonal_strings(rng, tilt=tilt)
    strings = find_strings(x, cell)
    assert strings.fraction == 1.0 and len(strings.sizes) == nstrings
    glob, local = hexatic_order(strings.centres, strings.plane_cell)
    assert glob > LATTICE_PSI6_MIN and local > LATTICE_PSI6_MIN
    # the same colloids at random: few strings, and random centres far from hexagonal
    y = random_in(cell, len(x), rng)
    loose = find_strings(y, cell)
    assert loose.fraction < RANDOM_STRING_FRACTION_MAX
    pts = random_in(Cell((1.0, 30.0, 30.0)), 200, rng)[:, 1:]
    glob, local = hexatic_order(pts, (np.diag([30.0, 30.0]), np.zeros(2)))
    assert glob < RANDOM_PSI6_GLOBAL_MAX and local < RANDOM_PSI6_LOCAL_MAX


def test_velocity_profiles_linear_and_banded():
    rng = np.random.default_rng(16)
    L, rate, frames, n = 12.0, 0.05, 40, 4000
    y = rng.uniform(0, L, size=(frames, n))
    noise = rng.normal(scale=1.0, size=y.shape)          # thermal velocities, kT/m = 1
    # linear (Lees-Edwards, u = rate * (y - L/2)): a constant local rate within errors
    prof = velocity_profile(y, rate * (y - L / 2) + noise, L, 12)
    _, r, r_se = shear_rate_profile(prof, window=3)
    assert np.sum(((r - rate) / r_se) ** 2) < CHI2_999[12]      # 12 points
    assert np.all(np.abs(prof.u - rate * (prof.y - L / 2)) < MANY_SIGMAS * prof.se)
    # banded: rate 3x in the bands y < 2 and y > 10 (continuous u), the core at 0.5x
    def banded(y):
        return np.where(y < 2, 3 * rate * (y - 2), 0) + np.where(y > 10, 3 * rate * (y - 10), 0) \
            + 0.5 * rate * (np.clip(y, 2, 10) - 6)
    prof = velocity_profile(y, banded(y) + noise, L, 24, nblocks=10)
    c, r, r_se = shear_rate_profile(prof, window=3)
    band, core = (c < 1.5) | (c > 10.5), (c > 2.5) & (c < 9.5)
    for where, expected in ((band, 3 * rate), (core, 0.5 * rate)):
        w = 1 / r_se[where] ** 2
        mean, se = np.sum(w * r[where]) / w.sum(), 1 / np.sqrt(w.sum())
        assert abs(mean - expected) < SIGMAS * se, (mean, se, expected)
    assert prof.counts.sum() == frames * n


def test_lees_edwards_banding_linear_and_banded():
    """Block profiles as fix ave/chunk writes them (24 bins, 20 blocks), with the noise a
    Lees-Edwards cell has: independent noise per bin plus a random lowest velocity mode
    (amplitude 0.03 per block, the thermal mode that spans all bins). A linear profile
    passes Hotelling's test of its Fourier modes (false alarms at the 1e-3 level in about
    1 of 1000 draws: 200 draws here give at most a few) and has band / core 1 within
    error; a banded one (rate 2.5 gdot within 2 of the periodic boundary, 0.25 gdot in the
    core, the same jump gdot L across the cell) fails it and gives band / core = 10."""
    rng = np.random.default_rng(23)
    L, rate, nbins, nblocks = 12.0, 0.05, 24, 20
    y = (np.arange(nbins) + 0.5) * L / nbins

    def measured(u):
        mode = rng.normal(scale=0.03, size=(nblocks, 1)) * np.sin(2 * np.pi * y / L
                                                                  + rng.uniform(0, 6.3))
        return u + mode + rng.normal(scale=0.01, size=(nblocks, nbins))
    alarms = 0
    for _ in range(200):
        linear = lees_edwards_banding(y, measured(rate * (y - L / 2)), L, rate * L, edge=2.0)
        alarms += linear.p_linear < ALARM_P
    assert alarms <= MAX_ALARMS
    assert abs(linear.rate[0] - rate) < MANY_SIGMAS * linear.rate[1]
    assert abs(linear.ratio[0] - 1) < MANY_SIGMAS * linear.ratio[1], linear
    band, core = 2.5 * rate, 0.25 * rate
    u = np.where(y < 2, band * (y - 2), 0) + np.where(y > 10, band * (y - 10), 0) \
        + core * (np.clip(y, 2, 10) - 6)
    assert band * 4 + core * 8 == pytest.approx(rate * L)
    banded = lees_edwards_banding(y, measured(u), L, rate * L, edge=2.0)
    assert banded.p_linear < BANDED_P_MAX
    assert abs(banded.band[0] - band) < MANY_SIGMAS * banded.band[1]
    assert abs(banded.core[0] - core) < MANY_SIGMAS * banded.core[1]
    assert (abs(banded.ratio[0] - 10) < MANY_SIGMAS * banded.ratio[1]
            and banded.ratio[0] > BANDED_RATIO_MIN)
    with pytest.raises(ValueError):
        lees_edwards_banding(y, measured(u), L, rate * L, edge=0.1)
    # four coarse bins (a colloid profile) resolve one mode: its test stays defined
    coarse = measured(rate * (y - L / 2)).reshape(nblocks, 4, -1).mean(axis=2)
    few = lees_edwards_banding(y.reshape(4, -1).mean(axis=1), coarse, L, rate * L, edge=3.0)
    assert few.modes.shape == (2, 2) and 0 <= few.p_linear <= 1
    # the block profiles' mean and error for plotting
    prof = chunk_profile(y, measured(u), np.full((nblocks, nbins), 500.0))
    assert np.all(np.abs(prof.u - u) < PROFILE_SIGMAS * prof.se)



# Hotelling's test on blocks correlated in time (lag-one correlation 0.5 per block, as a
# glassy suspension's profile at Pe 0.1): false alarms at the 5 % level measured 8.5 % on
# merged blocks, 55 % on the raw ones (dpdrot.flow.lees_edwards_banding); the bound is 4
# binomial SE (1.6 % over 300 draws) above the measured rate
CORRELATED_ALARM_RATE_MAX = 0.15


def test_lees_edwards_banding_merges_correlated_blocks():
    """Linear profiles whose Fourier modes are AR(1) in time (correlation 0.5 per block,
    120 blocks of 10 bins): the blocks are merged (by about 4 tau = 6) and Hotelling's
    test keeps its false alarms near the nominal 5 % (below CORRELATED_ALARM_RATE_MAX),
    where on the raw blocks they would be 55 %. Independent blocks are merged at most by
    2 (a chance lag-one correlation)."""
    from scipy.signal import lfilter
    rng = np.random.default_rng(31)
    L, nbins, nblocks, rho = 10.0, 10, 120, 0.5
    y = (np.arange(nbins) + 0.5) * L / nbins
    alarms, merged = 0, []
    for _ in range(300):
        noise = lfilter([1.0], [1.0, -rho], rng.normal(size=(nblocks, nbins)), axis=0)
        band = lees_edwards_banding(y, 0.1 * (y - L / 2) + 0.05 * noise, L, 0.1 * L, edge=2.0)
        alarms += band.p_linear < 0.05
        merged.append(band.merged)
    assert alarms / 300 < CORRELATED_ALARM_RATE_MAX, alarms
    assert np.median(merged) >= 4
    white = lees_edwards_banding(y, 0.1 * (y - L / 2) + 0.05 * rng.normal(size=(nblocks, nbins)),
                                 L, 0.1 * L, edge=2.0)
    assert white.merged <= 2


def test_dump_cells_of_a_tilted_box(tmp_path):
    # LAMMPS writes the bounding box of a tilted cell: xlo_bound = xlo + min(0, xy, xz, xy+xz)
    dump = tmp_path / "t.dump"
    dump.write_text("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\n"
                    "ITEM: BOX BOUNDS xy xz yz pp pp pp\n-1.5 10.0 -1.5\n0.0 8.0 0.0\n0.0 9.0 0.0\n"
                    "ITEM: ATOMS id x y z\n1 0 0 0\n"
                    "ITEM: TIMESTEP\n10\nITEM: NUMBER OF ATOMS\n1\n"
                    "ITEM: BOX BOUNDS pp pp pp\n0.0 10.0\n0.0 8.0\n0.0 9.0\n"
                    "ITEM: ATOMS id x y z\n1 0 0 0\n")
    tilted, ortho = read_dump_cells(dump)
    assert tilted.lengths == pytest.approx((10.0, 8.0, 9.0))
    assert tilted.lo == pytest.approx((0, 0, 0))
    assert tilted.tilt == pytest.approx((-1.5, 0.0, 0.0))
    assert ortho.tilt == (0.0, 0.0, 0.0) and ortho.volume == pytest.approx(720.0)


def test_unwrap_follows_particles_across_the_boundary():
    """Two particles in a box of 10: one drifts +0.7 per frame through x = 10, the other
    stays; unwrapped, the first moves 0.7 per frame less the pair's mean drift."""
    from dpdrot.structure import unwrap
    frames = np.zeros((30, 2, 3))
    frames[:, 0, 0] = np.mod(9.0 + 0.7 * np.arange(30), 10.0)
    frames[:, 1] = 5.0
    u = unwrap(frames, [10.0, 10.0, 10.0])
    assert np.allclose(np.diff(u[:, 0, 0] - u[:, 1, 0]), 0.7)
    assert np.allclose(u[:, :, 0].mean(axis=1), u[0, :, 0].mean())
