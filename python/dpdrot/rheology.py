"""Empirical zero-shear relative viscosities of hard-sphere suspensions (the paper's
eqs 14-17, maximum packing phi_m = 0.65) and the Lees-Edwards viscosity estimate."""

import math
from pathlib import Path

import numpy as np

from .params import KT, R_COLLOID
from .readers import read_ave_chunk, read_ave_time, read_dump_cells, read_dump_frames
from .stats import BlockStats, block_average, cautious_mean

PHI_M = 0.65


def batchelor(phi):
    phi = np.asarray(phi, dtype=float)
    return 1 + 2.5 * phi + 6.2 * phi**2


def eilers(phi, phi_m=PHI_M):
    phi = np.asarray(phi, dtype=float)
    return (1 + 1.25 * phi / (1 - phi / phi_m)) ** 2


def krieger_dougherty(phi, phi_m=PHI_M):
    phi = np.asarray(phi, dtype=float)
    return (1 - phi / phi_m) ** (-2.5 * phi_m)


def bicerano(phi, phi_m=PHI_M):
    x = np.asarray(phi, dtype=float) / phi_m
    return (1 - x) ** -2 * (1 - 0.4 * x + 0.34 * x**2)


EMPIRICAL = {"Batchelor": batchelor, "Eilers": eilers, "Krieger-Dougherty": krieger_dougherty,
             "Bicerano": bicerano}


