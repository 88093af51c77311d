"""Flow analysis: reverse Poiseuille flow (Backer et al., J. Chem. Phys. 122 (2005)
154503) and the centreline fits of Pan, Caswell & Karniadakis (2010) section 3.5; binned
velocity profiles u_x(y) and local shear rates with standard errors (Couette and
Lees-Edwards flow, Fig. 8).

Reverse Poiseuille flow: a body force +g per unit mass in 0 <= y < H and -g in
H <= y < 2H (fully periodic). For a Newtonian fluid of mass density rho each half
carries v(s) = (rho g / 2 eta) s (H - s) + c, s measured from that half's edge, with the
opposite sign in the second half."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class RPFFit:
    eta: float         # viscosity from the fitted curvature
    offset: float      # uniform drift velocity c
    vmax: float        # peak velocity of the parabola, rho g H^2 / (8 eta)
    residual: float    # rms deviation of the profile from the fit


def rpf_viscosity(y, v, box_height: float, rho: float, g: float) -> RPFFit:
    """Fit both halves of a reverse-Poiseuille profile at once (one curvature, one drift).

    y: bin centres in [0, box_height); v: mean flow velocity in each bin."""
    y = np.asarray(y, dtype=float)
    v = np.asarray(v, dtype=float)
    H = 0.5 * box_height
    first = y < H
    s = np.where(first, y, y - H)
    shape = np.where(first, 1.0, -1.0) * s * (H - s)    # v = A shape + c
    design = np.stack([shape, np.ones_like(y)], axis=1)
    (A, c), *_ = np.linalg.lstsq(design, v, rcond=None)
    resid = v - design @ np.array([A, c])
    eta = rho * g / (2.0 * A)
    return RPFFit(float(eta), float(c), float(A * H * H / 4.0), float(np.sqrt(np.mean(resid**2))))


def centre_fit(y, v, centre: float, halfwidth: float, rho: float, g: float, order: int = 4):
    """Zero-shear viscosity from an even polynomial V = Vc - (rho g / 2 eta0) u^2 + ...
    fitted to |u| = |y - centre| < halfwidth (the paper's eq 19). Returns (eta0, Vc)."""
    y = np.asarray(y, dtype=float)
    v = np.asarray(v, dtype=float)
    u = y - centre
    keep = np.abs(u) < halfwidth
    powers = np.arange(0, order + 1, 2)
    design = np.stack([u[keep] ** p for p in powers], axis=1)
    coef, *_ = np.linalg.lstsq(design, v[keep], rcond=None)
    return float(-rho * g / (2.0 * coef[1])), float(coef[0])


def rpf_shear_stress(y, box_height: float, rho: float, g: float):
    """Imposed shear stress |S_xy| = rho g |H/2 - s| at distance s from a half's edge."""
    H = 0.5 * box_height
    s = np.mod(np.asarray(y, dtype=float), H)
    return rho * g * np.abs(0.5 * H - s)


def local_shear_rate(y, v, spacing: float):
    """Shear rate dv/dy at midpoints of a uniformly spaced profile (central differences
    of a cubic-spline interpolant, as in the paper). Returns (midpoints, rate)."""
    from scipy.interpolate import CubicSpline
    y = np.asarray(y, dtype=float)
    spline = CubicSpline(y, np.asarray(v, dtype=float))
    grid = np.arange(y[0], y[-1] + 1e-12, spacing)
    vg = spline(grid)
    return 0.5 * (grid[1:] + grid[:-1]), np.diff(vg) / spacing


@dataclass
class Profile:
    """A binned mean profile with standard errors (velocity_profile)."""
    y: np.ndarray        # bin centres
    u: np.ndarray        # mean over every sample in the bin
    se: np.ndarray       # standard error from blocks of frames
    counts: np.ndarray   # samples per bin, all frames


def velocity_profile(y, u, height: float, nbins: int, ylo: float = 0.0,
                     nblocks: int | None = None) -> Profile:
    """Profile u(y) of a per-particle quantity (e.g. u_x against y in Couette or
    Lees-Edwards flow) in nbins slabs of [ylo, ylo + height): y, u of shape (frames, n),
    positions wrapped into the box (a Lees-Edwards box's tilt does not change y). The
    mean in a bin pools every particle of every frame; its standard error comes from
    nblocks contiguous blocks of frames (None: every frame its own block, frames taken as
    independent)."""
    y = np.atleast_2d(np.asarray(y, dtype=float))
    u = np.atleast_2d(np.asarray(u, dtype=float))
    k = np.clip(((y - ylo) / height * nbins).astype(int), 0, nbins - 1)
    sums = np.stack([np.bincount(kf, uf, nbins) for kf, uf in zip(k, u)])
    counts = np.stack([np.bincount(kf, minlength=nbins) for kf in k]).astype(float)
    nblocks = len(y) if nblocks is None else nblocks
    if nblocks < 2 or len(y) < nblocks:
        raise ValueError(f"{len(y)} frames cannot make {nblocks} blocks")
    blocks = np.array_split(np.arange(len(y)), nblocks)
    block_means = np.stack([sums[b].sum(axis=0) / counts[b].sum(axis=0) for b in blocks])
    centres = ylo + (np.arange(nbins) + 0.5) * height / nbins
    return Profile(centres, sums.sum(axis=0) / counts.sum(axis=0),
                   block_means.std(axis=0, ddof=1) / np.sqrt(nblocks), counts.sum(axis=0))


def shear_rate_profile(profile: Profile, window: int = 3):
    """Local shear rate du/dy with its standard error: a straight line fitted by weighted
    least squares (weights 1 / se^2) to the `window` bins around each bin (fewer at the
    ends of the profile, which is not wrapped). Returns (y, rate, rate_se)."""
    if window < 2:
        raise ValueError("a slope needs a window of at least two bins")
    y, u, w = profile.y, profile.u, 1.0 / profile.se**2
    rate, rate_se = np.empty(len(y)), np.empty(len(y))
    half = window // 2
    for k in range(len(y)):
        lo = max(0, min(k - half, len(y) - window))
        s = slice(lo, lo + window)
        ym = np.sum(w[s] * y[s]) / w[s].sum()
        sxx = np.sum(w[s] * (y[s] - ym) ** 2)
        rate[k] = np.sum(w[s] * (y[s] - ym) * u[s]) / sxx
        rate_se[k] = 1.0 / np.sqrt(sxx)
    return y, rate, rate_se
