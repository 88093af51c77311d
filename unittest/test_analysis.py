"""The analysis package on synthetic data with known answers."""

import numpy as np
import pytest

from dpdrot import (block_average, centre_fit, correlated_mean, diffusion_coefficient,
                    fold_halves, local_shear_rate, local_viscosity, sphere_volume_fraction,
                    msd_multi_origin, parse_thermo, rdf, rpf_shear_stress, rpf_viscosity)
from dpdrot.flow import channel_halves

# a mean of random draws against its known value: 3 of its SE (0.3 % false alarms)
SIGMAS = 3
# closed-form answers (fits of exact data, sums of exact kernels, root finding): round-off
EXACT_REL_TOL = 1e-9
# the cubic spline's central differences of an exact parabola: its round-off and end effects
SPLINE_TOL = 1e-6
# "measured": the test's estimator rerun on more seeds (100-400 series) or on its own data
# mean of 40 block SEMs (20 blocks): bias -2 %, SE 2.5 % (measured); ~6 SE
BLOCK_SEM_REL_TOL = 0.15
# SD of 40 (60) means: its SE 1/sqrt(2 (n - 1)) = 11 % (9 %); 2.7 (3.3) SE
MEANS_SD_REL_TOL = 0.3
# mean of 60 tau-based SEMs: bias -2.4 %, SE 2.1 % (measured); ~6 SE
TAU_SEM_REL_TOL = 0.12
# mean of 60 N / (2 tau): bias +8 %, SE 3.2 % (measured); the bias + 3.7 SE
NBLOCKS_REL_TOL = 0.2
# one white series' SEM: bias +1 %, SD 1.9 % (measured); ~5 SD
WHITE_SEM_REL_TOL = 0.1
# D fitted from 200 walkers: SD 0.8 % over 8 seeds (measured); ~4 SD
DIFFUSION_REL_TOL = 0.03
# set by hand: the inner compared shell (~25000 pairs) scatters by 0.6 %; measured max 0.01
RDF_IDEAL_TOL = 0.05
LATTICE_PEAK_TOL = 0.05         # one bin of the lattice rdf (1.5 / 30)
# set by hand: the mean of 50 fits scatters by 0.05 % in eta, 1.3e-4 in the offset
# (measured); the offset's bound is 10 % of the drift
RPF_ETA_REL_TOL, RPF_OFFSET_TOL = 0.01, 0.002
# set by hand: the rms residual of 80 points of noise 0.01 (measured 0.0093-0.0106)
RESIDUAL_REL_TOL = 0.3
# set by hand (the docstring's 1 %): the method errs by 3e-4 on 400 exact bins (measured)
LOCAL_VISCOSITY_REL_TOL = 0.01
# set by hand: the centre polynomial on the Cross profile errs by 0.18 % (measured)
CENTRE_FIT_REL_TOL = 0.02
DETECT_P = 0.001                # a broken symmetry is flagged at p below 0.1 % (the docstrings')
DETECT_FRACTION = 0.95          # set by hand, "nearly always": 200 of 200 flagged (measured)
# set by hand: between the mean lag-1 at c = 0.5 (-0.09) and at c = 0.98 (0.20-0.23, measured)
LAG1_MIN = 0.2
FOLD_SPREAD_MIN = 0.04          # 80 % of the exact 0.05 (SD of 4 quarters, one offset by 0.1)
# set by hand: the bin-averaged cross-section pi (R^2 - h^2 / 12) is exact (measured 1e-16)
CROSS_SECTION_REL_TOL = 1e-3
HASIMOTO_DILUTE_TOL = 1e-4      # set by hand: K - 1 at R / L = 1e-6 is 2.8e-6
# the next order of K - 1 at R / L = 1e-3 is 2.837 R / L relative: 0.3 %
HASIMOTO_LEADING_REL_TOL = 0.01
# set by hand: Yeh-Hummer and Hasimoto differ at 2nd order in R / L (measured 3e-5, L = 50)
YEH_HUMMER_REL_TOL = 2e-3
# set by hand: 3 grid spacings (0.01) in position, 4 SD of the points' noise (0.02) in height
PEAK_POSITION_TOL, PEAK_HEIGHT_TOL = 0.03, 0.08
# set by hand: the 36 cells' mean -0.5 %, SD 0.02 (measured)
PLANE_MEAN_REL_TOL, PLANE_SD_MAX = 0.03, 0.15
# Bicerano's slope 1.6 / 0.65 is 1.5 % below 2.5 (the others 3e-4 at phi 1e-4)
EINSTEIN_SLOPE_REL_TOL = 0.02
# set by hand: stress_mean's larger of two SEs is biased up, +6.7 % (SE 1.5 %, measured)
LE_ERROR_REL_TOL = 0.1
# np.gradient at h = 0.25 on a unit-width Gaussian: 0.7 % (measured)
GRADIENT_REL_TOL = 0.02


