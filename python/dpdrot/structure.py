"""Structure from particle coordinates in periodic boxes: radial and plane-resolved pair
distributions, the Steinhardt bond order Q6, contact-pair angles, and strings with the
6-fold order of their lattice (Figs 3, 5-8).

Boxes are LAMMPS's: orthogonal or triclinic (a Lees-Edwards box under `fix deform xy`
is tilted), described by a Cell. Pairs come from one routine, `pair_vectors`: the
coordinates are mapped to fractional coordinates of the cell and wrapped, the periodic
images within the cutoff of the cell's faces are added, and a cKDTree finds every pair
(the images of a window larger than half the box included), so a sheared box needs no
special treatment; `shell_pairs` selects the pairs of a shell (Q6's bonds, contact pairs,
string links) from them. `rdf` (orthogonal boxes) uses cKDTree's own periodic boxsize."""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from math import factorial

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree
from scipy.special import gammaln, lpmv

from .params import R_COLLOID


# the bonds of colloid bond order (Q6): pairs closer than the first minimum of g(r), in units
# of R (doc/structure.md)
BOND_CUT = 2.8


@dataclass(frozen=True)
class Cell:
    """A periodic LAMMPS box: edge lengths (lx, ly, lz), tilts (xy, xz, yz), lower corner.
    Its edge vectors are the columns of `h`: a = (lx, 0, 0), b = (xy, ly, 0),
    c = (xz, yz, lz)."""
    lengths: tuple
    tilt: tuple = (0.0, 0.0, 0.0)
    lo: tuple = (0.0, 0.0, 0.0)

    @classmethod
    def of(cls, box) -> "Cell":
        """A Cell from a Cell or from the box lengths of an orthogonal box."""
        return box if isinstance(box, Cell) else cls(tuple(float(v) for v in box))

    @classmethod
    def from_bounds(cls, bounds, tilt=(0.0, 0.0, 0.0)) -> "Cell":
        """From the three `lo_bound hi_bound` lines of a LAMMPS dump (the bounding box of
        a tilted cell) and its tilts."""
        (xlo_b, xhi_b), (ylo_b, yhi_b), (zlo, zhi) = np.asarray(bounds, dtype=float)
        xy, xz, yz = (float(t) for t in tilt)
        xlo = xlo_b - min(0.0, xy, xz, xy + xz)
        xhi = xhi_b - max(0.0, xy, xz, xy + xz)
        ylo, yhi = ylo_b - min(0.0, yz), yhi_b - max(0.0, yz)
        return cls((xhi - xlo, yhi - ylo, zhi - zlo), (xy, xz, yz), (xlo, ylo, zlo))

    @property
    def h(self) -> np.ndarray:
        (lx, ly, lz), (xy, xz, yz) = self.lengths, self.tilt
        return np.array([[lx, xy, xz], [0.0, ly, yz], [0.0, 0.0, lz]], dtype=float)

    @property
    def volume(self) -> float:
        return float(np.prod(self.lengths))

    def transverse(self, axis: int):
        """(h, lo) of the 2-D periodic cell of the coordinates other than `axis` (the
        plane a line along `axis` projects onto; e.g. strings along x onto (y, z)).
        The projection is periodic only if the cell's edge along `axis` has no component
        in that plane (true for x in any LAMMPS box, for z in a box without xz, yz)."""
        h, keep = self.h, [k for k in range(3) if k != axis]
        if np.any(h[keep, axis] != 0.0):
            raise ValueError(f"the box tilt couples axis {axis} to the plane {keep}")
        return h[np.ix_(keep, keep)], np.asarray(self.lo, dtype=float)[keep]


def unwrap(frames, box):
    """Unwrapped trajectories (frames, particles, 3) from wrapped positions in an
    orthogonal periodic box of the given lengths: each step's displacement taken to its
    nearest image (valid while no particle moves half a box between frames), with the
    group's mean displacement removed (the centre-of-mass drift of a subset)."""
    x = np.asarray(frames, dtype=float)
    box = np.asarray(box, dtype=float)
    d = np.diff(x, axis=0)
    d -= box * np.round(d / box)
    u = np.concatenate([x[:1], x[:1] + np.cumsum(d, axis=0)])
    return u - (u.mean(axis=1, keepdims=True) - u[:1].mean(axis=1, keepdims=True))


