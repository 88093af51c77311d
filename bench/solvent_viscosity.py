#!/usr/bin/python3
"""Solvent viscosity by two independent methods, with spins free and spins frozen:
reverse Poiseuille flow (velocity profile; Backer et al. 2005) and Lees-Edwards shear
(-<P_xy>/rate, LAMMPS's xy virial component, sum r_x F_y). Also D from the MSD and the
Stokes-Einstein radius kT / (6 pi eta D).

  /usr/bin/python3 bench/solvent_viscosity.py [--L 10] [--time 100] [--out DIR]

With free spins the two methods must agree; with frozen spins (fix nve: omega stays 0)
the noncentral forces make the virial asymmetric and -P_xy/rate is not the momentum
flux, while the RPF profile still measures it."""

import argparse
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "python"))

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from dpdrot.decks import lees_edwards, solvent_box  # noqa: E402
from dpdrot import (Build, block_average, diffusion_coefficient, msd_multi_origin,  # noqa: E402
                    parse_thermo, read_dump_frames, rpf_viscosity, run_deck,
                    shear_viscosity)

DT = 0.005
PAIR = "pair_style dpd/rot 1.0 1.0 2981\npair_coeff 1 1 25.0 4.5 4.5 0.25\n"


def header(plugin, L, rate=None):
    return solvent_box(plugin, L=L, seed=8191, shear_rate=rate) + PAIR


def rpf(build, out, L, steps, integrator, g):
    nbins = 40
    deck = header(build.plugin, L) + f"""fix 1 all {integrator}
variable fx atom mass*{g}*(2*(y<{L / 2})-1)
fix 2 all addforce v_fx 0.0 0.0
compute layers all chunk/atom bin/1d y lower {1.0 / nbins} units reduced
timestep {DT}
run {int(20 / DT)}
fix prof all ave/chunk 10 100 1000 layers vx file profile.txt
run {steps}
"""
    run_deck(deck, out)
    rows = [l.split() for l in (out / "profile.txt").read_text().splitlines()
            if not l.startswith("#")]
    data = np.array([[float(v) for v in r] for r in rows if len(r) == 4]).reshape(-1, nbins, 4)
    y = data[0, :, 1] * L
    etas = [rpf_viscosity(y, blk[:, 3], L, 3.0, g).eta for blk in data]
    nb = 10
    per = np.array(etas[: len(etas) // nb * nb]).reshape(nb, -1).mean(axis=1)
    return y, data[:, :, 3].mean(axis=0), per.mean(), per.std(ddof=1) / np.sqrt(nb)


def lees_edwards_run(build, out, L, steps, integrator, rate):
    deck = header(build.plugin, L, rate) + lees_edwards(integrator, rate, DT, int(20 / DT), steps)
    return shear_viscosity(parse_thermo(run_deck(deck, out).stdout)[-1], rate)


def diffusion(build, out, L, integrator):
    deck = header(build.plugin, L) + f"""fix 1 all {integrator}
timestep {DT}
run 1000
dump u all custom 20 traj.dump id xu yu zu
dump_modify u sort id
run 10000
"""
    run_deck(deck, out)
    x = read_dump_frames(out / "traj.dump", ["xu", "yu", "zu"])
    lags, msd = msd_multi_origin(x, 100)
    t = lags * 20 * DT
    slopes = [diffusion_coefficient(t, msd[:, k::8].mean(axis=1), fit_from=2.0) for k in range(8)]
    return np.mean(slopes), np.std(slopes, ddof=1) / np.sqrt(8)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--L", type=float, default=10.0)
    ap.add_argument("--time", type=float, default=100.0)
    ap.add_argument("--g", type=float, default=0.3)
    ap.add_argument("--rate", type=float, default=0.5)
    ap.add_argument("--out", default=str(REPO / "build/bench/solvent_viscosity"))
    args = ap.parse_args()
    build = Build.find()
    out = Path(args.out)
    steps = int(args.time / DT)
    rows = []
    fig, ax = plt.subplots(figsize=(6, 4))
    for label, integ in (("spins free", "nve/sphere"), ("spins frozen", "nve")):
        y, v, eta_rpf, se_rpf = rpf(build, out / f"rpf_{integ.replace('/', '_')}", args.L,
                                    steps, integ, args.g)
        eta_le, se_le = lees_edwards_run(build, out / f"le_{integ.replace('/', '_')}", args.L,
                                     steps, integ, args.rate)
        D, se_D = diffusion(build, out / f"msd_{integ.replace('/', '_')}", args.L, integ)
        rse = 1.0 / (6 * np.pi * eta_rpf * D)
        rse_se = rse * np.hypot(se_rpf / eta_rpf, se_D / D)
        rows.append((label, eta_rpf, se_rpf, eta_le, se_le, D, se_D, rse, rse_se))
        print(f"{label:13s} eta_RPF {eta_rpf:.3f} +- {se_rpf:.3f}   eta_LE(-Pxy/rate) "
              f"{eta_le:.3f} +- {se_le:.3f}   D {D:.4f} +- {se_D:.4f}   "
              f"R_SE = kT/(6 pi eta_RPF D) {rse:.3f} +- {rse_se:.3f}", flush=True)
        ax.plot(y, v, "o", ms=3, label=label)
    ax.set_xlabel("y")
    ax.set_ylabel("<v_x>")
    ax.legend()
    fig.tight_layout()
    out.mkdir(parents=True, exist_ok=True)
    fig.savefig(out / "rpf_profiles.png", dpi=110)
    with open(out / "solvent_viscosity.csv", "w") as fh:
        fh.write("case,eta_rpf,eta_rpf_sem,eta_le,eta_le_sem,D,D_sem,R_SE,R_SE_sem\n")
        fh.writelines(",".join([r[0]] + [f"{v:.5g}" for v in r[1:]]) + "\n" for r in rows)
    print(f"wrote {out / 'solvent_viscosity.csv'} and {out / 'rpf_profiles.png'}")


if __name__ == "__main__":
    main()