def test_block_average_of_correlated_series():
    # AR(1) with correlation c: the standard error of the mean is
    # sigma / sqrt(n) * sqrt((1 + c) / (1 - c)); block averaging must recover it.
    rng = np.random.default_rng(1)
    c, n, reps = 0.9, 50000, 40
    sems, means = [], []
    for _ in range(reps):
        x = np.empty(n)
        x[0] = rng.normal()
        noise = rng.normal(size=n) * np.sqrt(1 - c * c)
        for k in range(1, n):
            x[k] = c * x[k - 1] + noise[k]
        s = block_average(x, 20)
        sems.append(s.sem)
        means.append(s.mean)
    expected = np.sqrt((1 + c) / (1 - c) / n)
    assert np.mean(sems) == pytest.approx(expected, rel=BLOCK_SEM_REL_TOL)
    assert np.std(means) == pytest.approx(expected, rel=MEANS_SD_REL_TOL)


def test_correlated_mean_finds_the_correlation_time():
    # AR(1) series (c = 0.95, tau_int = (1 + c) / (2 (1 - c)) = 19.5 samples) of 4000
    # points: the estimated error matches the known one and the spread of the means
    # over 60 series; white noise gives sd / sqrt(n)
    rng = np.random.default_rng(3)
    c, n, reps = 0.95, 4000, 60
    from scipy.signal import lfilter
    sems, means, samples = [], [], []
    for _ in range(reps):
        x = lfilter([np.sqrt(1 - c * c)], [1, -c], rng.normal(size=n + 500))[500:]
        s = correlated_mean(x)
        sems.append(s.sem)
        means.append(s.mean)
        samples.append(s.nblocks)
    expected = np.sqrt((1 + c) / (1 - c) / n)
    assert np.mean(sems) == pytest.approx(expected, rel=TAU_SEM_REL_TOL)
    assert np.std(means, ddof=1) == pytest.approx(expected, rel=MEANS_SD_REL_TOL)
    assert np.mean(samples) == pytest.approx(n / (2 * 19.5), rel=NBLOCKS_REL_TOL)
    white = correlated_mean(rng.normal(size=n))
    assert white.sem == pytest.approx(1 / np.sqrt(n), rel=WHITE_SEM_REL_TOL)


def test_diffusion_of_random_walk():
    rng = np.random.default_rng(2)
    D, dt = 0.7, 0.1
    steps = rng.normal(scale=np.sqrt(2 * D * dt), size=(2000, 200, 3))
    x = np.cumsum(steps, axis=0)
    lags, msd = msd_multi_origin(x, 50)
    est = diffusion_coefficient(lags * dt, msd.mean(axis=1), fit_from=0.5)
    assert est == pytest.approx(D, rel=DIFFUSION_REL_TOL)