def cells(box, nframes: int) -> list:
    """One Cell per frame from a Cell, the three lengths of an orthogonal box, or one of
    either per frame (e.g. readers.read_dump_cells of a Lees-Edwards run)."""
    if isinstance(box, Cell) or all(np.isscalar(v) for v in box):
        return [Cell.of(box)] * nframes
    if len(box) != nframes:
        raise ValueError(f"{len(box)} boxes for {nframes} frames")
    return [Cell.of(b) for b in box]


def _images(x, h, lo, r_max: float):
    """Wrapped coordinates of x in the cell (h, lo) of any dimension, and the periodic
    images of every point within r_max of the cell: (wrapped, images, atom of each image,
    shift of each image as integer multiples of the edge vectors)."""
    x = np.asarray(x, dtype=float)
    s = np.linalg.solve(h, (x - lo).T).T
    s -= np.floor(s)
    wrapped = lo + s @ h.T
    # the distance between opposite faces along each edge: 1 / |row of h^-1|
    reach = r_max * np.linalg.norm(np.linalg.inv(h), axis=1)
    ranges = [range(-int(np.ceil(f)), int(np.ceil(f)) + 1) for f in reach]
    images, atoms, shifts = [], [], []
    for n in itertools.product(*ranges):
        n = np.array(n)
        keep = np.all((s + n > -reach) & (s + n < 1 + reach), axis=1)
        images.append(wrapped[keep] + h @ n)
        atoms.append(np.flatnonzero(keep))
        shifts.append(np.tile(n, (keep.sum(), 1)))
    return wrapped, np.concatenate(images), np.concatenate(atoms), np.concatenate(shifts)


def _pairs(x, h, lo, r_max: float):
    """Every pair within r_max in the periodic cell (h, lo), once: (i, j, d) with d the
    vector from i to the image of j (images of i itself included when the cell is
    smaller than 2 r_max)."""
    wrapped, images, atom, shift = _images(x, h, lo, r_max)
    found = cKDTree(wrapped).sparse_distance_matrix(cKDTree(images), r_max,
                                                    output_type="ndarray")
    i, k = found["i"], found["j"]
    j = atom[k]
    # the pair (i, image n of j) is the pair (j, image -n of i): keep one of the two
    n = shift[k]
    first = n[np.arange(len(n)), np.argmax(n != 0, axis=1)]    # first nonzero component
    keep = ((i < j) | ((i == j) & (first > 0))) & (found["v"] < r_max)
    return i[keep], j[keep], images[k[keep]] - wrapped[i[keep]]


def pair_vectors(x, box, r_max: float):
    """Pairs of one configuration x (n, 3) within r_max in a periodic box (a Cell or the
    lengths of an orthogonal box), each once: (i, j, d) with d = (image of x_j) - x_i for
    every image within r_max (only the nearest when r_max is below half the box's
    narrowest width; a particle's own images when r_max exceeds it)."""
    cell = Cell.of(box)
    return _pairs(x, cell.h, np.asarray(cell.lo, dtype=float), r_max)


def shell_pairs(x, box, r_out: float, r_in: float = 0.0):
    """The pairs of one configuration in the shell r_in <= r < r_out, each once: (i, j, d)
    as pair_vectors gives them. The one first-shell filter of this module: Q6's bonds
    (r_out the first minimum of g(r)), contact pairs (a shell about 2R), string links."""
    i, j, d = pair_vectors(x, box, r_out)
    if r_in > 0.0:
        keep = np.linalg.norm(d, axis=1) >= r_in
        i, j, d = i[keep], j[keep], d[keep]
    return i, j, d


