"""Low-Reynolds-number references for one sphere in a periodic cubic box, used to
calibrate and validate the colloid model."""

from __future__ import annotations

import numpy as np
from scipy.optimize import brentq

HASIMOTO_XI = 2.837297   # cubic lattice sum of the Oseen tensor (Hasimoto 1959)


def hasimoto_factor(radius: float, box: float) -> float:
    """Drag on a sphere in a simple cubic array (periodic box of side `box`) over the
    unbounded Stokes drag at the same mean relative velocity: 1 / (1 - 1.7601 c^(1/3)
    + c - 1.5593 c^2 + ...), c the solid fraction (Hasimoto 1959; Sangani & Acrivos 1982)."""
    c = 4.0 / 3.0 * np.pi * radius**3 / box**3
    return 1.0 / (1.0 - 1.7601 * c ** (1 / 3) + c - 1.5593 * c**2 + 3.9799 * c ** (8 / 3))


def drag_radius(friction: float, eta: float, box: float | None = None) -> float:
    """Hydrodynamic radius R with friction = 6 pi eta R K(R, box) (K = 1 unbounded)."""
    if box is None:
        return friction / (6 * np.pi * eta)
    return brentq(lambda r: 6 * np.pi * eta * r * hasimoto_factor(r, box) - friction,
                  1e-3, 0.45 * box)


def torque_radius(rot_friction: float, eta: float) -> float:
    """R with rot_friction = 8 pi eta R^3 (periodic images change it only at O(c))."""
    return (rot_friction / (8 * np.pi * eta)) ** (1 / 3)


def unbounded_diffusion(d_periodic: float, eta: float, box: float, kT: float = 1.0) -> float:
    """Yeh-Hummer correction of a self-diffusion coefficient measured in a cubic periodic
    box: D0 = D_PBC + xi kT / (6 pi eta L)."""
    return d_periodic + HASIMOTO_XI * kT / (6 * np.pi * eta * box)


def stokes_einstein_radius(diffusion: float, eta: float, kT: float = 1.0) -> float:
    """R_SE = kT / (6 pi eta D)."""
    return kT / (6 * np.pi * eta * diffusion)