def test_rdf_of_ideal_gas_is_one_and_excludes_overlaps():
    rng = np.random.default_rng(3)
    box = np.array([10.0, 10.0, 10.0])
    frames = rng.uniform(0, 10, size=(20, 2000, 3))
    r, g = rdf(frames, box, 4.0, 20)
    assert np.allclose(g[2:], 1.0, atol=RDF_IDEAL_TOL)
    # a simple cubic lattice: first neighbours at exactly the lattice spacing
    grid = np.stack(np.meshgrid(*[np.arange(10.0)] * 3, indexing="ij"), -1).reshape(-1, 3)
    r, g = rdf(grid[None] + 0.5, box, 1.5, 30)
    assert g[r < 0.95].max() == 0.0
    assert r[np.argmax(g)] == pytest.approx(1.0, abs=LATTICE_PEAK_TOL)


def test_parse_thermo_reads_each_run():
    log = """LAMMPS
   Step          Temp          Press
         0   1.0            2.0
        10   1.1            2.1
Loop time of 0.1 on 1 procs
   Step          Temp
        10   1.1
        20   1.2
Loop time
"""
    runs = parse_thermo(log)
    assert len(runs) == 2
    assert list(runs[0]["Press"]) == [2.0, 2.1]
    assert list(runs[1]["Step"]) == [10, 20]


def test_rpf_fit_recovers_viscosity_from_noisy_profile():
    rng = np.random.default_rng(4)
    L, rho, g, eta, drift = 20.0, 3.0, 0.05, 3.7, 0.02
    y = (np.arange(80) + 0.5) * L / 80
    H = L / 2
    sign, s = channel_halves(y, L)
    v = sign * rho * g / (2 * eta) * s * (H - s) + drift
    fits = [rpf_viscosity(y, v + rng.normal(scale=0.01, size=y.size), L, rho, g)
            for _ in range(50)]
    etas = np.array([f.eta for f in fits])
    assert np.mean(etas) == pytest.approx(eta, rel=RPF_ETA_REL_TOL)
    assert np.mean([f.offset for f in fits]) == pytest.approx(drift, abs=RPF_OFFSET_TOL)
    assert fits[0].residual == pytest.approx(0.01, rel=RESIDUAL_REL_TOL)
    # a Newtonian profile's centre curvature gives the same viscosity
    eta0, vc = centre_fit(y, v, centre=H / 2, halfwidth=H / 3, rho=rho, g=g)
    assert eta0 == pytest.approx(eta, rel=EXACT_REL_TOL)
    assert vc == pytest.approx(rho * g * H * H / (8 * eta) + drift, rel=EXACT_REL_TOL)


def test_local_shear_rate_and_stress():
    y = np.linspace(0, 5, 51)
    r, rate = local_shear_rate(y, 0.3 * y**2, spacing=0.1)
    assert np.allclose(rate, 0.6 * r, rtol=SPLINE_TOL, atol=SPLINE_TOL)
    assert np.allclose(rpf_shear_stress([0.0, 2.5, 5.0, 7.5], 10.0, 3.0, 0.1), [0.75, 0.0, 0.75, 0.0])


def synthetic_rpf(shear_rate_of_stress, box_height=20.0, rho=3.0, g=0.05, nbins=400):
    """A reverse-Poiseuille profile of a fluid whose shear rate at stress S is given: in
    each half, v(u) = integral from u to H/2 of rate(rho g u') du' (u from the centreline),
    the second half opposite."""
    from scipy.integrate import cumulative_trapezoid
    H = box_height / 2
    y = (np.arange(nbins) + 0.5) * box_height / nbins
    u = np.linspace(0, H / 2, 4001)
    rate = shear_rate_of_stress(rho * g * u)
    v_of_u = cumulative_trapezoid(rate[::-1], u, initial=0)[::-1]   # 0 at the edge u = H/2
    sign, s = channel_halves(y, box_height)
    v = np.interp(np.abs(s - H / 2), u, v_of_u)
    return y, sign * v, rho, g