def rdf(frames_a, box, r_max: float, nbins: int, frames_b=None):
    """g(r) between sets a and b (b = a if None), averaged over frames.

    frames_a, frames_b: (frames, n, 3) wrapped coordinates in [0, L); box: (3,) lengths,
    or a Cell or one Cell per frame (e.g. a sheared box; then b = a, any r_max).
    Returns bin centres and g normalised by the ideal-gas count of b around each a."""
    edges = np.linspace(0.0, r_max, nbins + 1)
    if isinstance(box, Cell) or not all(np.isscalar(v) for v in box):
        if frames_b is not None:
            raise ValueError("g(r) in a Cell is between the particles of one set")
        counts, norm = _cell_pair_counts(frames_a, box, edges)
    else:
        counts, norm = _periodic_pair_counts(frames_a, frames_b, box, edges)
    shell = 4.0 / 3.0 * np.pi * np.diff(edges**3)
    return 0.5 * (edges[1:] + edges[:-1]), counts / (shell * norm)


def _cell_pair_counts(frames, box, edges):
    """rdf's pair counts per bin (each pair twice, as a around b) over the frames in a Cell
    or one per frame, and the sum over frames of N (N - 1) / V."""
    counts, norm = np.zeros(len(edges) - 1), 0.0
    for x, cell in zip(frames, cells(box, len(frames))):
        _, _, d = pair_vectors(x, cell, edges[-1])
        counts += 2 * np.histogram(np.linalg.norm(d, axis=1), edges)[0]
        norm += len(x) * (len(x) - 1) / cell.volume
    return counts, norm


def _periodic_pair_counts(frames_a, frames_b, box, edges):
    """rdf's counts of b around a per bin in an orthogonal box (cKDTree's periodic
    boxsize, r_max up to half the smallest length), and the sum over frames of
    N_a N_b / V (N_a (N_a - 1) / V when b is a)."""
    box = np.asarray(box, dtype=float)
    if edges[-1] > 0.5 * box.min():
        raise ValueError("r_max must not exceed half the smallest box length")
    counts = np.zeros(len(edges) - 1)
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
    return counts, norm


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


# ---- bond-orientational order ----------------------------------------------------------

def _spherical_harmonics(l: int, d):
    """Y_lm of the directions d (n, 3) for m = 0..l, shape (l + 1, n)."""
    d = np.asarray(d, dtype=float)
    r = np.linalg.norm(d, axis=1)
    cos_polar, azimuth = d[:, 2] / r, np.arctan2(d[:, 1], d[:, 0])
    out = np.empty((l + 1, len(d)), dtype=complex)
    for m in range(l + 1):
        norm = np.sqrt((2 * l + 1) / (4 * np.pi) * factorial(l - m) / factorial(l + m))
        out[m] = norm * lpmv(m, l, cos_polar) * np.exp(1j * m * azimuth)
    return out


def bond_order(x, box, r_cut: float, l: int = 6):
    """Global Steinhardt bond order Q_l of one configuration: the bonds are the pairs
    within r_cut (for colloids the first minimum of g(r), about 1.4 x 2R), and
    Q_l = sqrt(4 pi / (2l + 1) sum_m |<Y_lm(bond)>|^2), the average over all bonds.
    Returns (Q_l, number of bonds). An ideal fcc crystal has Q6 = 0.575 (12 neighbours);
    a disordered configuration has Q6 of order 1 / sqrt(bonds) (bond_order_random)."""
    bonds = shell_pairs(x, box, r_cut)[2]
    return _steinhardt(bonds, l), len(bonds)


def _steinhardt(bonds, l: int = 6) -> float:
    """Q_l of a set of bond vectors (each bond once)."""
    if l % 2:
        raise ValueError("odd l: a bond and its reverse would cancel")
    if len(bonds) == 0:
        raise ValueError("no bonds")
    q = _spherical_harmonics(l, bonds).mean(axis=1)
    total = abs(q[0]) ** 2 + 2 * np.sum(np.abs(q[1:]) ** 2)   # |q_-m| = |q_m|
    return float(np.sqrt(4 * np.pi / (2 * l + 1) * total))


