"""Small LAMMPS decks shared by the tests and benchmarks."""

HEADER = """plugin load {plugin}
units lj
atom_style sphere
comm_modify vel yes
"""


def solvent_box(plugin, L=6.0, nsol=None, seed=12345, radius=0.27, boundary="p p p",
                ntypes=1, extra_create="", velocities=True, shear_rate=None, dims=None):
    """A periodic box of solvent at density 3 (radius 0.27, mass 1), L on a side or
    dims = (Lx, Ly, Lz). With shear_rate the box is triclinic (for fix deform) and the
    velocities start in the frame that compute temp/deform measures from,
    u_x = rate (y - ylo)."""
    lx, ly, lz = dims if dims is not None else (L, L, L)
    nsol = int(round(3 * lx * ly * lz)) if nsol is None else nsol
    region = (f"prism 0 {lx} 0 {ly} 0 {lz} 0 0 0" if shear_rate is not None
              else f"block 0 {lx} 0 {ly} 0 {lz}")
    vel = "velocity all create 1.0 4928 loop geom\n" if velocities else ""
    if velocities and shear_rate is not None:
        vel += f"velocity all ramp vx 0 {shear_rate * ly} y 0 {ly} sum yes\n"
    return HEADER.format(plugin=plugin) + f"""boundary {boundary}
region box {region}
create_box {ntypes} box
{extra_create}
create_atoms 1 random {nsol} {seed} NULL
set type 1 diameter {2 * radius}
set type 1 mass 1.0
{vel}neighbor 0.3 bin
neigh_modify every 1 delay 0 check yes
"""


def sorted_startup(steps):
    """A start-up run that sorts the atoms spatially: create_atoms leaves them in random
    order and LAMMPS sorts only every 1000 steps, which a long run would have done; the
    default sorting resumes after it."""
    return f"atom_modify sort 20 0.0\nrun {steps}\natom_modify sort 1000 0.0\n"


def dump_positions(name, every):
    return (f"dump pos all custom {every} {name} id x y z vx vy vz omegax omegay omegaz\n"
            "dump_modify pos sort id format float %.17g\n")


def read_last_dump(path):
    """id-sorted array of the last frame of a 'custom' dump."""
    import numpy as np
    lines = open(path).read().splitlines()
    start = max(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    return np.array([[float(v) for v in l.split()] for l in lines[start + 1:]])


# a solvent-colloid mixture exercising every kernel: linear ss, exponential cs and cc,
# shear friction of the paper's size between colloid and solvent
MIXTURE_PAIRS = """pair_style dpd/rot 1.0 1.0 34387
pair_coeff 1 1 25.0 4.5 4.5 0.25 1.0
pair_coeff 1 2 30.0 500 1800 0.25 1.6 exp 3.0
pair_coeff 2 2 100.0 0.045 0.045 0.25 2.4 exp 5.0
"""


def overlay_pairs(fused):
    """The same interactions as a fused dpd/rot set (`pair_coeff i j a gC gS s rc exp b`),
    with the exponential repulsion moved to exp/colloid under hybrid/overlay."""
    head, *coeffs = [line.split() for line in fused.strip().splitlines()]
    lines = [f"pair_style hybrid/overlay {' '.join(head[1:])} exp/colloid 1.0"]
    for c in coeffs:
        if "exp" in c:
            k = c.index("exp")
            i, j, a, rest, b = c[1], c[2], c[3], c[4:k], c[k + 1]
            lines.append(f"pair_coeff {i} {j} dpd/rot 0.0 {' '.join(rest)}")
            lines.append(f"pair_coeff {i} {j} exp/colloid {a} {b} {rest[-1]}")
        else:
            lines.append(f"pair_coeff {c[1]} {c[2]} dpd/rot {' '.join(c[3:])}")
    return "\n".join(lines) + "\n"


# the same interactions with the exponential repulsion from exp/colloid instead
MIXTURE_PAIRS_OVERLAY = overlay_pairs(MIXTURE_PAIRS)


# radii and masses of solvent (type 1) and colloids (type 2)
SUSPENSION_TYPES = """set type 1 diameter 0.54
set type 1 mass 1.0
set type 2 diameter 1.96
set type 2 mass 10.0
"""


def lees_edwards(integrator, rate, dt, equil, steps, every=10):
    """Lees-Edwards shear (fix deform xy remap v) with temp/deform and the pressure built
    on it; thermo columns c_td and c_p[4] (P_xy) every `every` steps of the last run."""
    return f"""fix 1 all {integrator}
fix 2 all deform 1 xy erate {rate} remap v
compute td all temp/deform
compute p all pressure td
thermo_style custom step c_td c_p[4]
timestep {dt}
thermo {every}
run {equil}
run {steps}
"""


def mixture(plugin, L=6.0, ncol=8, boundary="p p p", pairs=MIXTURE_PAIRS):
    # colloids first (kept apart), then solvent, then the solvent inside colloids removed
    colloids = f"create_atoms 2 random {ncol} 777 NULL overlap 2.2 maxtry 1000"
    deck = solvent_box(plugin, L=L, ntypes=2, boundary=boundary, extra_create=colloids,
                       velocities=False)
    return deck + SUSPENSION_TYPES + f"""velocity all create 1.0 4928 loop geom
group sol type 1
group col type 2
{pairs}delete_atoms overlap 0.9 sol col
"""


# translational and rotational temperatures of the solvent (sol) and colloid (col)
# groups; a subgroup's momentum is not conserved, so it keeps all 3 dof per particle
GROUP_TEMPERATURES = """compute ts sol temp
compute_modify ts extra/dof 0
compute rs sol temp/sphere dof rotate
compute tc col temp
compute_modify tc extra/dof 0
compute rc col temp/sphere dof rotate
"""
