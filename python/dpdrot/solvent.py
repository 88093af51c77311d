"""Solvent measurements shared by the calibration example and the benchmarks: viscosity by
reverse Poiseuille flow (velocity profile) and by Lees-Edwards shear (-P_xy / rate), and
self-diffusion from the MSD, for a box of rotational-DPD solvent (density 3, a = 25,
gamma = 4.5, s = 0.25, R = 0.27)."""

from __future__ import annotations

import numpy as np

from .decks import lees_edwards, solvent_box
from .flow import rpf_viscosity, shear_viscosity
from .runner import parse_thermo, read_dump_frames, run_deck
from .stats import diffusion_coefficient, msd_multi_origin

PAIR = "pair_style dpd/rot 1.0 1.0 2981\npair_coeff 1 1 25.0 4.5 4.5 0.25\n"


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
    rows = [l.split() for l in (out / "profile.txt").read_text().splitlines()
            if not l.startswith("#")]
    data = np.array([[float(v) for v in r] for r in rows if len(r) == 4]).reshape(-1, nbins, 4)
    y = data[0, :, 1] * L
    etas = [rpf_viscosity(y, blk[:, 3], L, 3.0, g).eta for blk in data]
    nb = 10
    per = np.array(etas[: len(etas) // nb * nb]).reshape(nb, -1).mean(axis=1)
    return y, data[:, :, 3].mean(axis=0), per.mean(), per.std(ddof=1) / np.sqrt(nb)


def lees_edwards_run(build, out, L, steps, integrator, rate, dt, nprocs=1):
    """Viscosity -<P_xy>/rate under Lees-Edwards shear: (eta, standard error)."""
    deck = header(build.plugin, L, rate) + lees_edwards(integrator, rate, dt, int(20 / dt), steps)
    return shear_viscosity(parse_thermo(run_deck(deck, out, nprocs=nprocs).stdout)[-1], rate)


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
    lags, msd = msd_multi_origin(x, 100)
    t = lags * every * dt
    slopes = [diffusion_coefficient(t, msd[:, k::8].mean(axis=1), fit_from=2.0) for k in range(8)]
    return np.mean(slopes), np.std(slopes, ddof=1) / np.sqrt(8)
