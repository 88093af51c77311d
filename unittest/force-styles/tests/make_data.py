#!/usr/bin/env python3
"""Write the data files of the harness inputs (run once; the files are committed).

data.dpdrot      atom_style sphere, 3 types, polydisperse diameters, random velocities
                 and spins: the pair-style tests (in.dpdrot)
data.dpdrot_mol  atom_style hybrid full sphere (real units), 5 types, 5 bond and 4 angle
                 types (no bonds): LAMMPS's fix harness sets up an lj/cut + harmonic force field for
                 5 types and groups by molecule before our post_commands replace it
                 (in.dpdrot_mol)
"""
import math
import pathlib
import random

here = pathlib.Path(__file__).resolve().parent


def atoms(rng, n_by_type, box, mass, diam, vscale=1.0):
    out = []
    tag = 0
    for t, n in enumerate(n_by_type, start=1):
        for _ in range(n):
            tag += 1
            d = rng.uniform(*diam[t])
            m = mass[t] * rng.uniform(0.8, 1.25)
            rho = m / (math.pi / 6.0 * d**3)
            x = [rng.uniform(0.0, box) for _ in range(3)]
            v = [rng.gauss(0.0, vscale / math.sqrt(m)) for _ in range(3)]
            inertia = 0.1 * m * d * d
            w = [rng.gauss(0.0, vscale / math.sqrt(inertia)) for _ in range(3)]
            out.append((tag, t, d, rho, x, v, w))
    return out


def write_sphere(path, rng):
    box = 5.0
    mass = {1: 1.0, 2: 8.0, 3: 2.0}
    diam = {1: (0.3, 0.7), 2: (1.6, 2.4), 3: (0.8, 1.2)}
    rows = atoms(rng, (26, 6, 8), box, mass, diam)
    with open(path, "w") as f:
        f.write("DPD-ROT harness input: polydisperse spheres (unittest/force-styles/tests/make_data.py)\n\n")
        f.write(f"{len(rows)} atoms\n3 atom types\n\n")
        for ax in "xyz":
            f.write(f"0.0 {box} {ax}lo {ax}hi\n")
        f.write("\nAtoms # sphere\n\n")
        for tag, t, d, rho, x, v, w in rows:
            f.write(f"{tag} {t} {d:.6f} {rho:.6f} {x[0]:.6f} {x[1]:.6f} {x[2]:.6f}\n")
        f.write("\nVelocities\n\n")
        for tag, t, d, rho, x, v, w in rows:
            f.write(f"{tag} {v[0]:.6f} {v[1]:.6f} {v[2]:.6f} {w[0]:.6f} {w[1]:.6f} {w[2]:.6f}\n")


def write_mol(path, rng):
    box = 6.0
    mass = {1: 1.0, 2: 1.0, 3: 2.0, 4: 4.0, 5: 1.5}
    diam = {1: (0.3, 0.7), 2: (0.3, 0.7), 3: (0.6, 1.0), 4: (1.0, 1.6), 5: (0.4, 0.8)}
    # real units (the fix harness's dt is 0.25): velocities ~0.01 A/fs
    rows = atoms(rng, (8, 8, 6, 4, 4), box, mass, diam, vscale=0.01)
    with open(path, "w") as f:
        f.write("DPD-ROT harness input: spheres with molecule IDs (unittest/force-styles/tests/make_data.py)\n\n")
        f.write(f"{len(rows)} atoms\n5 atom types\n0 bonds\n5 bond types\n0 angles\n4 angle types\n\n")
        for ax in "xyz":
            f.write(f"0.0 {box} {ax}lo {ax}hi\n")
        # hybrid full sphere: id type x y z  molecule q  diameter density
        f.write("\nAtoms # hybrid\n\n")
        for k, (tag, t, d, rho, x, v, w) in enumerate(rows):
            mol = 1 + k % 5
            f.write(f"{tag} {t} {x[0]:.6f} {x[1]:.6f} {x[2]:.6f} {mol} 0.0 {d:.6f} {rho:.6f}\n")
        f.write("\nVelocities\n\n")
        for tag, t, d, rho, x, v, w in rows:
            f.write(f"{tag} {v[0]:.8f} {v[1]:.8f} {v[2]:.8f} {w[0]:.8f} {w[1]:.8f} {w[2]:.8f}\n")


if __name__ == "__main__":
    write_sphere(here / "data.dpdrot", random.Random(24))
    write_mol(here / "data.dpdrot_mol", random.Random(2410))
