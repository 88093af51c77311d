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


def carnahan_starling_contact(phi):
    """Hard-sphere contact value of g(r), g(sigma+) = (1 - phi/2) / (1 - phi)^3."""
    phi = np.asarray(phi, dtype=float)
    return (1 - phi / 2) / (1 - phi) ** 3



def first_peak(r, g, r_min: float = 0.0, window: float = 0.5):
    """(position, height) of the first peak of g beyond r_min: the largest g within
    `window` of the first bin where g exceeds 1 (robust to bin noise; the measured
    contact value of a steep but not hard repulsion, which peaks just outside contact)."""
    r = np.asarray(r, dtype=float)
    g = np.asarray(g, dtype=float)
    above = np.flatnonzero((r > r_min) & (g > 1.0))
    if above.size == 0:
        raise ValueError("g never exceeds 1 beyond r_min")
    near = np.flatnonzero((r >= r[above[0]]) & (r <= r[above[0]] + window))
    k = near[np.argmax(g[near])]
    return float(r[k]), float(g[k])


PLANES = {"xy": (0, 1, 2), "xz": (0, 2, 1), "yz": (1, 2, 0)}


def plane_pair_distribution(frames, box, plane: str, half_thickness: float, r_max: float,
                            nbins: int):
    """Pair distribution g(d1, d2) in a plane ('xy' flow, 'xz' shear, 'yz' neutral):
    separations of pairs whose third component is within +-half_thickness, binned on a
    (nbins, nbins) grid over [-r_max, r_max]^2 and normalised by the ideal-gas count of
    the slab. frames: (frames, n, 3) coordinates in an orthogonal periodic box (for a
    sheared triclinic box pass coordinates already mapped to the Lees-Edwards frame).
    Returns (bin centres, g)."""
    box = np.asarray(box, dtype=float)
    a, b, c = PLANES[plane]
    edges = np.linspace(-r_max, r_max, nbins + 1)
    counts = np.zeros((nbins, nbins))
    pairs_density = 0.0
    for x in frames:
        x = np.mod(np.asarray(x, dtype=float), box)
        tree = cKDTree(x, boxsize=box)
        pairs = tree.query_pairs(np.sqrt(2) * r_max + half_thickness, output_type="ndarray")
        d = x[pairs[:, 0]] - x[pairs[:, 1]]
        d -= box * np.round(d / box)
        d = np.concatenate([d, -d])                 # both orderings of each pair
        keep = np.abs(d[:, c]) < half_thickness
        h, _, _ = np.histogram2d(d[keep, a], d[keep, b], bins=[edges, edges])
        counts += h
        pairs_density += len(x) * (len(x) - 1) / np.prod(box)
    cell = (edges[1] - edges[0]) ** 2 * 2 * half_thickness
    centres = 0.5 * (edges[1:] + edges[:-1])
    return centres, counts / (cell * pairs_density)