def bond_order_random(n_bonds, l: int = 6):
    """(mean, standard deviation) of the global Q_l of n_bonds independent, isotropic
    bond directions: the 2l + 1 real components of the bond-averaged harmonics are
    independent Gaussians of variance 1 / (4 pi n), so (2l + 1) n Q_l^2 is chi-squared with
    2l + 1 degrees of freedom: mean Q6 = 0.981 / sqrt(n), sd 0.194 / sqrt(n)."""
    k = 2 * l + 1
    n = np.asarray(n_bonds, dtype=float)
    chi_mean = np.sqrt(2.0) * np.exp(gammaln((k + 1) / 2) - gammaln(k / 2))
    mean = chi_mean / np.sqrt(k * n)
    return mean, np.sqrt(1.0 / n - mean**2)


@dataclass(frozen=True)
class Crystallinity:
    """Local crystalline order of one configuration (local_crystallinity)."""
    solid: np.ndarray     # per particle: solid-like
    largest: int          # particles in the largest crystallite (solid-like, connected)
    crystallites: int     # crystallites of at least MIN_CRYSTALLITE particles

    @property
    def solid_fraction(self) -> float:
        return float(self.solid.mean())

    @property
    def largest_fraction(self) -> float:
        return self.largest / len(self.solid)


# ten Wolde, Ruiz-Montero & Frenkel (J. Chem. Phys. 104, 9932, 1996): two neighbours are
# "connected" when their normalised q6 vectors overlap by more than 0.7 (Re q6(i).q6(j)*),
# a particle is solid-like with at least 7 connections (of about 12 in a close-packed
# crystal); crystallites are the connected clusters of solid-like neighbours
CONNECTION, MIN_CONNECTIONS, MIN_CRYSTALLITE = 0.7, 7, 10


def local_crystallinity(x, box, r_cut: float, l: int = 6, connection: float = CONNECTION,
                        min_connections: int = MIN_CONNECTIONS) -> Crystallinity:
    """The solid-like particles of one configuration and their crystallites, by each
    particle's own bond order: q_lm(i), the average of Y_lm over its bonds (pairs within
    r_cut, the first minimum of g(r)), normalised over m; a bond is a connection when the
    two ends' vectors overlap by more than `connection`. Unlike the global Q6 it finds
    crystallites of any orientation, each in its own, among a disordered rest (the
    "local crystallites" that the global Q6 averages away)."""
    if l % 2:
        raise ValueError("odd l: a bond seen from its two ends would differ in sign")
    x = np.asarray(x, dtype=float)
    i, j, d = shell_pairs(x, box, r_cut)
    n = len(x)
    y = _spherical_harmonics(l, d)                     # (l + 1, bonds), m = 0..l
    # the bond seen from j is -d, and Y_lm(-d) = (-1)^l Y_lm(d) = Y_lm(d) for even l; the
    # normalisation below makes the sum an average
    q = np.zeros((n, l + 1), dtype=complex)
    np.add.at(q, i, y.T)
    np.add.at(q, j, y.T)
    q = q.T
    norm = np.sqrt(np.abs(q[0]) ** 2 + 2 * np.sum(np.abs(q[1:]) ** 2, axis=0))
    qhat = q / np.where(norm > 0, norm, 1.0)
    # sum over m = -l..l of qhat_m(i) conj qhat_m(j), with q_-m = (-1)^m conj q_m
    overlap = (qhat[0, i] * np.conj(qhat[0, j])).real + 2 * np.sum(
        (qhat[1:, i] * np.conj(qhat[1:, j])).real, axis=0)
    linked = overlap > connection
    connections = np.bincount(i[linked], minlength=n) + np.bincount(j[linked], minlength=n)
    solid = connections >= min_connections
    both = linked & solid[i] & solid[j]
    graph = coo_matrix((np.ones(both.sum()), (i[both], j[both])), shape=(n, n))
    _, label = connected_components(graph, directed=False)
    sizes = np.bincount(label[solid], minlength=label.max() + 1) if solid.any() else np.zeros(1)
    return Crystallinity(solid, int(sizes.max()), int(np.sum(sizes >= MIN_CRYSTALLITE)))


