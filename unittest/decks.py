"""Small LAMMPS decks shared by the tests."""

HEADER = """plugin load {plugin}
units lj
atom_style sphere
comm_modify vel yes
"""


def solvent_box(plugin, L=6.0, nsol=None, seed=12345, radius=0.27, boundary="p p p",
                ntypes=1, extra_create="", velocities=True):
    """A periodic box of solvent at density 3 (radius 0.27, mass 1)."""
    nsol = int(round(3 * L**3)) if nsol is None else nsol
    return HEADER.format(plugin=plugin) + f"""boundary {boundary}
region box block 0 {L} 0 {L} 0 {L}
create_box {ntypes} box
{extra_create}
create_atoms 1 random {nsol} {seed} NULL
set type 1 diameter {2 * radius}
set type 1 mass 1.0
{"velocity all create 1.0 4928 loop geom" if velocities else ""}
neighbor 0.3 bin
neigh_modify every 1 delay 0 check yes
"""


def dump_positions(name, every):
    return (f"dump pos all custom {every} {name} id x y z vx vy vz omegax omegay omegaz\n"
            "dump_modify pos sort id format float %.17g\n")


def read_last_dump(path):
    """id-sorted array of the last frame of a 'custom' dump."""
    import numpy as np
    lines = open(path).read().splitlines()
    start = max(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    return np.array([[float(v) for v in l.split()] for l in lines[start + 1:]])
