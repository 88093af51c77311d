"""Small LAMMPS decks shared by the tests and benchmarks. Suspensions come from the one
builder, examples/common/suspension.lmp (suspension() below); pair coefficients from the
parameter files in potentials/ (dpdrot.params)."""

from . import params

REPO = params.REPO
# the deck contract's paths (examples/README.md): -var potentials and -var examples
PATHS = dict(potentials=REPO / "potentials", examples=REPO / "examples")

HEADER = """plugin load {plugin}
units lj
atom_style sphere
comm_modify vel yes
"""


def solvent_box(plugin, L=6.0, nsol=None, seed=12345, radius=params.R_SOLVENT, boundary="p p p",
                velocities=True, shear_rate=None, dims=None):
    """A periodic box of solvent at density 3 (radius R_solvent, mass 1), L on a side or
    dims = (Lx, Ly, Lz). With shear_rate the box is triclinic (for fix deform) and the
    velocities start in the frame that compute temp/deform measures from,
    u_x = rate (y - ylo)."""
    lx, ly, lz = dims if dims is not None else (L, L, L)
    nsol = int(round(params.SOLVENT_DENSITY * lx * ly * lz)) if nsol is None else nsol
    region = (f"prism 0 {lx} 0 {ly} 0 {lz} 0 0 0" if shear_rate is not None
              else f"block 0 {lx} 0 {ly} 0 {lz}")
    vel = f"velocity all create {params.KT} 4928 loop geom\n" if velocities else ""
    if velocities and shear_rate is not None:
        vel += f"velocity all ramp vx 0 {shear_rate * ly} y 0 {ly} sum yes\n"
    return HEADER.format(plugin=plugin) + f"""boundary {boundary}
region box {region}
create_box 1 box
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


# the provisional (pre-calibration) set of potentials/provisional.lmp, which the tests and
# the benchmark records use: linear ss, exponential cs and cc, the paper's frictions
MIXTURE_PAIRS = params.pair_lines(params.PROVISIONAL_SET)
# its radii, masses and pair style, for decks that place their own atoms
PROVISIONAL = f"include {params.PROVISIONAL_SET}\n"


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


BUILDER = REPO / "examples" / "common" / "suspension.lmp"


def suspension(L=10.0, phi=None, ncol=None, set_file="suspension.lmp", box="ortho",
               pairs=None, builder=BUILDER, **variables):
    """A deck that builds a suspension with examples/common/suspension.lmp: parameter set
    set_file from potentials/, a cubic box of side L at volume fraction phi, or with exactly
    ncol colloids; box "tilted" for fix deform. Further builder variables (build_seed,
    warmup) as keywords. pairs, if given, replaces the set's pair style after the build
    (e.g. overlay_pairs(...)). builder: another file with the builder's interface (to
    compare with an earlier version). Leaves groups sol and col, velocities at the set's
    T."""
    if (phi is None) == (ncol is None):
        raise ValueError("give phi or ncol")
    if ncol is not None:
        radius = params.value("R_colloid", REPO / "potentials" / set_file)
        phi = ncol * params.colloid_volume(radius) / L**3
    settings = dict(PATHS, L=L, phi=f"{phi:.12g}", set=set_file, box=box, **variables)
    lines = [f"include {REPO}/examples/common/suspension_init.lmp"]
    lines += [f"variable {k} index {v}" for k, v in settings.items()]
    lines += [f"include {builder}"]
    return "\n".join(lines) + "\n" + (pairs or "")


# the colloid positions of the current state, id-sorted, in col.dump (dpdrot.readers)
COLLOID_SNAPSHOT = "write_dump col custom col.dump id x y z modify sort id\n"


def mixture(L=6.0, ncol=8, pairs=None):
    """The provisional set's suspension (ncol colloids in a box of side L) from the builder:
    a solvent-colloid mixture exercising every kernel, for tests and benchmarks."""
    return suspension(L=L, ncol=ncol, set_file="provisional.lmp", pairs=pairs)


# translational and rotational temperatures of the solvent (sol) and colloid (col)
# groups; a subgroup's momentum is not conserved, so it keeps all 3 dof per particle
GROUP_TEMPERATURES = """compute ts sol temp
compute_modify ts extra/dof 0
compute rs sol temp/sphere dof rotate
compute tc col temp
compute_modify tc extra/dof 0
compute rc col temp/sphere dof rotate
"""