def layer_structure(frames, box, axis: int, n_max: int) -> np.ndarray:
    """Per frame, the structure factor S(k_n) = |sum_j exp(2 pi i n s_j)|^2 / N of the
    density waves along `axis` (1: y, the gradient direction; 2: z) for n = 1..n_max,
    shape (frames, n_max); s is the fractional coordinate along the axis, so the waves are
    periodic in a Lees-Edwards cell (its tilt xy leaves y and z lattice planes). Random
    positions give S = 1 on average at every n; layers of spacing l_axis / n give S of
    order N. Comparing the gradient direction with the neutral one at the same n tells
    shear-induced layering from the liquid's own structure-factor peak."""
    if axis not in (1, 2):
        raise ValueError(f"axis {axis}: the density waves along x are not periodic in a "
                         "tilted cell")
    frames = np.asarray(frames, dtype=float)
    out = np.empty((len(frames), n_max))
    n = np.arange(1, n_max + 1)
    for k, (x, cell) in enumerate(zip(frames, cells(box, len(frames)))):
        frac = np.linalg.solve(cell.h, (x - np.asarray(cell.lo)).T)[axis]
        rho = np.exp(2j * np.pi * n[:, None] * frac[None, :]).sum(axis=1)
        out[k] = np.abs(rho) ** 2 / len(x)
    return out


# ---- contact pairs and plane-resolved pair distributions --------------------------------

PLANES = {"xy": (0, 1, 2), "xz": (0, 2, 1), "yz": (1, 2, 0)}


def in_plane(d, plane: str, half_thickness: float):
    """The in-plane components (d1, d2) of the pair vectors d whose component normal to
    the plane ('xy', 'xz', 'yz') is below half_thickness."""
    a, b, c = PLANES[plane]
    keep = np.abs(d[:, c]) < half_thickness
    return d[keep, a], d[keep, b]


def folded_angle(d1, d2):
    """The in-plane angle atan2(d2, d1) of pairs, folded into [0, pi): a pair and its
    reverse are one."""
    return np.arctan2(d2, d1) % np.pi


@dataclass
class ContactAngles:
    """Angles of contact pairs in a plane, folded into [0, 180) degrees. The standard
    errors of share, sin2 and cos4 treat the pairs as independent (binomial for the share,
    sd / sqrt(pairs) for the moments); the per-frame values (`frame`) give the error over
    independent configurations (over_frames) or, block-averaged, over a run."""
    edges: np.ndarray         # bin edges, degrees
    counts: np.ndarray        # pairs per bin, all frames
    pairs: int                # contact pairs counted (each pair once per frame and plane)
    share: float              # the sector's share of the pairs over its isotropic share
    share_se: float
    sin2: tuple               # <sin 2 theta> and its SE: < 0 for compressional-axis pairs
    cos4: tuple               # <cos 4 theta> and its SE: -1 for a lattice's diagonals
    frame: dict               # "share", "sin2", "cos4": the value of each frame

    def over_frames(self, name: str):
        """(mean, standard error) of a measure over the frames, taken as independent."""
        from .stats import mean_sem
        values = self.frame[name][np.isfinite(self.frame[name])]
        if len(values) < 2:
            return float(values.mean()) if len(values) else np.nan, np.nan
        return tuple(float(v) for v in mean_sem(values))

    @property
    def relative(self) -> np.ndarray:
        """Counts per bin over the isotropic (mean) count."""
        return self.counts / self.counts.mean()