@pytest.mark.parametrize("law", ["power", "cross"])
def test_profile_method_recovers_the_viscosity_law(law):
    """Section 3.5's method on exact profiles of a power-law fluid (eta = K rate^(n - 1),
    n = 0.6) and a Cross fluid (eta = eta_inf + (eta0 - eta_inf) / (1 + (lam rate)^m)):
    the local viscosity against the local rate follows the law within 1 % away from the
    centreline, and for the Cross fluid the centre fit gives eta0 within 2 %. The Cross
    exponent is m = 2, whose profile is even in the distance from the centreline as the
    centre fit's polynomial assumes (m = 1 adds a |u|^3 term: 7.51 instead of 8, -6 %)."""
    from scipy.optimize import brentq
    if law == "power":
        K, n = 4.0, 0.6
        def eta_of(rate):
            return K * rate ** (n - 1)
        def rate_of(stress):
            return (stress / K) ** (1 / n)
    else:
        eta0, eta_inf, lam, m = 8.0, 3.0, 20.0, 2.0
        def eta_of(rate):
            return eta_inf + (eta0 - eta_inf) / (1 + (lam * rate) ** m)
        def rate_of(stress):
            return np.array([brentq(lambda r: eta_of(r) * r - S, 0, S / eta_inf + 1) if S > 0
                             else 0.0 for S in np.atleast_1d(stress)])
    y, v, rho, g = synthetic_rpf(rate_of)
    mid, rate, stress, eta = local_viscosity(y, v, 20.0, rho, g, spacing=0.1, margin=1.0)
    assert len(mid) > 50
    assert np.allclose(eta, eta_of(rate), rtol=LOCAL_VISCOSITY_REL_TOL), \
        np.max(np.abs(eta / eta_of(rate) - 1))
    if law == "cross":
        eta_c, _ = centre_fit(y, v, centre=5.0, halfwidth=1.0, rho=rho, g=g)
        assert eta_c == pytest.approx(eta0, rel=CENTRE_FIT_REL_TOL)


def test_fold_symmetry_p_is_calibrated_and_sees_an_asymmetry():
    """Symmetric Poisson counts (the upper bound of a repulsive fluid's frozen-in count
    fluctuations): p is uniform, so p < 0.01 in 1 % of draws (3 binomial SE); halves at
    2 : 1 density (16 against 8 centres per slab) are flagged at p < 0.001 nearly always;
    the bins must fold."""
    from dpdrot.flow import fold_symmetry_p
    rng = np.random.default_rng(7)
    draws = 2000
    p = np.array([fold_symmetry_p(rng.poisson(3.0, 40), 0.5, 2.0) for _ in range(draws)])
    assert abs(np.mean(p < 0.01) - 0.01) < SIGMAS * np.sqrt(0.01 * 0.99 / draws)
    assert abs(np.mean(p < 0.5) - 0.5) < SIGMAS * np.sqrt(0.25 / draws)
    rate = np.r_[np.full(20, 16.0), np.full(20, 8.0)]
    p = np.array([fold_symmetry_p(rng.poisson(rate), 0.5, 2.0) for _ in range(200)])
    assert np.mean(p < DETECT_P) > DETECT_FRACTION
    with pytest.raises(ValueError):
        fold_symmetry_p(np.ones(38), 0.5, 2.0)


def test_fold_contrasts_p_on_correlated_blocks():
    """Blocks of symmetric counts with relaxing fluctuations (AR(1), correlation 0.5 per
    block, 400 blocks in 8 batches of 50, much longer than the relaxation): p is uniform
    (p < 0.01 in 1 % of runs, p < 0.5 in half, within 3 binomial SE); a 20 % excess in one
    half is found (p < 0.001); with a relaxation as long as a batch (correlation 0.98) the
    batch means' lag-1 correlation flags it (> 0.2)."""
    from dpdrot.flow import fold_contrasts_p
    rng = np.random.default_rng(3)

    def blocks(rate, n=400, c=0.5):
        x = np.zeros((n, rate.size))
        x[0] = rng.normal(size=rate.size)
        for k in range(1, n):
            x[k] = c * x[k - 1] + np.sqrt(1 - c**2) * rng.normal(size=rate.size)
        return rate + np.sqrt(rate) * x

    flat = np.full(40, 4.0)
    draws = 300
    p = np.array([fold_contrasts_p(blocks(flat), 0.5, 2.0)[0] for _ in range(draws)])
    assert abs(np.mean(p < 0.01) - 0.01) < SIGMAS * np.sqrt(0.01 * 0.99 / draws)
    assert abs(np.mean(p < 0.5) - 0.5) < SIGMAS * np.sqrt(0.25 / draws)
    tilted = np.r_[np.full(20, 4.8), np.full(20, 4.0)]
    assert all(fold_contrasts_p(blocks(tilted), 0.5, 2.0)[0] < DETECT_P for _ in range(10))
    assert np.mean([fold_contrasts_p(blocks(flat, c=0.98), 0.5, 2.0)[1]
                    for _ in range(20)]) > LAG1_MIN


