#!/usr/bin/python3
"""How disordered the suspension builder's start is: builds with several seeds at each
volume fraction, the colloids dumped straight after the builder (or after --relax time
units more of colloid-only Langevin dynamics, the equilibrium-fluid reference), and their
disorder measures (dpdrot.structure.disorder: Q6 over its independent-bond value, the
(x, y) contact pairs' 15-75 degree share, <cos 4 theta> of the contacts in three planes,
the closest pair and its force) with the wall time of a build; builder_structure.csv (one
row per build) and builder_structure.png (the contact-angle histograms) in --out.
doc/structure.md records its output.

  /usr/bin/python3 bench/builder_structure.py [--L 10] [--phi 0.4,0.64] [--seeds 8]
      [--first-seed 1] [--relax 0] [--warmup 2000] [--builder FILE] [--np 1]
      [--var NAME=VALUE ...] [--out build/bench/builder_structure]

--var sets a builder variable (the compression's build_compress, build_relax, ...).

--builder runs another file with the builder's interface, e.g. the fcc-lattice builder
before issue 19: git show 9e296a3:examples/common/suspension.lmp > /tmp/fcc_builder.lmp"""

import argparse
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "python"))

from dpdrot import loop_times, read_dump_cells, read_dump_frames, run_deck  # noqa: E402
from dpdrot.decks import BUILDER, COLLOID_SNAPSHOT, suspension  # noqa: E402
from dpdrot.figure import Figure  # noqa: E402
from dpdrot.params import coefficients  # noqa: E402
from dpdrot.structure import disorder  # noqa: E402

# the equilibrium-fluid reference: the colloids alone, Langevin at T, after the builder
RELAX = """delete_atoms group sol
fix relax_t col langevin ${{T}} ${{T}} 1.0 {seed}
fix relax_i col nve
timestep 0.01
run {steps}
"""


def cc_force(r):
    """Colloid-colloid pair force and energy of the shipped set at separation r."""
    c = coefficients()[(2, 2)]
    a, b, rc = c["a"], c["b"], c["rc"]
    amp = a / (1 - np.exp(-b))
    force = amp * (np.exp(-b * r / rc) - np.exp(-b))
    energy = amp * ((rc / b) * (np.exp(-b * r / rc) - np.exp(-b)) - np.exp(-b) * (rc - r))
    return force, energy


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--L", type=float, default=10.0)
    ap.add_argument("--phi", default="0.4,0.64")
    ap.add_argument("--seeds", type=int, default=8)
    ap.add_argument("--first-seed", type=int, default=1)
    ap.add_argument("--relax", type=float, default=0.0, help="time units of colloid-only Langevin")
    ap.add_argument("--warmup", type=int, default=2000)
    ap.add_argument("--builder", type=Path, default=BUILDER)
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--var", action="append", default=[], metavar="NAME=VALUE")
    ap.add_argument("--out", type=Path, default=REPO / "build" / "bench" / "builder_structure")
    args = ap.parse_args()
    variables = dict(v.split("=", 1) for v in args.var)
    print(f"builder {args.builder}, L = {args.L}, {args.seeds} seeds from {args.first_seed},"
          f" relax {args.relax} time units, warmup {args.warmup} steps {variables or ''}")
    args.out.mkdir(parents=True, exist_ok=True)
    fig = Figure(args.out, "builder_structure",
                 f"Disorder of the builder's start: {args.builder.name}")
    ax = fig.axes(figsize=(5.5, 4))
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for phi in (float(p) for p in args.phi.split(",")):
            frames, boxes, walls, loops = [], [], [], []
            for seed in range(args.first_seed, args.first_seed + args.seeds):
                deck = suspension(L=args.L, phi=phi, builder=args.builder.resolve(),
                                  build_seed=seed, warmup=args.warmup, **variables)
                if args.relax > 0:
                    deck += RELAX.format(seed=seed + 7, steps=round(args.relax / 0.01))
                out = Path(tmp) / f"phi{phi}_{seed}"
                start = time.perf_counter()
                proc = run_deck(deck + COLLOID_SNAPSHOT, out, nprocs=args.np)
                walls.append(time.perf_counter() - start)
                loops.append(sum(loop_times(proc.stdout)))
                frames.append(read_dump_frames(out / "col.dump", ["x", "y", "z"])[0])
                boxes.append(read_dump_cells(out / "col.dump")[0])
            d = disorder(frames, boxes)
            force, energy = cc_force(d.min_distance)
            fig.say(f"phi = {phi}: {len(frames[0])} colloids; {d}; its force {force:.0f},"
                    f" energy {energy:.1f} kT; wall {np.mean(walls):.2f} s per build"
                    f" (LAMMPS runs {np.mean(loops):.2f} s)")
            angles = d.all_planes
            ax.plot(0.5 * (angles.edges[1:] + angles.edges[:-1]), angles.relative, "o-",
                    label=f"phi = {phi}")
            rows += [(phi, seed, *values) for seed, *values in zip(
                range(args.first_seed, args.first_seed + args.seeds), d.q6, d.q6_ratio,
                d.flow_plane.frame["share"], angles.frame["cos4"], walls)]
    ax.axhline(1.0, color="k", lw=0.5)
    ax.set_xlabel("in-plane angle of contact pairs (deg), (x,y) (x,z) (y,z) pooled")
    ax.set_ylabel("pairs / isotropic")
    ax.set_title(f"{args.builder.name}, L = {args.L}, {args.seeds} builds", fontsize=9)
    ax.legend(fontsize=8)
    fig.save(["phi", "seed", "q6", "q6_over_random", "share_15_75_xy", "cos4", "wall_s"], rows)


if __name__ == "__main__":
    main()
