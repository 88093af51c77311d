"""Structure from particle coordinates: radial distribution functions in periodic
orthogonal boxes (scipy cKDTree with periodic boundaries)."""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree


def rdf(frames_a, box, r_max: float, nbins: int, frames_b=None):
    """g(r) between sets a and b (b = a if None), averaged over frames.

    frames_a, frames_b: (frames, n, 3) wrapped coordinates in [0, L); box: (3,) lengths.
    Returns bin centres and g normalised by the ideal-gas count of b around each a."""
    box = np.asarray(box, dtype=float)
    if r_max > 0.5 * box.min():
        raise ValueError("r_max must not exceed half the smallest box length")
    edges = np.linspace(0.0, r_max, nbins + 1)
    counts = np.zeros(nbins)
    same = frames_b is None
    frames_b = frames_a if same else frames_b
    volume = float(np.prod(box))
    norm = 0.0
    for xa, xb in zip(frames_a, frames_b):
        xa = np.mod(xa, box)
        xb = np.mod(xb, box)
        ta = cKDTree(xa, boxsize=box)
        tb = ta if same else cKDTree(xb, boxsize=box)
        cum = ta.count_neighbors(tb, edges)
        if same:
            cum = cum - len(xa)    # drop self pairs (at r = 0)
        counts += np.diff(cum)
        pairs = len(xa) * (len(xb) - 1 if same else len(xb))
        norm += pairs / volume
    shell = 4.0 / 3.0 * np.pi * np.diff(edges**3)
    return 0.5 * (edges[1:] + edges[:-1]), counts / (shell * norm)