def test_fold_halves_and_sphere_volume_fraction():
    """Folding: an RPF velocity profile (odd between halves, mirror-symmetric in each)
    folds with zero spread; a broken symmetry shows in the spread. Volume fraction: spheres
    whose centres are uniform give phi = n V_sphere everywhere; a single slab of centres
    gives the sphere's cross-section profile; phi integrates to N V_sphere / area."""
    y = (np.arange(40) + 0.5) * 0.5
    H = 10.0
    sign, s = channel_halves(y, 2 * H)
    v = sign * s * (H - s)
    s_fold, mean, spread = fold_halves(y, v, 20.0, parity=-1)
    assert np.allclose(mean, (s_fold * (H - s_fold))) and np.allclose(spread, 0)
    assert fold_halves(y, v + 0.1 * (y < 5), 20.0, parity=-1)[2].max() > FOLD_SPREAD_MIN
    with pytest.raises(ValueError):
        fold_halves(y[:-2], v[:-2], 19.0, parity=-1)
    R, period = 0.98, 20.0
    yb = (np.arange(200) + 0.5) * period / 200
    uniform = sphere_volume_fraction(yb, np.full(200, 0.1), R, period)
    assert np.allclose(uniform, 0.1 * 4 / 3 * np.pi * R**3)
    one = np.zeros(200)
    one[100] = 1.0 / 0.1                     # one centre per unit area in a bin of 0.1
    phi = sphere_volume_fraction(yb, one, R, period)
    assert phi.sum() * 0.1 == pytest.approx(4 / 3 * np.pi * R**3, rel=EXACT_REL_TOL)
    assert phi[100] == pytest.approx(np.pi * (R**2 - 0.05**2 / 3) , rel=CROSS_SECTION_REL_TOL)
    assert phi[np.abs(yb - yb[100]) > R + 0.1].max() == 0


def test_fix_output_readers(tmp_path):
    from dpdrot.readers import read_ave_chunk, read_ave_time
    (tmp_path / "t.dat").write_text("# Time-averaged data for fix a\n# TimeStep c_x c_y\n"
                                    "100 1.5 2\n200 2.5 3\n")
    names, data = read_ave_time(tmp_path / "t.dat")
    assert names == ["TimeStep", "c_x", "c_y"] and data.shape == (2, 3) and data[1, 1] == 2.5
    (tmp_path / "c.dat").write_text(
        "# Chunk-averaged data for fix d and group all\n# Timestep Number-of-chunks Total-count\n"
        "# Chunk Coord1 Ncount density/number\n"
        "10 2 5\n  1 0.5 2 1.0\n  2 1.5 3 2.0\n20 2 5\n  1 0.5 1 3.0\n  2 1.5 4 4.0\n")
    steps, names, data = read_ave_chunk(tmp_path / "c.dat")
    assert list(steps) == [10, 20] and names[-1] == "density/number"
    assert data.shape == (2, 2, 4) and data[1, 1, 3] == 4.0
    # a run continued from the restart at step 10 appended 20 and 30 again: its outputs
    # replace those of the interrupted run
    with open(tmp_path / "c.dat", "a") as f:
        f.write("20 2 5\n  1 0.5 1 7.0\n  2 1.5 4 8.0\n30 2 5\n  1 0.5 1 9.0\n  2 1.5 4 9.5\n")
    steps, _, data = read_ave_chunk(tmp_path / "c.dat")
    assert list(steps) == [10, 20, 30] and data[1, 0, 3] == 7.0 and data[2, 1, 3] == 9.5
    with open(tmp_path / "t.dat", "a") as f:
        f.write("200 7 8\n300 9 9\n")
    _, data = read_ave_time(tmp_path / "t.dat")
    assert list(data[:, 0]) == [100, 200, 300] and data[1, 1] == 7