def contact_angles(frames, box, radius: float = R_COLLOID, plane="xy", shell=(1.9, 2.2),
                   slab: float = 1.0, sector=(15.0, 75.0), nbins: int = 12) -> ContactAngles:
    """Angular statistics of the contact pairs in a plane ('xy' flow, 'xz', 'yz', or a
    sequence of planes pooled): pairs at separations shell[0] R to shell[1] R whose
    component normal to the plane is below slab x R, their in-plane angle
    theta = atan2(d2, d1) folded into [0, 180), histogrammed; the share of the pairs
    within `sector` (degrees) over its isotropic share (1 when the contacts are isotropic,
    in any plane), and the moments <sin 2 theta> and <cos 4 theta> (0 when isotropic).
    frames: (frames, n, 3); box: one Cell/lengths or one per frame."""
    planes = [plane] if isinstance(plane, str) else list(plane)
    frames = np.asarray(frames, dtype=float)
    iso = (sector[1] - sector[0]) / 180.0
    thetas, frame = [], {"share": [], "sin2": [], "cos4": []}
    for x, cell in zip(frames, cells(box, len(frames))):
        _, _, d = shell_pairs(x, cell, shell[1] * radius, shell[0] * radius)
        theta = np.concatenate([folded_angle(*in_plane(d, p, slab * radius)) for p in planes])
        thetas.append(theta)
        inside = (theta >= np.radians(sector[0])) & (theta < np.radians(sector[1]))
        for name, values in (("share", inside / iso), ("sin2", np.sin(2 * theta)),
                             ("cos4", np.cos(4 * theta))):
            frame[name].append(values.mean() if len(theta) else np.nan)
    theta = np.concatenate(thetas)
    n = len(theta)
    if n < 2:
        raise ValueError("fewer than two contact pairs")
    p = np.mean((theta >= np.radians(sector[0])) & (theta < np.radians(sector[1])))
    edges = np.linspace(0.0, 180.0, nbins + 1)

    def moment(values):
        return float(values.mean()), float(values.std(ddof=1) / np.sqrt(n))
    return ContactAngles(edges, np.histogram(np.degrees(theta), edges)[0].astype(float), n,
                         float(p / iso), float(np.sqrt(p * (1 - p) / n) / iso),
                         moment(np.sin(2 * theta)), moment(np.cos(4 * theta)),
                         {k: np.array(v) for k, v in frame.items()})


def sector_pair_density(frames, box, radius: float = R_COLLOID, plane: str = "xy",
                        shell=(1.8, 2.5), sector=(0.0, 180.0), slab: float = 1.0):
    """g averaged over a sector of the first shell in a plane, one value per frame: the
    pairs at separations shell[0] R to shell[1] R whose component normal to the plane is
    below slab x R (slab <= shell[0]) and whose in-plane angle, folded into [0, 180),
    lies in `sector` (degrees), over their ideal-gas count
    N (N - 1) / V x (sector width / 360) x 2 pi slab R^2 (shell[1]^2 - shell[0]^2)
    (the slab cuts the spherical shell into a flat annulus's volume exactly). In the flow
    plane the compressional quadrant is (90, 180), the extensional (0, 90); the whole
    ring (0, 180) gives the plane's mean contact value. Returns an array (frames,)."""
    if slab > shell[0]:
        raise ValueError("the slab must not exceed the inner radius of the shell")
    width = sector[1] - sector[0]
    out = []
    for x, cell in zip(np.asarray(frames, dtype=float), cells(box, len(frames))):
        _, _, d = shell_pairs(x, cell, shell[1] * radius, shell[0] * radius)
        theta = np.degrees(folded_angle(*in_plane(d, plane, slab * radius)))
        count = np.count_nonzero((theta >= sector[0]) & (theta < sector[1]))
        ideal = (len(x) * (len(x) - 1) / cell.volume * width / 360.0
                 * 2 * np.pi * slab * radius**3 * (shell[1]**2 - shell[0]**2))
        out.append(count / ideal)
    return np.array(out)


def plane_pair_distribution(frames, box, plane: str, half_thickness: float, r_max: float,
                            nbins: int):
    """Pair distribution g(d1, d2) in a plane ('xy' flow, 'xz' shear, 'yz' neutral):
    separations of pairs whose third component is within +-half_thickness (a slab of
    about one diameter, half_thickness = R, around the plane through the reference
    particle), binned on a (nbins, nbins) grid over [-r_max, r_max]^2 (a window of
    2 r_max, e.g. 6 or 7 diameters) and normalised by the ideal-gas count of the slab, so
    that g -> 1 far away. frames: (frames, n, 3); box: one Cell/lengths or one per frame
    (a sheared box through its tilt; a window wider than the box counts the periodic
    images). Returns (bin centres, g) with g[k1, k2] at (centres[k1], centres[k2])."""
    edges = np.linspace(-r_max, r_max, nbins + 1)
    counts = np.zeros((nbins, nbins))
    pairs_density = 0.0
    frames = np.asarray(frames, dtype=float)
    for x, cell in zip(frames, cells(box, len(frames))):
        _, _, d = pair_vectors(x, cell, np.sqrt(2 * r_max**2 + half_thickness**2))
        d = np.concatenate([d, -d])                 # both orderings of each pair
        counts += np.histogram2d(*in_plane(d, plane, half_thickness), bins=[edges, edges])[0]
        pairs_density += len(x) * (len(x) - 1) / cell.volume
    cell_volume = (edges[1] - edges[0]) ** 2 * 2 * half_thickness
    centres = 0.5 * (edges[1:] + edges[:-1])
    return centres, counts / (cell_volume * pairs_density)


