"""Friction of one colloid, by two independent routes, and the corrections that turn a
periodic-box, finite-concentration measurement into the unbounded single-sphere value.

Driven: a colloid made much heavier than it is (decks examples/calibration/in.drag,
in.torque) moves at constant U or turns at constant Omega; the force or torque it
receives is the change of its momentum or spin between samples, M dV/dt or I dOmega/dt.
That integrates every step's force, whether it comes from the pair style or from the
impulses of fix shardlow/rot.

Equilibrium (Green-Kubo): free colloids (in.diffusion); D = int <v(0)v(t)> dt and
D_r = int <w(0)w(t)> dt per Cartesian component, the friction kT / D."""

from __future__ import annotations

import math

import numpy as np

from .hydro import unbounded_diffusion
from .params import INERTIA_FACTOR, KT
from .stats import BlockStats, autocorrelation  # noqa: F401 (autocorrelation: its old home)

# Dilute-suspension hindrance of the short-time self-diffusion: D = D0 (1 - a phi)
# (translation: Batchelor 1976, a = 1.832; rotation: Degiorgio, Piazza & Jones 1995, 0.631).
HINDRANCE_TRANSLATION = 1.832
HINDRANCE_ROTATION = 0.631


def blocks_of(x) -> BlockStats:
    """Mean and standard error of independent block estimates x."""
    x = np.asarray(x, dtype=float)
    return BlockStats(float(x.mean()), float(x.std(ddof=1) / np.sqrt(len(x))), len(x))


def driven_friction(samples, sample_time: float, inertia: float, drive: float,
                    nblocks: int = 10) -> BlockStats:
    """Friction -<F>/U (or -<T>/Omega) from the velocity (spin) samples of a driven heavy
    colloid of mass (moment of inertia) `inertia`, with the error of nblocks blocks."""
    v = np.asarray(samples, dtype=float)
    n = (len(v) - 1) // nblocks
    if n < 1:
        raise ValueError(f"{len(v)} samples are too few for {nblocks} blocks")
    # each block's mean force is its momentum change over its duration
    ends = v[::n][: nblocks + 1]
    force = inertia * np.diff(ends) / (n * sample_time)
    return blocks_of(-force / drive)


def colloid_inertia(mass: float, radius: float) -> float:
    """Moment of inertia of the solid sphere both fixes assume, I = k m R^2."""
    return INERTIA_FACTOR * mass * radius**2


def green_kubo_blocks(x, sample_time: float, window: float, max_blocks: int = 10):
    """int_0^window <x(0)x(t)> dt (trapezoid) per component in each of the independent
    blocks of the series x (frames, ...), each at least two windows long and at most
    max_blocks of them: (per-block integrals, lags, per-block acfs)."""
    x = np.asarray(x, dtype=float)
    max_lag = int(round(window / sample_time))
    nblocks = min(max_blocks, x.shape[0] // (2 * max_lag))
    if nblocks < 3:
        raise ValueError(f"{x.shape[0]} samples give fewer than 3 blocks of two windows "
                         f"of {max_lag}")
    n = x.shape[0] // nblocks
    acfs = np.array([autocorrelation(x[k * n:(k + 1) * n], max_lag) for k in range(nblocks)])
    integrals = sample_time * (acfs.sum(axis=1) - 0.5 * (acfs[:, 0] + acfs[:, -1]))
    return integrals, np.arange(max_lag + 1) * sample_time, acfs


def green_kubo(x, sample_time: float, window: float, max_blocks: int = 10):
    """The Green-Kubo integral of green_kubo_blocks as (BlockStats over the blocks, lags,
    mean acf)."""
    integrals, lags, acfs = green_kubo_blocks(x, sample_time, window, max_blocks)
    return blocks_of(integrals), lags, acfs.mean(axis=0)


def translational_friction_gk(diffusion: BlockStats, eta: float, box: float, phi: float,
                              kT: float = KT) -> BlockStats:
    """Unbounded single-sphere friction kT / D0 from the periodic-box D of colloids at
    volume fraction phi: Yeh-Hummer, then the O(phi) hindrance."""
    d0 = unbounded_diffusion(diffusion.mean, eta, box, kT) / (1 - HINDRANCE_TRANSLATION * phi)
    d0_se = diffusion.sem / (1 - HINDRANCE_TRANSLATION * phi)
    return BlockStats(kT / d0, kT * d0_se / d0**2, diffusion.nblocks)


def rotational_friction_gk(spin_diffusion: BlockStats, phi: float, kT: float = KT) -> BlockStats:
    """Single-sphere rotational friction kT / D_r0 (the periodic images change it at
    O((R/L)^3), below 1 % in an L = 8 box, and are left out)."""
    if spin_diffusion.mean == 0.0:    # no torque ever reached the spin (gammaS = 0)
        return BlockStats(math.inf, 0.0, spin_diffusion.nblocks)
    dr0 = spin_diffusion.mean / (1 - HINDRANCE_ROTATION * phi)
    dr0_se = spin_diffusion.sem / (1 - HINDRANCE_ROTATION * phi)
    return BlockStats(kT / dr0, kT * dr0_se / dr0**2, spin_diffusion.nblocks)