def stress_mean(series, nblocks: int = 20) -> BlockStats:
    """Mean of a series of stress samples (per-time-unit means of every step) with the
    larger of two standard errors: nblocks contiguous blocks (fewer for a series shorter
    than 5 nblocks samples), and the integrated autocorrelation time (a dense suspension's
    stress can stay correlated longer than a block: structural relaxation takes R^2/D0 = 64
    time units at rest)."""
    x = np.asarray(series, dtype=float).ravel()
    return cautious_mean(x, max(2, min(nblocks, x.size // 5)))


def lees_edwards_viscosity(pxy, shear_rate, nblocks=20):
    """eta = -<P_xy> / shear rate (LAMMPS's pressure is minus the stress) with its standard
    error (stress_mean), from a series of P_xy samples (a Lees-Edwards run's c_p[4] thermo
    column or fix ave/time output, see decks.lees_edwards). The one Lees-Edwards viscosity of the
    package. LAMMPS's xy component is sum r_x F_y: it is the momentum flux only when the
    pair virial is symmetric on average (spins free); compute pressure/rot's 7th component
    p_yx (sum r_y F_x) is the momentum flux always."""
    s = stress_mean(-np.asarray(pxy, dtype=float) / shear_rate, nblocks)
    return s.mean, s.sem


def normal_stress_differences(pxx, pyy, pzz) -> tuple[BlockStats, BlockStats]:
    """N1 = S_xx - S_yy and N2 = S_yy - S_zz (S = -p; flow x, gradient y, vorticity z) from
    series of the pressure tensor's diagonal, each with its standard error (stress_mean).
    The diagonal is symmetric whatever the torques."""
    pxx, pyy, pzz = (np.asarray(a, dtype=float) for a in (pxx, pyy, pzz))
    return stress_mean(pyy - pxx), stress_mean(pzz - pyy)


def lees_edwards_cases(run) -> list[dict]:
    """The cases of a Lees-Edwards study (the lines of run/cases.txt written by
    examples/common/couette_stress.lmp: series phi phi_actual Pe gdot dt L Nc stress-file),
    each read and reduced: eta (from p_yx, the momentum flux; p_xy in records made before
    compute pressure/rot) and its series (eta_series, one sample per output line), the mean
    torque density p_xy - p_yx, N1 and N2 where the diagonal was recorded, and the solvent
    and colloid temperatures."""
    run = Path(run)
    cases = []
    for line in (run / "cases.txt").read_text().splitlines():
        if not line.strip():
            continue
        series, phi, phi_actual, Pe, gdot, dt, L, nc, name = line.split()
        names, data = read_ave_time(run / name)
        col = {n: data[:, k] for k, n in enumerate(names)}
        flux = col.get("c_p[7]", col["c_p[4]"])
        eta, eta_se = lees_edwards_viscosity(flux, float(gdot))
        case = dict(path=run / name, series=series, phi=float(phi_actual), Pe=float(Pe), gdot=float(gdot),
                    dt=float(dt), L=float(L), nc=int(nc), eta=eta, eta_se=eta_se,
                    time=data.shape[0], eta_series=-flux / float(gdot), t_sol=block_average(col["c_tsol"], 10),
                    t_col=block_average(col["c_tcol"], 10) if int(nc) else None,
                    asym=(block_average(col["c_p[4]"] - col["c_p[7]"], 10)
                          if "c_p[7]" in col else None), N1=None, N2=None)
        if "c_p[1]" in col:
            case["N1"], case["N2"] = normal_stress_differences(col["c_p[1]"], col["c_p[2]"],
                                                               col["c_p[3]"])
        cases.append(case)
    return cases


def cross_fit(pe, eta_r, se):
    """Cross's law eta_r(Pe) = eta_inf + (eta_0 - eta_inf) / (1 + (Pe / Pe_c)^m), weighted
    least squares on the points' standard errors (absolute), Pe_c bounded to a decade
    beyond the data and m to [0.2, 3]. Returns (params, standard errors) in the order
    eta_0, eta_inf, Pe_c, m, or None when fewer than five points. eta_0 is a measurement
    only when the data reach the plateau (the two lowest Pe agree within their errors);
    otherwise it is an extrapolation."""
    from scipy.optimize import curve_fit
    pe, eta_r, se = (np.asarray(a, dtype=float) for a in (pe, eta_r, se))
    if pe.size < 5:
        return None

    def law(x, eta0, eta_inf, log_pc, m):
        return eta_inf + (eta0 - eta_inf) / (1 + (x / np.exp(log_pc)) ** m)

    start = (eta_r.max(), eta_r.min(), np.log(np.median(pe)), 1.0)
    bounds = ([0, 0, np.log(pe.min() / 10), 0.2], [np.inf, np.inf, np.log(pe.max() * 10), 3])
    popt, cov = curve_fit(law, pe, eta_r, p0=start, sigma=se, absolute_sigma=True,
                          bounds=bounds, max_nfev=20000)
    err = np.sqrt(np.diag(cov))
    params = np.array([popt[0], popt[1], np.exp(popt[2]), popt[3]])
    errors = np.array([err[0], err[1], np.exp(popt[2]) * err[2], err[3]])
    return params, errors


def steady_state_drift(series, parts: int = 4):
    """The drift of a stress series: the mean of its last 1/parts minus that of its first,
    with the standard error of the difference (stress_mean of each part). A drift beyond
    3 SE means the run has not reached its steady state."""
    chunks = np.array_split(np.asarray(series, dtype=float), parts)
    first, last = stress_mean(chunks[0], 5), stress_mean(chunks[-1], 5)
    return last.mean - first.mean, float(np.hypot(first.sem, last.sem))


def zero_shear_law(phi, eta0_r, eta0_r_se):
    """The model's own eta0_r(phi): Krieger-Dougherty's form with its maximum packing
    fitted, (1 - phi/phi_m)^(-2.5 phi_m) (the dilute limit 1 + 2.5 phi fixed), weighted
    least squares on the points' standard errors. Returns (law, phi_m, phi_m_se, chi2 per
    degree of freedom); law(phi) is the fitted eta0_r, for superposition_shift, NaN at and
    above phi_m (law.phi_m), where a caller must not use it."""
    from scipy.optimize import curve_fit
    phi, eta, se = (np.asarray(a, dtype=float) for a in (phi, eta0_r, eta0_r_se))
    lower = phi.max() * 1.001
    (phi_m,), cov = curve_fit(krieger_dougherty, phi, eta, p0=(max(PHI_M, 1.01 * lower),),
                              sigma=se, absolute_sigma=True, bounds=([lower], [1.0]))
    chi2 = float(np.sum(((krieger_dougherty(phi, phi_m) - eta) / se) ** 2) / max(phi.size - 1, 1))

    def law(x):
        return krieger_dougherty(x, phi_m)
    law.phi_m = float(phi_m)
    return law, float(phi_m), float(np.sqrt(cov[0, 0])), chi2


def superposition_shift(phi_local, phi_ref: float, eta0=bicerano):
    """The concentration shift a_phi = eta0_r(phi_ref) / eta0_r(phi_local) (Bicerano's
    zero-shear law by default): a local point (Pe, eta_r) at phi_local maps onto the curve
    of phi_ref as (Pe / a_phi, eta_r a_phi), exactly so when eta_r / eta0_r is one function
    of Pe eta0_r (a master curve in the reduced rate)."""
    return np.asarray(eta0(phi_ref), dtype=float) / np.asarray(eta0(phi_local), dtype=float)


def poiseuille_local_rheology(s, v, v_se, phi_local, half_width: float, rho: float,
                              accel: float, eta_s: float, d0: float, radius: float,
                              margin: float, phi_ref: float, draws: int = 200, seed: int = 1,
                              eta0=bicerano):
    """The local rheology of a reverse-Poiseuille channel (the paper's section 3.5): from the
    folded velocity profile v(s) (s the distance from the channel edge, in [0, H/2]) the
    local shear rate (flow.local_viscosity: central differences of a cubic spline) and the
    imposed stress rho accel (H/2 - s) give eta(s), at midpoints at least `margin` from the
    centreline; eta_r = eta / eta_s, Pe = rate R^2 / D0, the local volume fraction
    interpolated there, and the shifted (Pe / a_phi, eta_r a_phi) onto phi_ref
    (superposition_shift with the zero-shear law eta0: Bicerano's, or the model's own from
    zero_shear_law). Errors: the spread over `draws` profiles perturbed by v_se (bins
    taken as independent). Returns a dict of arrays: s, rate, Pe, eta_r, eta_r_se, phi,
    a_phi, Pe_shifted, eta_r_shifted, eta_r_shifted_se."""
    from .flow import local_viscosity
    s, v, v_se = (np.asarray(a, dtype=float) for a in (s, v, v_se))
    spacing = float(np.mean(np.diff(s)))
    box = 4 * half_width                              # two channels of width 2 half_width

    def reduce(profile):
        mid, rate, stress, eta = local_viscosity(s, profile, box, rho, accel, spacing, margin)
        return mid, rate, eta / eta_s

    mid, rate, eta_r = reduce(v)
    rng = np.random.default_rng(seed)
    noisy = np.array([reduce(v + v_se * rng.normal(size=v.size))[2] for _ in range(draws)])
    eta_r_se = noisy.std(axis=0, ddof=1)
    phi = np.interp(mid, s, np.asarray(phi_local, dtype=float))
    a = superposition_shift(phi, phi_ref, eta0)
    pe = rate * radius**2 / d0
    return dict(s=mid, rate=rate, Pe=pe, eta_r=eta_r, eta_r_se=eta_r_se, phi=phi, a_phi=a,
                Pe_shifted=pe / a, eta_r_shifted=eta_r * a, eta_r_shifted_se=eta_r_se * a)


# ---- what couette_stress.lmp writes beside a case's stress file -------------------------

def case_file(case, kind: str, suffix: str = ".dat") -> Path:
    """The file kind_<tag><suffix> beside a case's stress_<tag>.dat."""
    path = Path(case["path"])
    return path.parent / f"{kind}{path.stem[len('stress'):]}{suffix}"


def end_state(case):
    """The structure of a case's final frame (final_<tag>.dump), or None: the fractions of
    colloids in strings along x (the flow) and along z (the isotropic reference), and the
    global Q6 over its value for as many random bonds."""
    from .structure import BOND_CUT, bond_order, bond_order_random, find_strings
    dump = case_file(case, "final", ".dump")
    if not dump.exists():
        return None
    x = read_dump_frames(dump, ["x", "y", "z"])[-1]
    cell = read_dump_cells(dump)[-1]
    q6, bonds = bond_order(x, cell, BOND_CUT * R_COLLOID)
    return (find_strings(x, cell, axis=0).fraction, find_strings(x, cell, axis=2).fraction,
            q6 / bond_order_random(bonds)[0])


# a case whose final frame has more solid-like colloids than this has crystallised: the
# disordered builds hold 0-0.5 %, a glass at phi 0.6 up to 5 %, a phi 0.5 fluid at rest
# 0.8 % on average (129 builds at 350 time units, one at 21 %), a crystallised one 76-84 %
# (doc/calibration.md); its viscosity is not the fluid's
CRYSTALLISED = 0.1


def last_frame_crystallinity(dump) -> float:
    """The fraction of solid-like colloids (structure.local_crystallinity, ten Wolde's) in
    the last frame of a colloid dump."""
    from .structure import BOND_CUT, local_crystallinity
    x = read_dump_frames(dump, ["x", "y", "z"])[-1]
    return local_crystallinity(x, read_dump_cells(dump)[-1], BOND_CUT * R_COLLOID).solid_fraction


def end_crystallinity(case):
    """last_frame_crystallinity of a case's final frame (final_<tag>.dump), or None without
    one."""
    dump = case_file(case, "final", ".dump")
    return last_frame_crystallinity(dump) if dump.exists() else None


def crystallisation_onset(case, dt: float):
    """The time (time units from step 0) of the first frame of a case's colloid dump
    (colloids_<tag>.dump, couette_stress.lmp) with more solid-like colloids than
    CRYSTALLISED, inf if none has, None without the dump."""
    from .readers import read_dump_steps
    from .structure import BOND_CUT, local_crystallinity
    dump = case_file(case, "colloids", ".dump")
    if not dump.exists():
        return None
    frames = zip(read_dump_steps(dump), read_dump_frames(dump, ["x", "y", "z"]),
                 read_dump_cells(dump))
    for step, x, cell in frames:
        if local_crystallinity(x, cell, BOND_CUT * R_COLLOID).solid_fraction > CRYSTALLISED:
            return float(step) * dt
    return math.inf


def shear_profile(case):
    """The streaming velocity v_x(y) of all atoms (profile_<tag>.dat, blocks of 50 time
    units) against the imposed line, as flow.lees_edwards_banding in units of gdot L
    (slope, Hotelling's test of linearity on the lowest Fourier modes, the shear rate
    within one colloid diameter of the periodic boundary over the core's), or None when
    there are too few blocks for the test."""
    from .flow import lees_edwards_banding
    path = case_file(case, "profile")
    if not path.exists():
        return None
    _, names, data = read_ave_chunk(path)
    y = data[0, :, names.index("Coord1")]
    v = data[:, :, names.index("vx")] / (case["gdot"] * case["L"])
    try:
        return lees_edwards_banding(y, v, 1.0, 1.0, 2 * R_COLLOID / case["L"])
    except ValueError:
        return None


PAIR_ROWS = ("ss", "cs", "cc")


def stress_parts(case):
    """The shear stress -p_yx / gdot of each part (parts_<tag>.dat and kinetic_<tag>.dat
    of a run with -var decompose yes, compute pressure/rot/types under fix shardlow/rot),
    or None: a dict of stress_mean BlockStats keyed by (pairs, part), pairs ss, cs, cc and
    part "conservative" (the pair style's forces), "central friction+noise" and
    "noncentral friction+noise" (the sweep's impulses along r_ij and normal to it: the
    shear friction, which carries the torques), and ("s", "kinetic"), ("c", "kinetic") for
    the solvent's and the colloids' momentum transport. The parts sum to the case's eta
    (each sample, to the files' printed precision). Files of 18 columns (without the
    noncentral split) give "friction+noise" whole."""
    parts, kinetic = case_file(case, "parts"), case_file(case, "kinetic")
    if not (parts.exists() and kinetic.exists()):
        return None
    _, names, data = read_ave_chunk(parts)
    knames, kdata = read_ave_time(kinetic)
    volume = case["L"] ** 3

    def shear(column, row):          # pyx is the 7th of each block of nine
        return -data[:, row, names.index(f"c_parts[{column + 7}]")] / case["gdot"]

    split = "c_parts[36]" in names
    out = {}
    for row, pairs in enumerate(PAIR_ROWS):
        out[(pairs, "conservative")] = stress_mean(shear(0, row))
        if split:
            noncentral = shear(27, row)
            out[(pairs, "central friction+noise")] = stress_mean(shear(9, row) - noncentral)
            out[(pairs, "noncentral friction+noise")] = stress_mean(noncentral)
        else:
            out[(pairs, "friction+noise")] = stress_mean(shear(9, row))
    for who, name in (("s", "c_tsol[4]"), ("c", "c_tcol[4]")):
        out[(who, "kinetic")] = stress_mean(-kdata[:, knames.index(name)] / volume / case["gdot"])
    return out


def green_kubo_viscosity(p, volume: float, sample_time: float, window: float,
                         kT: float = KT, max_blocks: int = 10):
    """The Green-Kubo shear viscosity eta = V / (10 kT) int_0^window sum_ab
    <P_ab(0) P_ab(t)> dt over the traceless symmetric part of the pressure tensor (the
    five independent components of an isotropic fluid), from every-step samples p (steps,
    9: xx yy zz xy xz yz yx zx zy, compute pressure/rot). The off-diagonals are
    symmetrised, (p_ab + p_ba) / 2: with spins integrated the antisymmetric part carries
    the spin relaxation, not the shear viscosity. Returns (BlockStats over independent
    blocks, lags, running integral of the mean autocorrelation in viscosity units)."""
    from .friction import green_kubo
    p = np.asarray(p, dtype=float)
    off = (p[:, 3:6] + p[:, 6:9]) / 2
    diag = p[:, :3] - p[:, :3].mean(axis=1, keepdims=True)
    # sum_ab over nine components: each off-diagonal twice, each diagonal once
    x = np.concatenate([np.sqrt(2) * off, diag], axis=1)
    scale = volume / (10 * kT) * x.shape[1]     # green_kubo averages over the columns
    stats, lags, acf = green_kubo(x, sample_time, window, max_blocks)
    running = scale * sample_time * (np.cumsum(acf) - 0.5 * (acf[0] + acf))
    return BlockStats(scale * stats.mean, scale * stats.sem, stats.nblocks), lags, running