def shell_moment(centres, g, r_in: float, r_out: float) -> float:
    """<sin 2 theta> of a plane pair distribution over the shell r_in <= r < r_out,
    weighted by g (theta from the first axis of the plane). In the flow plane of
    u_x = rate * y the compressional axis lies at 135 degrees: accumulation of pairs
    there (depletion along the extensional 45 degrees) makes the moment negative."""
    u, v = np.meshgrid(centres, centres, indexing="ij")
    r2 = u**2 + v**2
    keep = (r2 >= r_in**2) & (r2 < r_out**2)
    weight = np.asarray(g, dtype=float)[keep]
    if weight.sum() <= 0:
        raise ValueError("no pairs in the shell")
    return float(np.sum(weight * 2 * u[keep] * v[keep] / r2[keep]) / weight.sum())


@dataclass
class Disorder:
    """How disordered configurations of colloids are (disorder): the measures that the
    test of the suspension builder and doc/structure.md use."""
    q6: np.ndarray               # global Q6 of each configuration
    q6_ratio: np.ndarray         # Q6 over the independent-bond mean, per configuration
    flow_plane: ContactAngles    # contacts in (x, y): the sector share
    all_planes: ContactAngles    # contacts in (x, y), (x, z), (y, z) pooled: <cos 4 theta>
    min_distance: float          # closest pair of all configurations
    close_pairs: float           # pairs closer than 2R, per colloid

    def __str__(self) -> str:
        q = self.q6_ratio
        sd = q.std(ddof=1) if len(q) > 1 else np.nan
        share, cos4 = self.flow_plane, self.all_planes
        return (f"Q6 / random {q.mean():.2f} +- {sd / np.sqrt(len(q)):.2f} (sd {sd:.2f},"
                f" {len(q)} configurations; largest Q6 {self.q6.max():.3f}); (x,y) contacts"
                f" in 15-75 deg: {share.share:.3f} +- {share.share_se:.3f} of isotropic"
                f" ({share.pairs} pairs;"
                " over configurations %.3f +- %.3f); <cos 4 theta>, three planes:"
                " %+.3f +- %.3f (pairs independent +- %.3f); closest pair %.3f; pairs inside"
                " 2R per colloid %.2f" % (*share.over_frames("share"), *cos4.over_frames("cos4"),
                                          cos4.cos4[1], self.min_distance, self.close_pairs))


def disorder(frames, box, radius: float = R_COLLOID, bond_cut: float = BOND_CUT) -> Disorder:
    """Disorder measures of independent configurations (e.g. builds with different
    seeds): the global Q6 (bonds within bond_cut x R, the first minimum of g(r)) over its
    value for independent bonds, and the contact angles in the flow plane and in all
    three planes (contact_angles), the closest pair and the pairs inside 2R."""
    frames = np.asarray(frames, dtype=float)
    boxes = cells(box, len(frames))
    q6, ratio, closest, close = [], [], np.inf, 0
    for x, cell in zip(frames, boxes):
        _, _, d = shell_pairs(x, cell, bond_cut * radius)
        q6.append(_steinhardt(d))
        ratio.append(q6[-1] / bond_order_random(len(d))[0])
        r = np.linalg.norm(d, axis=1)
        closest = min(closest, r.min())
        close += np.sum(r < 2 * radius)
    return Disorder(np.array(q6), np.array(ratio), contact_angles(frames, boxes, radius),
                    contact_angles(frames, boxes, radius, plane=("xy", "xz", "yz")),
                    float(closest), close / frames.shape[0] / frames.shape[1])


# ---- strings and their lattice ---------------------------------------------------------

