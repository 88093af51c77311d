#!/usr/bin/python3
"""The colloids' structure at the end of each finished replica case (issue 39, item 5: is
a phi 0.5 channel in the disordered state that Figure 12's superposition assumes?): the
case's newest restart written out as a dump by LAMMPS, then ten Wolde's solid-like
fraction (dpdrot.structure.local_crystallinity) and the fraction of colloids in strings
along the flow (find_strings).

  /usr/bin/python3 examples/fig09-migration/end_structure.py [study_dir]
  (default $DPDROT_RUNS/fig09-replicas; writes end_structure.csv there)

in.fig09 writes no colloid dump during a run, so this gives the end state only, not the
strain at which a channel ordered."""

import sys
from collections import defaultdict
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1] / "python"))

from dpdrot import read_dump_cells, read_dump_frames  # noqa: E402
from dpdrot.figure import write_csv  # noqa: E402
from dpdrot.params import R_COLLOID  # noqa: E402
from dpdrot.rheology import CRYSTALLISED  # noqa: E402
from dpdrot.runner import _newest_restart as newest_restart, run_deck  # noqa: E402
from dpdrot.structure import BOND_CUT, find_strings, local_crystallinity  # noqa: E402
from dpdrot.study import study_dir  # noqa: E402

COLLOID_TYPE = 2
DECK = """plugin load dpdrotplugin.so
read_restart ${restart}
write_dump all custom end.dump id type x y z modify sort id
"""


def end_structure(case: Path) -> dict:
    state = newest_restart(case)         # the runner's own choice of slot
    if state is None:
        raise FileNotFoundError(f"{case}: no complete restart")
    restart, time = case / f"restart{state['slot']}", float(state["time"])
    # beside the cases, not in one (a case's folder holds only what its runner writes)
    work = case.parent / "end_structure" / case.name
    run_deck(DECK, work, variables={"restart": restart}, log="log.end_structure")
    dump = work / "end.dump"
    atoms = read_dump_frames(dump, ["type", "x", "y", "z"])[-1]
    x = atoms[atoms[:, 0] == COLLOID_TYPE][:, 1:]
    cell = read_dump_cells(dump)[-1]
    crystal = local_crystallinity(x, cell, BOND_CUT * R_COLLOID)
    return dict(case=case.name, time=time, colloids=len(x), solid=crystal.solid_fraction,
                largest=crystal.largest, strings=find_strings(x, cell).fraction)


def main(folder=None):
    folder = Path(folder or study_dir("fig09-replicas"))
    rows = [end_structure(c) for c in sorted(folder.iterdir()) if (c / "done").exists()]
    if not rows:
        raise SystemExit(f"end_structure: no finished case in {folder}")
    states = defaultdict(list)
    for r in rows:
        print(f"  {r['case']}: at {r['time']:g} time units, {r['colloids']} colloids: solid-like "
              f"{r['solid']:.3f} (largest crystallite {r['largest']}), in x-strings "
              f"{r['strings']:.3f}" + (" ordered" if r["solid"] > CRYSTALLISED else ""))
        states[r["case"].rsplit("_s", 1)[0]].append(r)
    for state, rs in states.items():
        ordered = sum(r["solid"] > CRYSTALLISED for r in rs)
        print(f"{state}: {ordered} of {len(rs)} starts ordered (solid-like above "
              f"{CRYSTALLISED:g}); solid-like {np.mean([r['solid'] for r in rs]):.3f}, "
              f"x-strings {np.mean([r['strings'] for r in rs]):.3f} (mean over starts)")
    write_csv(folder / "end_structure.csv",
              ["case", "time_units", "colloids", "solid_like", "largest_crystallite", "x_strings"],
              [(r["case"], r["time"], r["colloids"], r["solid"], r["largest"], r["strings"])
               for r in rows], fmt=["s", "g", "d", ".4f", "d", ".4f"])
    print(f"wrote {folder / 'end_structure.csv'}")


if __name__ == "__main__":
    main(*sys.argv[1:])
