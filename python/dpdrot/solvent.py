"""Solvent measurements shared by the calibration example and the benchmarks: viscosity by
reverse Poiseuille flow (velocity profile) and by Lees-Edwards shear (-P_xy / rate), and
self-diffusion from the MSD, for a box of the shipped set's rotational-DPD solvent
(potentials/suspension.lmp, pair 1 1)."""

from __future__ import annotations

from .decks import lees_edwards, solvent_box
from .flow import rpf_viscosity
import numpy as np

from . import params
from .params import solvent_pair
from .readers import parse_thermo, read_ave_chunk, read_dump_frames
from .rheology import lees_edwards_viscosity
from .runner import run_deck
from .stats import block_average, group_diffusion

PAIR = solvent_pair(seed=2981)


def header(plugin, L, rate=None):
    return solvent_box(plugin, L=L, seed=8191, shear_rate=rate) + PAIR


def rpf(build, out, L, steps, integrator, g, dt, nprocs=1):
    """Reverse Poiseuille flow (body force +-g per unit mass in the two halves):
    (y, mean profile, eta, eta standard error over 10 blocks)."""
    nbins = 40
    nfreq = max(10, round(0.5 / dt))           # a profile every 0.5 time units
    nevery = max(1, nfreq // 100)
    deck = header(build.plugin, L) + f"""fix 1 all {integrator}
variable fx atom mass*{g}*(2*(y<{L / 2})-1)
fix 2 all addforce v_fx 0.0 0.0
compute layers all chunk/atom bin/1d y lower {1.0 / nbins} units reduced
timestep {dt}
run {int(20 / dt)}
fix prof all ave/chunk {nevery} {nfreq // nevery} {nevery * (nfreq // nevery)} layers vx file profile.txt
run {steps}
"""
    run_deck(deck, out, nprocs=nprocs)
    _, names, data = read_ave_chunk(out / "profile.txt")
    vx = data[:, :, names.index("vx")]
    y = data[0, :, names.index("Coord1")] * L
    etas = [rpf_viscosity(y, v, L, 3.0, g).eta for v in vx]
    s = block_average(etas, 10)
    return y, vx.mean(axis=0), s.mean, s.sem


def lees_edwards_run(build, out, L, steps, integrator, rate, dt, nprocs=1):
    """Viscosity -<P_xy>/rate under Lees-Edwards shear: (eta, standard error)."""
    deck = header(build.plugin, L, rate) + lees_edwards(integrator, rate, dt, int(20 / dt), steps)
    th = parse_thermo(run_deck(deck, out, nprocs=nprocs).stdout)[-1]
    return lees_edwards_viscosity(th["c_p[4]"][1:], rate)


def diffusion(build, out, L, integrator, dt, nprocs=1):
    """Solvent self-diffusion from the MSD (50 time units, slope beyond t = 2), with the
    standard error over 8 groups of particles: (D, standard error)."""
    every = max(1, round(0.1 / dt))            # a frame every 0.1 time units
    deck = header(build.plugin, L) + f"""fix 1 all {integrator}
timestep {dt}
run {every * 10}
dump u all custom {every} traj.dump id xu yu zu
dump_modify u sort id
run {every * 500}
"""
    run_deck(deck, out, nprocs=nprocs)
    x = read_dump_frames(out / "traj.dump", ["xu", "yu", "zu"])
    return group_diffusion(x, every * dt, max_lag=100, fit_from=2.0)



GROOT_WARREN_ALPHA = 0.101     # p = rho kT + alpha a rho^2 (Groot & Warren 1997, rho > 2)


def groot_warren_sound_speed(a: float | None = None, rho: float | None = None,
                             kT: float | None = None, mass: float = 1.0) -> float:
    """Isothermal sound speed of a DPD solvent from the Groot-Warren equation of state,
    c_s^2 = (kT + 2 alpha a rho) / m; by default the shipped set's solvent (a_ss, density
    3, kT): about 4.0, so a flow's Mach number is v / 4."""
    a = params.coefficients()[(1, 1)]["a"] if a is None else a
    rho = params.SOLVENT_DENSITY if rho is None else rho
    kT = params.KT if kT is None else kT
    return float(np.sqrt((kT + 2 * GROOT_WARREN_ALPHA * a * rho) / mass))
