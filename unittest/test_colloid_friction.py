"""Single-colloid friction: the estimators of dpdrot.friction against processes with known
answers, and the rotational friction of the shipped set at its production step."""

import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "examples" / "calibration"))

from dpdrot.friction import autocorrelation, driven_friction, green_kubo  # noqa: E402
from dpdrot.params import ETA_S, R_COLLOID, value  # noqa: E402

# the estimators on processes with known answers: within 3 SE (4 for the driven series with
# noise); the Green-Kubo error below 3 % of the integral at 200 000 samples; the lag-0
# value at the unit variance within 1 %; a noise-free momentum loss exact to 1e-6 (the
# round-off of v - U at v near U)
ESTIMATOR_SIGMAS, NOISY_SIGMAS = 3, 4
GREEN_KUBO_SE_MAX_REL, VARIANCE_TOL = 0.03, 0.01
EXACT_REL_TOL = 1e-6
# the production step's rotational friction within 10 % of Stokes beyond 3 SE (the record
# 0.943 +- 0.021, doc/calibration.md), resolved to 0.03 (150 time units gave 0.014-0.017)
STOKES_REL_TOL, STOKES_SIGMAS, STOKES_SE_MAX = 0.10, 3, 0.03


def test_green_kubo_of_an_ornstein_uhlenbeck_process():
    """x' = a x + sqrt(1 - a^2) xi has <x(0)x(kh)> = a^k: the trapezoid integral over a
    window of w lags is h (1/2 + sum_{k=1}^{w-1} a^k + a^w / 2); the estimate lies within
    3 of its own standard errors, and the lag-0 value is the variance 1."""
    rng = np.random.default_rng(7)
    h, tau, n = 0.01, 0.05, 200_000
    a = np.exp(-h / tau)
    x = np.empty((n, 3))
    x[0] = rng.standard_normal(3)
    noise = np.sqrt(1 - a * a) * rng.standard_normal((n, 3))
    for k in range(1, n):
        x[k] = a * x[k - 1] + noise[k]
    window = 1.0
    w = int(round(window / h))
    exact = h * (0.5 + (a - a**w) / (1 - a) + 0.5 * a**w)
    stats, lags, acf = green_kubo(x, h, window)
    assert stats.nblocks == 10 and len(lags) == w + 1
    assert abs(stats.mean - exact) < ESTIMATOR_SIGMAS * stats.sem, (stats, exact)
    assert stats.sem < GREEN_KUBO_SE_MAX_REL * exact
    assert abs(autocorrelation(x, 0)[0] - 1) < VARIANCE_TOL


def test_driven_friction_reads_the_momentum_change():
    """A colloid of mass M losing velocity at the constant rate F / M under force F = -zeta U
    gives zeta exactly, and noise in the samples sets the error."""
    M, U, zeta, h = 1e7, 0.3, 100.0, 0.1
    t = np.arange(1001) * h
    v = U - zeta * U / M * t
    stats = driven_friction(v, h, M, U)
    assert abs(stats.mean - zeta) < EXACT_REL_TOL * zeta and stats.sem < EXACT_REL_TOL * zeta
    rng = np.random.default_rng(3)
    noisy = v + np.cumsum(rng.normal(0, 1e-8, len(v)))
    stats = driven_friction(noisy, h, M, U)
    assert abs(stats.mean - zeta) < NOISY_SIGMAS * stats.sem and stats.sem > 0


def test_rotational_friction_at_the_production_step(build, tmp_path):
    """One colloid turning at Omega = 1 with fix shardlow/rot at the set's dt_production
    (150 time units, about 50 s): its rotational friction stays within 10 % of Stokes's
    8 pi eta_s R^3 beyond 3 standard errors (a colloid whose surface loses its coupling to
    the solvent, as with gammaS = 0, receives no torque at all). 60 time units were too
    few: between builds that round differently the block error ranged over a factor 3
    (doc/calibration.md, "Measurements behind the test tolerances")."""
    from calibrate import torque
    zeta = torque(tmp_path, "shardlow", value("dt_production"), 1.0, 150)
    stokes = 8 * np.pi * ETA_S * R_COLLOID**3
    ratio, se = zeta.mean / stokes, zeta.sem / stokes
    assert se < STOKES_SE_MAX, (ratio, se)
    assert abs(ratio - 1) < STOKES_REL_TOL + STOKES_SIGMAS * se, (ratio, se)