def test_hydrodynamic_references():
    from dpdrot.hydro import (drag_radius, hasimoto_factor, stokes_einstein_radius,
                              torque_radius, unbounded_diffusion)
    from dpdrot.params import ETA_S as eta, R_COLLOID as R
    assert hasimoto_factor(1.0, 1e6) == pytest.approx(1.0, abs=HASIMOTO_DILUTE_TOL)
    # leading periodic correction: K ~ 1 + 1.7601 c^(1/3) = 1 + 2.837 R / L
    assert hasimoto_factor(0.1, 100.0) - 1 == pytest.approx(2.837 * 0.1 / 100,
                                                            rel=HASIMOTO_LEADING_REL_TOL)
    for L in (8.0, 12.0, None):
        K = 1.0 if L is None else hasimoto_factor(R, L)
        assert drag_radius(6 * np.pi * eta * R * K, eta, L) == pytest.approx(R, rel=EXACT_REL_TOL)
    assert torque_radius(8 * np.pi * eta * R**3, eta) == pytest.approx(R)
    # Yeh-Hummer and Hasimoto agree to leading order: kT/(6 pi eta R K) + xi kT/(6 pi eta L)
    L = 50.0
    d_box = 1 / (6 * np.pi * eta * R * hasimoto_factor(R, L))
    assert unbounded_diffusion(d_box, eta, L) == pytest.approx(1 / (6 * np.pi * eta * R),
                                                               rel=YEH_HUMMER_REL_TOL)
    assert stokes_einstein_radius(1 / (6 * np.pi * eta * R), eta) == pytest.approx(R)


def test_hard_sphere_contact_and_first_peak():
    from dpdrot.structure import carnahan_starling_contact, first_peak
    assert carnahan_starling_contact(0.0) == 1.0
    assert carnahan_starling_contact(0.3) == pytest.approx(0.85 / 0.7**3)
    r = np.linspace(0, 5, 501)
    rng = np.random.default_rng(4)
    g = np.where(r < 2, 0.0, 1 + 1.5 * np.exp(-(r - 2.05) ** 2 / 0.01)) + rng.normal(0, 0.02, r.size)
    g[r < 2] = 0
    pos, height = first_peak(r, g, r_min=1.0, window=0.3)
    assert pos == pytest.approx(2.05, abs=PEAK_POSITION_TOL)
    assert height == pytest.approx(2.5, abs=PEAK_HEIGHT_TOL)


def test_plane_pair_distribution_of_ideal_gas_and_of_a_lattice():
    from dpdrot.structure import plane_pair_distribution
    rng = np.random.default_rng(5)
    box = np.array([10.0, 10.0, 10.0])
    frames = rng.uniform(0, 10, size=(20, 400, 3))
    c, g = plane_pair_distribution(frames, box, "xy", 0.5, 3.0, 6)
    assert g.mean() == pytest.approx(1.0, rel=PLANE_MEAN_REL_TOL) and g.std() < PLANE_SD_MAX
    # a square lattice of spacing 2 in x and y (z constant): peaks at (+-2, 0), (0, +-2)
    grid = np.stack(np.meshgrid(np.arange(0, 10, 2.0), np.arange(0, 10, 2.0), [5.0]),
                    -1).reshape(-1, 3)
    c, g = plane_pair_distribution(grid[None], box, "xy", 0.5, 3.25, 13)   # centres on 0.5 k
    at = lambda u, v: g[np.argmin(abs(c - u)), np.argmin(abs(c - v))]
    assert at(2, 0) > 0 and at(0, -2) > 0 and at(2, 2) > 0 and at(-2, -2) > 0
    assert at(1, 1) == 0 and at(0, 0) == 0 and at(1, 0) == 0 and at(3, 0) == 0