@dataclass
class Strings:
    """Chains of colloids linked along one axis (find_strings)."""
    label: np.ndarray     # string index of each colloid, -1 outside strings
    sizes: np.ndarray     # colloids in each string
    centres: np.ndarray   # (strings, 2) mean transverse position, wrapped into the cell
    fraction: float       # fraction of the colloids in strings
    plane_cell: tuple     # (h, lo) of the transverse periodic cell (for psi6)


def find_strings(x, box, radius: float = R_COLLOID, axis: int = 0, link: float = 1.2,
                 offset: float = 0.5, min_size: int = 3) -> Strings:
    """Strings along `axis` (x, the flow, by default): two colloids are linked when
    their separation is below link x 2R and their offset transverse to the axis below
    offset x R; a string is a connected set of at least min_size linked colloids. Its
    centre is the mean transverse position of its members (unwrapped along the links)."""
    cell = Cell.of(box)
    plane_h, plane_lo = cell.transverse(axis)
    others = [k for k in range(3) if k != axis]
    x = np.asarray(x, dtype=float)
    n = len(x)
    i, j, d = shell_pairs(x, cell, link * 2 * radius)
    linked = np.linalg.norm(d[:, others], axis=1) < offset * radius
    i, j, d = i[linked], j[linked], d[linked]
    graph = coo_matrix((np.ones(len(i)), (i, j)), shape=(n, n))
    _, comp = connected_components(graph, directed=False)
    sizes = np.bincount(comp, minlength=comp.max() + 1)
    strings = np.flatnonzero(sizes >= min_size)
    label = np.full(n, -1)
    label[np.isin(comp, strings)] = np.searchsorted(strings, comp[np.isin(comp, strings)])
    # unwrap each string along its links and average its members
    neighbours = [[] for _ in range(n)]
    for a, b, v in zip(i, j, d):
        neighbours[a].append((b, v))
        neighbours[b].append((a, -v))
    position = np.full((n, 3), np.nan)
    for root in (np.flatnonzero(label == s)[0] for s in range(len(strings))):
        position[root], queue = x[root], [root]
        while queue:
            a = queue.pop()
            for b, v in neighbours[a]:
                if np.isnan(position[b, 0]):
                    position[b] = position[a] + v
                    queue.append(b)
    centres = np.array([position[label == s][:, others].mean(axis=0)
                        for s in range(len(strings))]).reshape(-1, 2)
    if len(centres):
        frac = np.linalg.solve(plane_h, (centres - plane_lo).T).T
        centres = plane_lo + (frac - np.floor(frac)) @ plane_h.T
    return Strings(label, sizes[strings], centres, float(np.mean(label >= 0)),
                   (plane_h, plane_lo))


def hexatic_order(points, plane_cell, neighbours: int = 6):
    """6-fold bond order of 2-D points in a periodic cell (h, lo), e.g. string centres
    projected on (y, z): psi6_j = mean over the j's nearest neighbours of exp(6 i theta).
    Returns (global |<psi6_j>|, local <|psi6_j|>): both 1 for a perfect hexagonal
    lattice; for random points the global value is of order 1 / sqrt(points) and the
    local one about 0.3-0.4."""
    h, lo = plane_cell
    points = np.asarray(points, dtype=float)
    if len(points) < 2:
        raise ValueError("psi6 needs at least two points")
    spacing = np.sqrt(abs(np.linalg.det(h)) / len(points))
    r = 2.0 * spacing
    while True:
        i, j, d = _pairs(points, h, lo, r)
        src = np.concatenate([i, j])
        vec = np.concatenate([d, -d])
        if np.all(np.bincount(src, minlength=len(points)) >= neighbours):
            break
        r *= 1.5
    dist = np.linalg.norm(vec, axis=1)
    order = np.lexsort((dist, src))            # by point, nearest first
    src, vec = src[order], vec[order]
    start = np.searchsorted(src, np.arange(len(points)))
    nearest = (start[:, None] + np.arange(neighbours)).ravel()
    angle = np.arctan2(vec[nearest, 1], vec[nearest, 0]).reshape(len(points), neighbours)
    psi = np.exp(6j * angle).mean(axis=1)
    return float(abs(psi.mean())), float(np.abs(psi).mean())
