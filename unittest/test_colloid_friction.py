"""Single-colloid friction: the estimators of dpdrot.friction against processes with known
answers, and the rotational friction of the shipped set at its production step."""

import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "examples" / "calibration"))

from dpdrot.friction import autocorrelation, driven_friction, green_kubo  # noqa: E402
from dpdrot.params import ETA_S, R_COLLOID, value  # noqa: E402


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
    assert abs(stats.mean - exact) < 3 * stats.sem, (stats, exact)
    assert stats.sem < 0.03 * exact
    assert abs(autocorrelation(x, 0)[0] - 1) < 0.01


def test_driven_friction_reads_the_momentum_change():
    """A colloid of mass M losing velocity at the constant rate F / M under force F = -zeta U
    gives zeta exactly, and noise in the samples sets the error."""
    M, U, zeta, h = 1e7, 0.3, 100.0, 0.1
    t = np.arange(1001) * h
    v = U - zeta * U / M * t
    stats = driven_friction(v, h, M, U)
    assert abs(stats.mean - zeta) < 1e-6 * zeta and stats.sem < 1e-6 * zeta
    rng = np.random.default_rng(3)
    noisy = v + np.cumsum(rng.normal(0, 1e-8, len(v)))
    stats = driven_friction(noisy, h, M, U)
    assert abs(stats.mean - zeta) < 4 * stats.sem and stats.sem > 0


def test_rotational_friction_at_the_production_step(build, tmp_path):
    """One colloid turning at Omega = 1 with fix shardlow/rot at the set's dt_production
    (150 time units, about 50 s): its rotational friction stays within 10 % of Stokes's
    8 pi eta_s R^3 beyond 3 standard errors (measured 0.943 +- 0.021 of it at dt = 0.005,
    0.96 at 0.0002 and 0.84 at 0.01, doc/calibration.md; a colloid whose surface loses its
    coupling to the solvent, as with gammaS = 0, receives no torque at all). 60 time units
    were too few: between builds that round differently (the same physics, another
    realization) the block error of the friction alone ranged from 0.012 to 0.036 and the
    mean from 0.86 to 0.94; at 150, 0.93 +- 0.017 and 0.90 +- 0.014."""
    from calibrate import torque
    zeta = torque(tmp_path, "shardlow", value("dt_production"), 1.0, 150)
    stokes = 8 * np.pi * ETA_S * R_COLLOID**3
    ratio, se = zeta.mean / stokes, zeta.sem / stokes
    assert se < 0.03, (ratio, se)
    assert abs(ratio - 1) < 0.10 + 3 * se, (ratio, se)
