#!/usr/bin/python3
"""Solvent viscosity by two independent methods, with spins free and spins frozen:
reverse Poiseuille flow (velocity profile; Backer et al. 2005) and Lees-Edwards shear
(-<P_xy>/rate, LAMMPS's xy virial component, sum r_x F_y). Also D from the MSD and the
Stokes-Einstein radius kT / (6 pi eta D).

  /usr/bin/python3 bench/solvent_viscosity.py [--L 10] [--time 100] [--dt 0.005]
                                              [--free-only] [--out DIR]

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

from dpdrot import Build  # noqa: E402
from dpdrot.solvent import diffusion, lees_edwards_run, rpf  # noqa: E402

DT = 0.005   # default time step; --dt changes it


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--L", type=float, default=10.0)
    ap.add_argument("--time", type=float, default=100.0)
    ap.add_argument("--g", type=float, default=0.3)
    ap.add_argument("--rate", type=float, default=0.5)
    ap.add_argument("--dt", type=float, default=DT)
    ap.add_argument("--free-only", action="store_true", help="skip the frozen-spin case")
    ap.add_argument("--out", default=str(REPO / "build/bench/solvent_viscosity"))
    args = ap.parse_args()
    build = Build.find()
    out = Path(args.out)
    steps = int(args.time / args.dt)
    rows = []
    fig, ax = plt.subplots(figsize=(6, 4))
    cases = (("spins free", "nve/sphere"), ("spins frozen", "nve"))
    for label, integ in cases[:1] if args.free_only else cases:
        y, v, eta_rpf, se_rpf = rpf(build, out / f"rpf_{integ.replace('/', '_')}", args.L,
                                    steps, integ, args.g, args.dt)
        eta_le, se_le = lees_edwards_run(build, out / f"le_{integ.replace('/', '_')}", args.L,
                                     steps, integ, args.rate, args.dt)
        D, se_D = diffusion(build, out / f"msd_{integ.replace('/', '_')}", args.L, integ, args.dt)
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
