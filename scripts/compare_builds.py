#!/usr/bin/python3
"""Trajectories of two builds of the plugin against each other, bitwise: for a refactor that
must not change the physics. Every variant starts from one mixture (written once by the
first build), runs STEPS steps with each build and writes its final positions, velocities,
spins and forces at full precision; the script reports each variant as identical or as
the largest difference, and exits 1 on any difference.

  /usr/bin/python3 scripts/compare_builds.py OLD_BUILD NEW_BUILD [--steps 100] [--out DIR]
      [--only NAME,...]

A build directory is one with dpdrotplugin.so and lmp (cmake's build/, or a copy); compare
portable builds (-DDPDROT_NATIVE=OFF) for bitwise identity: the native build's FMA
contraction may differ between two correct codes. The variants are the ones the physics
depends on: both integrators, the kernel kinds (shear or not, envelopes s = 1, 0.5, 0.25 and
a general s), newton off, the exp/colloid overlay, Lees-Edwards shear, OpenMP threads (2
and 4), two MPI ranks and two ranks of two threads."""

import argparse
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "python"))

from dpdrot.decks import MIXTURE_PAIRS, mixture, overlay_pairs  # noqa: E402
from dpdrot.runner import Build, run_deck  # noqa: E402

START = """plugin load {plugin}
units lj
atom_style sphere
comm_modify vel yes
{newton}read_data {data}
{pairs}neighbor 0.3 bin
neigh_modify every 1 delay 0 check yes
"""
FINAL = ("write_dump all custom final.dump id x y z vx vy vz omegax omegay omegaz fx fy fz "
         "tqx tqy tqz modify sort id format float %.17g\n")
SHARDLOW = "fix sweep all shardlow/rot\nfix integrate all mvv/rot\ntimestep 0.005\n"
MVV = "fix integrate all mvv/rot\ntimestep 0.0002\n"


def with_field(pairs, field, value):
    """The mixture's pair lines with one pair_coeff field (5: gammaS, 6: the envelope
    exponent s) set to value in every line."""
    out = []
    for line in pairs.strip().splitlines():
        w = line.split()
        if w[0] == "pair_coeff":
            w[field] = str(value)
        out.append(" ".join(w))
    return "\n".join(out) + "\n"


GAMMA_S, ENVELOPE = 5, 6


def no_shear(pairs):
    return with_field(pairs, GAMMA_S, 0.0)


def with_envelope(pairs, s):
    return with_field(pairs, ENVELOPE, s)


# name: (pair lines, integrator and extra commands, nprocs, LAMMPS arguments)
VARIANTS = {
    "shardlow": (MIXTURE_PAIRS, SHARDLOW, 1, []),
    "mvv": (MIXTURE_PAIRS, MVV, 1, []),
    "shardlow_no_shear": (no_shear(MIXTURE_PAIRS), SHARDLOW, 1, []),
    "mvv_no_shear": (no_shear(MIXTURE_PAIRS), MVV, 1, []),
    "shardlow_s1": (with_envelope(MIXTURE_PAIRS, 1.0), SHARDLOW, 1, []),
    "shardlow_s0.5": (with_envelope(MIXTURE_PAIRS, 0.5), SHARDLOW, 1, []),
    "shardlow_s0.4": (with_envelope(MIXTURE_PAIRS, 0.4), SHARDLOW, 1, []),
    "mvv_s0.4": (with_envelope(MIXTURE_PAIRS, 0.4), MVV, 1, []),
    "shardlow_newton_off": (MIXTURE_PAIRS, SHARDLOW, 1, ["newton off"]),
    "mvv_overlay": (overlay_pairs(MIXTURE_PAIRS), MVV, 1, []),
    "shardlow_sheared": (MIXTURE_PAIRS, "change_box all triclinic\n" + SHARDLOW
                         + "fix shear all deform 1 xy erate 0.05 remap v\n", 1, []),
    "mvv_omp": (MIXTURE_PAIRS, MVV, 1, ["-sf", "omp", "-pk", "omp", "2"]),
    "shardlow_omp": (MIXTURE_PAIRS, SHARDLOW, 1, ["-sf", "omp", "-pk", "omp", "2"]),
    "shardlow_omp4": (MIXTURE_PAIRS, SHARDLOW, 1, ["-sf", "omp", "-pk", "omp", "4"]),
    "shardlow_2ranks": (MIXTURE_PAIRS, SHARDLOW, 2, []),
    "shardlow_2ranks_omp": (MIXTURE_PAIRS, SHARDLOW, 2, ["-sf", "omp", "-pk", "omp", "2"]),
    "mvv_2ranks": (MIXTURE_PAIRS, MVV, 2, []),
}


def run_variant(build, name, data, out, steps):
    pairs, integrate, nprocs, args = VARIANTS[name]
    newton = "newton off\n" if "newton off" in args else ""
    lmp_args = [a for a in args if a != "newton off"]
    deck = START.format(plugin=build.plugin, data=data, pairs=pairs, newton=newton)
    deck += integrate + f"run {steps}\n" + FINAL
    path = out / name
    run_deck(deck, path, nprocs=nprocs, build=build, args=lmp_args)
    return (path / "final.dump").read_bytes()


def largest_difference(a: bytes, b: bytes) -> str:
    def table(raw):
        lines = raw.decode().splitlines()
        start = next(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS")) + 1
        return np.array([[float(v) for v in l.split()] for l in lines[start:]])
    ta, tb = table(a), table(b)
    if ta.shape != tb.shape:
        return f"shapes {ta.shape} and {tb.shape}"
    d = np.abs(ta - tb) / np.maximum(np.abs(ta), 1e-300)
    k = np.unravel_index(np.argmax(d), d.shape)
    return f"largest relative difference {d[k]:.2e} (atom row {k[0]}, column {k[1]})"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("old", type=Path)
    ap.add_argument("new", type=Path)
    ap.add_argument("--steps", type=int, default=100)
    ap.add_argument("--out", type=Path, default=REPO / "build/compare-builds")
    ap.add_argument("--only", default="")
    a = ap.parse_args()
    old, new = Build(a.old.resolve()), Build(a.new.resolve())
    names = a.only.split(",") if a.only else list(VARIANTS)
    a.out.mkdir(parents=True, exist_ok=True)
    run_deck(mixture() + "write_data mixture.data nocoeff\n", a.out / "start", build=old)
    data = a.out / "start/mixture.data"
    differ = 0
    for name in names:
        x = run_variant(old, name, data, a.out / "old", a.steps)
        y = run_variant(new, name, data, a.out / "new", a.steps)
        verdict = "identical" if x == y else largest_difference(x, y)
        differ += x != y
        print(f"{name:22s} {verdict}", flush=True)
    print(f"{len(names) - differ} identical, {differ} different")
    sys.exit(1 if differ else 0)


if __name__ == "__main__":
    main()