def test_empirical_viscosities_and_lees_edwards_estimate():
    from dpdrot.rheology import EMPIRICAL, bicerano, lees_edwards_viscosity
    from dpdrot.stats import ratio_error
    # every empirical law starts with Einstein's 1 + 2.5 phi (Bicerano's with 1.6 / 0.65)
    phi = 1e-4
    for name, fn in EMPIRICAL.items():
        assert fn(0.0) == pytest.approx(1.0)
        slope = (fn(phi) - 1) / phi
        assert slope == pytest.approx(2.5, rel=EINSTEIN_SLOPE_REL_TOL), name
    assert bicerano(0.5) == pytest.approx((1 - 0.5 / 0.65) ** -2 * (1 - 0.2 / 0.65 + 0.34 * (0.5 / 0.65) ** 2))
    # white stress noise around -eta * rate: the estimate recovers eta and its error
    rng = np.random.default_rng(4)
    rate, eta, sd, n = 0.02, 7.0, 0.05, 4000
    ests, errs = [], []
    for _ in range(30):
        e, de = lees_edwards_viscosity(-eta * rate + sd * rng.normal(size=n), rate)
        ests.append(e)
        errs.append(de)
    expected = sd / rate / np.sqrt(n)
    assert np.mean(errs) == pytest.approx(expected, rel=LE_ERROR_REL_TOL)
    assert np.mean(ests) == pytest.approx(eta, abs=SIGMAS * expected / np.sqrt(30))
    r, dr = ratio_error(6.0, 0.3, 2.0, 0.1)
    assert r == 3.0 and dr == pytest.approx(3.0 * np.hypot(0.05, 0.05))


def test_rpf_stress_from_density_is_the_force_balance():
    """Uniform density: the linear rpf_shear_stress (signed). A density with extra mass at
    the channel centres: the stress still vanishes there and its slope is -rho g."""
    from dpdrot.flow import rpf_shear_stress, rpf_stress_from_density
    y = (np.arange(80) + 0.5) * 0.25
    S = rpf_stress_from_density(y, np.full(80, 3.0), 20.0, 0.07)
    assert np.allclose(S, rpf_shear_stress(y, 20.0, 3.0, 0.07, signed=True))
    rho = 3.0 + np.exp(-((np.mod(y, 10.0) - 5.0) ** 2))
    S = rpf_stress_from_density(y, rho, 20.0, 0.07)
    slope = np.gradient(S, y)
    inner = (np.abs(np.mod(y, 10.0) - 5.0) < 4) & (y > 1) & (y < 19)
    assert np.allclose(slope[inner] * np.where(y[inner] < 10, -1, 1), 0.07 * rho[inner],
                       rtol=GRADIENT_REL_TOL)


def test_relaxation_fit_and_first_crossing():
    """An exponential approach (tau 300, to 1.3) sampled every 20 with 1 % noise: tau
    within 3 SE; a profile crossing 1 at s = 1.5 found by interpolation."""
    from dpdrot.flow import first_crossing, relaxation_fit
    rng = np.random.default_rng(5)
    t = np.arange(0, 2000, 20.0)
    x = 1.3 - 0.3 * np.exp(-t / 300) + 0.01 * rng.normal(size=t.size)
    x_inf, x_se, tau, tau_se = relaxation_fit(t, x)
    assert abs(tau - 300) < SIGMAS * tau_se and abs(x_inf - 1.3) < SIGMAS * x_se
    s = np.linspace(0, 5, 21)
    assert abs(first_crossing(s, 0.8 + 0.2 * s / 1.5) - 1.5) < EXACT_REL_TOL
